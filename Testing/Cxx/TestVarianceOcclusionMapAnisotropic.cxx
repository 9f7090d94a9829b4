// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// Anisotropic spacing: the map of a world-space sphere is isotropic. The
// blurred profile through the centre along z (the coarse axis) equals the
// profile along x (the fine axis) at the same world distances, on every
// level, for spacings (1, 1, 2.5), (0.676, 0.676, 1) as in the bunny scan,
// and (1, 1, 2). The x profile is interpolated at the z samples' distances
// with Catmull-Rom cubics (exact where the samples coincide).
//
// The sphere is a smooth world-space function (a linear ramp one largest
// spacing wide across the surface), so that sampling it on the two grids
// gives the same shape; a hard-edged voxelisation would put the surface up
// to half a coarse voxel off along z. The centre lies on every level's grid
// and the sphere is 3.5 coarsest sigmas from the borders.
//
// Tolerance: the footprint has the same variance along every axis, but not
// quite the same shape: the coarse axis gets the 5-tap kernel, the fine axes
// wider 3-sigma kernels, each within 6.2e-3 of a Gaussian's step response
// (TestVarianceOcclusionMapHalfSpace). Measured worst difference: 5.9e-3,
// also where no interpolation is needed (spacing 1, 1, 2). Hence 0.01. A map
// blurred in voxels rather than world units would differ by 0.6 to 0.96
// here; the test prints that figure too.

#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionTestCompare.h"
#include "vtkVarianceOcclusionTestMapReference.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
/// M1 along one axis through the voxel at `centre`, for offsets 0, 1, ...
std::vector<double> Profile(vtkImageData* level, const int centre[3], int axis)
{
  int dims[3];
  level->GetDimensions(dims);
  std::vector<double> values;
  int ijk[3] = { centre[0], centre[1], centre[2] };
  for (int o = 0; centre[axis] + o < dims[axis]; ++o)
  {
    ijk[axis] = centre[axis] + o;
    const vtkIdType v = level->ComputePointId(ijk);
    values.push_back(vtkVarianceOcclusionTest::LevelValue(level, v, 0));
  }
  return values;
}

/// Catmull-Rom interpolation of samples at spacing h (even about 0) at u.
double Interpolate(const std::vector<double>& f, double h, double u)
{
  const int n = static_cast<int>(f.size());
  auto at = [&](int i) { return f[std::min(n - 1, std::abs(i))]; };
  const double x = u / h;
  const int i = static_cast<int>(std::floor(x));
  const double t = x - i;
  const double p0 = at(i - 1), p1 = at(i), p2 = at(i + 1), p3 = at(i + 2);
  return p1 +
    0.5 * t *
    (p2 - p0 + t * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3 + t * (3.0 * (p1 - p2) + p3 - p0)));
}

bool Check(const double spacing[3], double tolerance, double& worstAll)
{
  const double largest = std::max({ spacing[0], spacing[1], spacing[2] });
  const int levels = 3;
  const double radius = 10.0 * largest;
  const double sigma = std::ldexp(largest, levels); // of the last level, half start
  const double reach = radius + largest + 3.5 * sigma;
  int dims[3], centre[3];
  for (int a = 0; a < 3; ++a)
  {
    // The centre on every level's grid: a multiple of 2^levels samples.
    const int half = (static_cast<int>(std::ceil(reach / spacing[a])) + 7) / 8 * 8;
    centre[a] = half;
    dims[a] = 2 * half + 1;
  }
  vtkNew<vtkImageData> image;
  image->SetDimensions(dims);
  image->SetSpacing(spacing);
  image->AllocateScalars(VTK_FLOAT, 1);
  float* values = static_cast<float*>(image->GetScalarPointer());
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
      {
        const double r = std::hypot(
          (i - centre[0]) * spacing[0], (j - centre[1]) * spacing[1], (k - centre[2]) * spacing[2]);
        *values++ = static_cast<float>(std::min(1.0, std::max(0.0, 0.5 - (r - radius) / largest)));
      }
  vtkNew<vtkVarianceOcclusionMap> map;
  map->SetNumberOfLevels(levels);
  map->SetInputData(image);
  map->Update();
  if (map->GetNumberOfBuiltLevels() != levels)
  {
    return false;
  }
  double worst = 0.0, voxelSpace = 0.0;
  for (int level = 0; level < levels; ++level)
  {
    vtkImageData* built = map->GetLevel(level);
    const int stride = 1 << (1 + level);
    const int c[3] = { centre[0] / stride, centre[1] / stride, centre[2] / stride };
    const std::vector<double> alongX = Profile(built, c, 0);
    const std::vector<double> alongZ = Profile(built, c, 2);
    const double hx = built->GetSpacing()[0], hz = built->GetSpacing()[2];
    for (size_t o = 0; o < alongZ.size() && o * hz < (alongX.size() - 2) * hx; ++o)
    {
      worst = vtkVarianceOcclusionTest::Worse(
        worst, std::abs(alongZ[o] - Interpolate(alongX, hx, o * hz)));
      if (o < alongX.size())
      {
        voxelSpace = vtkVarianceOcclusionTest::Worse(voxelSpace, std::abs(alongZ[o] - alongX[o]));
      }
    }
  }
  worstAll = vtkVarianceOcclusionTest::Worse(worstAll, worst);
  const bool ok = worst <= tolerance;
  std::printf("spacing %g %g %g: |z profile - x profile| at equal world distances %.3g "
              "(tolerance %g; at equal voxel offsets it would be %.3g) %s\n",
    spacing[0], spacing[1], spacing[2], worst, tolerance, voxelSpace, ok ? "ok" : "FAILED");
  return ok;
}
} // namespace

int TestVarianceOcclusionMapAnisotropic(int, char*[])
{
  bool ok = true;
  const double tolerance = 0.01;
  double worst = 0.0;
  const double spacings[][3] = { { 1.0, 1.0, 2.5 }, { 0.676, 0.676, 1.0 }, { 1.0, 1.0, 2.0 } };
  for (const auto& spacing : spacings)
  {
    ok &= Check(spacing, tolerance, worst);
  }
  std::printf("worst difference %.3g\n", worst);
  return ok ? 0 : 1;
}
