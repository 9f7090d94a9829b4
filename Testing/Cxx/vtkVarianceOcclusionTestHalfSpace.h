// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkVarianceOcclusionTestHalfSpace.h
 * @brief Test helper: the analytic half-space cases of the map.
 *
 * A volume split by a plane: the occluding fraction (M1 of the binary volume)
 * at signed distance d along the normal is the Gaussian CDF Phi(-d / sigma),
 * sigma = GetLevelSigma(level), at every level's voxel centres. The discrete
 * surface sits half a voxel past the last inside voxel. Axis-aligned planes
 * along x, y and z, with isotropic and anisotropic (1, 1, 2.5) spacing, and
 * half and full start levels. Edges repeat, and the volume is constant near
 * them along the normal, so the borders change nothing.
 *
 * Tolerance: the map's footprint has exactly the variance sigma^2, but it is
 * a cascade of sampled Gaussians and [1 2 1]/4 halvings, not a continuous
 * Gaussian, so its step response differs from Phi by a little. Measured: at
 * most 6.2e-3 (isotropic, level 0, half a voxel from the surface), 5.2e-4
 * along the fine axes of anisotropic data (wider, 3-sigma kernels). A sigma
 * 10% off changes Phi by up to phi(1) (1 - 1/1.1) = 0.022 (at d = sigma), so
 * 0.01 passes the map and fails a wrong width; the test asserts that
 * sigma * 1.1 and sigma / 1.1 both fail.
 */
#ifndef vtkVarianceOcclusionTestHalfSpace_h
#define vtkVarianceOcclusionTestHalfSpace_h

#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionShaderFunctions.h"
#include "vtkVarianceOcclusionTestCompare.h"
#include "vtkVarianceOcclusionTestLevels.h"
#include "vtkVarianceOcclusionTestMapReference.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace vtkVarianceOcclusionTest
{
namespace HalfSpace
{
inline double Phi(double x)
{
  return 0.5 * std::erfc(-x / std::sqrt(2.0));
}

/// The largest |M1 - Phi(-d / (sigma * factor))| over all levels and voxels.
inline double MaximumError(
  const Levels& levels, vtkVarianceOcclusionMap* map, int axis, double surface, double factor)
{
  double worst = levels.empty() ? 1e30 : 0.0;
  for (int level = 0; level < static_cast<int>(levels.size()); ++level)
  {
    vtkImageData* built = levels[level];
    const double sigma = map->GetLevelSigma(level) * factor;
    for (vtkIdType v = 0; v < built->GetNumberOfPoints(); ++v)
    {
      double point[3];
      built->GetPoint(v, point);
      const double d = point[axis] - surface;
      worst = Worse(worst, std::abs(LevelValue(built, v, 0) - Phi(-d / sigma)));
    }
  }
  return worst;
}

inline bool Check(const LevelBuilder& build, int axis, const double spacing[3], int start)
{
  // Long along the normal, thin across it; inside (1) up to index `last`,
  // 3.5 coarsest sigmas from either end: the cascade repeats the edges of
  // blurred levels, which differ from the data's edge values within reach of
  // a wide kernel.
  const double coarsest = std::ldexp(std::max({ spacing[0], spacing[1], spacing[2] }), start + 3);
  const int half = static_cast<int>(std::ceil(3.5 * coarsest / spacing[axis]));
  int dims[3] = { 6, 5, 7 };
  dims[axis] = 2 * half + 1;
  const int last = half - 3; // off every level's grid
  vtkNew<vtkImageData> image;
  image->SetDimensions(dims);
  image->SetSpacing(spacing);
  image->SetOrigin(-3.0, 1.5, 2.0);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  for (vtkIdType t = 0; t < image->GetNumberOfPoints(); ++t)
  {
    int ijk[3];
    ijk[0] = static_cast<int>(t % dims[0]);
    ijk[1] = static_cast<int>((t / dims[0]) % dims[1]);
    ijk[2] = static_cast<int>(t / (static_cast<vtkIdType>(dims[0]) * dims[1]));
    scalars->SetComponent(t, 0, ijk[axis] <= last ? 255 : 0);
  }
  vtkNew<vtkVarianceOcclusionMap> map;
  map->SetStartLevel(start);
  map->SetNumberOfLevels(4);
  const Levels levels = build(map, image);

  const double surface = image->GetOrigin()[axis] + (last + 0.5) * spacing[axis];
  const double error = MaximumError(levels, map, axis, surface, 1.0);
  const double wider = MaximumError(levels, map, axis, surface, 1.1);
  const double narrower = MaximumError(levels, map, axis, surface, 1.0 / 1.1);
  const double tolerance = 0.01;
  const bool ok = error <= tolerance && wider > tolerance && narrower > tolerance;
  std::printf("normal %c, spacing %g %g %g, %s start: |M1 - Phi| %.3g (tolerance %g); "
              "sigma*1.1: %.3g, sigma/1.1: %.3g %s\n",
    "xyz"[axis], spacing[0], spacing[1], spacing[2], start ? "half" : "full", error, tolerance,
    wider, narrower, ok ? "ok" : "FAILED");
  return ok;
}
} // namespace HalfSpace
} // namespace vtkVarianceOcclusionTest

namespace vtkVarianceOcclusionTest
{
namespace HalfSpace
{
/// The filled fraction that level @a level of @a map, built from a volume
/// filled below z = planeZ, gives a lookup at height z as GL reads it:
/// Phi(-d / sigma) at its voxel centres, linear between them, and zero
/// moments past its first and last centres (the levels' border).
inline double InterpolatedFraction(vtkVarianceOcclusionMap* map, int level, double z, double planeZ)
{
  vtkImageData* image = map->GetLevel(level);
  double origin[3], spacing[3];
  int dims[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  image->GetDimensions(dims);
  const double c = (z - origin[2]) / spacing[2];
  const double below = std::floor(c);
  const int k = static_cast<int>(std::max(-2.0, std::min(below, static_cast<double>(dims[2]))));
  const double t = c - below;
  const double sigma = map->GetLevelSigma(level);
  const auto at = [&](int i)
  { return i < 0 || i >= dims[2] ? 0.0 : Phi(-(origin[2] + i * spacing[2] - planeZ) / sigma); };
  return (1.0 - t) * at(k) + t * at(k + 1);
}

/// The ways along z (+1, -1, or 0 for none) that the neighbourhood's
/// normal of a map built from a volume filled below z = planeZ may take at
/// height z, as vo_neighbourhoodNormal finds it: away from the gradient of
/// level 0's fraction, one level-0 voxel each way, none where that changes
/// by no more than vo_flatNeighbourhood(). Where the change is within the
/// fractions' own error (0.0062 each) of the floor, the map may find
/// either, and both are returned.
inline std::vector<double> NeighbourhoodWays(vtkVarianceOcclusionMap* map, double z, double planeZ)
{
  double spacing[3];
  map->GetLevel(0)->GetSpacing(spacing);
  const double rise = InterpolatedFraction(map, 0, z + spacing[2], planeZ) -
    InterpolatedFraction(map, 0, z - spacing[2], planeZ);
  const double floor = vtkVarianceOcclusionGLSL::vo_flatNeighbourhood(), error = 2.0 * 0.0062;
  const double way = rise < 0.0 ? 1.0 : -1.0;
  if (std::abs(rise) > floor + error)
  {
    return { way };
  }
  return std::abs(rise) < floor - error ? std::vector<double>{ 0.0 }
                                        : std::vector<double>{ way, 0.0 };
}

/// |value - expected(way)| at height z against the nearest of the ways
/// NeighbourhoodWays allows there; NaN, once met, is kept.
template <typename ExpectedAlong>
double NearestWayError(vtkVarianceOcclusionMap* map, double z, double planeZ, double value,
  const ExpectedAlong& expected)
{
  double error = std::numeric_limits<double>::infinity();
  for (const double way : NeighbourhoodWays(map, z, planeZ))
  {
    const double e = std::abs(value - expected(way));
    error = e < error || std::isnan(e) ? e : error;
  }
  return error;
}

/// Every case of the test; true when all pass.
inline bool RunCases(const LevelBuilder& build)
{
  bool ok = true;
  const double isotropic[3] = { 1.0, 1.0, 1.0 };
  const double anisotropic[3] = { 1.0, 1.0, 2.5 };
  for (int axis = 0; axis < 3; ++axis)
  {
    ok &= Check(build, axis, isotropic, vtkVarianceOcclusionMap::HalfResolution);
    ok &= Check(build, axis, anisotropic, vtkVarianceOcclusionMap::HalfResolution);
  }
  ok &= Check(build, 0, isotropic, vtkVarianceOcclusionMap::FullResolution);
  ok &= Check(build, 2, anisotropic, vtkVarianceOcclusionMap::FullResolution);
  return ok;
}
} // namespace HalfSpace
} // namespace vtkVarianceOcclusionTest

#endif
