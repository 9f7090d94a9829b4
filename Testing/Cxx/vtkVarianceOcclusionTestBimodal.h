// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkVarianceOcclusionTestBimodal.h
 * @brief Test helper: the analytic bimodal cases of the map.
 *
 * Paper section 3.4: for a volume of exactly two values d1 < d2, Chebyshev's
 * one-sided bound on the map is exact. Normalised, d1 -> 0 and d2 -> 1, the
 * moments of every voxel are M1 = M2 = p, the blurred fraction of d2-voxels,
 * so at t = 1: var = p - p^2 and var / (var + (1 - p)^2) = p. The test
 * evaluates the bound on every voxel of every level of the built map and
 * compares it with the blurred indicator from the brute-force reference.
 *
 * Float32 cancellation: var = M2 - M1^2 is evaluated from two stored floats.
 * Where p is close to 1 the true variance p (1 - p) is as small as the
 * rounding of M2 - M1^2 could be, and the bound 1 / (1 + (1 - p)^2 / var)
 * would then be as uncertain as var is. It does not happen here: the values
 * are 0 and 1 (or 1 less one ulp, see the scale rounding in the class), so
 * x^2 == x and M1 and M2 go through the same float operations; their
 * roundings are the same and M2 - M1^2 keeps only the rounding of M1^2. The
 * test reports the worst error of the bound evaluated in double from the
 * stored floats (what the map holds) and in float (what a shader computes),
 * asserts 1e-4 on both, and prints the smallest 1 - p below 1 it met to show
 * how close to that cancellation the data came (measured: about 2e-7 worst
 * error with 1 - p down to 4e-8).
 */
#ifndef vtkVarianceOcclusionTestBimodal_h
#define vtkVarianceOcclusionTestBimodal_h

#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionSceneSource.h"
#include "vtkVarianceOcclusionTestCompare.h"
#include "vtkVarianceOcclusionTestLevels.h"
#include "vtkVarianceOcclusionTestMapReference.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vtkVarianceOcclusionTest
{
namespace Bimodal
{
/// The one-sided Chebyshev bound at t on moments m1, m2 (paper eq. 3).
template <typename Real>
Real Chebyshev(Real m1, Real m2, Real t)
{
  if (t <= m1)
  {
    return Real(1);
  }
  const Real variance = std::max(Real(0), m2 - m1 * m1);
  const Real d = t - m1;
  return variance / (variance + d * d);
}

struct Errors
{
  double Double = 0.0;
  double Float = 0.0;
  double ClosestToOne = 1.0;
};

inline Errors Measure(
  const LevelBuilder& build, vtkImageData* image, double d2, vtkVarianceOcclusionMap* map)
{
  const Levels levels = build(map, image);
  // The indicator of d2-voxels, blurred by the reference's convolutions.
  Volume indicator;
  image->GetDimensions(indicator.Dims);
  indicator.Channels = 1;
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  for (vtkIdType t = 0; t < scalars->GetNumberOfTuples(); ++t)
  {
    indicator.Data.push_back(scalars->GetComponent(t, 0) == d2 ? 1.0 : 0.0);
  }
  const auto reference = BlurLikeMap(indicator, map);
  Errors errors;
  if (levels.empty())
  {
    errors.Double = errors.Float = 1e30;
    return errors;
  }
  const double t = map->NormalizeValue(d2); // 1
  for (int level = 0; level < static_cast<int>(levels.size()); ++level)
  {
    vtkImageData* built = levels[level];
    for (vtkIdType v = 0; v < built->GetNumberOfPoints(); ++v)
    {
      const float m1 = static_cast<float>(LevelValue(built, v, 0));
      const float m2 = static_cast<float>(LevelValue(built, v, 1));
      const double p = reference[level].Data[v];
      errors.Double = Worse(errors.Double, std::abs(Chebyshev<double>(m1, m2, t) - p));
      errors.Float =
        Worse(errors.Float, std::abs(Chebyshev<float>(m1, m2, static_cast<float>(t)) - p));
      if (p < 1.0)
      {
        errors.ClosestToOne = std::min(errors.ClosestToOne, 1.0 - p);
      }
    }
  }
  return errors;
}

inline bool Check(const LevelBuilder& build, const char* what, vtkImageData* image, double d2,
  vtkVarianceOcclusionMap* map)
{
  const Errors errors = Measure(build, image, d2, map);
  const double tolerance = 1e-4;
  const bool ok = errors.Double <= tolerance && errors.Float <= tolerance;
  std::printf("%-44s bound error: double %.3g, float %.3g (tolerance %g); smallest 1-p %.3g %s\n",
    what, errors.Double, errors.Float, tolerance, errors.ClosestToOne, ok ? "ok" : "FAILED");
  return ok;
}

/// Two values d1 < d2 in blobs and slabs over a float volume.
inline vtkSmartPointer<vtkImageData> Blobs(int nx, int ny, int nz, double d1, double d2)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  image->SetSpacing(0.5, 0.5, 0.5);
  image->AllocateScalars(VTK_FLOAT, 1);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  vtkIdType t = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i, ++t)
      {
        const double r = std::hypot(i - 0.4 * nx, j - 0.5 * ny, k - 0.6 * nz);
        const bool inside = r < 0.3 * nx || k < 3 || (i > nx - 5 && j % 7 < 3) ||
          ((i * 31 + j * 17 + k * 13) % 97 == 0);
        scalars->SetComponent(t, 0, inside ? d2 : d1);
      }
  return image;
}
} // namespace Bimodal
} // namespace vtkVarianceOcclusionTest

namespace vtkVarianceOcclusionTest
{
namespace Bimodal
{
/// Every case of the test; true when all pass.
inline bool RunCases(const LevelBuilder& build)
{
  bool ok = true;
  {
    // The synthetic scene without smoothing holds exactly 20 and 200.
    vtkNew<vtkVarianceOcclusionSceneSource> scene;
    scene->SetResolution(48);
    scene->SmoothEdgesOff();
    scene->Update();
    vtkNew<vtkVarianceOcclusionMap> map;
    ok &= Check(build, "scene 48^3 uint8 {20, 200}, half start", scene->GetOutput(), 200.0, map);
  }
  {
    vtkNew<vtkVarianceOcclusionMap> map;
    map->SetStartLevelToFullResolution();
    map->SetNumberOfLevels(3);
    ok &= Check(build, "blobs 37x30x26 float {-3.5, 7.25}, full start",
      Blobs(37, 30, 26, -3.5, 7.25), 7.25, map);
  }
  {
    vtkNew<vtkVarianceOcclusionMap> map;
    map->SetStartLevelToQuarterResolution();
    map->SetNumberOfLevels(3);
    ok &= Check(
      build, "blobs 41x44x39 float {0, 1}, quarter start", Blobs(41, 44, 39, 0.0, 1.0), 1.0, map);
  }
  return ok;
}
} // namespace Bimodal
} // namespace vtkVarianceOcclusionTest

#endif
