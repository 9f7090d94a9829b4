// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkVarianceOcclusionTestReferenceUtilities.h
 * @brief Test helper: small pieces shared by the tests of
 * vtkVarianceOcclusionReferenceRenderer.
 *
 * Volumes sampled from an analytic field, cameras looking straight down, and
 * access to the renderer's output arrays.
 */
#ifndef vtkVarianceOcclusionTestReferenceUtilities_h
#define vtkVarianceOcclusionTestReferenceUtilities_h

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkVarianceOcclusionReferenceRenderer.h"

#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>
#include <functional>

namespace vtkVarianceOcclusionReferenceTest
{
using glm::dvec3;

/// A float volume of n[0] x n[1] x n[2] samples, spacing 1, origin 0, with
/// value field(x) at voxel x.
inline vtkSmartPointer<vtkImageData> MakeVolume(
  int nx, int ny, int nz, const std::function<double(const dvec3&)>& field)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  image->SetSpacing(1.0, 1.0, 1.0);
  image->SetOrigin(0.0, 0.0, 0.0);
  image->AllocateScalars(VTK_FLOAT, 1);
  float* values = static_cast<float*>(image->GetScalarPointer());
  for (int k = 0; k < nz; ++k)
  {
    for (int j = 0; j < ny; ++j)
    {
      for (int i = 0; i < nx; ++i)
      {
        *values++ = static_cast<float>(field(dvec3(i, j, k)));
      }
    }
  }
  return image;
}

/// A parallel-projection camera at height z above (x, y), looking down -z
/// with +y up, showing [x - scale * aspect, x + scale * aspect] x
/// [y - scale, y + scale].
inline vtkSmartPointer<vtkCamera> TopCamera(double x, double y, double z, double scale)
{
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->SetPosition(x, y, z);
  camera->SetFocalPoint(x, y, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(scale);
  camera->SetClippingRange(0.5, 2.0 * z + 10.0);
  return camera;
}

/// Component c of array name at pixel p of the renderer's output.
inline double Value(vtkImageData* image, const char* name, vtkIdType p, int c = 0)
{
  return vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray(name))->GetComponent(p, c);
}

inline dvec3 Position(vtkImageData* image, vtkIdType p)
{
  return dvec3(Value(image, "HitPosition", p, 0), Value(image, "HitPosition", p, 1),
    Value(image, "HitPosition", p, 2));
}

/// Fraction of the unit disk with x >= a (the cosine-weighted rays of a
/// hemisphere project to the uniform distribution on the disk).
inline double DiskFractionBeyond(double a)
{
  if (a >= 1.0)
  {
    return 0.0;
  }
  if (a <= -1.0)
  {
    return 1.0;
  }
  return (std::acos(a) - a * std::sqrt(1.0 - a * a)) / glm::pi<double>();
}

/// Fraction of the unit disk with x >= a and y >= b, for a, b >= 0.
inline double DiskFractionBeyondBoth(double a, double b)
{
  if (a * a + b * b >= 1.0)
  {
    return 0.0;
  }
  auto primitive = [](double x) { return 0.5 * (x * std::sqrt(1.0 - x * x) + std::asin(x)); };
  const double xm = std::sqrt(1.0 - b * b);
  return (primitive(xm) - primitive(a) - b * (xm - a)) / glm::pi<double>();
}
} // namespace vtkVarianceOcclusionReferenceTest

#endif
