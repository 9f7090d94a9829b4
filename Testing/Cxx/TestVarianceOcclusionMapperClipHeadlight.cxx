// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// A clipping plane must not let cut-away material shadow what it uncovers.
// The scene: a solid ball over a floor slab, 48^3, seen from the
// front by the headlight alone, through a parallel projection. The oracle
// needs no shader: the headlight then shines along every view ray, so what
// the camera sees is lit, up to a few grazing pixels. A
// clipping plane through the ball's centre, facing away from the camera,
// removes its front half: the rays then start inside the ball and VTK draws
// the inside of its back half, the "cut face". Over the pixels the volume
// covers, the hard-shadow-only picture must stay white (mean visibility at
// least 0.97, at most 3% of pixels below 0.5) and the soft one nearly so
// (at least 0.88: the map's estimate, not a ray, decides it), and no darker
// than the uncut ball's (by 0.02). The same holds with the plane facing
// the camera and with a cropping region instead. With
// CutAwayMaterialOccludes on, the ball's cut-away front half shadows the
// cut face: the hard shadows must then darken it (mean below 0.8), so that
// the test can tell the two rules apart.

#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPlane.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"

#include <cstdio>
#include <vector>

namespace
{
using Mapper = vtkVarianceOcclusionVolumeMapper;
using Parameters = vtkVarianceOcclusionParameters;

enum Cut
{
  NoCut,
  PlaneAway,   // keeps y >= 0: the camera looks into the ball
  PlaneToward, // keeps y <= 0: the camera sees the ball's front
  CropHalf     // cropping keeps y >= 0
};

/// The ball (radius 0.3, centre (0, 0, -0.05)) over a floor slab (z < -0.4),
/// two voxels above it so that no crease self-shadows: 200 inside, 0
/// outside, over [-0.5, 0.5]^3.
vtkSmartPointer<vtkImageData> BallOnFloor()
{
  const int n = 48;
  const double h = 1.0 / (n - 1);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->SetSpacing(h, h, h);
  image->SetOrigin(-0.5, -0.5, -0.5);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  unsigned char* values = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const double x = -0.5 + i * h, y = -0.5 + j * h, z = -0.5 + k * h;
        const bool ball = x * x + y * y + (z + 0.05) * (z + 0.05) < 0.09;
        values[(k * n + j) * n + i] = (ball || z < -0.4) ? 200 : 0;
      }
    }
  }
  return image;
}

/// The window's grey levels (0 to 1) of the volume drawn with output
/// mode output and shadow mode shadows, on a black background.
std::vector<double> Picture(vtkRenderWindow* window, vtkImageData* input, Cut cut, int output,
  int shadows, bool cutAwayOccludes)
{
  window->GetRenderers()->RemoveAllItems();
  vtkNew<Mapper> mapper;
  mapper->SetBlendModeToIsoSurface();
  mapper->SetInputData(input);
  mapper->SetOutputMode(output);
  mapper->GetOcclusionParameters()->SetShadowMode(shadows);
  mapper->GetOcclusionParameters()->SetCutAwayMaterialOccludes(cutAwayOccludes);
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(0.0, 0.0, 0.0);
  plane->SetNormal(0.0, cut == PlaneToward ? -1.0 : 1.0, 0.0);
  if (cut == PlaneAway || cut == PlaneToward)
  {
    mapper->AddClippingPlane(plane);
  }
  if (cut == CropHalf)
  {
    mapper->CroppingOn();
    mapper->SetCroppingRegionPlanes(-1.0, 1.0, 0.0, 1.0, -1.0, 1.0);
    mapper->SetCroppingRegionFlagsToSubVolume();
  }
  const double full[4] = { 0, 0, 1, 1 };
  auto renderer = vtkVarianceOcclusionTest::AddView(
    window, mapper, vtkVarianceOcclusionTest::MakeProperty(50.0, 0.0, 255.0), full);
  renderer->SetBackground(0.0, 0.0, 0.0);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.0, -3.0, 0.6);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(0.6);
  renderer->ResetCameraClippingRange();
  window->Render();
  int size[2];
  const auto pixels = vtkVarianceOcclusionTest::ReadPixels(window, size);
  window->GetRenderers()->RemoveAllItems();
  std::vector<double> grey(pixels.size() / 3);
  for (size_t p = 0; p < grey.size(); ++p)
  {
    grey[p] = (pixels[3 * p] + pixels[3 * p + 1] + pixels[3 * p + 2]) / (3.0 * 255.0);
  }
  return grey;
}
}

int TestVarianceOcclusionMapperClipHeadlight(int, char*[])
{
  vtkNew<vtkRenderWindow> window;
  window->SetSize(128, 128);
  window->SetMultiSamples(0);
  auto input = BallOnFloor();
  struct Case
  {
    const char* Name;
    Cut How;
    int Shadows;
    bool CutAwayOccludes;
    double MinimumMean; // of the visibility over the volume's pixels
    double MaximumMean;
  };
  // Hard shadows: a march leaves the surface a voxel along its normal, so
  // the one-pixel band at the ball's lower outline, where that normal
  // grazes the light, may darken (about 2% of the pixels). Soft shadows:
  // the map's estimate of an open surface stays within 12% of lit.
  const double hard = 0.97, soft = 0.88, band = 0.03;
  const Case cases[] = {
    { "no cut, hard", NoCut, Parameters::ShadowHard, false, hard, 1.0 },
    { "no cut, soft", NoCut, Parameters::ShadowSoft, false, soft, 1.0 },
    { "plane away, hard", PlaneAway, Parameters::ShadowHard, false, hard, 1.0 },
    { "plane away, soft", PlaneAway, Parameters::ShadowSoft, false, soft, 1.0 },
    { "plane toward, hard", PlaneToward, Parameters::ShadowHard, false, hard, 1.0 },
    { "plane toward, soft", PlaneToward, Parameters::ShadowSoft, false, soft, 1.0 },
    { "cropped, hard", CropHalf, Parameters::ShadowHard, false, hard, 1.0 },
    { "cropped, soft", CropHalf, Parameters::ShadowSoft, false, soft, 1.0 },
    { "plane away, kept, hard", PlaneAway, Parameters::ShadowHard, true, 0.0, 0.8 },
  };
  bool ok = true;
  double uncut[2] = { 0.0, 0.0 }; // hard, soft
  for (const Case& c : cases)
  {
    // The volume's pixels: white where a surface is hit, with no shadows.
    const auto mask =
      Picture(window, input, c.How, Mapper::OutputShadowOnly, Parameters::ShadowNone, false);
    const auto visibility =
      Picture(window, input, c.How, Mapper::OutputShadowOnly, c.Shadows, c.CutAwayOccludes);
    double sum = 0.0;
    int covered = 0, dark = 0;
    for (size_t p = 0; p < mask.size(); ++p)
    {
      if (mask[p] > 0.5)
      {
        sum += visibility[p];
        ++covered;
        dark += visibility[p] < 0.5 ? 1 : 0;
      }
    }
    const double mean = covered > 0 ? sum / covered : 0.0;
    const double darkShare = covered > 0 ? static_cast<double>(dark) / covered : 1.0;
    const int kind = c.Shadows == Parameters::ShadowHard ? 0 : 1;
    if (c.How == NoCut)
    {
      uncut[kind] = mean;
    }
    // Written so that NaN fails. A cut uncovers no darker surface than the
    // uncut ball shows (within 0.02).
    const bool passed = covered > 500 && mean >= c.MinimumMean && mean <= c.MaximumMean &&
      (c.CutAwayOccludes || (darkShare <= band && mean >= uncut[kind] - 0.02));
    std::printf("%-24s %5d pixels: mean visibility %.3f, below 0.5 on %.2f%%: %s\n", c.Name,
      covered, mean, 100.0 * darkShare, passed ? "ok" : "FAILED");
    ok = ok && passed;
  }
  return ok ? 0 : 1;
}
