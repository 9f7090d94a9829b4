// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkVarianceOcclusionCutRule.h
 * @brief  What VTK's cropping regions and clipping planes remove, on the CPU.
 *
 * One rule for vtkVarianceOcclusionVolumeMapper (its visible-part map) and
 * vtkVarianceOcclusionReferenceRenderer (its view rays and occluders); the
 * shader's vo_visible follows it. Cropping as vtkVolumeMapper's: along each
 * axis [min, max) is the middle region, region x + 3 y + 9 z is kept where
 * its bit of the flags is set. A clipping plane (n, w) keeps the points where
 * dot(n, p) + w >= 0.
 */
#ifndef vtkVarianceOcclusionCutRule_h
#define vtkVarianceOcclusionCutRule_h

#include "vtkVarianceOcclusionABINamespace.h" // For VTK_ABI_NAMESPACE_BEGIN

VTK_ABI_NAMESPACE_BEGIN
/// Whether cropping removes p, for planes (xmin, xmax, ymin, ymax, zmin, zmax).
template <typename Real>
bool vtkVarianceOcclusionIsCropped(const Real planes[6], int flags, const double p[3])
{
  auto region = [](double x, double low, double high) { return x < low ? 0 : (x < high ? 1 : 2); };
  const int r = region(p[0], planes[0], planes[1]) + 3 * region(p[1], planes[2], planes[3]) +
    9 * region(p[2], planes[4], planes[5]);
  return ((flags >> r) & 1) == 0;
}

/// Whether one of count planes (each indexable as n.x, n.y, n.z, w) removes p.
template <typename Plane>
bool vtkVarianceOcclusionIsClipped(const Plane* planes, int count, const double p[3])
{
  for (int i = 0; i < count; ++i)
  {
    if (planes[i][0] * p[0] + planes[i][1] * p[1] + planes[i][2] * p[2] + planes[i][3] < 0.0)
    {
      return true;
    }
  }
  return false;
}

VTK_ABI_NAMESPACE_END
#endif
// VTK-HeaderTest-Exclude: vtkVarianceOcclusionCutRule.h
