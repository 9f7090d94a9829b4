// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// One volume, one mapper, two render windows rendered in turn, with
// occlusion and soft shadows: on each change of context VTK releases the
// mapper's resources from inside its render, the occlusion map's textures
// included, and the mapper must make them anew for the window at hand. The
// pictures of both windows must equal, at every turn, the first window's
// first picture (mean difference 0.5/255 at most): a crash, a missing
// texture (no occlusion) or a stale one shows.

#include "vtkVarianceOcclusionTestDropInScenes.h"
#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <cstdio>

int TestVarianceOcclusionMapperTwoWindows(int, char*[])
{
  using namespace vtkVarianceOcclusionDropIn;
  auto image = Wavelet();
  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  mapper->SetBlendModeToIsoSurface();
  mapper->GetOcclusionParameters()->SetShadowModeToSoft();
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(IsoProperty({ 150.0 }, { 1.0 }));
  mapper->SetInputData(image);
  mapper->SetSampleDistance(0.5);
  mapper->AutoAdjustSampleDistancesOff();

  vtkNew<vtkRenderWindow> windows[2];
  vtkNew<vtkRenderer> renderers[2];
  for (int w = 0; w < 2; ++w)
  {
    windows[w]->SetSize(160, 160);
    windows[w]->SetMultiSamples(0);
    if (w == 1)
    {
      // One X connection for both: a second XOpenDisplay fails now and then.
      windows[1]->SetDisplayId(windows[0]->GetGenericDisplayId());
    }
    windows[w]->AddRenderer(renderers[w]);
    renderers[w]->AddVolume(volume);
    const double key[3] = { 1.0, -1.0, 2.0 };
    SceneLight(renderers[w], key);
    ThreeQuarterCamera(renderers[w]);
  }

  bool ok = true;
  std::vector<unsigned char> first;
  int size[2];
  for (int turn = 0; turn < 4; ++turn)
  {
    const int w = turn % 2;
    windows[w]->Render();
    const auto picture = vtkVarianceOcclusionTest::ReadPixels(windows[w], size);
    if (first.empty())
    {
      first = picture;
    }
    const double mean = vtkVarianceOcclusionTest::ComparePictures(first, picture).Mean;
    const bool passed = mean <= 0.5;
    std::printf("turn %d, window %d: mean |difference| from the first picture %.3f/255: %s\n", turn,
      w, mean, passed ? "ok" : "FAILED");
    ok = ok && passed;
  }
  // Occlusion was drawn: the picture is not the unoccluded one.
  mapper->GetOcclusionParameters()->AmbientOcclusionOff();
  mapper->GetOcclusionParameters()->SetShadowModeToNone();
  windows[0]->Render();
  const auto plain = vtkVarianceOcclusionTest::ReadPixels(windows[0], size);
  const double darkening = vtkVarianceOcclusionTest::ComparePictures(first, plain).Signed;
  const bool darkened = darkening > 1.0;
  std::printf("occlusion and shadows darken the picture by %.3f/255: %s\n", darkening,
    darkened ? "ok" : "FAILED");
  return ok && darkened ? 0 : 1;
}
