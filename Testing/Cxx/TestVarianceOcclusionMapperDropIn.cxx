// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// The drop-in suite: every scene of vtkVarianceOcclusionTestDropInScenes.h is
// rendered with VTK's stock vtkOpenGLGPUVolumeRayCastMapper and with
// vtkVarianceOcclusionVolumeMapper, in one process and one window, and the
// two pictures are compared: the mean absolute channel difference and the
// share of pixels off by more than 10/255 in some channel.
//
// With occlusion and shadows off and NumberOfRefinementSteps 0 (VTK's hit
// rule) the mapper must draw what VTK draws: every non-isosurface scene
// identical (mean <= 0.5/255; it renders through the superclass), every
// isosurface scene within 1/255 and 0.5% of pixels (its crossing search,
// compositing and lighting reproduce VTK's; a wrong light term, a missed
// translucent surface or a wrong hit is several times that). The default
// refinement must bring the picture closer to the truth: to the stock
// mapper sampling eight times more finely, whose hit is eight times closer
// to the crossing (unless the coarse picture is within 0.25/255 of it
// already, as for planar layers). The scene of twenty-four translucent
// layers has more crossings than a ray keeps for its shading after the loop
// (16); the later ones share the last one's shading, which there is theirs,
// so it must match too (dropping them is 2.8% of pixels off). With
// occlusion and soft shadows
// on, each scene must render with no error (ctest fails the test on any
// VTK error) and only darken: the mean signed difference from the
// unoccluded picture must not be positive.
//
// A further case: seven lights. VTK 9.1 copies the lights into arrays of
// six, which seven overflow: the mapper must warn and light the volume with
// the first six, so that its picture equals the stock mapper's with six
// lights. VTK 9.2 and later draw any number: the picture must equal
// stock's with seven, and nothing is said.

#include "vtkVarianceOcclusionTestDropInScenes.h"
#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkNew.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkTestErrorObserver.h"
#include "vtkVersionMacros.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace
{
using vtkVarianceOcclusionDropIn::Scene;

using Difference = vtkVarianceOcclusionTest::PictureDifference;
using vtkVarianceOcclusionTest::ComparePictures;

using vtkVarianceOcclusionDropIn::MapperFactory;

std::vector<unsigned char> Render(vtkRenderWindow* window, const Scene& scene,
  const MapperFactory& make, double sampleDistance = 0.0)
{
  window->GetRenderers()->RemoveAllItems();
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.1, 0.1, 0.15);
  window->AddRenderer(renderer);
  std::vector<vtkSmartPointer<vtkGPUVolumeRayCastMapper>> made;
  scene.Build(renderer,
    [&]()
    {
      made.push_back(make());
      return made.back();
    });
  if (sampleDistance > 0.0)
  {
    for (auto& mapper : made)
    {
      // AddVolume sets the sample distance: override it after the build.
      mapper->SetSampleDistance(sampleDistance);
    }
  }
  window->Render();
  int size[2];
  auto pixels = vtkVarianceOcclusionTest::ReadPixels(window, size);
  window->GetRenderers()->RemoveAllItems();
  return pixels;
}

MapperFactory Ours(int refinement, bool occlusion, vtkCommand* warnings = nullptr)
{
  return [=]() -> vtkSmartPointer<vtkGPUVolumeRayCastMapper>
  {
    auto mapper = vtkSmartPointer<vtkVarianceOcclusionVolumeMapper>::New();
    mapper->GetOcclusionParameters()->SetNumberOfRefinementSteps(refinement);
    mapper->GetOcclusionParameters()->SetAmbientOcclusion(occlusion);
    mapper->GetOcclusionParameters()->SetShadowMode(occlusion
        ? vtkVarianceOcclusionParameters::ShadowSoft
        : vtkVarianceOcclusionParameters::ShadowNone);
    if (warnings)
    {
      mapper->AddObserver(vtkCommand::WarningEvent, warnings);
    }
    return mapper;
  };
}

MapperFactory Stock()
{
  return []() -> vtkSmartPointer<vtkGPUVolumeRayCastMapper>
  { return vtkSmartPointer<vtkOpenGLGPUVolumeRayCastMapper>::New(); };
}

bool SevenLights(vtkRenderWindow* window)
{
  auto build = [](int lights)
  {
    return [lights](vtkRenderer* renderer, const MapperFactory& make)
    {
      auto mapper = make();
      vtkVarianceOcclusionDropIn::AddVolume(renderer, mapper, vtkVarianceOcclusionDropIn::Wavelet(),
        vtkVarianceOcclusionDropIn::IsoProperty({ 150.0 }, { 1.0 }));
      mapper->SetBlendModeToIsoSurface();
      for (int l = 0; l < lights; ++l)
      {
        const double position[3] = { std::cos(l * 0.9), std::sin(l * 0.9), 0.5 };
        vtkVarianceOcclusionDropIn::SceneLight(renderer, position, 0.3, 0.3, 0.3);
      }
      vtkVarianceOcclusionDropIn::ThreeQuarterCamera(renderer);
    };
  };
#if VTK_VERSION_NUMBER < VTK_VERSION_CHECK(9, 2, 0)
  const int stockLights = 6;
  const bool warningExpected = true;
#else
  const int stockLights = 7;
  const bool warningExpected = false;
#endif
  const auto reference = Render(window, Scene{ "stock lights", true, build(stockLights) }, Stock());
  vtkNew<vtkTest::ErrorObserver> warnings;
  const auto picture =
    Render(window, Scene{ "seven lights", true, build(7) }, Ours(0, false, warnings));
  const Difference d = ComparePictures(reference, picture);
  const bool warned =
    warnings->GetWarning() && warnings->GetWarningMessage().find("at most 6") != std::string::npos;
  const bool ok = warned == warningExpected && !(warnings->GetWarning() && !warned) &&
    d.Mean <= 1.0 && d.Off <= 0.005;
  const std::string what = "seven lights (against stock with " + std::to_string(stockLights) + ")";
  std::printf("%-52s %8.3f %8.3f%%  %s%s\n", what.c_str(), d.Mean, 100.0 * d.Off,
    ok ? "ok" : "FAILED",
    warned == warningExpected ? ""
      : warningExpected       ? " (no warning)"
                              : " (a warning)");
  return ok;
}
}

int TestVarianceOcclusionMapperDropIn(int, char*[])
{
  vtkNew<vtkRenderWindow> window;
  window->SetSize(200, 200);
  window->SetMultiSamples(0);
  window->SetAlphaBitPlanes(1);

  bool ok = true;
  std::printf(
    "%-52s %8s %9s %8s %8s %8s\n", "scene", "mean", "off>10", "coarse", "refined", "occluded");
  for (const Scene& scene : vtkVarianceOcclusionDropIn::AllScenes())
  {
    const auto reference = Render(window, scene, Stock());
    const auto exact = Render(window, scene, Ours(0, false));
    const auto refined = Render(window, scene, Ours(8, false));
    const auto occluded = Render(window, scene, Ours(8, true));
    const Difference d = ComparePictures(reference, exact);
    const Difference o = ComparePictures(refined, occluded);
    // A NaN difference (an empty read-back) fails every comparison below.
    bool passed = scene.Isosurface ? (d.Mean <= 1.0 && d.Off <= 0.005) : (d.Mean <= 0.5);
    passed = passed && o.Signed <= 0.0 && !std::isnan(o.Mean);
    Difference coarse, closer;
    if (scene.Isosurface)
    {
      const auto truth = Render(window, scene, Stock(), 0.5 / 8.0);
      coarse = ComparePictures(truth, exact);
      closer = ComparePictures(truth, refined);
      // Where the shading does not depend on where along the ray a crossing
      // lies (planar layers), the coarse picture is the fine one already
      // and refinement has nothing to bring closer.
      passed = passed && (closer.Mean < coarse.Mean || coarse.Mean <= 0.25);
    }
    std::printf("%-52s %8.3f %8.3f%% %8.3f %8.3f %8.3f  %s\n", scene.Name.c_str(), d.Mean,
      100.0 * d.Off, coarse.Mean, closer.Mean, o.Signed, passed ? "ok" : "FAILED");
    ok = ok && passed;
  }
  ok = SevenLights(window) && ok;
  std::printf("(mean, off>10: NumberOfRefinementSteps 0 against stock; coarse, refined: 0 and 8 "
              "steps against stock sampling 8x finer; occluded: mean signed change from "
              "occlusion and soft shadows; all in 1/255)\n");
  return ok ? 0 : 1;
}
