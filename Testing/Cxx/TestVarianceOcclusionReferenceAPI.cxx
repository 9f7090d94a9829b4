// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// The plumbing of vtkVarianceOcclusionReferenceRenderer: progress events,
// clear errors for bad input, deterministic and NaN-free output, the
// automatic parameters, a user-supplied map, a user's property left as it
// was, and PrintSelf.

#include "vtkVarianceOcclusionTestReferenceUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkTestErrorObserver.h"
#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionSceneSource.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

using namespace vtkVarianceOcclusionReferenceTest;

namespace
{
std::vector<double> Progress;

void OnProgress(vtkObject*, unsigned long, void*, void* callData)
{
  Progress.push_back(*static_cast<double*>(callData));
}

vtkSmartPointer<vtkCamera> SceneCamera()
{
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->SetPosition(2.2, -2.6, 1.8);
  camera->SetFocalPoint(0.0, 0.0, -0.4);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetClippingRange(0.5, 10.0);
  return camera;
}

bool Report(const char* what, bool pass)
{
  std::printf("%-60s %s\n", what, pass ? "ok" : "FAILED");
  return pass;
}

/// Runs the renderer expecting an error whose message contains text.
bool ExpectError(vtkVarianceOcclusionReferenceRenderer* renderer, const char* text)
{
  vtkNew<vtkTest::ErrorObserver> errors;
  vtkNew<vtkTest::ErrorObserver> executiveErrors;
  const unsigned long a = renderer->AddObserver(vtkCommand::ErrorEvent, errors);
  const unsigned long b =
    renderer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, executiveErrors);
  renderer->Modified();
  renderer->Update();
  renderer->RemoveObserver(a);
  renderer->GetExecutive()->RemoveObserver(b);
  const std::string message = errors->GetErrorMessage() + executiveErrors->GetErrorMessage();
  const bool pass = message.find(text) != std::string::npos;
  if (!pass)
  {
    std::printf("  expected an error with \"%s\", got \"%s\"\n", text, message.c_str());
  }
  return pass;
}

bool AllFinite(vtkImageData* image)
{
  for (int a = 0; a < image->GetPointData()->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = image->GetPointData()->GetArray(a);
    for (vtkIdType v = 0; v < array->GetNumberOfValues(); ++v)
    {
      const double value = array->GetComponent(
        v / array->GetNumberOfComponents(), static_cast<int>(v % array->GetNumberOfComponents()));
      if (!std::isfinite(value))
      {
        return false;
      }
    }
  }
  return true;
}

bool SameArrays(vtkImageData* a, vtkImageData* b, const char* name)
{
  vtkDataArray* x = a->GetPointData()->GetArray(name);
  vtkDataArray* y = b->GetPointData()->GetArray(name);
  for (vtkIdType v = 0; v < x->GetNumberOfTuples(); ++v)
  {
    if (x->GetComponent(v, 0) != y->GetComponent(v, 0))
    {
      return false;
    }
  }
  return true;
}
} // namespace

int TestVarianceOcclusionReferenceAPI(int, char*[])
{
  bool ok = true;
  vtkNew<vtkVarianceOcclusionSceneSource> scene;
  scene->SetResolution(40);
  vtkNew<vtkVarianceOcclusionReferenceRenderer> renderer;
  renderer->SetInputConnection(scene->GetOutputPort());
  renderer->SetCamera(SceneCamera());
  renderer->SetImageSize(40, 32);
  renderer->SetIsovalue(110.0);
  renderer->SetNumberOfRays(16);

  // Progress: several events, rising, ending at 1.
  vtkNew<vtkCallbackCommand> progress;
  progress->SetCallback(OnProgress);
  renderer->AddObserver(vtkCommand::ProgressEvent, progress);
  renderer->Update();
  bool rising = true;
  for (size_t i = 1; i < Progress.size(); ++i)
  {
    rising = rising && Progress[i] >= Progress[i - 1];
  }
  std::printf(
    "progress: %zu events, last %g\n", Progress.size(), Progress.empty() ? -1.0 : Progress.back());
  ok &= Report("progress events fire, rise, and end at 1",
    Progress.size() >= 10 && rising && Progress.back() == 1.0);

  // Output layout and values.
  vtkImageData* image = renderer->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  const char* names[] = { "HitMask", "HitPosition", "Normal", "MapOcclusion", "RayTracedOcclusion",
    "NeighbourhoodOcclusion", "ShadowVisibility" };
  bool arrays = dims[0] == 40 && dims[1] == 32 && dims[2] == 1;
  for (const char* name : names)
  {
    arrays = arrays && image->GetPointData()->GetArray(name) &&
      image->GetPointData()->GetArray(name)->GetDataType() == VTK_FLOAT;
  }
  ok &= Report("40 x 32 x 1 output with the seven float arrays", arrays);
  ok &= Report("no NaN or infinity in any array", AllFinite(image));
  double hits = 0.0, inRange = 1.0;
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    hits += Value(image, "HitMask", p);
    for (const char* name : { "MapOcclusion", "RayTracedOcclusion", "NeighbourhoodOcclusion" })
    {
      const double v = Value(image, name, p);
      inRange = (v >= 0.0 && v <= 1.0) ? inRange : 0.0;
    }
  }
  ok &= Report("some pixels hit, occlusions within [0, 1]", hits > 200 && inRange == 1.0);

  // The automatic parameters.
  vtkVarianceOcclusionMap* map = renderer->GetEffectiveOcclusionMap();
  const double spacing = 2.0 / 39.0;
  ok &= Report("automatic sample distance: half the spacing",
    std::abs(renderer->GetLastSampleDistance() - 0.5 * spacing) < 1e-12);
  ok &= Report("automatic maximum distance: (offset + 2) * sigma of the last level",
    map && renderer->GetLastNumberOfOcclusionLevels() == 4 &&
      std::abs(renderer->GetLastMaximumDistance() - 4.0 * map->GetLevelSigma(3)) < 1e-12 &&
      std::abs(map->GetLevelSigma(3) - 16.0 * spacing) < 1e-12);

  // Determinism, and the seed.
  vtkNew<vtkImageData> first;
  first->DeepCopy(image);
  renderer->Modified();
  renderer->Update();
  ok &= Report("the same seed gives the same image",
    SameArrays(first, renderer->GetOutput(), "RayTracedOcclusion"));
  renderer->SetRandomSeed(7);
  renderer->Update();
  ok &= Report("another seed gives other rays",
    !SameArrays(first, renderer->GetOutput(), "RayTracedOcclusion") &&
      SameArrays(first, renderer->GetOutput(), "MapOcclusion"));
  renderer->SetRandomSeed(0);

  // Fewer levels, and a map given by the user.
  vtkNew<vtkVarianceOcclusionMap> userMap;
  userMap->SetInputConnection(scene->GetOutputPort());
  userMap->SetNumberOfLevels(3);
  renderer->SetOcclusionMap(userMap);
  renderer->Update();
  ok &= Report("a user map is used and caps the levels",
    renderer->GetEffectiveOcclusionMap() == userMap.GetPointer() &&
      renderer->GetLastNumberOfOcclusionLevels() == 3);
  renderer->SetOcclusionMap(nullptr);
  renderer->GetOcclusionParameters()->SetNumberOfOcclusionLevels(3);
  renderer->Update();
  ok &= Report("the internal map follows NumberOfOcclusionLevels",
    renderer->GetLastNumberOfOcclusionLevels() == 3);

  // A map of another volume is refused.
  vtkNew<vtkVarianceOcclusionSceneSource> otherScene;
  otherScene->SetResolution(24);
  vtkNew<vtkVarianceOcclusionMap> otherMap;
  otherMap->SetInputConnection(otherScene->GetOutputPort());
  renderer->SetOcclusionMap(otherMap);
  ok &= Report("error: a map of another volume", ExpectError(renderer, "does not match the input"));
  renderer->SetOcclusionMap(nullptr);

  // Clear errors.
  renderer->SetCamera(nullptr);
  ok &= Report("error: no camera", ExpectError(renderer, "No camera"));
  renderer->SetCamera(SceneCamera());
  renderer->SetImageSize(0, 32);
  ok &= Report("error: zero image size", ExpectError(renderer, "image size"));
  renderer->SetImageSize(40, 32);
  vtkNew<vtkImageData> empty;
  empty->SetDimensions(4, 4, 4);
  renderer->SetInputData(empty);
  ok &= Report("error: no scalars", ExpectError(renderer, "no point scalars"));
  vtkNew<vtkImageData> rotated;
  rotated->DeepCopy(scene->GetOutput());
  rotated->SetDirectionMatrix(0, -1, 0, 1, 0, 0, 0, 0, 1);
  renderer->SetInputData(rotated);
  ok &= Report(
    "error: a direction matrix other than the identity", ExpectError(renderer, "direction matrix"));
  vtkNew<vtkVarianceOcclusionReferenceRenderer> unconnected;
  unconnected->SetCamera(SceneCamera());
  ok &= Report("error: no input", ExpectError(unconnected, "0 connections"));

  // GetMTime reads the user's property and leaves it alone: a grey one
  // stays grey (it turned RGB), and nothing is created in it.
  vtkNew<vtkVolumeProperty> grey;
  vtkNew<vtkPiecewiseFunction> greyRamp;
  greyRamp->AddPoint(0.0, 0.0);
  greyRamp->AddPoint(255.0, 1.0);
  grey->SetColor(greyRamp);
  grey->SetScalarOpacity(greyRamp);
  renderer->SetVolumeProperty(grey);
  renderer->SetBlendModeToComposite();
  const vtkMTimeType greyTime = grey->GetMTime();
  const vtkMTimeType rendererTime = renderer->GetMTime();
  const bool untouched = grey->GetMTime() == greyTime && grey->GetColorChannels(0) == 1 &&
    grey->GetGrayTransferFunction(0) == greyRamp;
  greyRamp->AddPoint(128.0, 0.5);
  ok &= Report("GetMTime leaves a grey property as it was, and follows it",
    untouched && renderer->GetMTime() > rendererTime);
  renderer->SetBlendModeToIsosurface();
  renderer->SetVolumeProperty(nullptr);

  std::ostringstream printed;
  renderer->Print(printed);
  ok &= Report("PrintSelf prints the properties",
    printed.str().find("OcclusionThresholdMode: HalfVoxelBelow") != std::string::npos &&
      printed.str().find("NumberOfRays: 16") != std::string::npos);
  return ok ? 0 : 1;
}
