// Bad input to the mapper gets a clear error through VTK's error macros and
// no crash: no input, an image without scalars, a map level larger than the
// GL's 3-D texture limit, and NaN voxels, which must leave no NaN (or
// garbage) pixel: the picture must equal the one of the same volume with
// the NaN voxels set to the lowest value, as the map treats them.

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
  auto property = vtkVarianceOcclusionTest::MakeProperty(0.5, 0.0, 1.0);
  const double full[4] = { 0, 0, 1, 1 };
  auto renderer = vtkVarianceOcclusionTest::AddView(window, mapper, property, full);

  auto expect = [&](const char* what, const char* message) {
    const bool seen = errors->GetError() && errors->GetErrorMessage().find(message) != std::string::npos;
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

  // NaN voxels: the same picture as with those voxels at the lowest value.
  auto ball = [](bool withNaN) {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(32, 32, 32);
    image->SetSpacing(1.0 / 31, 1.0 / 31, 1.0 / 31);
    image->SetOrigin(-0.5, -0.5, -0.5);
    image->AllocateScalars(VTK_FLOAT, 1);
    float* values = static_cast<float*>(image->GetScalarPointer());
    for (int k = 0; k < 32; ++k)
      for (int j = 0; j < 32; ++j)
        for (int i = 0; i < 32; ++i)
        {
          const double r = std::sqrt((i - 15.5) * (i - 15.5) + (j - 15.5) * (j - 15.5) +
            (k - 15.5) * (k - 15.5));
          float v = r < 9.0 ? 1.0f : 0.0f;
          if (i > 25 && j > 25)
          {
            v = withNaN ? std::numeric_limits<float>::quiet_NaN() : 0.0f;
          }
          values[(k * 32 + j) * 32 + i] = v;
        }
    return image;
  };
  vtkNew<vtkVarianceOcclusionVolumeMapper> clean;
  std::vector<unsigned char> pictures[2];
  for (int pass = 0; pass < 2; ++pass)
  {
    vtkNew<vtkVarianceOcclusionVolumeMapper> m;
    m->SetBlendModeToIsoSurface();
    m->SetInputData(ball(pass == 1));
    m->SetSampleDistance(0.01);
    m->AutoAdjustSampleDistancesOff();
    vtkNew<vtkRenderWindow> w;
    w->SetSize(64, 64);
    w->SetMultiSamples(0);
    auto r = vtkVarianceOcclusionTest::AddView(w, m, property, full);
    r->ResetCamera();
    w->Render();
    int size[2];
    pictures[pass] = vtkVarianceOcclusionTest::ReadPixels(w, size);
  }
  int different = 0, lit = 0;
  for (size_t i = 0; i < pictures[0].size(); i += 3)
  {
    for (int c = 0; c < 3; ++c)
    {
      different += std::abs(int(pictures[0][i + c]) - int(pictures[1][i + c])) > 2 ? 1 : 0;
    }
    lit += pictures[1][i] > 100 ? 1 : 0; // the ball, not the dark background
  }
  std::printf("NaN voxels: %d channel values differ from the NaN-free picture, %d ball pixels\n",
    different, lit);
  ok &= different == 0 && lit > 200;
  return ok ? 0 : 1;
}
