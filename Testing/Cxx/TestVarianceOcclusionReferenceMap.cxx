// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// The map's occlusion and the exact neighbourhood occlusion of
// vtkVarianceOcclusionReferenceRenderer:
//  - on a two-valued volume queried at the upper value, Chebyshev's bound is
//    exact, so MapOcclusion equals NeighbourhoodOcclusion to rounding, with
//    either combine mode, view-dependent offsets, each start level, four
//    moments, float16 storage (to its precision) and anisotropic spacing;
//  - the brute-force neighbourhood sums use the map's own filter: for a
//    constant threshold they equal M1 of a map built from the 0/1 indicator
//    volume, looked up independently here;
//  - Chebyshev's bound is an upper bound: MapOcclusion >= NeighbourhoodOcclusion
//    everywhere, for any threshold (here the paper's half voxel below).

#include "vtkVarianceOcclusionTestCompare.h"
#include "vtkVarianceOcclusionTestReferenceUtilities.h"

#include "vtkNew.h"
#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionSceneSource.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace vtkVarianceOcclusionReferenceTest;

namespace
{
vtkSmartPointer<vtkCamera> SceneCamera()
{
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->SetPosition(2.2, -2.6, 1.8);
  camera->SetFocalPoint(0.0, 0.0, -0.4);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(35.0);
  camera->SetClippingRange(0.5, 10.0);
  return camera;
}

/// Largest |a - b| over the hit pixels, and the number of hits.
double LargestDifference(vtkImageData* image, const char* a, const char* b, int& hits)
{
  double largest = 0.0;
  hits = 0;
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    if (Value(image, "HitMask", p) > 0.5)
    {
      ++hits;
      largest =
        vtkVarianceOcclusionTest::Worse(largest, std::abs(Value(image, a, p) - Value(image, b, p)));
    }
  }
  return largest;
}

/// M1 of a level at world point q: trilinear, clamped, written separately
/// from the renderer's.
double SampleM1(vtkImageData* level, const dvec3& q)
{
  // A clamp-to-border texture: corners past the grid read 0.
  int dims[3];
  level->GetDimensions(dims);
  const double* origin = level->GetOrigin();
  const double* spacing = level->GetSpacing();
  vtkDataArray* moments = level->GetPointData()->GetArray("Moments");
  int i0[3];
  double f[3];
  for (int a = 0; a < 3; ++a)
  {
    const double c = std::min(dims[a] + 1.0, std::max(-2.0, (q[a] - origin[a]) / spacing[a]));
    i0[a] = static_cast<int>(std::floor(c));
    f[a] = c - i0[a];
  }
  double sum = 0.0;
  for (int corner = 0; corner < 8; ++corner)
  {
    double w = 1.0;
    int index[3];
    bool inside = true;
    for (int a = 0; a < 3; ++a)
    {
      const int bit = (corner >> a) & 1;
      index[a] = i0[a] + bit;
      inside = inside && index[a] >= 0 && index[a] < dims[a];
      w *= bit ? f[a] : 1.0 - f[a];
    }
    if (inside)
    {
      sum += w *
        moments->GetComponent(
          (static_cast<vtkIdType>(index[2]) * dims[1] + index[1]) * dims[0] + index[0], 0);
    }
  }
  return sum;
}
} // namespace

int TestVarianceOcclusionReferenceMap(int, char*[])
{
  bool ok = true;

  // Two values, 20 outside and 200 inside; threshold 200.
  vtkNew<vtkVarianceOcclusionSceneSource> bimodal;
  bimodal->SetResolution(64);
  bimodal->SmoothEdgesOff();
  vtkNew<vtkVarianceOcclusionReferenceRenderer> renderer;
  // These are the paper's identities: Chebyshev's bound along the normal.
  renderer->GetOcclusionParameters()->SetOcclusionSamplingToNormal();
  renderer->GetOcclusionParameters()->SetOcclusionEstimatorToChebyshev();
  renderer->SetInputConnection(bimodal->GetOutputPort());
  renderer->SetCamera(SceneCamera());
  renderer->SetImageSize(64, 64);
  renderer->SetIsovalue(110.0);
  renderer->GetOcclusionParameters()->SetOcclusionThresholdModeToFixedValue();
  renderer->GetOcclusionParameters()->SetOcclusionThresholdValue(200.0);
  renderer->ComputeRayTracedOcclusionOff();
  renderer->ComputeShadowVisibilityOff();
  struct Case
  {
    const char* Name;
    int Combine;
    bool ViewDependent;
  };
  for (const Case& c : { Case{ "maximum", vtkVarianceOcclusionParameters::CombineMaximum, false },
         Case{ "average", vtkVarianceOcclusionParameters::CombineAverage, false },
         Case{ "maximum, view-dependent", vtkVarianceOcclusionParameters::CombineMaximum, true } })
  {
    renderer->GetOcclusionParameters()->SetOcclusionCombineMode(c.Combine);
    renderer->GetOcclusionParameters()->SetViewDependentOcclusion(c.ViewDependent);
    renderer->Update();
    int hits = 0;
    const double error =
      LargestDifference(renderer->GetOutput(), "MapOcclusion", "NeighbourhoodOcclusion", hits);
    double mean = 0.0;
    for (vtkIdType p = 0; p < renderer->GetOutput()->GetNumberOfPoints(); ++p)
    {
      mean += Value(renderer->GetOutput(), "MapOcclusion", p) / std::max(hits, 1);
    }
    const bool pass = hits > 1500 && error < 1e-5 && mean > 0.05;
    std::printf("two-valued, %s: %d hits, mean occlusion %.4f, largest |map - exact| %.2e "
                "(< 1e-5) %s\n",
      c.Name, hits, mean, error, pass ? "ok" : "FAILED");
    ok &= pass;
  }

  // The same exactness with the other start levels, float16 storage and four
  // moments of a user map, and anisotropic spacing (per-axis kernels).
  bimodal->Update();
  vtkNew<vtkImageData> anisotropic;
  anisotropic->ShallowCopy(bimodal->GetOutput());
  anisotropic->SetSpacing(0.7 * 2.0 / 63.0, 2.0 / 63.0, 1.6 * 2.0 / 63.0);
  struct MapCase
  {
    const char* Name;
    int StartLevel;
    int Storage;
    int Moments;
    bool Anisotropic;
    double Tolerance;
  };
  renderer->GetOcclusionParameters()->SetOcclusionCombineModeToMaximum();
  renderer->GetOcclusionParameters()->ViewDependentOcclusionOff();
  renderer->SetImageSize(48, 48);
  // float16 keeps 11 bits (4.9e-4 relative), and Chebyshev's bound then
  // sets aside three roundings of E[x^2] as noise, not variance: 3e-3.
  for (const MapCase& c : { MapCase{ "full-resolution start", 0, 0, 2, false, 1e-5 },
         MapCase{ "quarter-resolution start", 2, 0, 2, false, 1e-5 },
         MapCase{ "four moments", 1, 0, 4, false, 1e-5 },
         MapCase{ "float16 storage", 1, 1, 2, false, 3e-3 },
         MapCase{ "anisotropic spacing", 1, 0, 2, true, 1e-5 } })
  {
    vtkNew<vtkVarianceOcclusionMap> map;
    map->SetStartLevel(c.StartLevel);
    map->SetStorageType(c.Storage);
    map->SetNumberOfMoments(c.Moments);
    map->SetNumberOfLevels(c.StartLevel == 2 ? 3 : 4);
    if (c.Anisotropic)
    {
      map->SetInputData(anisotropic);
      renderer->SetInputData(anisotropic);
    }
    else
    {
      map->SetInputConnection(bimodal->GetOutputPort());
      renderer->SetInputConnection(bimodal->GetOutputPort());
    }
    renderer->SetOcclusionMap(map);
    renderer->Update();
    int hits = 0;
    const double error =
      LargestDifference(renderer->GetOutput(), "MapOcclusion", "NeighbourhoodOcclusion", hits);
    const bool pass = hits > 700 && error < c.Tolerance;
    std::printf("two-valued, %s: %d hits, largest |map - exact| %.2e (< %g) %s\n", c.Name, hits,
      error, c.Tolerance, pass ? "ok" : "FAILED");
    ok &= pass;
  }
  renderer->SetOcclusionMap(nullptr);
  renderer->SetImageSize(64, 64);

  // Smooth edges, constant threshold: the exact sums against M1 of the
  // indicator's own map at the same points.
  vtkNew<vtkVarianceOcclusionSceneSource> smooth;
  smooth->SetResolution(64);
  smooth->Update();
  vtkImageData* volume = smooth->GetOutput();
  const double threshold = 110.0;
  vtkNew<vtkImageData> indicator;
  indicator->CopyStructure(volume);
  indicator->AllocateScalars(VTK_FLOAT, 1);
  for (vtkIdType v = 0; v < volume->GetNumberOfPoints(); ++v)
  {
    indicator->GetPointData()->GetScalars()->SetComponent(
      v, 0, volume->GetPointData()->GetScalars()->GetComponent(v, 0) >= threshold ? 1.0 : 0.0);
  }
  vtkNew<vtkVarianceOcclusionMap> indicatorMap;
  indicatorMap->SetInputData(indicator);
  indicatorMap->Update();
  renderer->SetInputData(volume);
  renderer->GetOcclusionParameters()->SetOcclusionThresholdModeToIsovalue();
  renderer->SetIsovalue(threshold);
  renderer->GetOcclusionParameters()->SetOcclusionCombineModeToMaximum();
  renderer->GetOcclusionParameters()->ViewDependentOcclusionOff();
  renderer->Update();
  {
    vtkImageData* image = renderer->GetOutput();
    vtkVarianceOcclusionMap* map = renderer->GetEffectiveOcclusionMap();
    double largest = 0.0;
    int hits = 0;
    for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
    {
      if (Value(image, "HitMask", p) < 0.5)
      {
        continue;
      }
      ++hits;
      const dvec3 x = Position(image, p);
      const dvec3 n(
        Value(image, "Normal", p, 0), Value(image, "Normal", p, 1), Value(image, "Normal", p, 2));
      double expected = 0.0;
      for (int level = 0; level < renderer->GetLastNumberOfOcclusionLevels(); ++level)
      {
        const dvec3 q = x +
          n *
            (renderer->GetOcclusionParameters()->GetOcclusionOffsetScale() *
              map->GetLevelSigma(level));
        expected =
          vtkVarianceOcclusionTest::Worse(expected, SampleM1(indicatorMap->GetLevel(level), q));
      }
      // HitPosition and Normal are stored as float: allow for their rounding.
      largest = vtkVarianceOcclusionTest::Worse(
        largest, std::abs(expected - Value(image, "NeighbourhoodOcclusion", p)));
    }
    const bool pass = hits > 1500 && largest < 1e-5;
    std::printf("smooth, constant threshold: %d hits, largest |exact - indicator map M1| %.2e "
                "(< 1e-5) %s\n",
      hits, largest, pass ? "ok" : "FAILED");
    ok &= pass;
  }

  // The paper's threshold: the bound holds pixel by pixel.
  renderer->GetOcclusionParameters()->SetOcclusionThresholdModeToHalfVoxelBelow();
  for (int combine : { vtkVarianceOcclusionParameters::CombineMaximum,
         vtkVarianceOcclusionParameters::CombineAverage })
  {
    renderer->GetOcclusionParameters()->SetOcclusionCombineMode(combine);
    renderer->Update();
    vtkImageData* image = renderer->GetOutput();
    double worst = 0.0, meanGap = 0.0;
    int hits = 0;
    for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
    {
      if (Value(image, "HitMask", p) > 0.5)
      {
        ++hits;
        const double gap =
          Value(image, "MapOcclusion", p) - Value(image, "NeighbourhoodOcclusion", p);
        worst = std::min(worst, gap);
        meanGap += gap;
      }
    }
    meanGap /= std::max(hits, 1);
    const bool pass = hits > 1500 && worst > -1e-4;
    std::printf("smooth, half voxel below, %s: mean (map - exact) %.4f, most negative %.2e "
                "(> -1e-4) %s\n",
      combine == 0 ? "maximum" : "average", meanGap, worst, pass ? "ok" : "FAILED");
    ok &= pass;
  }
  return ok ? 0 : 1;
}
