// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// The mapper's occlusion against the CPU reference renderer, pixel by
// pixel, for every sampling (the paper's along the normal, and cones) and
// every estimator, on the synthetic scene: both read one map and one
// vtkVarianceOcclusionParameters, from one camera at one sample distance.
// The reference finds its hits in double precision and samples the levels
// by its own trilinear interpolation, so it is independent of the shader
// except for the estimator functions, which are the shipped GLSL compiled as
// C++ (other tests check those against theory).
// What correct code must reach: the read-back grey quantises 1 - occlusion
// to 1/255 (an error of at most 0.002), the GPU's texture filtering keeps
// 8 bits of the interpolation weights (llvmpipe), and a hit refined by 8
// bisections of half a voxel is 1/512 voxel off, which moves a level sample
// by far less than its sigma. Over the pixels both have a surface: mean
// |mapper - reference| <= 0.01 and at most 1% of the pixels off by more
// than 0.1 (silhouettes, where one pixel's ray grazes the surface).
// Fails on NaN. No baseline: the picture is the same as
// TestVarianceOcclusionMapperScene's occlusion-only view.

#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionParameters.h"
#include "vtkVarianceOcclusionReferenceRenderer.h"
#include "vtkVarianceOcclusionSceneSource.h"
#include "vtkVarianceOcclusionTestCompare.h"
#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <cstdio>

int TestVarianceOcclusionMapperEstimators(int, char*[])
{
  using Parameters = vtkVarianceOcclusionParameters;
  const int size = 96;
  vtkNew<vtkVarianceOcclusionSceneSource> scene;
  scene->SetResolution(64);
  scene->Update();
  vtkNew<vtkVarianceOcclusionMap> map;
  map->SetInputConnection(scene->GetOutputPort());
  map->SetNumberOfMoments(4);
  vtkNew<Parameters> parameters;

  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  mapper->SetBlendModeToIsoSurface();
  mapper->SetInputConnection(scene->GetOutputPort());
  mapper->SetOcclusionMap(map);
  mapper->SetOcclusionParameters(parameters);
  mapper->SetOutputModeToOcclusionOnly();
  mapper->AutoAdjustSampleDistancesOff();
  vtkNew<vtkRenderWindow> window;
  window->SetSize(size, size);
  window->SetMultiSamples(0);
  auto property = vtkVarianceOcclusionTest::MakeProperty(110.0, 0.0, 255.0);
  const double full[4] = { 0, 0, 1, 1 };
  auto renderer = vtkVarianceOcclusionTest::AddView(window, mapper, property, full);
  renderer->SetBackground(1.0, 0.0, 1.0);
  vtkVarianceOcclusionTest::SetSceneCamera(renderer);

  vtkNew<vtkVarianceOcclusionReferenceRenderer> reference;
  reference->SetInputConnection(scene->GetOutputPort());
  reference->SetOcclusionMap(map);
  reference->SetOcclusionParameters(parameters);
  reference->SetCamera(renderer->GetActiveCamera());
  reference->SetImageSize(size, size);
  reference->SetIsovalue(110.0);
  reference->ComputeRayTracedOcclusionOff();
  reference->ComputeNeighbourhoodOcclusionOff();
  reference->ComputeShadowVisibilityOff();
  reference->Update();
  mapper->SetSampleDistance(reference->GetLastSampleDistance());

  bool ok = true;
  for (int sampling : { Parameters::SamplingNormal, Parameters::SamplingCones })
  {
    for (int estimator : { Parameters::EstimatorChebyshev, Parameters::EstimatorFourMomentUpper,
           Parameters::EstimatorFourMomentLower, Parameters::EstimatorFourMomentMidpoint,
           Parameters::EstimatorFourMomentBlend })
    {
      parameters->SetOcclusionSampling(sampling);
      parameters->SetOcclusionEstimator(estimator);
      parameters->SetOcclusionEstimatorBlend(0.3);
      reference->Update();
      const std::vector<unsigned char> pixels = vtkVarianceOcclusionTest::RenderAndRead(window);
      vtkDataArray* hits = reference->GetOutput()->GetPointData()->GetArray("HitMask");
      vtkDataArray* occlusion = reference->GetOutput()->GetPointData()->GetArray("MapOcclusion");
      double sum = 0.0, meanOcclusion = 0.0;
      int compared = 0, over = 0;
      for (int p = 0; p < size * size; ++p)
      {
        const unsigned char* c = &pixels[3 * p];
        const bool grey = c[0] == c[1] && c[1] == c[2];
        if (!grey || hits->GetComponent(p, 0) < 0.5)
        {
          continue;
        }
        const double expected = occlusion->GetComponent(p, 0);
        const double error = std::abs((1.0 - c[0] / 255.0) - expected);
        sum = std::isfinite(expected) ? sum + error : NAN;
        over += error > 0.1 ? 1 : 0;
        meanOcclusion += expected;
        ++compared;
      }
      const double mean = compared ? sum / compared : NAN;
      const double share = compared ? over / static_cast<double>(compared) : NAN;
      const bool pass = compared > 2000 && mean <= 0.01 && share <= 0.01;
      std::printf("%-6s %-18s %5d pixels, mean occlusion %.3f, mean |mapper - reference| %.4f "
                  "(<= 0.01), off by > 0.1: %.2f%% (<= 1%%) %s\n",
        Parameters::SamplingModeToString(sampling), Parameters::EstimatorToString(estimator),
        compared, compared ? meanOcclusion / compared : NAN, mean, 100.0 * share,
        pass ? "ok" : "FAILED");
      ok &= pass;
    }
  }
  return ok ? 0 : 1;
}
