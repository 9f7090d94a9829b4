// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// Isosurfaces inside direct volume rendering (CompositeIsosurfaces), on the
// synthetic scene (its shapes at 110, air 0, solid 255).
//
// The oracle: with an opacity function that is 0 below the isovalue and 1
// from just under it (109.6 to 109.8, wide enough for VTK's opacity table),
// the surface saturates every ray it crosses and almost no sample in front
// of it is drawn, so composite with isosurfaces must draw what the
// isosurface mode draws. Without occlusion: mean |difference| at most
// 1/255 and at most 1% of pixels off by more than 10/255 (the rays that
// meet a sample in the 0.4 under the isovalue, at grazing angles). With
// occlusion, on the pixels that agree without it (the surface's own): the
// same bounds, so the surface's occlusion is the isosurface mode's. Then
// the scene's solid drawn as a surface inside translucent
// "tissue" (the band 40-100 at opacity 0.05): the picture must differ from
// the DVR alone and from the isosurface alone (each by more than 1/255: a
// mode that drops either part fails), and no pixel is black where the DVR
// alone is lit (a NaN). A correct picture: the scene's shapes as lit
// isosurfaces seen through a faint translucent shell.

#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"

#include <cstdio>
#include <cstdlib>

namespace
{
std::vector<unsigned char> Draw(
  vtkRenderWindow* window, vtkVarianceOcclusionVolumeMapper* mapper, int blend, bool isosurfaces)
{
  mapper->SetBlendMode(blend);
  mapper->SetCompositeIsosurfaces(isosurfaces);
  return vtkVarianceOcclusionTest::RenderAndRead(window);
}
}

int TestVarianceOcclusionMapperCompositeIsosurfaces(int, char*[])
{
  // Air around the scene, which the oracle is not about.
  auto scene = vtkVarianceOcclusionTest::NewPaddedScene();
  vtkNew<vtkRenderWindow> window;
  window->SetSize(200, 200);
  window->SetMultiSamples(0);
  auto property = vtkVarianceOcclusionTest::MakeProperty(110.0, 0.0, 255.0);
  property->SetScalarOpacity(vtkVarianceOcclusionTest::NewIsovalueStep());
  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  mapper->SetInputConnection(scene->GetOutputPort());
  mapper->SetSampleDistance(0.01);
  mapper->AutoAdjustSampleDistancesOff();
  const double viewport[4] = { 0.0, 0.0, 1.0, 1.0 };
  auto renderer = vtkVarianceOcclusionTest::AddView(window, mapper, property, viewport);
  vtkVarianceOcclusionTest::SetSceneCamera(renderer);

  mapper->GetOcclusionParameters()->AmbientOcclusionOff();
  const auto plainSurface = Draw(window, mapper, vtkVolumeMapper::ISOSURFACE_BLEND, false);
  const auto plainCombined = Draw(window, mapper, vtkVolumeMapper::COMPOSITE_BLEND, true);
  mapper->GetOcclusionParameters()->AmbientOcclusionOn();
  const auto surface = Draw(window, mapper, vtkVolumeMapper::ISOSURFACE_BLEND, false);
  const auto combined = Draw(window, mapper, vtkVolumeMapper::COMPOSITE_BLEND, true);
  const auto plain = vtkVarianceOcclusionTest::ComparePictures(plainSurface, plainCombined);
  // The occluded pictures on the pixels the unoccluded ones agree on.
  std::vector<unsigned char> maskedSurface, maskedCombined;
  for (size_t p = 0; p + 2 < surface.size(); p += 3)
  {
    bool agree = true;
    for (int c = 0; c < 3; ++c)
    {
      agree = agree && std::abs(plainSurface[p + c] - plainCombined[p + c]) <= 2;
    }
    if (agree)
    {
      maskedSurface.insert(maskedSurface.end(), &surface[p], &surface[p] + 3);
      maskedCombined.insert(maskedCombined.end(), &combined[p], &combined[p] + 3);
    }
  }
  const auto same = vtkVarianceOcclusionTest::ComparePictures(maskedSurface, maskedCombined);
  const bool sameOk =
    plain.Mean <= 1.0 && plain.Off <= 0.01 && same.Mean <= 1.0 && same.Off <= 0.01;
  std::printf("step opacity: composite with isosurfaces against the isosurface mode: without "
              "occlusion mean %.3f/255, %.2f%% of pixels off; with it, on the %zu pixels that "
              "agree without, mean %.3f/255, %.2f%% off: %s\n",
    plain.Mean, 100.0 * plain.Off, maskedSurface.size() / 3, same.Mean, 100.0 * same.Off,
    sameOk ? "ok" : "FAILED");

  // The solid as a surface inside translucent tissue.
  vtkNew<vtkPiecewiseFunction> tissue;
  tissue->AddPoint(0.0, 0.0);
  tissue->AddPoint(40.0, 0.0);
  tissue->AddPoint(45.0, 0.05);
  tissue->AddPoint(100.0, 0.05);
  tissue->AddPoint(105.0, 0.0);
  tissue->AddPoint(255.0, 0.0);
  vtkNew<vtkPiecewiseFunction> withSurface;
  withSurface->DeepCopy(tissue);
  withSurface->AddPoint(110.0, 1.0);
  withSurface->AddPoint(255.0, 1.0);
  property->SetScalarOpacity(tissue);
  const auto dvr = Draw(window, mapper, vtkVolumeMapper::COMPOSITE_BLEND, false);
  property->SetScalarOpacity(withSurface);
  const auto both = Draw(window, mapper, vtkVolumeMapper::COMPOSITE_BLEND, true);
  const auto alone = Draw(window, mapper, vtkVolumeMapper::ISOSURFACE_BLEND, false);
  const auto fromDVR = vtkVarianceOcclusionTest::ComparePictures(dvr, both);
  const auto fromSurface = vtkVarianceOcclusionTest::ComparePictures(alone, both);
  int black = 0;
  for (size_t p = 0; p + 2 < both.size(); p += 3)
  {
    const bool lit = dvr[p] + dvr[p + 1] + dvr[p + 2] > 30;
    black += (lit && both[p] + both[p + 1] + both[p + 2] == 0) ? 1 : 0;
  }
  // Written to fail on NaN: !(x > 1) is true for NaN.
  const bool mixOk = fromDVR.Mean > 1.0 && fromSurface.Mean > 1.0 && black == 0;
  std::printf("surface in tissue: mean |difference| from the DVR alone %.3f/255, from the "
              "surface alone %.3f/255, black pixels %d: %s\n",
    fromDVR.Mean, fromSurface.Mean, black, mixOk ? "ok" : "FAILED");
  return sameOk && mixOk ? 0 : 1;
}
