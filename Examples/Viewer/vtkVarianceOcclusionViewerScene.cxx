// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVarianceOcclusionViewerScene.h"

#include "vtkVarianceOcclusionViewerLoading.h"
#include "vtkVarianceOcclusionViewerOptions.h"
#include "vtkVarianceOcclusionViewerTransfer.h"

#include "vtkVarianceOcclusionExampleProperty.h"
#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkVarianceOcclusionCliErrorObserver.h"
#include "vtkVarianceOcclusionCliMedian.h"
#include "vtkVarianceOcclusionCliProgress.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTimerLog.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cstdio>
#include <vector>

//------------------------------------------------------------------------------
vtkVarianceOcclusionViewerScene::vtkVarianceOcclusionViewerScene()
{
  this->Mapper->SetBlendModeToIsoSurface();
}

//------------------------------------------------------------------------------
vtkVarianceOcclusionViewerScene::~vtkVarianceOcclusionViewerScene() = default;

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionViewerScene::BuildMap(vtkImageData* image, std::string& failure)
{
  // Built here, with progress, so that the first frame only renders.
  // The map is built here, on the CPU, with progress and its build time;
  // the mapper then uploads it rather than building it again on the GPU.
  this->Mapper->SetMapBuildModeToCPU();
  vtkVarianceOcclusionMap* map = this->Mapper->GetOcclusionMap();
  vtkNew<vtkVarianceOcclusionCliProgress> mapProgress;
  this->Errors->Watch(map);
  mapProgress->Watch(map, "occlusion map");
  map->SetInputData(image);
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  map->Update();
  timer->StopTimer();
  this->MapSeconds = timer->GetElapsedTime();
  if (map->GetNumberOfBuiltLevels() == 0)
  {
    failure = "cannot build the occlusion map: " + this->Errors->GetMessage();
    return false;
  }
  std::printf("occlusion map: %d levels, %.1f MiB, built in %.0f ms\n",
    map->GetNumberOfBuiltLevels(), map->GetMapMemorySize() / 1048576.0, 1000.0 * this->MapSeconds);
  return true;
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionViewerScene::SetUp(const vtkVarianceOcclusionViewerOptions& options,
  const vtkVarianceOcclusionViewerVolume& volume, double isovalue, std::string& failure)
{
  vtkImageData* image = volume.Image;
  this->Range[0] = volume.Range[0];
  this->Range[1] = volume.Range[1];
  this->Isovalue = isovalue;

  // Mapper and property. A step of one voxel: the mapper refines each hit
  // by bisection, and half a voxel doubles the frame time to change 0.3% of
  // the synthetic scene's pixels.
  double spacing[3];
  image->GetSpacing(spacing);
  this->SampleDistance = options.SampleDistance > 0
    ? options.SampleDistance
    : std::min(spacing[0], std::min(spacing[1], spacing[2]));
  vtkVarianceOcclusionVolumeMapper* mapper = this->Mapper;
  mapper->SetInputData(image);
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetSampleDistance(this->SampleDistance);
  mapper->SetOcclusionParameters(options.Parameters);
  mapper->SetOutputMode(options.View);
  this->Errors->Watch(mapper);

  const double sand[3] = { 0.95, 0.85, 0.65 };
  if (options.Blend == vtkVolumeMapper::COMPOSITE_BLEND)
  {
    // Composite: the color map file's colors (and its opacity when it has
    // Points), or the preset's.
    mapper->SetBlendModeToComposite();
    vtkNew<vtkColorTransferFunction> color;
    vtkNew<vtkPiecewiseFunction> opacity;
    const int preset = options.Preset >= 0 ? options.Preset : vtkVarianceOcclusionViewerPresetBone;
    const std::string scaling =
      vtkVarianceOcclusionViewerApplyPreset(preset, this->Range, color, opacity);
    std::string what = std::string("preset ") +
      vtkVarianceOcclusionViewerPresetWords().GetWord(preset) + " in " + scaling;
    if (!options.ColorMap.empty())
    {
      bool hasOpacity = false;
      std::string name;
      if (!vtkVarianceOcclusionReadViewerColorMap(
            options.ColorMap, color, opacity, hasOpacity, name, failure))
      {
        return false;
      }
      what = "color map '" + (name.empty() ? options.ColorMap : name) + "'" +
        (hasOpacity ? std::string(" with its opacity") : ", opacity of the " + what);
    }
    std::printf("composite: %s\n", what.c_str());
    this->Property = vtkSmartPointer<vtkVolumeProperty>::New();
    this->Property->SetColor(color);
    this->Property->SetScalarOpacity(opacity);
    this->Property->SetInterpolationTypeToLinear();
    // Opacities per voxel, not per world unit (VTK's default unit of 1):
    // a preset looks alike whatever the spacing.
    this->Property->SetScalarOpacityUnitDistance(
      std::min(spacing[0], std::min(spacing[1], spacing[2])));
  }
  else
  {
    this->Property = vtkVarianceOcclusionOpaqueIsosurface(this->Range, isovalue, sand);
  }
  this->Property->ShadeOn();
  this->Property->SetAmbient(0.35);
  this->Property->SetDiffuse(0.65);
  this->Property->SetSpecular(0.15);
  this->Property->SetSpecularPower(20.0);
  this->Volume->SetMapper(mapper);
  this->Volume->SetProperty(this->Property);

  // Scene: a camera light, so that shadows fall the same way in every view.
  vtkRenderer* renderer = this->Renderer;
  renderer->SetBackground(0.2, 0.25, 0.3);
  renderer->AddVolume(this->Volume);
  vtkNew<vtkLight> light;
  light->SetLightTypeToCameraLight();
  light->SetPositional(false);
  light->SetPosition(options.Light.data());
  light->SetFocalPoint(0.0, 0.0, 0.0);
  // With any light but a lone headlight, VTK's ray caster takes the ambient
  // term from the lights' ambient colors (black by default, which leaves
  // shadows black) and not from the material's: the material's color as the
  // light's ambient gives ambient x color, as a headlight does.
  light->SetAmbientColor(sand[0], sand[1], sand[2]);
  renderer->AddLight(light);
  vtkCamera* camera = renderer->GetActiveCamera();
  // z up, seen from -y, then turned: a three-quarter view of z-up data.
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, -1.0, 0.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(30.0);
  renderer->ResetCamera(this->Volume->GetBounds());
  camera->Azimuth(options.Azimuth);
  camera->Elevation(options.Elevation);
  camera->OrthogonalizeViewUp();
  camera->Roll(options.Roll);
  camera->Zoom(options.Zoom);
  renderer->ResetCameraClippingRange(this->Volume->GetBounds());

  vtkRenderWindow* window = this->Window;
  window->SetSize(options.Size[0], options.Size[1]);
  window->SetMultiSamples(0);
  const bool replay = !options.Play.empty();
  window->SetOffScreenRendering(!options.Interactive && !replay);
  window->SetWindowName(("vtkVarianceOcclusionViewer: " + volume.Name).c_str());
  window->AddRenderer(renderer);
  this->Errors->Watch(window);
  return true;
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionViewerScene::Render(
  const vtkVarianceOcclusionViewerOptions& options, double loadSeconds, std::string& failure)
{
  // The first frame builds the shaders and uploads the volume and the map.
  vtkRenderWindow* window = this->Window;
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  window->Render();
  window->WaitForCompletion();
  timer->StopTimer();
  const double firstSeconds = timer->GetElapsedTime();
  if (!this->Errors->GetMessage().empty())
  {
    failure = "rendering failed: " + this->Errors->GetMessage();
    return false;
  }
  std::vector<double> frameSeconds;
  for (int frame = 0; frame < options.Frames; ++frame)
  {
    timer->StartTimer();
    window->Render();
    window->WaitForCompletion();
    timer->StopTimer();
    frameSeconds.push_back(timer->GetElapsedTime());
  }
  this->FrameSeconds =
    frameSeconds.empty() ? firstSeconds : vtkVarianceOcclusionCliMedian(frameSeconds);
  std::printf("time: load %.0f ms, map %.0f ms, first frame %.0f ms", 1000.0 * loadSeconds,
    1000.0 * this->MapSeconds, 1000.0 * firstSeconds);
  if (!frameSeconds.empty())
  {
    std::printf(", per frame %.0f ms (median of %d at %d x %d)", 1000.0 * this->FrameSeconds,
      options.Frames, options.Size[0], options.Size[1]);
  }
  std::printf("\n");
  return true;
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionWriteViewerImage(vtkRenderWindow* window, const std::string& fileName)
{
  vtkNew<vtkWindowToImageFilter> grabber;
  grabber->SetInput(window);
  grabber->SetInputBufferTypeToRGB();
  grabber->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grabber->GetOutputPort());
  writer->SetFileName(fileName.c_str());
  vtkNew<vtkVarianceOcclusionCliErrorObserver> errors;
  errors->Watch(writer);
  writer->Write();
  if (writer->GetErrorCode() != 0 || !errors->GetMessage().empty())
  {
    return false;
  }
  std::printf("wrote %s\n", vtksys::SystemTools::CollapseFullPath(fileName).c_str());
  return true;
}
