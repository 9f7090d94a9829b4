// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// Cropping, clipping planes and several volumes in one renderer: the stock
// ray caster (left) and this mapper with occlusion off (right) render the
// same two volumes, one cropped to a sub-box and one cut by a clipping
// plane, and must agree as closely as in TestVarianceOcclusionMapperStock.
// Then occlusion on must still only darken.
// A correct picture: in each half, a scene cut open by cropping (left
// volume) and a scene sliced by an oblique plane (right volume).

#include "vtkVarianceOcclusionSceneSource.h"
#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPlane.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"

#include <cstdio>
#include <cstdlib>

int TestVarianceOcclusionMapperCropClip(int argc, char* argv[])
{
  vtkNew<vtkVarianceOcclusionSceneSource> scene;
  scene->SetResolution(64);
  auto property = vtkVarianceOcclusionTest::MakeProperty(110.0, 0.0, 255.0);

  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 200);
  window->SetMultiSamples(0);
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(0.0, 0.0, -0.2);
  plane->SetNormal(-0.5, 0.3, -1.0);
  vtkSmartPointer<vtkVarianceOcclusionVolumeMapper> ours[2];
  const double viewports[2][4] = { { 0, 0, 0.5, 1 }, { 0.5, 0, 1, 1 } };
  for (int side = 0; side < 2; ++side)
  {
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(viewports[side]);
    renderer->SetBackground(0.2, 0.25, 0.3);
    window->AddRenderer(renderer);
    for (int v = 0; v < 2; ++v)
    {
      vtkSmartPointer<vtkGPUVolumeRayCastMapper> mapper;
      if (side == 0)
      {
        mapper = vtkSmartPointer<vtkOpenGLGPUVolumeRayCastMapper>::New();
      }
      else
      {
        ours[v] = vtkSmartPointer<vtkVarianceOcclusionVolumeMapper>::New();
        ours[v]->GetOcclusionParameters()->AmbientOcclusionOff();
        mapper = ours[v];
      }
      mapper->SetInputConnection(scene->GetOutputPort());
      mapper->SetBlendModeToIsoSurface();
      mapper->SetSampleDistance(0.015);
      mapper->AutoAdjustSampleDistancesOff();
      if (v == 0)
      {
        mapper->CroppingOn();
        mapper->SetCroppingRegionPlanes(-1.0, 0.3, -0.2, 1.0, -1.0, 1.0);
        mapper->SetCroppingRegionFlagsToSubVolume();
      }
      else
      {
        mapper->AddClippingPlane(plane);
      }
      vtkNew<vtkVolume> volume;
      volume->SetMapper(mapper);
      volume->SetProperty(property);
      volume->SetPosition(v == 0 ? -1.1 : 1.1, 0.0, 0.0);
      renderer->AddVolume(volume);
    }
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetFocalPoint(0.0, 0.0, -0.3);
    camera->SetPosition(2.0, -6.0, 3.5);
    camera->SetViewUp(0.0, 0.0, 1.0);
    renderer->ResetCamera();
    camera->Zoom(1.5);
  }
  window->Render();

  int size[2];
  std::vector<unsigned char> pixels = vtkVarianceOcclusionTest::ReadPixels(window, size);
  double mean = 0.0, visibleFraction = 0.0;
  vtkVarianceOcclusionTest::CompareHalves(pixels, size, 24, mean, visibleFraction);
  std::printf("cropped and clipped, stock vs this mapper: mean |difference| %.4f, visibly "
              "different pixels %.4f\n",
    mean, visibleFraction);
  bool ok = mean < 0.025 && visibleFraction < 0.06;

  const int result = vtkRegressionTestImageThreshold(window, 0.05);
  // With occlusion the same cut scenes only darken.
  for (auto& mapper : ours)
  {
    mapper->GetOcclusionParameters()->AmbientOcclusionOn();
  }
  window->Render();
  std::vector<unsigned char> occluded = vtkVarianceOcclusionTest::ReadPixels(window, size);
  int brighter = 0;
  for (int j = 0; j < size[1]; ++j)
  {
    for (int i = size[0] / 2; i < size[0]; ++i)
    {
      brighter += occluded[3 * (j * size[0] + i)] > pixels[3 * (j * size[0] + i)] + 1 ? 1 : 0;
    }
  }
  std::printf("with occlusion, brighter pixels: %d\n", brighter);
  ok &= brighter == 0;
  return (ok && result != vtkRegressionTester::FAILED) ? 0 : 1;
}
