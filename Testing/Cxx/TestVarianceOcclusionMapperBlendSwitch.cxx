// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// One volume whose mapper switches blend mode between frames, isosurface
// with occlusion first: the mapper must never leave a render pass in the
// volume's keys (VTK 9.1 then sizes its framebuffer from a pass that is not
// there and crashes), and each frame must equal the stock mapper's frame in
// that mode. A correct run prints one line per frame, each "ok"; the
// isosurface and composite frames differ from stock only by occlusion, so
// they are only checked to darken (TestVarianceOcclusionMapperComposite
// checks the composite occlusion against the CPU reference).

#include "vtkVarianceOcclusionTestDropInScenes.h"
#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkOpenGLRenderPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <cstdio>

int TestVarianceOcclusionMapperBlendSwitch(int, char*[])
{
  using namespace vtkVarianceOcclusionDropIn;
  vtkNew<vtkRenderWindow> window;
  window->SetSize(160, 160);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  Headlight(renderer);

  auto image = Wavelet();
  auto property = CompositeProperty();
  property->GetIsoSurfaceValues()->SetValue(0, 150.0);
  vtkNew<vtkVarianceOcclusionVolumeMapper> ours;
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> stock;
  vtkVolume* volume = AddVolume(renderer, ours, image, property);
  for (vtkGPUVolumeRayCastMapper* m : { static_cast<vtkGPUVolumeRayCastMapper*>(stock),
         static_cast<vtkGPUVolumeRayCastMapper*>(ours) })
  {
    m->SetInputData(image);
    m->SetSampleDistance(0.5);
    m->AutoAdjustSampleDistancesOff();
  }
  ThreeQuarterCamera(renderer);

  const int modes[] = { vtkVolumeMapper::ISOSURFACE_BLEND, vtkVolumeMapper::COMPOSITE_BLEND,
    vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, vtkVolumeMapper::ISOSURFACE_BLEND,
    vtkVolumeMapper::ADDITIVE_BLEND, vtkVolumeMapper::COMPOSITE_BLEND };
  bool ok = true;
  int size[2];
  for (int mode : modes)
  {
    // The stock mapper's frame in this mode, on the same volume.
    volume->SetMapper(stock);
    stock->SetBlendMode(mode);
    ours->SetBlendMode(mode);
    window->Render();
    const auto reference = vtkVarianceOcclusionTest::ReadPixels(window, size);
    volume->SetMapper(ours);
    window->Render();
    const auto picture = vtkVarianceOcclusionTest::ReadPixels(window, size);
    vtkInformation* keys = volume->GetPropertyKeys();
    const bool clean = !keys || !keys->Has(vtkOpenGLRenderPass::RenderPasses());
    const auto difference = vtkVarianceOcclusionTest::ComparePictures(reference, picture);
    const double mean = difference.Mean;
    bool passed = clean;
    if (mode == vtkVolumeMapper::ISOSURFACE_BLEND || mode == vtkVolumeMapper::COMPOSITE_BLEND)
    {
      passed = passed && mean > 1.0 && difference.Signed < 0.0;
    }
    else
    {
      passed = passed && mean <= 0.5;
    }
    std::printf("blend mode %d: mean |difference| from stock %.3f/255, keys %s: %s\n", mode, mean,
      clean ? "clean" : "hold a pass", passed ? "ok" : "FAILED");
    ok = ok && passed;
  }
  return ok ? 0 : 1;
}
