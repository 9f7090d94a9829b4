// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// What the user cuts away stops occluding and shadowing. Two volumes: a
// floor, a box A, and a box B floating beside A, between A and a light
// from the upper right; and the same without B. A clipping plane (then a
// cropping region) removes everything right of x = 0.1, B with it. The
// oracle is independent of the shader: the volume that never had B, cut the
// same way. With the default (CutAwayMaterialOccludes off) the full
// volume's occlusion-only, hard-shadow-only and soft-shadow-only pictures
// must equal those of the volume without B (mean difference at most 1/255,
// at most 0.5% of pixels off by more than 10/255): A's face toward B is lit
// as a free face, and B's shadow on A and the floor is gone. With
// CutAwayMaterialOccludes on, B must still show (mean difference at least
// 1/255), so the test can tell the two apart.

#include "vtkVarianceOcclusionTestCutScene.h"
#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPlane.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace
{
using Mapper = vtkVarianceOcclusionVolumeMapper;

enum Cut
{
  ClippingPlane,
  CroppingRegion
};

std::vector<unsigned char> Picture(
  vtkRenderWindow* window, bool withB, Cut cut, int output, int shadows, bool cutAwayOccludes)
{
  window->GetRenderers()->RemoveAllItems();
  vtkNew<Mapper> mapper;
  mapper->SetBlendModeToIsoSurface();
  mapper->SetInputData(vtkVarianceOcclusionTest::Boxes(withB));
  mapper->SetSampleDistance(0.01);
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetOutputMode(output);
  mapper->GetOcclusionParameters()->SetShadowMode(shadows);
  mapper->GetOcclusionParameters()->SetCutAwayMaterialOccludes(cutAwayOccludes);
  if (cut == ClippingPlane)
  {
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(0.1, 0.0, 0.0);
    plane->SetNormal(-1.0, 0.0, 0.0);
    mapper->AddClippingPlane(plane);
  }
  else
  {
    mapper->CroppingOn();
    mapper->SetCroppingRegionPlanes(-2.0, 0.1, -2.0, 2.0, -2.0, 2.0);
    mapper->SetCroppingRegionFlagsToSubVolume();
  }
  const double full[4] = { 0, 0, 1, 1 };
  auto renderer = vtkVarianceOcclusionTest::AddView(
    window, mapper, vtkVarianceOcclusionTest::MakeProperty(110.0, 0.0, 255.0), full);
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPosition(1.6, -0.4, 1.0);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  renderer->AddLight(light);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(-0.1, 0.0, -0.3);
  camera->SetPosition(3.0, -1.6, 1.4);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(30.0);
  renderer->ResetCameraClippingRange();
  window->Render();
  int size[2];
  auto pixels = vtkVarianceOcclusionTest::ReadPixels(window, size);
  window->GetRenderers()->RemoveAllItems();
  return pixels;
}

void Compare(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b, double& mean,
  double& off)
{
  const auto difference = vtkVarianceOcclusionTest::ComparePictures(a, b);
  mean = difference.Mean;
  off = difference.Off;
}
}

int TestVarianceOcclusionMapperCutAway(int, char*[])
{
  vtkNew<vtkRenderWindow> window;
  window->SetSize(160, 160);
  window->SetMultiSamples(0);
  struct Case
  {
    const char* Name;
    Cut How;
    int Output;
    int Shadows;
  };
  const Case cases[] = {
    { "clipped, occlusion", ClippingPlane, Mapper::OutputOcclusionOnly,
      vtkVarianceOcclusionParameters::ShadowNone },
    { "clipped, hard shadows", ClippingPlane, Mapper::OutputShadowOnly,
      vtkVarianceOcclusionParameters::ShadowHard },
    { "clipped, soft shadows", ClippingPlane, Mapper::OutputShadowOnly,
      vtkVarianceOcclusionParameters::ShadowSoft },
    { "cropped, occlusion", CroppingRegion, Mapper::OutputOcclusionOnly,
      vtkVarianceOcclusionParameters::ShadowNone },
    { "cropped, hard shadows", CroppingRegion, Mapper::OutputShadowOnly,
      vtkVarianceOcclusionParameters::ShadowHard },
  };
  bool ok = true;
  for (const Case& c : cases)
  {
    const auto without = Picture(window, false, c.How, c.Output, c.Shadows, false);
    const auto cut = Picture(window, true, c.How, c.Output, c.Shadows, false);
    const auto kept = Picture(window, true, c.How, c.Output, c.Shadows, true);
    double mean, off, keptMean, keptOff;
    Compare(without, cut, mean, off);
    Compare(without, kept, keptMean, keptOff);
    const bool passed = mean <= 1.0 && off <= 0.005 && keptMean >= 1.0;
    std::printf("%-24s cut away: mean %.3f/255, off %.2f%%; kept occluding: mean %.3f/255: %s\n",
      c.Name, mean, 100.0 * off, keptMean, passed ? "ok" : "FAILED");
    ok = ok && passed;
  }
  return ok ? 0 : 1;
}
