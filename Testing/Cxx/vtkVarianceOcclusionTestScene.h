// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkVarianceOcclusionTestScene.h
 * @brief Shared set-up of the rendering tests: a volume, its property, a
 * fixed camera, and pixel read-back.
 */
#ifndef vtkVarianceOcclusionTestScene_h
#define vtkVarianceOcclusionTestScene_h

#include "vtkAlgorithm.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkImageConstantPad.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionSceneSource.h"
#include "vtkVarianceOcclusionVolumeMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include <vector>

namespace vtkVarianceOcclusionTest
{
/// An opaque isosurface property: constant color, opacity 1, shading on.
inline vtkSmartPointer<vtkVolumeProperty> MakeProperty(double isovalue, double low, double high)
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(low, 0.95, 0.85, 0.65);
  color->AddRGBPoint(high, 0.95, 0.85, 0.65);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(low, 1.0);
  opacity->AddPoint(high, 1.0);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->ShadeOn();
  property->SetInterpolationTypeToLinear();
  property->SetAmbient(0.35);
  property->SetDiffuse(0.65);
  property->SetSpecular(0.15);
  property->SetSpecularPower(20.0);
  property->GetIsoSurfaceValues()->SetValue(0, isovalue);
  return property;
}

/// The synthetic scene at 64^3 (its shapes at 110, air 0, solid 255) in
/// four voxels of air on every side: material cut by the volume's box is
/// drawn by the composite mode (its first sample is inside) and not by the
/// isosurface mode (no crossing), so with the air both draw the same
/// surfaces.
inline vtkSmartPointer<vtkAlgorithm> NewPaddedScene()
{
  vtkNew<vtkVarianceOcclusionSceneSource> scene;
  scene->SetResolution(64);
  auto pad = vtkSmartPointer<vtkImageConstantPad>::New();
  pad->SetInputConnection(scene->GetOutputPort());
  pad->SetOutputWholeExtent(-4, 67, -4, 67, -4, 67);
  pad->SetConstant(0.0);
  return pad;
}

/// An opacity of 0 below the scene's isovalue and 1 from just under it
/// (109.6 to 109.8, wide enough for VTK's opacity table): the first sample
/// in a surface saturates the ray, so a composite pixel is one sample.
inline vtkSmartPointer<vtkPiecewiseFunction> NewIsovalueStep()
{
  auto step = vtkSmartPointer<vtkPiecewiseFunction>::New();
  step->AddPoint(0.0, 0.0);
  step->AddPoint(109.6, 0.0);
  step->AddPoint(109.8, 1.0);
  step->AddPoint(255.0, 1.0);
  return step;
}

/// A volume in its own viewport of the window, seen by a fixed camera.
inline vtkSmartPointer<vtkRenderer> AddView(vtkRenderWindow* window, vtkVolumeMapper* mapper,
  vtkVolumeProperty* property, const double viewport[4])
{
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  renderer->SetBackground(0.2, 0.25, 0.3);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  renderer->AddVolume(volume);
  window->AddRenderer(renderer);
  return renderer;
}

/// Four views in the window's quarters (top left, top right, bottom left,
/// bottom right) of one input with one property, their mappers sharing one
/// map. Each mapper starts with its defaults.
struct FourViews
{
  vtkSmartPointer<vtkVarianceOcclusionVolumeMapper> Mappers[4];
  vtkSmartPointer<vtkRenderer> Renderers[4];

  FourViews(vtkRenderWindow* window, vtkAlgorithm* input, vtkVarianceOcclusionMap* map,
    vtkVolumeProperty* property, double sampleDistance)
  {
    const double viewports[4][4] = { { 0, 0.5, 0.5, 1 }, { 0.5, 0.5, 1, 1 }, { 0, 0, 0.5, 0.5 },
      { 0.5, 0, 1, 0.5 } };
    map->SetInputConnection(input->GetOutputPort());
    for (int v = 0; v < 4; ++v)
    {
      this->Mappers[v] = vtkSmartPointer<vtkVarianceOcclusionVolumeMapper>::New();
      this->Mappers[v]->SetBlendModeToIsoSurface();
      this->Mappers[v]->SetInputConnection(input->GetOutputPort());
      this->Mappers[v]->SetOcclusionMap(map);
      this->Mappers[v]->SetSampleDistance(sampleDistance);
      this->Mappers[v]->AutoAdjustSampleDistancesOff();
      this->Renderers[v] = AddView(window, this->Mappers[v], property, viewports[v]);
    }
  }
};

/// The three-quarter view of the synthetic scene used by every test.
inline void SetSceneCamera(vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, -0.35);
  camera->SetPosition(2.6, -3.4, 2.4);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(30.0);
  renderer->ResetCameraClippingRange();
}

/// RGB pixels of the window, bottom row first.
inline std::vector<unsigned char> ReadPixels(vtkRenderWindow* window, int size[2])
{
  vtkNew<vtkWindowToImageFilter> grabber;
  grabber->SetInput(window);
  grabber->SetInputBufferTypeToRGB();
  grabber->ReadFrontBufferOff();
  grabber->Update();
  vtkImageData* image = grabber->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  size[0] = dims[0];
  size[1] = dims[1];
  vtkUnsignedCharArray* pixels =
    vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  return std::vector<unsigned char>(
    pixels->GetPointer(0), pixels->GetPointer(0) + 3 * dims[0] * dims[1]);
}
/// The share of pixels that are not black (the tests' background); NaN
/// for an empty picture, so that every comparison fails.
inline double CoveredFraction(const std::vector<unsigned char>& pixels)
{
  const size_t count = pixels.size() / 3;
  size_t covered = 0;
  for (size_t p = 0; p < count; ++p)
  {
    covered += (pixels[3 * p] | pixels[3 * p + 1] | pixels[3 * p + 2]) != 0 ? 1 : 0;
  }
  return count ? double(covered) / count : std::nan("");
}

/// Compares the left and right halves of a side-by-side picture: the mean
/// absolute channel difference (0..1) and the fraction of pixels where some
/// channel differs by more than `visible` levels.
inline void CompareHalves(const std::vector<unsigned char>& pixels, const int size[2], int visible,
  double& mean, double& visibleFraction)
{
  const int half = size[0] / 2;
  double sum = 0.0;
  int count = 0, different = 0;
  for (int j = 0; j < size[1]; ++j)
  {
    for (int i = 0; i < half; ++i)
    {
      int worst = 0;
      for (int c = 0; c < 3; ++c)
      {
        const int d = std::abs(
          int(pixels[3 * (j * size[0] + i) + c]) - int(pixels[3 * (j * size[0] + i + half) + c]));
        worst = std::max(worst, d);
        sum += d;
      }
      different += worst > visible ? 1 : 0;
      ++count;
    }
  }
  mean = sum / (3.0 * count * 255.0);
  visibleFraction = double(different) / count;
}

/// How two pictures of the same size differ, per channel in levels of
/// 1/255: the mean absolute and the mean signed difference (b - a), and the
/// share of pixels whose worst channel is off by more than `visible`. All
/// NaN when the sizes differ or a picture is empty, so every comparison
/// against a tolerance fails.
struct PictureDifference
{
  double Mean = 0.0;
  double Signed = 0.0;
  double Off = 0.0;
};

inline PictureDifference ComparePictures(
  const std::vector<unsigned char>& a, const std::vector<unsigned char>& b, int visible = 10)
{
  PictureDifference d;
  if (a.size() != b.size() || a.empty())
  {
    d.Mean = d.Signed = d.Off = std::nan("");
    return d;
  }
  const size_t pixels = a.size() / 3;
  size_t off = 0;
  for (size_t p = 0; p < pixels; ++p)
  {
    int worst = 0;
    for (int c = 0; c < 3; ++c)
    {
      const int delta = int(b[3 * p + c]) - int(a[3 * p + c]);
      d.Mean += std::abs(delta);
      d.Signed += delta;
      worst = std::max(worst, std::abs(delta));
    }
    off += worst > visible ? 1 : 0;
  }
  d.Mean /= 3.0 * pixels;
  d.Signed /= 3.0 * pixels;
  d.Off = double(off) / pixels;
  return d;
}

/// Renders the window and reads it back.
inline std::vector<unsigned char> RenderAndRead(vtkRenderWindow* window)
{
  window->Render();
  int size[2];
  return ReadPixels(window, size);
}

/// A scene light from the upper left, the one the shadow pictures use. Its
/// ambient color is MakeProperty's color: VTK takes the ambient term of a
/// scene light from the light's ambient color, not the material's.
inline void AddKeyLight(vtkRenderer* renderer, double x, double y, double z)
{
  vtkNew<vtkLight> light;
  light->SetAmbientColor(0.95, 0.85, 0.65);
  light->SetLightTypeToSceneLight();
  light->SetPositional(false);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  light->SetPosition(x, y, z);
  light->SetIntensity(1.0);
  renderer->AddLight(light);
}

/// The directory of the shared CT scans, or "" when it is missing. CTest
/// sets VARIANCE_OCCLUSION_DATA (the cache's VARIANCE_OCCLUSION_DATA_DIRECTORY).
inline std::string DataDirectory()
{
  const char* fromEnvironment = std::getenv("VARIANCE_OCCLUSION_DATA");
  const std::string directory = fromEnvironment ? fromEnvironment : "";
  return !directory.empty() && vtksys::SystemTools::FileExists(directory + "/README.md")
    ? directory
    : std::string();
}
} // namespace vtkVarianceOcclusionTest

#endif
