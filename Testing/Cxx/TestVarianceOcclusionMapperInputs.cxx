// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// What the occlusion reads must be what VTK renders. Three pairs of
// occlusion-only pictures of the synthetic scene at 110 that must agree
// (mean difference at most 1/255 and at most 0.5% of pixels off by more
// than 10/255):
//  - the image turned by a direction matrix, and the camera turned with it,
//    against the image unturned: the map's levels must be placed and the
//    gradient turned by the matrix (with levels placed by origin and
//    spacing only, the occlusion is sampled beside the surface and the
//    picture comes out dark);
//  - the field as a non-active array chosen by SelectScalarArray, the active
//    scalars being its mirror, against the field as the active scalars;
//  - the field as component 1 of independent components, VTK's crossing
//    component by weight, against the field alone.
// And the occlusion must be there at all: over the surface (every pixel but
// the blue background) the mean grey lies between 5/255 and 250/255.

#include "vtkVarianceOcclusionSceneSource.h"
#include "vtkVarianceOcclusionTestDropInScenes.h"
#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"

#include <cmath>
#include <cstdio>
#include <functional>

namespace
{
using namespace vtkVarianceOcclusionDropIn;

/// The synthetic scene (20 outside, 200 inside) as float "field", centred
/// on the origin, so that a direction matrix turns it about its centre; with
/// "pair" (its mirror 220 - field, then the field) beside it.
vtkSmartPointer<vtkImageData> SceneImage()
{
  vtkNew<vtkVarianceOcclusionSceneSource> source;
  source->SetResolution(96);
  source->Update();
  vtkImageData* made = source->GetOutput();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(-48, 47, -48, 47, -48, 47);
  image->SetSpacing(made->GetSpacing());
  image->SetOrigin(0.0, 0.0, 0.0);
  vtkDataArray* values = made->GetPointData()->GetScalars();
  vtkNew<vtkFloatArray> field, pair;
  field->SetName("field");
  pair->SetName("pair");
  pair->SetNumberOfComponents(2);
  field->SetNumberOfTuples(values->GetNumberOfTuples());
  pair->SetNumberOfTuples(values->GetNumberOfTuples());
  for (vtkIdType t = 0; t < values->GetNumberOfTuples(); ++t)
  {
    const double v = values->GetTuple1(t);
    field->SetValue(t, static_cast<float>(v));
    pair->SetTuple2(t, 220.0 - v, v);
  }
  image->GetPointData()->SetScalars(field);
  image->GetPointData()->AddArray(pair);
  return image;
}

vtkSmartPointer<vtkVolumeProperty> White(int component = 0)
{
  auto property = IsoProperty({ 110.0 }, { 1.0 }, component);
  vtkNew<vtkColorTransferFunction> white;
  white->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
  property->SetColor(component, white);
  return property;
}

std::vector<unsigned char> OcclusionPicture(vtkRenderWindow* window,
  std::function<void(vtkRenderer*, vtkVarianceOcclusionVolumeMapper*)> build)
{
  window->GetRenderers()->RemoveAllItems();
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 1.0);
  window->AddRenderer(renderer);
  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  mapper->SetBlendModeToIsoSurface();
  mapper->SetOutputModeToOcclusionOnly();
  build(renderer, mapper);
  window->Render();
  int size[2];
  auto pixels = vtkVarianceOcclusionTest::ReadPixels(window, size);
  window->GetRenderers()->RemoveAllItems();
  return pixels;
}

void Camera(vtkRenderer* renderer, const double rotation[9])
{
  double position[3] = { 2.6, -3.4, 2.4 }, focal[3] = { 0.0, 0.0, -0.2 }, up[3] = { 0.0, 0.0, 1.0 };
  for (double* v : { position, focal, up })
  {
    double turned[3];
    vtkMatrix3x3::MultiplyPoint(rotation, v, turned);
    std::copy_n(turned, 3, v);
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(position);
  camera->SetFocalPoint(focal);
  camera->SetViewUp(up);
  camera->SetViewAngle(30.0);
  renderer->ResetCameraClippingRange();
}

bool Agree(
  const char* what, const std::vector<unsigned char>& a, const std::vector<unsigned char>& b)
{
  const auto difference = vtkVarianceOcclusionTest::ComparePictures(a, b);
  const double mean = difference.Mean, off = difference.Off;
  double grey = std::nan("");
  double surface = 0.0;
  size_t surfacePixels = 0;
  for (size_t p = 0; p < a.size() / 3; ++p)
  {
    if (!(a[3 * p] == 0 && a[3 * p + 1] == 0 && a[3 * p + 2] == 255))
    {
      surface += a[3 * p];
      ++surfacePixels;
    }
  }
  if (surfacePixels > 0)
  {
    grey = surface / surfacePixels;
  }
  const bool ok = mean <= 1.0 && off <= 0.005 && grey >= 5.0 && grey <= 250.0;
  std::printf("%-44s mean %.3f/255, off %.3f%%, surface grey %.1f/255: %s\n", what, mean,
    100.0 * off, grey, ok ? "ok" : "FAILED");
  return ok;
}
}

int TestVarianceOcclusionMapperInputs(int, char*[])
{
  vtkNew<vtkRenderWindow> window;
  window->SetSize(160, 160);
  window->SetMultiSamples(0);
  const double identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  const double c = std::cos(0.7), s = std::sin(0.7);
  // About the axis (1, 1, 1)/sqrt(3) by 0.7 radians (Rodrigues).
  const double k = (1.0 - c) / 3.0, q = s / std::sqrt(3.0);
  const double rotation[9] = { c + k, k - q, k + q, k + q, c + k, k - q, k - q, k + q, c + k };

  auto plain = [&](vtkRenderer* renderer, vtkVarianceOcclusionVolumeMapper* mapper)
  {
    AddVolume(renderer, mapper, SceneImage(), White());
    Camera(renderer, identity);
  };
  const auto reference = OcclusionPicture(window, plain);

  bool ok = Agree("direction matrix", reference,
    OcclusionPicture(window,
      [&](vtkRenderer* renderer, vtkVarianceOcclusionVolumeMapper* mapper)
      {
        auto image = SceneImage();
        image->SetDirectionMatrix(rotation);
        AddVolume(renderer, mapper, image, White());
        Camera(renderer, rotation);
      }));

  ok = Agree("selected array", reference,
         OcclusionPicture(window,
           [&](vtkRenderer* renderer, vtkVarianceOcclusionVolumeMapper* mapper)
           {
             // The active scalars are the mirror: the mapper is told to
             // draw "field".
             auto image = SceneImage();
             vtkNew<vtkFloatArray> mirror;
             mirror->SetName("mirror");
             mirror->SetNumberOfTuples(image->GetNumberOfPoints());
             for (vtkIdType t = 0; t < image->GetNumberOfPoints(); ++t)
             {
               mirror->SetValue(t, 220.0f - image->GetPointData()->GetArray("field")->GetTuple1(t));
             }
             image->GetPointData()->AddArray(mirror);
             image->GetPointData()->SetActiveScalars("mirror");
             AddVolume(renderer, mapper, image, White());
             mapper->SetScalarModeToUsePointFieldData();
             mapper->SelectScalarArray("field");
             Camera(renderer, identity);
           })) &&
    ok;

  ok = Agree("crossing component of independent components", reference,
         OcclusionPicture(window,
           [&](vtkRenderer* renderer, vtkVarianceOcclusionVolumeMapper* mapper)
           {
             auto image = SceneImage();
             image->GetPointData()->SetActiveScalars("pair");
             auto property = White(1);
             property->SetScalarOpacity(0, White(0)->GetScalarOpacity(0));
             property->IndependentComponentsOn();
             property->SetComponentWeight(0, 0.1);
             property->SetComponentWeight(1, 0.9);
             AddVolume(renderer, mapper, image, property);
             Camera(renderer, identity);
           })) &&
    ok;
  return ok ? 0 : 1;
}
