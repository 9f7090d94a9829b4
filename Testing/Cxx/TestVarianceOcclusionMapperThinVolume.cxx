// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// A thin, very anisotropic volume (spacing 1e-3 x 1 x 1, 16 x 64 x 64): a
// coin of material across the thin axis, seen face-on, occlusion only.
// Nothing lies in front of the coin's face: the volume ends a few
// hundredths of a unit from it, while the map's footprints are units wide.
// So the face must come out unoccluded, grey at least 0.9 over its middle.
// It came out black: half a voxel "under the surface" was taken as half the
// largest spacing, far outside the volume across the thin axis, and the
// map's edge material was repeated past the border, as if the coin filled
// all space beside it. (Half a voxel is now taken along the normal, and the
// map reads nothing past its border.)

#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <cstdio>

int TestVarianceOcclusionMapperThinVolume(int, char*[])
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(16, 64, 64);
  image->SetSpacing(1e-3, 1.0, 1.0);
  image->AllocateScalars(VTK_FLOAT, 1);
  float* values = static_cast<float*>(image->GetScalarPointer());
  for (int k = 0; k < 64; ++k)
    for (int j = 0; j < 64; ++j)
      for (int i = 0; i < 16; ++i)
      {
        const double r = std::hypot(j - 31.5, k - 31.5);
        values[(k * 64 + j) * 16 + i] = (r < 20.0 && i >= 4 && i <= 11) ? 200.0f : 20.0f;
      }

  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  mapper->SetBlendModeToIsoSurface();
  mapper->SetOutputModeToOcclusionOnly();
  mapper->SetInputData(image);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(96, 96);
  window->SetMultiSamples(0);
  const double full[4] = { 0, 0, 1, 1 };
  auto renderer = vtkVarianceOcclusionTest::AddView(
    window, mapper, vtkVarianceOcclusionTest::MakeProperty(110.0, 0.0, 255.0), full);
  renderer->SetBackground(0.0, 0.0, 1.0);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0075, 31.5, 31.5);
  camera->SetPosition(200.0, 31.5, 31.5);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(20.0);
  renderer->ResetCameraClippingRange();
  window->Render();

  int size[2];
  const auto pixels = vtkVarianceOcclusionTest::ReadPixels(window, size);
  // The middle quarter of the picture lies on the coin's face.
  double sum = 0.0;
  int count = 0, background = 0;
  for (int y = 3 * size[1] / 8; y < 5 * size[1] / 8; ++y)
  {
    for (int x = 3 * size[0] / 8; x < 5 * size[0] / 8; ++x)
    {
      const unsigned char* p = &pixels[3 * (y * size[0] + x)];
      background += (p[0] == 0 && p[1] == 0 && p[2] == 255) ? 1 : 0;
      sum += p[0];
      ++count;
    }
  }
  const double grey = count > 0 ? sum / (255.0 * count) : std::nan("");
  const bool ok = background == 0 && grey >= 0.9;
  std::printf("thin volume, the coin's face: grey %.3f over %d pixels (%d background): %s\n", grey,
    count, background, ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
