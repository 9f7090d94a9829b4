// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkVarianceOcclusionExampleProperty.h
 * @brief The opaque isosurface property the example programs share.
 */
#ifndef vtkVarianceOcclusionExampleProperty_h
#define vtkVarianceOcclusionExampleProperty_h

#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkSmartPointer.h"
#include "vtkVolumeProperty.h"

/// One color over the data range, opacity 1, linear interpolation and the
/// isovalue: an opaque isosurface. Shading and coefficients are the
/// caller's.
inline vtkSmartPointer<vtkVolumeProperty> vtkVarianceOcclusionOpaqueIsosurface(
  const double range[2], double isovalue, const double rgb[3])
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(range[0], rgb[0], rgb[1], rgb[2]);
  color->AddRGBPoint(range[1], rgb[0], rgb[1], rgb[2]);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(range[0], 1.0);
  opacity->AddPoint(range[1], 1.0);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  property->GetIsoSurfaceValues()->SetValue(0, isovalue);
  return property;
}

#endif
