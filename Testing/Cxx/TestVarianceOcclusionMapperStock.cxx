// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// With occlusion off, the mapper draws what VTK's stock ray caster draws for
// the same isosurface scene, up to the refinement of the hit (the stock one
// shades the sample after the crossing, the mapper the bisected crossing):
// the synthetic scene, stock on the left, this mapper on the right, same
// property, camera and headlight. The shading is VTK's own, so what is left
// is the hit moving by less than one sample (0.01 here, 0.8 voxel), which
// shows only where the surface turns away: measured 0.0015 mean and 0.29%
// of pixels visibly different (more than 24/255 in a channel). Required:
// below 0.004 and 1%; a wrong light term or a missed surface gives tens of
// times more (the drop-in suite checks the exact hit rule to 1/255).
// A correct picture: two nearly identical renderings side by side.

#include "vtkVarianceOcclusionSceneSource.h"
#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkNew.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cstdio>
#include <cstdlib>

int TestVarianceOcclusionMapperStock(int argc, char* argv[])
{
  vtkNew<vtkVarianceOcclusionSceneSource> scene;
  scene->SetResolution(96);
  auto property = vtkVarianceOcclusionTest::MakeProperty(110.0, 0.0, 255.0);

  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> stock;
  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  mapper->SetBlendModeToIsoSurface();
  vtkGPUVolumeRayCastMapper* mappers[2] = { stock, mapper };
  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 200);
  window->SetMultiSamples(0);
  const double viewports[2][4] = { { 0, 0, 0.5, 1 }, { 0.5, 0, 1, 1 } };
  for (int v = 0; v < 2; ++v)
  {
    mappers[v]->SetInputConnection(scene->GetOutputPort());
    mappers[v]->SetBlendModeToIsoSurface();
    mappers[v]->SetSampleDistance(0.01);
    mappers[v]->AutoAdjustSampleDistancesOff();
    auto renderer = vtkVarianceOcclusionTest::AddView(window, mappers[v], property, viewports[v]);
    vtkVarianceOcclusionTest::SetSceneCamera(renderer);
  }
  mapper->GetOcclusionParameters()->AmbientOcclusionOff();
  window->Render();

  int size[2];
  std::vector<unsigned char> pixels = vtkVarianceOcclusionTest::ReadPixels(window, size);
  double mean = 0.0, visibleFraction = 0.0;
  vtkVarianceOcclusionTest::CompareHalves(pixels, size, 24, mean, visibleFraction);
  std::printf("stock vs Phong-only: mean |difference| %.4f, visibly different pixels %.4f\n", mean,
    visibleFraction);
  const bool ok = mean < 0.004 && visibleFraction < 0.01;
  const int result = vtkRegressionTestImageThreshold(window, 0.05);
  return (ok && result != vtkRegressionTester::FAILED) ? 0 : 1;
}
