// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// Shader oracle on an analytic scene. A two-valued volume filled below a
// plane is seen from straight above with a parallel camera, so every pixel's
// refined hit and normal are known exactly: the plane midway between the
// last filled voxel layer and the first empty one, normal +z. The mapper's
// occlusion-only output (grey = 1 - occlusion) is read back and compared,
// pixel by pixel, with a CPU evaluation of the same formula (glm, written
// like the GLSL) on the same map: the maximum over the levels of Chebyshev's
// bound at the hit moved along the normal by OcclusionOffsetScale * sigma.
// It also checks the bimodal exactness through the renderer: with the
// threshold at the filled value, the occlusion of level l is the filled
// fraction, the Gaussian CDF of -OcclusionOffsetScale. The same holds for
// the four-moment bound, which is then exact at the isovalue too: it gives
// the same grey for both thresholds, where Chebyshev's darkens.
// A correct picture is a uniform grey, 1 - Phi(-0.5) ~ 0.69, with the
// isovalue threshold a darker uniform grey.

#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionTestCompare.h"
#include "vtkVarianceOcclusionTestOracle.h"
#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

int TestVarianceOcclusionMapperHalfSpace(int, char*[])
{
  const int n = 48;
  const double h = 2.0 / (n - 1);
  const int filledLayers = 21; // z index 0..20 filled
  vtkNew<vtkImageData> image;
  image->SetDimensions(n, n, n);
  image->SetSpacing(h, h, h);
  image->SetOrigin(-1.0, -1.0, -1.0);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  unsigned char* values = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int k = 0; k < n; ++k)
  {
    std::fill_n(values + static_cast<size_t>(k) * n * n, n * n, k < filledLayers ? 200 : 20);
  }
  const double planeZ = -1.0 + (filledLayers - 0.5) * h;
  const float offsetScale = 0.5f;

  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  mapper->SetBlendModeToIsoSurface();
  mapper->SetInputData(image);
  mapper->SetSampleDistance(0.25 * h);
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetOutputModeToOcclusionOnly();
  // The oracle reads the levels of the mapper's own map: build it on the CPU.
  mapper->SetMapBuildModeToCPU();
  // The oracle is the paper's sampling along the normal.
  mapper->GetOcclusionParameters()->SetOcclusionSamplingToNormal();
  mapper->GetOcclusionParameters()->SetOcclusionOffsetScale(offsetScale);
  auto property = vtkVarianceOcclusionTest::MakeProperty(110.0, 0.0, 255.0);

  vtkNew<vtkRenderWindow> window;
  window->SetSize(96, 96);
  window->SetMultiSamples(0);
  const double full[4] = { 0, 0, 1, 1 };
  auto renderer = vtkVarianceOcclusionTest::AddView(window, mapper, property, full);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, 0.0, 5.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelScale(0.6);
  renderer->ResetCameraClippingRange();

  bool ok = true;
  struct Case
  {
    const char* Name;
    int Mode;
    float Threshold; // normalised
    int Bound;
  };
  using Mapper = vtkVarianceOcclusionVolumeMapper;
  const Case cases[] = { { "half voxel below",
                           vtkVarianceOcclusionParameters::ThresholdHalfVoxelBelow, 1.0f,
                           vtkVarianceOcclusionParameters::EstimatorChebyshev },
    { "fixed value 200", vtkVarianceOcclusionParameters::ThresholdFixedValue, 1.0f,
      vtkVarianceOcclusionParameters::EstimatorChebyshev },
    { "isovalue 110", vtkVarianceOcclusionParameters::ThresholdIsovalue, 0.5f,
      vtkVarianceOcclusionParameters::EstimatorChebyshev },
    { "4 moments, 200", vtkVarianceOcclusionParameters::ThresholdFixedValue, 1.0f,
      vtkVarianceOcclusionParameters::EstimatorFourMomentUpper },
    { "4 moments, 110", vtkVarianceOcclusionParameters::ThresholdIsovalue, 0.5f,
      vtkVarianceOcclusionParameters::EstimatorFourMomentUpper } };
  mapper->GetOcclusionParameters()->SetOcclusionThresholdValue(200.0);
  double exactCentre = -1.0;
  for (const Case& c : cases)
  {
    mapper->GetOcclusionParameters()->SetOcclusionThresholdMode(c.Mode);
    mapper->GetOcclusionParameters()->SetOcclusionEstimator(c.Bound);
    window->Render();
    vtkVarianceOcclusionMap* map = mapper->GetOcclusionMap();
    int size[2];
    std::vector<unsigned char> pixels = vtkVarianceOcclusionTest::ReadPixels(window, size);
    int bad = 0, covered = 0;
    double worst = 0.0, centre = -1.0, expectedCentre = 0.0;
    for (int j = 0; j < size[1]; ++j)
    {
      for (int i = 0; i < size[0]; ++i)
      {
        renderer->SetDisplayPoint(i + 0.5, j + 0.5, 0.0);
        renderer->DisplayToWorld();
        const double* world = renderer->GetWorldPoint();
        const glm::dvec3 p(world[0] / world[3], world[1] / world[3], planeZ);
        const glm::dvec3 normal(0.0, 0.0, 1.0);
        float occlusion = 0.0f;
        for (int level = 0; level < map->GetNumberOfBuiltLevels(); ++level)
        {
          const glm::dvec3 q = p + normal * double(offsetScale * map->GetLevelSigma(level));
          const float o = c.Bound == vtkVarianceOcclusionParameters::EstimatorFourMomentUpper
            ? vtkVarianceOcclusionTest::Hamburger(
                vtkVarianceOcclusionTest::SampleLevel4(map->GetLevel(level), q), c.Threshold)
            : vtkVarianceOcclusionTest::Chebyshev(
                vtkVarianceOcclusionTest::SampleLevel(map->GetLevel(level), q), c.Threshold);
          occlusion = glm::max(occlusion, o);
        }
        const double expected = 1.0 - occlusion;
        const double measured = pixels[3 * (j * size[0] + i)] / 255.0;
        const double error = std::abs(measured - expected);
        worst = vtkVarianceOcclusionTest::Worse(worst, error);
        bad += error > 2.0 / 255.0 ? 1 : 0;
        ++covered;
        if (i == size[0] / 2 && j == size[1] / 2)
        {
          centre = measured;
          expectedCentre = expected;
        }
      }
    }
    std::printf("%-18s pixels %d, off by > 2/255: %d, worst %.4f, centre %.4f (cpu %.4f)\n", c.Name,
      covered, bad, worst, centre, expectedCentre);
    ok &= bad == 0;
    if (c.Mode == vtkVarianceOcclusionParameters::ThresholdFixedValue)
    {
      exactCentre = centre;
    }
    if (c.Bound == vtkVarianceOcclusionParameters::EstimatorFourMomentUpper &&
      c.Mode == vtkVarianceOcclusionParameters::ThresholdIsovalue)
    {
      // Two materials: the four-moment bound is exact for any threshold
      // between them, so the isovalue gives the filled fraction as well.
      ok &= std::abs(centre - exactCentre) < 0.01;
    }
    if (c.Mode != vtkVarianceOcclusionParameters::ThresholdIsovalue)
    {
      // Bimodal exactness: the bound is the filled fraction at 0.5 sigma
      // above the plane, ~Phi(-0.5). The maximum over four levels of a
      // cascade that is only nearly Gaussian, read between level voxels,
      // measured 0.341 against 0.3085: 0.05 allows that and still fails a
      // wrong offset (1 sigma: 0.16) or a wrong threshold (0.90, below).
      const double phi = 0.5 * std::erfc(offsetScale / std::sqrt(2.0));
      std::printf("%-18s centre occlusion %.4f, Gaussian CDF %.4f\n", c.Name, 1.0 - centre, phi);
      ok &= std::abs((1.0 - centre) - phi) < 0.05;
    }
  }
  return ok ? 0 : 1;
}
