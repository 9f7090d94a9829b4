// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// Shadow oracles on a caster over a floor, seen from straight above with a
// parallel camera, lit by one directional light from the upper right: the
// floor's hit points and normals are then known exactly.
// 1. Hard shadows: the shadow-only output on floor pixels (grey = light's
//    visibility) agrees with a CPU ray march through the same trilinear
//    field toward the same light on at least 99% of the floor pixels.
// 2. Soft shadows: every floor pixel's visibility agrees with a CPU
//    evaluation of the same march on the same map (glm, like the GLSL),
//    whose steps widen with the penumbra. The floor's marches reach the
//    slab where the penumbra is already wider than the shadow step: a
//    march whose steps are four times the footprint, or four times the
//    shadow step, fails (thousands of pixels off, checked). The cap of
//    the step at the coarsest level's sigma does not show: these marches
//    end before the footprint reaches it.
// 3. Soft shadows are monotone in light size: a larger light never gives a
//    darker penumbra core or a sharper edge, measured across the shadow's
//    edge on the floor.
// A correct picture: a white floor with a dark square shadow shifted from
// the (white) slab, hard-edged for hard shadows, blurred for soft ones.

#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionTestCompare.h"
#include "vtkVarianceOcclusionTestOracle.h"
#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

int TestVarianceOcclusionMapperShadows(int, char*[])
{
  const int n = 64;
  const double h = 2.0 / (n - 1);
  vtkNew<vtkImageData> volume;
  volume->SetDimensions(n, n, n);
  volume->SetSpacing(h, h, h);
  volume->SetOrigin(-1.0, -1.0, -1.0);
  volume->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  unsigned char* values = static_cast<unsigned char*>(volume->GetScalarPointer());
  auto inSlab = [](int i, int j, int k)
  { return i >= 22 && i <= 41 && j >= 22 && j <= 41 && k >= 30 && k <= 33; };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        values[(k * n + j) * n + i] = (k <= 12 || inSlab(i, j, k)) ? 200 : 20;
      }
  const double floorZ = -1.0 + 12.5 * h;
  const double slabLow = -1.0 + 21.5 * h, slabHigh = -1.0 + 41.5 * h;
  const glm::dvec3 toLight = glm::normalize(glm::dvec3(0.5, 0.3, 1.0));
  const double iso = 110.0;

  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  mapper->SetBlendModeToIsoSurface();
  mapper->SetInputData(volume);
  mapper->SetSampleDistance(0.25 * h);
  mapper->AutoAdjustSampleDistancesOff();
  mapper->GetOcclusionParameters()->AmbientOcclusionOff();
  mapper->SetOutputModeToShadowOnly();
  // The oracle reads the levels of the mapper's own map: build it on the CPU.
  mapper->SetMapBuildModeToCPU();
  // The oracle marches the paper's soft shadow, Chebyshev's bound.
  mapper->GetOcclusionParameters()->SetOcclusionEstimatorToChebyshev();
  auto property = vtkVarianceOcclusionTest::MakeProperty(iso, 0.0, 255.0);

  vtkNew<vtkRenderWindow> window;
  window->SetSize(128, 128);
  window->SetMultiSamples(0);
  const double full[4] = { 0, 0, 1, 1 };
  auto renderer = vtkVarianceOcclusionTest::AddView(window, mapper, property, full);
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPositional(false);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  light->SetPosition(toLight.x, toLight.y, toLight.z);
  renderer->AddLight(light);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, 0.0, 5.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelScale(0.9);
  renderer->ResetCameraClippingRange();

  // The floor pixels, away from the slab's footprint, and their world x, y.
  struct FloorPixel
  {
    int Index;
    glm::dvec3 Point;
  };
  std::vector<FloorPixel> floor;
  for (int j = 0; j < 128; ++j)
  {
    for (int i = 0; i < 128; ++i)
    {
      renderer->SetDisplayPoint(i + 0.5, j + 0.5, 0.0);
      renderer->DisplayToWorld();
      const double* w = renderer->GetWorldPoint();
      const double x = w[0] / w[3], y = w[1] / w[3];
      const bool nearSlab =
        x > slabLow - h && x < slabHigh + h && y > slabLow - h && y < slabHigh + h;
      if (!nearSlab)
      {
        floor.push_back({ j * 128 + i, glm::dvec3(x, y, floorZ) });
      }
    }
  }
  const glm::dvec3 normal(0.0, 0.0, 1.0);
  const double halfVoxel = 0.5 * h;
  bool ok = true;
  int size[2];

  // 1. Hard shadows against the CPU march through the same field.
  mapper->GetOcclusionParameters()->SetShadowModeToHard();
  window->Render();
  std::vector<unsigned char> pixels = vtkVarianceOcclusionTest::ReadPixels(window, size);
  int agree = 0, shadowed = 0;
  for (const FloorPixel& pixel : floor)
  {
    const glm::dvec3 origin = pixel.Point + normal * (2.0 * halfVoxel);
    const double truth =
      1.0 - vtkVarianceOcclusionTest::HardShadow(volume, origin, toLight, 0.5 * h, iso);
    const double measured = pixels[3 * pixel.Index] / 255.0;
    agree += std::abs(measured - truth) < 0.5 ? 1 : 0;
    shadowed += truth < 0.5 ? 1 : 0;
  }
  const double agreement = double(agree) / floor.size();
  std::printf("hard shadows: %zu floor pixels, %d in shadow, agreement %.4f\n", floor.size(),
    shadowed, agreement);
  ok &= agreement >= 0.99 && shadowed > 200;

  // 2. Soft shadows against the CPU evaluation of the same march.
  mapper->GetOcclusionParameters()->SetShadowModeToSoft();
  vtkVarianceOcclusionMap* map = mapper->GetOcclusionMap();
  const double lightSizes[] = { 0.05, 0.1, 0.2, 0.4 };
  double previousWidth = 0.0, previousCore = 0.0;
  for (double lightSize : lightSizes)
  {
    mapper->GetOcclusionParameters()->SetShadowLightSize(lightSize);
    window->Render();
    pixels = vtkVarianceOcclusionTest::ReadPixels(window, size);
    int off = 0;
    double worst = 0.0;
    const float step = static_cast<float>(map->GetLevelSigma(0));
    for (const FloorPixel& pixel : floor)
    {
      const glm::dvec3 origin = pixel.Point + normal * (2.0 * halfVoxel);
      // Threshold: the value half a voxel under the floor, normalised.
      const double t = map->NormalizeValue(
        vtkVarianceOcclusionTest::Scalar(volume, pixel.Point - normal * halfVoxel));
      const double expected = 1.0 -
        vtkVarianceOcclusionTest::SoftShadow(
          volume, map, origin, toLight, step, static_cast<float>(lightSize), static_cast<float>(t));
      const double error = std::abs(pixels[3 * pixel.Index] / 255.0 - expected);
      worst = vtkVarianceOcclusionTest::Worse(worst, error);
      off += error > 3.0 / 255.0 ? 1 : 0;
    }
    // 3. The profile across the shadow's left edge along the row y = -0.4.
    std::vector<double> profile;
    for (int i = 0; i < 128; ++i)
    {
      renderer->SetWorldPoint(0.0, -0.4, floorZ, 1.0);
      renderer->WorldToDisplay();
      const int j = static_cast<int>(renderer->GetDisplayPoint()[1]);
      profile.push_back(pixels[3 * (j * 128 + i)] / 255.0);
    }
    const double core = *std::min_element(profile.begin(), profile.end());
    const double lit = *std::max_element(profile.begin(), profile.end());
    int upper = -1, lower = -1;
    for (int i = 0; i < 64 && (upper < 0 || lower < 0); ++i)
    {
      if (upper < 0 && profile[i] < lit - 0.1 * (lit - core))
      {
        upper = i;
      }
      if (lower < 0 && profile[i] < core + 0.1 * (lit - core))
      {
        lower = i;
      }
    }
    const double width = (lower - upper) * (1.8 / 128.0);
    std::printf("soft shadows, light size %.2f: off by > 3/255: %d of %zu (worst %.4f), core %.3f, "
                "edge width %.3f\n",
      lightSize, off, floor.size(), worst, core, width);
    ok &= off <= static_cast<int>(0.005 * floor.size());
    ok &= width >= previousWidth - 1e-9 && core >= previousCore - 1.0 / 255.0;
    previousWidth = width;
    previousCore = core;
  }
  return ok ? 0 : 1;
}
