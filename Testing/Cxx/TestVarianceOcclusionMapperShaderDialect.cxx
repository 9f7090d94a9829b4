// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// What the injection finds in the shader VTK generated, and every fallback.
//
// 1. Detection. For a headlight, a light kit and a positional spot light,
//    in isosurface and composite modes, the dialect found must be the one
//    VTK's own rules give, written down here from VTK's sources and not
//    from the detection code: a lone headlight of intensity 1 takes its
//    ambient term from the material, any other lights from their ambient
//    colors; VTK 9.1 mirrors the light kit's view position and fixes six
//    lights, 9.2 sizes the lights by a #define, 9.4 indexes the
//    coefficients by lightingComponent. On every supported VTK the lighting
//    terms are scaled inside computeLighting and nothing is reported
//    missing.
//    (VTK 9.1 keeps its shader when the lights change, and its light
//    complexity never goes down: every case has a mapper of its own.)
// 2. Fallbacks. Each piece is forced missing in turn, as a VTK that wrote
//    it differently would: the mapper must warn naming the piece (errors
//    for the tags and identifiers), and then draw what that fallback
//    promises. Split lighting, on a material whose lit color never
//    saturates, must draw the scaled picture (mean <= 1/255: the split is
//    exact there up to 8-bit rounding); the light-model, normal and
//    view-position fallbacks change nothing serially (<= 0.5/255); a
//    composite sample without computeColor draws no occlusion, so the
//    picture with occlusion off.
// 3. Unshaded, there is nothing to scale and nothing may be reported.
// 4. On VTK 9.2+, which draws any number of lights, 17 lights get a
//    warning that the shadows of the first 16 weigh the others.

#include "vtkVarianceOcclusionShaderDialect.h"
#include "vtkVarianceOcclusionTestDropInScenes.h"
#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkLightKit.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"
#include "vtkVersionMacros.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace
{
using Dialect = vtkVarianceOcclusionShaderDialect;
using vtkVarianceOcclusionTest::ComparePictures;
using vtkVarianceOcclusionTest::RenderAndRead;

bool Report(const std::string& what, bool ok)
{
  std::printf("%-72s %s\n", what.c_str(), ok ? "ok" : "FAILED");
  return ok;
}

bool Contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}

enum Lights
{
  HeadlightOnly,
  LightKit,
  PositionalSpot
};

void AddLights(vtkRenderer* renderer, Lights lights)
{
  renderer->RemoveAllLights();
  if (lights == HeadlightOnly)
  {
    vtkVarianceOcclusionDropIn::Headlight(renderer);
    return;
  }
  if (lights == LightKit)
  {
    vtkNew<vtkLightKit> kit;
    kit->AddLightsToRenderer(renderer);
    // A light-colored ambient term, so that the split fallback has one.
    vtkCollectionSimpleIterator it;
    renderer->GetLights()->InitTraversal(it);
    while (vtkLight* light = renderer->GetLights()->GetNextLight(it))
    {
      light->SetAmbientColor(0.15, 0.15, 0.15);
    }
    return;
  }
  vtkNew<vtkLight> spot;
  spot->SetLightTypeToSceneLight();
  spot->SetPositional(true);
  spot->SetPosition(60.0, 40.0, 80.0);
  spot->SetFocalPoint(0.0, 0.0, 0.0);
  spot->SetConeAngle(40.0);
  renderer->AddLight(spot);
}

void SetBlendMode(vtkVarianceOcclusionVolumeMapper* mapper, bool composite)
{
  if (composite)
  {
    mapper->SetBlendModeToComposite();
  }
  else
  {
    mapper->SetBlendModeToIsoSurface();
  }
}

/// The dialect VTK's sources say this VTK writes, for these lights.
std::string ExpectedWriter(Lights lights)
{
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
  (void)lights;
  return "VTK 9.4+";
#elif VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 2, 0)
  return lights == HeadlightOnly ? "VTK 9.1 to 9.3" : "VTK 9.2 to 9.3";
#else
  return lights == HeadlightOnly ? "VTK 9.1 to 9.3" : "VTK 9.1";
#endif
}

std::string ExpectedViewPosition(Lights lights)
{
  if (lights == HeadlightOnly)
  {
    return "view position unused";
  }
#if VTK_VERSION_NUMBER < VTK_VERSION_CHECK(9, 2, 0)
  return lights == LightKit ? "view position mirrored" : "view position exact";
#else
  return "view position exact";
#endif
}
}

int TestVarianceOcclusionMapperShaderDialect(int, char*[])
{
  using namespace vtkVarianceOcclusionDropIn;
  vtkNew<vtkRenderWindow> window;
  window->SetSize(160, 160);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  auto image = Wavelet();
  // Lit colors stay below 1: the split fallback is exact on this material.
  auto property = IsoProperty({ 150.0 }, { 1.0 });
  property->SetAmbient(0.2);
  property->SetDiffuse(0.45);
  property->SetSpecular(0.15);
  vtkNew<vtkTest::ErrorObserver> observer;
  vtkVolume* volume = nullptr;
  // A new mapper for each case: VTK 9.1's light complexity never goes down.
  auto newMapper = [&]()
  {
    auto mapper = vtkSmartPointer<vtkVarianceOcclusionVolumeMapper>::New();
    if (volume)
    {
      mapper->SetInputData(image);
      mapper->SetSampleDistance(0.5);
      mapper->AutoAdjustSampleDistancesOff();
      volume->SetMapper(mapper);
    }
    else
    {
      volume = AddVolume(renderer, mapper, image, property);
    }
    mapper->GetOcclusionParameters()->SetAmbientOcclusion(true);
    mapper->GetOcclusionParameters()->SetShadowModeToSoft();
    mapper->AddObserver(vtkCommand::WarningEvent, observer);
    mapper->AddObserver(vtkCommand::ErrorEvent, observer);
    return mapper;
  };
  auto mapper = newMapper();
  ThreeQuarterCamera(renderer);

  bool ok = true;
  // One frame of a new mapper: what it found in VTK's shader.
  auto renderCase = [&](bool composite, Lights lights)
  {
    mapper = newMapper();
    SetBlendMode(mapper, composite);
    AddLights(renderer, lights);
    observer->Clear();
    window->Render();
    return mapper->GetShaderDialect();
  };
  std::printf("VTK %s\n", VTK_VERSION);
  for (int composite = 0; composite < 2; ++composite)
  {
    for (Lights lights : { HeadlightOnly, LightKit, PositionalSpot })
    {
      const std::string found = renderCase(composite, lights);
      const std::string what = std::string(composite ? "composite, " : "isosurface, ") +
        (lights == HeadlightOnly ? "headlight"
            : lights == LightKit ? "light kit"
                                 : "spot light");
      std::printf("  %s: %s\n", what.c_str(), found.c_str());
      const bool expected = Contains(found, ExpectedWriter(lights) + " lighting: ") &&
        Contains(found, lights == HeadlightOnly ? ": headlight," : "lights") &&
        Contains(found, ExpectedViewPosition(lights)) && Contains(found, "] scaled");
      ok &= Report(what + ": the dialect VTK's rules give", expected);
      ok &= Report(what + ": terms scaled, nothing missing, no warning",
        mapper->GetLightingTermsScaled() && mapper->GetShaderDialectProblems().empty() &&
          !observer->GetWarning() && !observer->GetError());
    }
  }

  // Unshaded, under the light kit: VTK declares the lights but lights
  // nothing, so there is nothing to scale and nothing is missing.
  property->ShadeOff();
  for (int composite = 0; composite < 2; ++composite)
  {
    const std::string found = renderCase(composite, LightKit);
    std::printf("  unshaded: %s\n", found.c_str());
    ok &= Report(std::string(composite ? "composite" : "isosurface") +
        ", unshaded: coefficients unused, nothing missing, no warning",
      Contains(found, "coefficients unused") && mapper->GetShaderDialectProblems().empty() &&
        !observer->GetWarning() && !observer->GetError());
  }
  property->ShadeOn();

  // The fallbacks, on the light kit.
  mapper = newMapper();
  AddLights(renderer, LightKit);
  auto render = [&](bool compositeMode)
  {
    SetBlendMode(mapper, compositeMode);
    mapper->Modified(); // a new shader build, which detects again
    return RenderAndRead(window);
  };
  const auto isosurface = render(false);
  const auto compositePicture = render(true);
  mapper->GetOcclusionParameters()->SetAmbientOcclusion(false);
  mapper->GetOcclusionParameters()->SetShadowModeToNone();
  const auto compositeUnoccluded = render(true);
  mapper->GetOcclusionParameters()->SetAmbientOcclusion(true);
  mapper->GetOcclusionParameters()->SetShadowModeToSoft();

  struct Fallback
  {
    Dialect::Piece Piece;
    bool Composite;
    bool Error;
    double Tolerance; // mean, /255, against Expected
    const std::vector<unsigned char>* Expected;
  };
  const Fallback fallbacks[] = {
    { Dialect::LightingCoefficients, false, false, 1.0, &isosurface },
    { Dialect::LightingCoefficients, true, false, 1.0, &compositePicture },
    { Dialect::LightModel, false, false, 0.5, &isosurface },
    { Dialect::LightingNormals, false, false, 0.5, &isosurface },
    { Dialect::LightingViewPosition, false, false, 0.5, &isosurface },
    { Dialect::CompositeColor, true, false, 0.5, &compositeUnoccluded },
    { Dialect::Identifiers, false, true, -1.0, nullptr },
  };
  for (const Fallback& fallback : fallbacks)
  {
    Dialect::ForceFallback(fallback.Piece);
    observer->Clear();
    const auto picture = render(fallback.Composite);
    const std::string name = Dialect::GetPieceName(fallback.Piece);
    const std::string message =
      fallback.Error ? observer->GetErrorMessage() : observer->GetWarningMessage();
    const bool named = Contains(message, name) &&
      (fallback.Error ? observer->GetError() : observer->GetWarning() && !observer->GetError());
    const std::string what =
      std::string("fallback of ") + name + (fallback.Composite ? " (composite)" : " (isosurface)");
    ok &= Report(what + ": the " + (fallback.Error ? "error" : "warning") + " names it", named);
    if (fallback.Expected)
    {
      const double mean = ComparePictures(*fallback.Expected, picture).Mean;
      std::printf("    %.3f/255 from the expected picture\n", mean);
      ok &= Report(what + ": draws what the fallback promises", mean <= fallback.Tolerance);
      if (fallback.Piece == Dialect::LightingCoefficients)
      {
        ok &= Report(what + ": the terms are split", !mapper->GetLightingTermsScaled());
      }
    }
    else
    {
      ok &= Report(what + ": the injection is off", mapper->GetOcclusionInjectionFailed());
    }
    Dialect::ClearForcedFallbacks();
    render(fallback.Composite); // nothing missing again, for the next warning
  }
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 2, 0)
  // More lights than shadows are marched for: VTK 9.2+ draws them all, and
  // the mapper says whose visibility weighs the others.
  mapper = newMapper();
  SetBlendMode(mapper, false);
  renderer->RemoveAllLights();
  for (int l = 0; l < 17; ++l)
  {
    const double position[3] = { std::cos(0.37 * l), std::sin(0.37 * l), 0.5 };
    SceneLight(renderer, position, 0.05, 0.05, 0.05);
  }
  observer->Clear();
  window->Render();
  ok &= Report("17 lights: a warning that the first 16 weigh the others",
    observer->GetWarning() && Contains(observer->GetWarningMessage(), "the first 16 weigh"));
#endif
  return ok ? 0 : 1;
}
