// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// One volume whose mapper switches blend mode between frames, isosurface
// with occlusion first: the mapper must never leave a render pass in the
// volume's keys (VTK 9.1 then sizes its framebuffer from a pass that is not
// there and crashes), and each frame must equal the stock mapper's frame in
// that mode. A correct run prints one line per frame, each "ok"; the
// isosurface and composite frames differ from stock only by occlusion, so
// they are only checked to darken (TestVarianceOcclusionMapperComposite
// checks the composite occlusion against the CPU reference). The
// composite frame darkens little: the wavelet's occluding core (above half
// its largest opacity) is small and convex, and the material around it
// faces away from it (about 0.1/255 on the mean), where a frame without
// occlusion equals stock's (0.000/255, as the other modes). The slice
// mode, last, draws the property's plane as stock does; without a plane
// the mapper reports an error and draws nothing, where stock VTK's shader
// fails to compile.

#include "vtkVarianceOcclusionTestDropInScenes.h"
#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkOpenGLRenderPass.h"
#include "vtkPlane.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <cstdio>
#include <string>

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
    vtkVolumeMapper::ADDITIVE_BLEND, vtkVolumeMapper::COMPOSITE_BLEND,
    vtkVolumeMapper::SLICE_BLEND };
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(image->GetCenter());
  plane->SetNormal(0.3, 0.4, 1.0);
  property->SetSliceFunction(plane);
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
    if (mode == vtkVolumeMapper::ISOSURFACE_BLEND)
    {
      passed = passed && mean > 1.0 && difference.Signed < 0.0;
    }
    else if (mode == vtkVolumeMapper::COMPOSITE_BLEND)
    {
      passed = passed && mean > 0.05 && difference.Signed < 0.0;
    }
    else
    {
      passed = passed && mean <= 0.5;
    }
    if (mode == vtkVolumeMapper::SLICE_BLEND)
    {
      // The plane must be drawn, not only match a blank stock frame.
      passed = passed && vtkVarianceOcclusionTest::CoveredFraction(picture) > 0.05;
    }
    std::printf("blend mode %d: mean |difference| from stock %.3f/255, keys %s: %s\n", mode, mean,
      clean ? "clean" : "hold a pass", passed ? "ok" : "FAILED");
    ok = ok && passed;
  }

  // Slice mode without a plane: one clear error over two frames, an empty frame.
  struct Errors
  {
    int Count = 0;
    std::string Last;
  } errors;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&errors);
  onError->SetCallback(
    [](vtkObject*, unsigned long, void* client, void* message)
    {
      auto* e = static_cast<Errors*>(client);
      ++e->Count;
      e->Last = static_cast<const char*>(message);
    });
  ours->AddObserver(vtkCommand::ErrorEvent, onError);
  property->SetSliceFunction(nullptr);
  window->Render();
  window->Render();
  const auto empty = vtkVarianceOcclusionTest::ReadPixels(window, size);
  const double covered = vtkVarianceOcclusionTest::CoveredFraction(empty);
  const bool refused =
    errors.Count == 1 && errors.Last.find("slice function") != std::string::npos && covered == 0.0;
  std::printf("slice mode without a plane: %d error(s), covered %.3f: %s\n", errors.Count, covered,
    refused ? "ok" : "FAILED");
  ok = ok && refused;
  return ok ? 0 : 1;
}
