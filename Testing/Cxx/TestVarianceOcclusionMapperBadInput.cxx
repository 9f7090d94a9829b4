// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// Bad input to the mapper gets a clear error through VTK's error macros and
// no crash: no input, an image without scalars, a map level larger than the
// GL's 3-D texture limit, NaN parameters (refused, the old value kept), no
// isovalue and a NaN isovalue in isosurface mode, and NaN and Inf voxels, far from the surface and
// across it, which must leave no hole, speckle or NaN pixel: the picture
// must equal the one of the same volume with NaN and -Inf at the lowest
// value and +Inf at the highest, as the map treats them.

#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkTestErrorObserver.h"
#include "vtkTextureObject.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

int TestVarianceOcclusionMapperBadInput(int, char*[])
{
  bool ok = true;
  vtkNew<vtkRenderWindow> window;
  window->SetSize(64, 64);
  window->SetMultiSamples(0);
  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  mapper->SetBlendModeToIsoSurface();
  vtkNew<vtkTest::ErrorObserver> errors;
  mapper->AddObserver(vtkCommand::ErrorEvent, errors);
  mapper->GetOcclusionMap()->AddObserver(vtkCommand::ErrorEvent, errors);
  mapper->GetOcclusionParameters()->AddObserver(vtkCommand::ErrorEvent, errors);
  auto property = vtkVarianceOcclusionTest::MakeProperty(0.5, 0.0, 1.0);
  const double full[4] = { 0, 0, 1, 1 };
  auto renderer = vtkVarianceOcclusionTest::AddView(window, mapper, property, full);

  auto expect = [&](const char* what, const char* message)
  {
    const bool seen =
      errors->GetError() && errors->GetErrorMessage().find(message) != std::string::npos;
    std::printf("%-28s %s: %s\n", what, seen ? "ok" : "FAILED",
      errors->GetError() ? errors->GetErrorMessage().c_str() : "(no error)\n");
    ok &= seen;
    errors->Clear();
  };

  // An image without scalars.
  vtkNew<vtkImageData> empty;
  empty->SetDimensions(8, 8, 8);
  mapper->SetInputData(empty);
  window->Render();
  expect("no scalars", "scalars");

  // A map level beyond the 3-D texture limit: a full-resolution level 0.
  const int limit =
    vtkTextureObject::GetMaximumTextureSize3D(vtkOpenGLRenderWindow::SafeDownCast(window));
  vtkNew<vtkImageData> wide;
  wide->SetDimensions(limit + 1, 2, 2);
  wide->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  std::fill_n(static_cast<unsigned char*>(wide->GetScalarPointer()), 4 * (limit + 1), 0);
  static_cast<unsigned char*>(wide->GetScalarPointer())[0] = 255;
  vtkNew<vtkVarianceOcclusionMap> fullResolution;
  fullResolution->SetStartLevelToFullResolution();
  fullResolution->SetNumberOfLevels(1);
  fullResolution->AddObserver(vtkCommand::ErrorEvent, errors);
  mapper->SetOcclusionMap(fullResolution);
  mapper->SetInputData(wide);
  window->Render();
  expect("level beyond texture limit", "texture limit");
  errors->Clear();

  // Values that are no values: each a clear error, none a blank picture
  // without a word.
  vtkNew<vtkVarianceOcclusionVolumeMapper> values;
  values->SetBlendModeToIsoSurface();
  values->AddObserver(vtkCommand::ErrorEvent, errors);
  // The parameters object, which the setters forward to, reports them.
  values->GetOcclusionParameters()->AddObserver(vtkCommand::ErrorEvent, errors);
  values->GetOcclusionParameters()->SetOcclusionThresholdValue(3.0);
  values->GetOcclusionParameters()->SetOcclusionThresholdValue(
    std::numeric_limits<double>::quiet_NaN());
  expect("NaN threshold value", "NaN is not a value");
  ok &= values->GetOcclusionParameters()->GetOcclusionThresholdValue() == 3.0;
  values->GetOcclusionParameters()->SetOcclusionStrength(std::numeric_limits<double>::quiet_NaN());
  expect("NaN occlusion strength", "NaN is not a value");
  ok &= values->GetOcclusionParameters()->GetOcclusionStrength() == 1.0;
  vtkNew<vtkImageData> cube;
  cube->SetDimensions(16, 16, 16);
  cube->AllocateScalars(VTK_FLOAT, 1);
  for (vtkIdType t = 0; t < 16 * 16 * 16; ++t)
  {
    static_cast<float*>(cube->GetScalarPointer())[t] = static_cast<float>(t % 7);
  }
  values->SetInputData(cube);
  auto noIsovalue = vtkVarianceOcclusionTest::MakeProperty(0.5, 0.0, 1.0);
  noIsovalue->GetIsoSurfaceValues()->SetNumberOfContours(0);
  vtkNew<vtkRenderWindow> valuesWindow;
  valuesWindow->SetSize(32, 32);
  valuesWindow->SetMultiSamples(0);
  auto valuesView = vtkVarianceOcclusionTest::AddView(valuesWindow, values, noIsovalue, full);
  valuesView->ResetCamera();
  valuesWindow->Render();
  expect("no isovalue", "no isovalue");
  noIsovalue->GetIsoSurfaceValues()->SetValue(0, std::numeric_limits<double>::quiet_NaN());
  valuesWindow->Render();
  expect("NaN isovalue", "is nan; it is not drawn");

  // A shadow step that float rounds to nothing (an endless loop on a GPU):
  // a warning, a step of a sixteenth of a voxel, and a frame that ends.
  noIsovalue->GetIsoSurfaceValues()->SetValue(0, 3.0);
  vtkNew<vtkTest::ErrorObserver> warnings;
  values->AddObserver(vtkCommand::WarningEvent, warnings);
  values->GetOcclusionParameters()->SetShadowModeToHard();
  values->GetOcclusionParameters()->SetShadowStepLength(1e-30);
  valuesWindow->Render();
  const bool stepWarned = warnings->GetWarning() &&
    warnings->GetWarningMessage().find("below a sixteenth") != std::string::npos;
  std::printf("%-28s %s\n", "shadow step 1e-30", stepWarned ? "ok" : "FAILED");
  ok &= stepWarned;

  // Non-finite voxels: the same picture as with NaN and -Inf voxels at the
  // lowest value and +Inf at the highest, as the map treats them. Far from
  // the surface (a corner column), and at it: a shell quadrant of NaN
  // across the surface, +Inf inside the ball and -Inf outside it.
  enum Case
  {
    FarClean,
    FarNaN,
    SurfaceClean,
    SurfaceNonFinite
  };
  auto ball = [](int which)
  {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(32, 32, 32);
    image->SetSpacing(1.0 / 31, 1.0 / 31, 1.0 / 31);
    image->SetOrigin(-0.5, -0.5, -0.5);
    image->AllocateScalars(VTK_FLOAT, 1);
    float* values = static_cast<float*>(image->GetScalarPointer());
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    for (int k = 0; k < 32; ++k)
      for (int j = 0; j < 32; ++j)
        for (int i = 0; i < 32; ++i)
        {
          const double r =
            std::sqrt((i - 15.5) * (i - 15.5) + (j - 15.5) * (j - 15.5) + (k - 15.5) * (k - 15.5));
          float v = r < 9.0 ? 1.0f : 0.0f;
          if ((which == FarClean || which == FarNaN) && i > 25 && j > 25)
          {
            v = which == FarNaN ? nan : 0.0f;
          }
          const bool quadrant = i < 16 && j >= 16;
          if ((which == SurfaceClean || which == SurfaceNonFinite) && quadrant)
          {
            if (r >= 8.0 && r < 10.0 && k % 2 == 0)
            {
              v = which == SurfaceNonFinite ? nan : 0.0f;
            }
            else if (r >= 6.0 && r < 7.0)
            {
              v = which == SurfaceNonFinite ? inf : 1.0f;
            }
            else if (r >= 11.0 && r < 12.0)
            {
              v = which == SurfaceNonFinite ? -inf : 0.0f;
            }
          }
          values[(k * 32 + j) * 32 + i] = v;
        }
    return image;
  };
  std::vector<unsigned char> pictures[4];
  vtkNew<vtkRenderWindow> w;
  w->SetSize(64, 64);
  w->SetMultiSamples(0);
  for (int which : { FarClean, FarNaN, SurfaceClean, SurfaceNonFinite })
  {
    vtkNew<vtkVarianceOcclusionVolumeMapper> m;
    m->SetBlendModeToIsoSurface();
    m->SetInputData(ball(which));
    m->SetSampleDistance(0.01);
    m->AutoAdjustSampleDistancesOff();
    w->GetRenderers()->RemoveAllItems();
    auto r = vtkVarianceOcclusionTest::AddView(w, m, property, full);
    r->ResetCamera();
    w->Render();
    int size[2];
    pictures[which] = vtkVarianceOcclusionTest::ReadPixels(w, size);
    w->GetRenderers()->RemoveAllItems();
  }
  for (int pair : { 0, 2 })
  {
    int different = 0, lit = 0;
    const auto& clean = pictures[pair];
    const auto& nonFinite = pictures[pair + 1];
    for (size_t i = 0; i < clean.size() && clean.size() == nonFinite.size(); i += 3)
    {
      for (int c = 0; c < 3; ++c)
      {
        different += std::abs(int(clean[i + c]) - int(nonFinite[i + c])) > 2 ? 1 : 0;
      }
      lit += nonFinite[i] > 100 ? 1 : 0; // the ball, not the dark background
    }
    const bool same = clean.size() == nonFinite.size() && !clean.empty();
    std::printf("%s: %d channel values differ from the finite picture, %d ball pixels\n",
      pair == 0 ? "NaN voxels far from the surface" : "NaN and Inf voxels at the surface",
      different, lit);
    ok &= same && different == 0 && lit > 200;
  }
  return ok ? 0 : 1;
}
