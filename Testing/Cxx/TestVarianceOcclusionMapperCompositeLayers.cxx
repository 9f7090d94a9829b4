// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// CompositeLayerEntryOcclusion in the mapper, against the analytic
// half-space (vtkVarianceOcclusionTestCompositeHalfSpace.h) made
// translucent: opacity 0 up to 100 and 0.15 from 160, per voxel, so that a
// vertical ray through its thirty filled voxels composites an alpha of
// 0.99, seen from straight above.
//
// The oracle. With the paper's sampling along the normal and the
// four-moment midpoint estimator (exact for two materials), a composite
// sample at height z over the filled half below planeZ gets the occlusion
// o(z), the largest over the levels of their fraction Phi (interpolated as
// GL does) at z + OffsetScale sigma along +z. o grows with the depth. The
// threshold of CompositeOpacityLevel 0.5 (130) lies 0.01 voxel under the
// plane, so the layer's first sample lies within one step (a quarter voxel
// here) under it, and its effects are taken half of level 0's sigma out
// along the normal. With layer entry every composited sample takes them:
// the occlusion-only grey over the composited alpha (the unshaded white
// render) lies in [1 - o(zHigh), 1 - o(zLow)] for the entry's extreme
// heights moved out so, to within 0.01 (the map's step-response bound) and
// 2/255 (two 8-bit reads). Per sample, the samples under the surface see
// the layer above them: the same ratio falls below 1 - o(zLow) - 0.05.
// Precomputed (the default), the entry reads the volume there, whose
// lattice voxels TestVarianceOcclusionMapperCompositeVolume checks against
// the same oracle: within 0.03 more (the volume's own interpolation,
// TestVarianceOcclusionMapperCompositeReference). NaN fails.
// Dual depth peeling: two black squares of opacity 0.01 lie inside the
// layer, three and six voxels under its surface, so that VTK marches the
// stretch between them in a draw of its own. The layer goes on across
// them: the same bounds hold, the lower one lowered by the squares' 2 %;
// a layer started again at each draw measured 0.917 (per sample) and
// 0.834 (precomputed), against 0.968.
// The pictures are flat grey squares; no baseline.

#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionParameters.h"
#include "vtkVarianceOcclusionTestCompositeHalfSpace.h"
#include "vtkVarianceOcclusionTestHalfSpace.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
using vtkVarianceOcclusionTest::HalfSpace::InterpolatedFraction;

/// The oracle's occlusion of a sample at height z, its normal +z.
double Occlusion(vtkVarianceOcclusionMap* map, int levels, double scale, double z, double planeZ)
{
  double occlusion = 0.0;
  for (int level = 0; level < levels; ++level)
  {
    occlusion = std::max(
      occlusion, InterpolatedFraction(map, level, z + scale * map->GetLevelSigma(level), planeZ));
  }
  return occlusion;
}

/// The mean red channel over the middle 16 x 16 pixels of a 64 x 64 window.
double MiddleMean(vtkRenderWindow* window)
{
  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetPixelData(0, 0, 63, 63, 1, pixels);
  double sum = 0.0;
  for (int j = 24; j < 40; ++j)
  {
    for (int i = 24; i < 40; ++i)
    {
      sum += pixels->GetValue(3 * (j * 64 + i)) / 255.0;
    }
  }
  return sum / 256.0;
}
}

int TestVarianceOcclusionMapperCompositeLayers(int, char*[])
{
  vtkVarianceOcclusionTest::CompositeHalfSpace halfSpace(48, 30);
  const double h = halfSpace.Spacing;
  const double planeZ = halfSpace.PlaneZ;
  halfSpace.Opacity->RemoveAllPoints();
  halfSpace.Opacity->AddPoint(0.0, 0.0);
  halfSpace.Opacity->AddPoint(100.0, 0.0);
  halfSpace.Opacity->AddPoint(160.0, 0.15);
  halfSpace.Opacity->AddPoint(255.0, 0.15);
  halfSpace.Color->RemoveAllPoints();
  halfSpace.Color->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
  halfSpace.Color->AddRGBPoint(255.0, 1.0, 1.0, 1.0);
  halfSpace.Property->SetScalarOpacityUnitDistance(h);

  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  mapper->SetInputData(halfSpace.Image);
  mapper->SetBlendModeToComposite();
  mapper->SetMapBuildModeToCPU();
  mapper->AutoAdjustSampleDistancesOff();
  const double step = 0.25 * h;
  mapper->SetSampleDistance(step);
  vtkVarianceOcclusionParameters* parameters = mapper->GetOcclusionParameters();
  parameters->SetOcclusionSamplingToNormal();
  parameters->SetOcclusionEstimator(vtkVarianceOcclusionParameters::EstimatorFourMomentMidpoint);
  parameters->SetNumberOfOcclusionLevels(2);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(halfSpace.Property);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(64, 64);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, 0.0, 5.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelScale(0.5);
  camera->SetClippingRange(1.0, 10.0);

  // The composited alpha: unshaded white, nothing occluded.
  halfSpace.Property->ShadeOff();
  parameters->AmbientOcclusionOff();
  window->Render();
  const double alpha = MiddleMean(window);
  parameters->AmbientOcclusionOn();
  mapper->SetOutputModeToOcclusionOnly();
  window->Render(); // builds the map

  vtkVarianceOcclusionMap* map = mapper->GetOcclusionMap();
  const int levels = std::min(2, map ? map->GetNumberOfBuiltLevels() : 0);
  const double scale = parameters->GetOcclusionOffsetScale();
  const double threshold = planeZ + (0.5 - 130.0 / 255.0) * h;
  // The entry's effects are taken half of level 0's sigma out of the layer.
  const double out = map ? 0.5 * map->GetLevelSigma(0) : 0.0;
  const double high = map ? Occlusion(map, levels, scale, threshold + out, planeZ) : 0.0;
  const double low = map ? Occlusion(map, levels, scale, threshold - step + out, planeZ) : 1.0;
  const double tolerance = 0.01 + 2.0 / 255.0;
  std::printf("composited alpha %.4f; entry occlusion from %.4f to %.4f; offset %g, level 0's "
              "sigma %g, voxel %g\n",
    alpha, high, low, scale, map ? map->GetLevelSigma(0) : 0.0, h);
  bool ok = levels == 2 && alpha > 0.9 && std::isfinite(alpha);

  for (const bool precompute : { false, true })
  {
    mapper->SetPrecomputeCompositeOcclusion(precompute);
    for (const bool layerEntry : { true, false })
    {
      parameters->SetCompositeLayerEntryOcclusion(layerEntry);
      window->Render();
      const double ratio = MiddleMean(window) / alpha;
      bool pass = std::isfinite(ratio);
      if (layerEntry && !precompute)
      {
        pass = pass && ratio >= 1.0 - low - tolerance && ratio <= 1.0 - high + tolerance;
      }
      else if (layerEntry)
      {
        pass =
          pass && ratio >= 1.0 - low - tolerance - 0.03 && ratio <= 1.0 - high + tolerance + 0.03;
      }
      else
      {
        pass = pass && ratio < 1.0 - low - 0.05;
      }
      std::printf("%s, %s: grey / alpha %.4f, layer entry's [%.4f, %.4f]: %s\n",
        precompute ? "precomputed" : "per sample", layerEntry ? "layer entry" : "own effects",
        ratio, 1.0 - low, 1.0 - high, pass ? "ok" : "FAILED");
      ok = ok && pass;
    }
  }

  // The layer marched in three draws by dual depth peeling.
  parameters->CompositeLayerEntryOcclusionOn();
  const double squareOpacity = 0.01;
  for (const double depth : { 3.0, 6.0 })
  {
    vtkNew<vtkPlaneSource> square;
    square->SetOrigin(-0.8, -0.8, planeZ - depth * h);
    square->SetPoint1(0.8, -0.8, planeZ - depth * h);
    square->SetPoint2(-0.8, 0.8, planeZ - depth * h);
    vtkNew<vtkPolyDataMapper> squareMapper;
    squareMapper->SetInputConnection(square->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(squareMapper);
    actor->GetProperty()->SetColor(0.0, 0.0, 0.0);
    actor->GetProperty()->SetSpecular(0.0);
    actor->GetProperty()->SetOpacity(squareOpacity);
    renderer->AddActor(actor);
  }
  window->SetAlphaBitPlanes(1);
  renderer->UseDepthPeelingOn();
  renderer->UseDepthPeelingForVolumesOn();
  renderer->SetMaximumNumberOfPeels(8);
  renderer->SetOcclusionRatio(0.0);
  for (const bool precompute : { false, true })
  {
    mapper->SetPrecomputeCompositeOcclusion(precompute);
    window->Render();
    const double ratio = MiddleMean(window) / alpha;
    const double margin = tolerance + (precompute ? 0.03 : 0.0);
    const bool pass = std::isfinite(ratio) &&
      ratio >= (1.0 - low - margin) * (1.0 - 2.0 * squareOpacity) && ratio <= 1.0 - high + margin;
    std::printf("depth peeling, %s: grey / alpha %.4f, layer entry's [%.4f, %.4f]: %s\n",
      precompute ? "precomputed" : "per sample", ratio, 1.0 - low, 1.0 - high,
      pass ? "ok" : "FAILED");
    ok = ok && pass;
  }
  return ok ? 0 : 1;
}
