// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// Frame times of the variance occlusion mapper against VTK's stock ray
// caster, measured in one process and one window: the stock mapper in
// isosurface mode with shading, then this mapper with Phong only, ambient
// occlusion, hard shadows, soft shadows, and occlusion plus soft shadows;
// then composite blending (DVR) with a key light (the engine and the foot
// also with the headlight and with vtkLightKit): the stock mapper with
// shading, with VTK 9.2+ its volumetric shadows (reach 0.25, blending 1),
// then this mapper with Phong only (through VTK's own shader), occlusion
// (precomputed, per sample, and with every sample its own effects, no
// layer entry), soft shadows (from light volumes on the default level's
// lattice and on the next finer one, and per sample), both, occlusion from
// the opacity map, and each occlusion model with an opacity point moved
// before every frame (dragging a transfer-function point: the occlusion
// volume, and the opacity map, rebuilt in each).
// The modes take turns frame by frame, the camera orbiting 2 degrees
// before each: the camera lights (the key light, the headlight, the light
// kit's) move against the data, so the light volumes are rebuilt in every
// timed frame, but in the "still" rows, which repeat the row before them
// with the camera kept (what lights fixed in the scene cost). Each row is
// the median of its frames. Not a test: it prints figures.
//
// Usage: vtkVarianceOcclusionMapperBenchmark [--size N|W,H] [--frames N] [--json]
//        [--scenes TEXT] [--data DIR]

#include "vtkVarianceOcclusionAmbientVolume.h" // the kernel of the drag's rebuild
#include "vtkVarianceOcclusionExampleProperty.h"
#include "vtkVarianceOcclusionSceneSource.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkVarianceOcclusionCliArguments.h"
#include "vtkVarianceOcclusionCliMedian.h"
#include "vtkVarianceOcclusionCliProgram.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightKit.h"
#include "vtkMetaImageReader.h"
#include "vtkNew.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRTAnalyticSource.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTextureObject.h" // the ambient volume's inline GetTexture
#include "vtkTimerLog.h"
#include "vtkVersionMacros.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace
{
struct Row
{
  std::string Data;
  std::string Blend; // "iso" or "composite": ratios are within one blend
  std::string Mode;
  double Milliseconds;
};

/// The isosurfaces of an opaque isovalue, shaded.
vtkSmartPointer<vtkVolumeProperty> OpaqueIsovalue(vtkImageData* image, double isovalue)
{
  double range[2];
  image->GetScalarRange(range);
  const double sand[3] = { 0.95, 0.85, 0.65 };
  auto property = vtkVarianceOcclusionOpaqueIsosurface(range, isovalue, sand);
  property->ShadeOn();
  return property;
}

/// Translucent isosurfaces, as a user layers them: isovalues 150, 190 and
/// 220 of opacities 0.2, 0.6 and 1, shaded, linearly interpolated.
vtkSmartPointer<vtkVolumeProperty> TranslucentIsovalues()
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkPiecewiseFunction> opacity;
  vtkNew<vtkColorTransferFunction> color;
  const double layers[3][2] = { { 150.0, 0.2 }, { 190.0, 0.6 }, { 220.0, 1.0 } };
  for (int i = 0; i < 3; ++i)
  {
    property->GetIsoSurfaceValues()->SetValue(i, layers[i][0]);
    opacity->AddPoint(layers[i][0], layers[i][1]);
    color->AddRGBPoint(layers[i][0], 0.95, 0.85 - 0.2 * i, 0.65 - 0.2 * i);
  }
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  property->SetInterpolationTypeToLinear();
  property->ShadeOn();
  return property;
}

/// The lights of a composite row: a key light from the upper left (a
/// camera light), VTK's headlight, or vtkLightKit's five lights (ParaView's
/// default light kit).
enum class Lighting
{
  KeyLight,
  Headlight,
  LightKit
};

/// The renderer's lights; the renderer keeps them.
void AddLights(vtkRenderer* renderer, Lighting lighting)
{
  if (lighting == Lighting::LightKit)
  {
    vtkNew<vtkLightKit> kit;
    kit->AddLightsToRenderer(renderer);
    return;
  }
  vtkNew<vtkLight> light;
  if (lighting == Lighting::Headlight)
  {
    light->SetLightTypeToHeadlight();
  }
  else
  {
    light->SetLightTypeToCameraLight();
    light->SetPosition(-0.5, 0.8, 1.0);
    light->SetFocalPoint(0.0, 0.0, 0.0);
  }
  renderer->AddLight(light);
}

void Measure(vtkRenderWindow* window, const std::string& name, vtkImageData* image,
  vtkVolumeProperty* property, double sampleDistance, bool headlight, int frames,
  std::vector<Row>& rows)
{

  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  // VTK's stock shader takes a cheaper path for a lone headlight than for
  // any other light (it then takes the gradient at every sample).
  AddLights(renderer, headlight ? Lighting::Headlight : Lighting::KeyLight);
  // One volume per mapper, shown in turn: a mapper's state stays its own.
  vtkNew<vtkVolume> stockVolume, volume;
  for (vtkVolume* v : { static_cast<vtkVolume*>(stockVolume), static_cast<vtkVolume*>(volume) })
  {
    v->SetProperty(property);
    renderer->AddVolume(v);
  }

  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> stock;
  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  vtkGPUVolumeRayCastMapper* both[2] = { stock, mapper };
  for (vtkGPUVolumeRayCastMapper* m : both)
  {
    m->SetInputData(image);
    m->SetBlendModeToIsoSurface();
    m->SetSampleDistance(sampleDistance);
    m->AutoAdjustSampleDistancesOff();
  }
  stockVolume->SetMapper(stock);
  volume->SetMapper(mapper);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Elevation(30.0);
  renderer->GetActiveCamera()->Zoom(1.3);
  renderer->ResetCameraClippingRange();

  // Occlusion rows: the default (cones, four-moment upper bound), and the
  // paper's sampling along the normal with Chebyshev's bound and with the
  // four-moment midpoint.
  using Parameters = vtkVarianceOcclusionParameters;
  const int cones = Parameters::SamplingCones, normal = Parameters::SamplingNormal;
  const int upper = Parameters::EstimatorFourMomentUpper;
  struct Mode
  {
    const char* Name;
    bool Stock;
    bool Occlusion;
    int Shadow;
    int Sampling;
    int Estimator;
    std::vector<double> Times;
  };
  Mode modes[] = { { "stock isosurface, shaded", true, false, 0, cones, upper, {} },
    { "Phong only", false, false, 0, cones, upper, {} },
    { "occlusion (default: cones)", false, true, 0, cones, upper, {} },
    { "occlusion, paper", false, true, 0, normal, Parameters::EstimatorChebyshev, {} },
    { "occlusion, normal midpoint", false, true, 0, normal, Parameters::EstimatorFourMomentMidpoint,
      {} },
    { "hard shadows", false, false, 1, cones, upper, {} },
    { "soft shadows", false, false, 2, cones, upper, {} },
    { "occlusion + soft shadows", false, true, 2, cones, upper, {} } };
  auto select = [&](const Mode& mode)
  {
    stockVolume->SetVisibility(mode.Stock);
    volume->SetVisibility(!mode.Stock);
    mapper->GetOcclusionParameters()->SetAmbientOcclusion(mode.Occlusion);
    mapper->GetOcclusionParameters()->SetShadowMode(mode.Shadow);
    mapper->GetOcclusionParameters()->SetOcclusionSampling(mode.Sampling);
    mapper->GetOcclusionParameters()->SetOcclusionEstimator(mode.Estimator);
  };
  // Untimed frames build both shaders and upload the textures.
  for (const Mode& mode : modes)
  {
    select(mode);
    window->Render();
  }
  // Round robin: every mode is timed once per camera position, so that the
  // load of a shared machine falls on all rows alike.
  vtkNew<vtkTimerLog> timer;
  for (int f = 0; f < frames; ++f)
  {
    renderer->GetActiveCamera()->Azimuth(2.0);
    for (Mode& mode : modes)
    {
      select(mode);
      timer->StartTimer();
      window->Render();
      timer->StopTimer();
      mode.Times.push_back(1000.0 * timer->GetElapsedTime());
    }
  }
  for (Mode& mode : modes)
  {
    rows.push_back({ name, "iso", mode.Name, vtkVarianceOcclusionCliMedian(mode.Times) });
  }
  for (vtkGPUVolumeRayCastMapper* m : both)
  {
    m->ReleaseGraphicsResources(window);
  }
  window->RemoveRenderer(renderer);
}

// Composite blending: translucent material from low, 0.15 at mid, 0.8 from
// high up. The same rounds as Measure's.
void MeasureComposite(vtkRenderWindow* window, const std::string& name, vtkImageData* image,
  double low, double mid, double high, double sampleDistance, int frames, std::vector<Row>& rows,
  Lighting lighting = Lighting::KeyLight)
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(low, 0.75, 0.45, 0.35);
  color->AddRGBPoint(mid, 0.9, 0.7, 0.55);
  color->AddRGBPoint(high, 1.0, 0.97, 0.9);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(low, 0.0);
  opacity->AddPoint(mid, 0.15);
  opacity->AddPoint(high, 0.8);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  property->ShadeOn();
  property->SetAmbient(0.3);
  property->SetDiffuse(0.7);
  property->SetSpecular(0.2);

  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  AddLights(renderer, lighting);
  // One mapper per occlusion model and per dragged model: a mapper whose
  // model changes rebuilds its occlusion volume, which no row should time.
  vtkNew<vtkVolume> stockVolume, volume, opacityVolume, dragVolume, opacityDragVolume;
  for (vtkVolume* v : { static_cast<vtkVolume*>(stockVolume), static_cast<vtkVolume*>(volume),
         static_cast<vtkVolume*>(opacityVolume) })
  {
    v->SetProperty(property);
    renderer->AddVolume(v);
  }
  // The dragged transfer function: a property of its own, whose opacity
  // point at `mid` moves before every frame, so that its mapper rebuilds
  // its opacity map in each (what dragging a point in an editor costs).
  vtkNew<vtkPiecewiseFunction> dragOpacity;
  dragOpacity->DeepCopy(opacity);
  auto dragProperty = vtkSmartPointer<vtkVolumeProperty>::New();
  dragProperty->DeepCopy(property);
  dragProperty->SetScalarOpacity(dragOpacity);
  for (vtkVolume* v :
    { static_cast<vtkVolume*>(dragVolume), static_cast<vtkVolume*>(opacityDragVolume) })
  {
    v->SetProperty(dragProperty);
    renderer->AddVolume(v);
  }
  // VTK's own volumetric shadows (9.2 and later), as the issue compares
  // them: reach 0.25, blending 1, on a stock mapper of their own.
  vtkNew<vtkVolume> shadowVolume;
  shadowVolume->SetProperty(property);
  renderer->AddVolume(shadowVolume);
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> stock, stockShadows;
  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper, opacityMapper, dragMapper, opacityDragMapper,
    ownEffectsMapper, finerLightsMapper, oneLatticeMapper;
  vtkGPUVolumeRayCastMapper* all[9] = { stock, stockShadows, mapper, opacityMapper, dragMapper,
    opacityDragMapper, ownEffectsMapper, finerLightsMapper, oneLatticeMapper };
  for (vtkGPUVolumeRayCastMapper* m : all)
  {
    m->SetInputData(image);
    m->SetBlendModeToComposite();
    m->SetSampleDistance(sampleDistance);
    m->AutoAdjustSampleDistancesOff();
  }
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 2, 0)
  stockShadows->SetGlobalIlluminationReach(0.25f);
  stockShadows->SetVolumetricScatteringBlending(1.0f);
  const bool volumetricShadows = true;
#else
  const bool volumetricShadows = false;
#endif
  shadowVolume->SetMapper(stockShadows);
  stockVolume->SetMapper(stock);
  volume->SetMapper(mapper);
  opacityVolume->SetMapper(opacityMapper);
  dragVolume->SetMapper(dragMapper);
  opacityDragVolume->SetMapper(opacityDragMapper);
  opacityMapper->GetOcclusionParameters()->SetCompositeOcclusionModel(
    vtkVarianceOcclusionParameters::CompositeOpacityMap);
  opacityDragMapper->GetOcclusionParameters()->SetCompositeOcclusionModel(
    vtkVarianceOcclusionParameters::CompositeOpacityMap);
  // Occlusion with every sample its own (no layer entry), on a mapper of
  // its own: the switch rebuilds the shader.
  vtkNew<vtkVolume> ownEffectsVolume;
  ownEffectsVolume->SetProperty(property);
  ownEffectsVolume->SetMapper(ownEffectsMapper);
  renderer->AddVolume(ownEffectsVolume);
  ownEffectsMapper->GetOcclusionParameters()->CompositeLayerEntryOcclusionOff();
  ownEffectsMapper->GetOcclusionParameters()->AmbientOcclusionOn();
  ownEffectsMapper->GetOcclusionParameters()->SetShadowModeToNone();
  // The light volumes one level finer than the default's, on a mapper of
  // their own: the level is part of the shader and of the textures' size.
  vtkNew<vtkVolume> finerLightsVolume;
  finerLightsVolume->SetProperty(property);
  finerLightsVolume->SetMapper(finerLightsMapper);
  renderer->AddVolume(finerLightsVolume);
  const int finerLevel = std::max(0, mapper->GetCompositeLightVolumeLevel() - 1);
  finerLightsMapper->SetCompositeLightVolumeLevel(finerLevel);
  finerLightsMapper->SetCompositeDimLightVolumeLevel(finerLevel);
  const std::string finerName = "soft shadows, lights level " + std::to_string(finerLevel);
  const std::string finerBothName =
    "occlusion + soft shadows, lights level " + std::to_string(finerLevel);
  // Every light on the bright lights' lattice, dim ones too (the light
  // kit's layout before CompositeDimLightVolumeLevel), on a mapper of its
  // own; only where some light is dim.
  vtkNew<vtkVolume> oneLatticeVolume;
  oneLatticeVolume->SetProperty(property);
  oneLatticeVolume->SetMapper(oneLatticeMapper);
  renderer->AddVolume(oneLatticeVolume);
  const int brightLevel = mapper->GetCompositeLightVolumeLevel();
  oneLatticeMapper->SetCompositeDimLightVolumeLevel(brightLevel);
  const std::string oneName = "soft shadows, every light level " + std::to_string(brightLevel);
  const std::string oneBothName =
    "occlusion + soft shadows, every light level " + std::to_string(brightLevel);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Elevation(30.0);
  renderer->GetActiveCamera()->Zoom(1.3);
  renderer->ResetCameraClippingRange();

  struct Mode
  {
    const char* Name;
    bool Stock;
    bool Occlusion;
    int Shadow;
    int Model;
    bool Dragged; // the dragged volume, its opacity point moved before each frame
    std::vector<double> Times;
    bool VolumetricShadows = false; // the stock mapper with VTK's shadows
    bool PerSample = false;         // occlusion and shadows per sample, not precomputed
    bool Still = false;             // the camera kept from the row before
    bool OwnEffects = false;        // CompositeLayerEntryOcclusion off
    bool FinerLights = false;       // the light volumes a level finer than the default
    bool OneLattice = false;        // dim lights' volumes on the bright ones' lattice
  };
  const int soft = vtkVarianceOcclusionParameters::ShadowSoft;
  const int scalar = vtkVarianceOcclusionParameters::CompositeScalarMoments;
  const int opacityMap = vtkVarianceOcclusionParameters::CompositeOpacityMap;
  // Not named "stock ...": the ratios' yardstick is the row that is.
  std::vector<Mode> modes = { { "stock composite, shaded", true, false, 0, scalar, false, {} },
    { "Phong only (VTK shader)", false, false, 0, scalar, false, {} },
    { "occlusion", false, true, 0, scalar, false, {} },
    { "occlusion, per sample", false, true, 0, scalar, false, {}, false, true },
    { "occlusion, no layer entry", false, true, 0, scalar, false, {}, false, false, false, true },
    { "soft shadows", false, false, soft, scalar, false, {} },
    { "soft shadows, camera still", false, false, soft, scalar, false, {}, false, false, true },
    { "soft shadows, per sample", false, false, soft, scalar, false, {}, false, true },
    { finerName.c_str(), false, false, soft, scalar, false, {}, false, false, false, false, true },
    { "occlusion + soft shadows", false, true, soft, scalar, false, {} },
    { "occlusion + soft shadows, still", false, true, soft, scalar, false, {}, false, false, true },
    { finerBothName.c_str(), false, true, soft, scalar, false, {}, false, false, false, false,
      true },
    { oneName.c_str(), false, false, soft, scalar, false, {}, false, false, false, false, false,
      true },
    { oneBothName.c_str(), false, true, soft, scalar, false, {}, false, false, false, false, false,
      true },
    { "occlusion, TF dragged", false, true, 0, scalar, true, {} },
    { "occlusion, opacity map", false, true, 0, opacityMap, false, {} },
    { "opacity map, TF dragged", false, true, 0, opacityMap, true, {} } };
  if (finerLevel == mapper->GetCompositeLightVolumeLevel())
  {
    // No finer lattice than the default's: the rows would repeat theirs.
    modes.erase(
      std::remove_if(modes.begin(), modes.end(), [](const Mode& mode) { return mode.FinerLights; }),
      modes.end());
  }
  if (lighting != Lighting::LightKit)
  {
    // One light, or lights of one luminance: the rows would repeat theirs.
    modes.erase(
      std::remove_if(modes.begin(), modes.end(), [](const Mode& mode) { return mode.OneLattice; }),
      modes.end());
  }
  if (volumetricShadows)
  {
    modes.insert(
      modes.begin() + 1, Mode{ "VTK volumetric shadows", true, false, 0, scalar, false, {}, true });
  }
  auto select = [&](const Mode& mode)
  {
    const bool ours = !mode.Stock;
    const bool opacity = mode.Model == opacityMap;
    stockVolume->SetVisibility(mode.Stock && !mode.VolumetricShadows);
    shadowVolume->SetVisibility(mode.VolumetricShadows);
    volume->SetVisibility(ours && !mode.Dragged && !opacity && !mode.OwnEffects &&
      !mode.FinerLights && !mode.OneLattice);
    oneLatticeVolume->SetVisibility(mode.OneLattice);
    oneLatticeMapper->GetOcclusionParameters()->SetAmbientOcclusion(mode.Occlusion);
    oneLatticeMapper->GetOcclusionParameters()->SetShadowMode(mode.Shadow);
    ownEffectsVolume->SetVisibility(mode.OwnEffects);
    finerLightsVolume->SetVisibility(mode.FinerLights);
    finerLightsMapper->GetOcclusionParameters()->SetAmbientOcclusion(mode.Occlusion);
    finerLightsMapper->GetOcclusionParameters()->SetShadowMode(mode.Shadow);
    opacityVolume->SetVisibility(ours && !mode.Dragged && opacity);
    dragVolume->SetVisibility(mode.Dragged && !opacity);
    opacityDragVolume->SetVisibility(mode.Dragged && opacity);
    mapper->GetOcclusionParameters()->SetAmbientOcclusion(mode.Occlusion);
    mapper->GetOcclusionParameters()->SetShadowMode(mode.Shadow);
    mapper->SetPrecomputeCompositeOcclusion(!mode.PerSample);
    mapper->SetPrecomputeCompositeShadows(!mode.PerSample);
  };
  for (const Mode& mode : modes)
  {
    select(mode);
    window->Render();
  }
  const int buildsBefore = opacityDragMapper->GetNumberOfOpacityMapBuilds();
  const int volumeBuildsBefore = dragMapper->GetNumberOfCompositeOcclusionBuilds() +
    opacityDragMapper->GetNumberOfCompositeOcclusionBuilds();
  const int steadyBuildsBefore = mapper->GetNumberOfCompositeOcclusionBuilds() +
    opacityMapper->GetNumberOfCompositeOcclusionBuilds();
  vtkNew<vtkTimerLog> timer;
  for (int f = 0; f < frames; ++f)
  {
    for (Mode& mode : modes)
    {
      // The orbit: every row's frame sees the camera (and the camera
      // lights) moved, but a still row, which repeats the row before it.
      if (!mode.Still)
      {
        renderer->GetActiveCamera()->Azimuth(2.0);
      }
      select(mode);
      if (mode.Dragged)
      {
        // Each dragged row sees the point move since its own last frame.
        dragOpacity->AddPoint(mid, f % 2 ? 0.15 : 0.17);
      }
      timer->StartTimer();
      window->Render();
      timer->StopTimer();
      mode.Times.push_back(1000.0 * timer->GetElapsedTime());
    }
  }
  if (opacityDragMapper->GetNumberOfOpacityMapBuilds() - buildsBefore != frames)
  {
    std::printf("warning: %s: the dragged transfer function rebuilt the opacity map %d times "
                "in %d frames\n",
      name.c_str(), opacityDragMapper->GetNumberOfOpacityMapBuilds() - buildsBefore, frames);
  }
  // Both dragged rows rebuild the occlusion volume: the drag moves the
  // opacity level's threshold, and the opacity map.
  const int volumeBuilds = dragMapper->GetNumberOfCompositeOcclusionBuilds() +
    opacityDragMapper->GetNumberOfCompositeOcclusionBuilds() - volumeBuildsBefore;
  const int steadyBuilds = mapper->GetNumberOfCompositeOcclusionBuilds() +
    opacityMapper->GetNumberOfCompositeOcclusionBuilds() - steadyBuildsBefore;
  if (volumeBuilds != 2 * frames || steadyBuilds != 0)
  {
    std::printf("warning: %s: the occlusion volume was rebuilt %d times in %d frames of the two "
                "dragged rows (expected %d), %d times in the others (expected 0)\n",
      name.c_str(), volumeBuilds, frames, 2 * frames, steadyBuilds);
  }
  for (Mode& mode : modes)
  {
    rows.push_back({ name, "composite", mode.Name, vtkVarianceOcclusionCliMedian(mode.Times) });
  }
  for (vtkGPUVolumeRayCastMapper* m : all)
  {
    m->ReleaseGraphicsResources(window);
  }
  window->RemoveRenderer(renderer);
}

int Run(int argc, char* argv[])
{
  int size[2] = { 512, 512 };
  int frames = 7;
  bool json = false;
  std::string data;
  std::string scenes;
  vtkVarianceOcclusionCliArguments args(argc, argv);
  args.SetUsage("Usage: vtkVarianceOcclusionMapperBenchmark [options]\n"
                "Frame times of the mapper's modes beside VTK's stock ray caster.\n");
  args.AddSize("--size", size, 16, 8192, "w,h (or n for n,n): window size. Default 512.");
  args.AddInteger("--frames", &frames, 1, 1000, "Frames per row (median printed). Default 7.");
  args.AddFlag("--json", &json, "Print JSON instead of a table.");
  args.AddString("--scenes", &scenes,
    "Only the scenes whose name contains this text (e.g. wavelet, engine). Default: all.");
  args.AddDataDirectory(&data);
  const int status = args.Parse();
  if (status >= 0)
  {
    return status;
  }
  // Debian's VTK draws only through X and aborts without a display.
  if (!vtkVarianceOcclusionCliProgram::HasDisplay())
  {
    return vtkVarianceOcclusionCliProgram::FailWithoutDisplay();
  }

  // One window for every row: a second X window in one process sometimes
  // fails to open under Xvfb.
  vtkNew<vtkRenderWindow> window;
  window->SetSize(size[0], size[1]);
  window->SetMultiSamples(0);
  std::vector<Row> rows;
  auto wanted = [&](const std::string& name) { return name.find(scenes) != std::string::npos; };
  vtkNew<vtkVarianceOcclusionSceneSource> scene;
  scene->SetResolution(128);
  scene->Update();
  for (bool headlight : { true, false })
  {
    const char* name = headlight ? "scene 128^3, headlight" : "scene 128^3, key light";
    if (wanted(name))
    {
      Measure(window, name, scene->GetOutput(), OpaqueIsovalue(scene->GetOutput(), 110.0),
        0.5 * 2.0 / 127, headlight, frames, rows);
    }
  }
  // Translucent isosurfaces, whose crossings are shaded after the ray loop
  // as an opaque one is, beside the first of them made opaque: the same
  // camera, data and light.
  vtkNew<vtkRTAnalyticSource> wavelet;
  wavelet->SetWholeExtent(-64, 64, -64, 64, -64, 64);
  const bool translucent = wanted("wavelet 129^3, translucent");
  const bool opaque = wanted("wavelet 129^3, opaque 150");
  if (translucent || opaque)
  {
    wavelet->Update();
  }
  if (translucent)
  {
    Measure(window, "wavelet 129^3, translucent", wavelet->GetOutput(), TranslucentIsovalues(), 0.5,
      true, frames, rows);
  }
  if (opaque)
  {
    Measure(window, "wavelet 129^3, opaque 150", wavelet->GetOutput(),
      OpaqueIsovalue(wavelet->GetOutput(), 150.0), 0.5, true, frames, rows);
  }
  if (wanted("scene 128^3, key light"))
  {
    MeasureComposite(window, "scene 128^3, key light", scene->GetOutput(), 80.0, 110.0, 160.0,
      0.5 * 2.0 / 127, frames, rows);
  }
  if (vtksys::SystemTools::FileExists(data + "/engine.mha") &&
    (wanted("engine, headlight") || wanted("engine, key light") || wanted("engine, light kit")))
  {
    vtkNew<vtkMetaImageReader> reader;
    reader->SetFileName((data + "/engine.mha").c_str());
    reader->Update();
    for (bool headlight : { true, false })
    {
      const char* name = headlight ? "engine, headlight" : "engine, key light";
      if (wanted(name))
      {
        Measure(window, name, reader->GetOutput(), OpaqueIsovalue(reader->GetOutput(), 80.0), 0.5,
          headlight, frames, rows);
      }
    }
    // The composite rows under each lighting: VTK's volumetric shadows cost
    // differently with each (a shadow per light).
    const std::pair<const char*, Lighting> lightings[] = { { "engine, key light",
                                                             Lighting::KeyLight },
      { "engine, headlight", Lighting::Headlight }, { "engine, light kit", Lighting::LightKit } };
    for (const auto& entry : lightings)
    {
      if (wanted(entry.first))
      {
        MeasureComposite(window, entry.first, reader->GetOutput(), 60.0, 100.0, 170.0, 0.5, frames,
          rows, entry.second);
      }
    }
  }
  const std::pair<const char*, Lighting> footLightings[] = { { "foot 256^3, key light",
                                                               Lighting::KeyLight },
    { "foot 256^3, headlight", Lighting::Headlight },
    { "foot 256^3, light kit", Lighting::LightKit } };
  bool footWanted = false;
  for (const auto& entry : footLightings)
  {
    footWanted = footWanted || wanted(entry.first);
  }
  if (vtksys::SystemTools::FileExists(data + "/foot.mha") && footWanted)
  {
    // 256^3: the size at which the issue asks for a transfer-function drag
    // to stay interactive with the opacity map.
    vtkNew<vtkMetaImageReader> reader;
    reader->SetFileName((data + "/foot.mha").c_str());
    reader->Update();
    for (const auto& entry : footLightings)
    {
      if (wanted(entry.first))
      {
        MeasureComposite(window, entry.first, reader->GetOutput(), 30.0, 60.0, 120.0, 0.5, frames,
          rows, entry.second);
      }
    }
  }

  if (json)
  {
    std::printf("{\"size\": [%d, %d], \"frames\": %d, \"rows\": [\n", size[0], size[1], frames);
    for (size_t r = 0; r < rows.size(); ++r)
    {
      std::printf("  {\"data\": \"%s\", \"blend\": \"%s\", \"mode\": \"%s\", \"ms\": %.1f}%s\n",
        rows[r].Data.c_str(), rows[r].Blend.c_str(), rows[r].Mode.c_str(), rows[r].Milliseconds,
        r + 1 < rows.size() ? "," : "");
    }
    std::printf("]}\n");
    return 0;
  }
  std::printf("%dx%d window, median of %d frames, sample distance half a voxel; the occlusion "
              "volume's CPU rebuild (a drag) in the %s kernel\n",
    size[0], size[1], frames,
    vtkVarianceOcclusionAmbientVolume::InstructionSetToString(
      vtkVarianceOcclusionAmbientVolume::GetInstructionSetInUse()));
  std::printf(
    "%-24s %-9s %-26s %10s %9s %9s\n", "data", "blend", "mode", "ms/frame", "x stock", "x Phong");
  for (const Row& row : rows)
  {
    // Ratios against the same data set's and blend's stock and Phong-only
    // rows.
    double stockTime = row.Milliseconds, phongTime = row.Milliseconds;
    for (const Row& other : rows)
    {
      if (other.Data != row.Data || other.Blend != row.Blend)
      {
        continue;
      }
      if (other.Mode.rfind("stock", 0) == 0)
      {
        stockTime = other.Milliseconds;
      }
      if (other.Mode.rfind("Phong only", 0) == 0)
      {
        phongTime = other.Milliseconds;
      }
    }
    std::printf("%-24s %-9s %-26s %10.1f %9.2f %9.2f\n", row.Data.c_str(), row.Blend.c_str(),
      row.Mode.c_str(), row.Milliseconds, row.Milliseconds / stockTime,
      row.Milliseconds / phongTime);
  }
  return 0;
}
} // namespace

int main(int argc, char* argv[])
{
  return vtkVarianceOcclusionCliProgram::Run("vtkVarianceOcclusionMapperBenchmark", argc, argv, Run,
    vtkVarianceOcclusionCliProgram::MessagesOneLine);
}
