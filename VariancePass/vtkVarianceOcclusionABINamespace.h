// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkVarianceOcclusionABINamespace.h
 * @brief  VTK_ABI_NAMESPACE_BEGIN and VTK_ABI_NAMESPACE_END on every VTK.
 *
 * VTK's own (vtkABINamespace.h) where VTK has them, from 9.3; empty on the
 * VTKs before, so that the modules' classes sit in VTK's ABI namespace
 * wherever VTK builds with one.
 */
#ifndef vtkVarianceOcclusionABINamespace_h
#define vtkVarianceOcclusionABINamespace_h

#if defined(__has_include)
#if __has_include("vtkABINamespace.h")
#include "vtkABINamespace.h"
#endif
#endif
#ifndef VTK_ABI_NAMESPACE_BEGIN
#define VTK_ABI_NAMESPACE_BEGIN
#define VTK_ABI_NAMESPACE_END
#endif

#endif // vtkVarianceOcclusionABINamespace_h
// VTK-HeaderTest-Exclude: vtkVarianceOcclusionABINamespace.h
