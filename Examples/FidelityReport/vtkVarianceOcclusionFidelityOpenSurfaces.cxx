// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// The fidelity report's open-surface table: in the composite blend mode,
// do occlusion and soft shadows darken only what is occluded or shadowed?
//
// Per case (the DVR cases and headsq, shaded, with VTK's default lighting
// coefficients) the reference traces rays from each pixel's visible
// surface (where the composited alpha reaches 0.5): its ambient visibility,
// and its soft-shadow transmittance toward each light that faces the viewer
// (a direction with a component toward the camera: the light kit's key,
// fill and head lights; the headlight). A pixel is open where every one of
// those visibilities exceeds 0.9, occluded where the ambient one is under
// 0.6. The composited per-sample truth of the DVR table cannot say this: a
// sample inside a material is occluded by the material around it, so that
// an open opaque surface composites to a grey far under 0.9.
//
// The mapper then renders each candidate set of parameters with occlusion
// and soft shadows, and with both off (VTK's Phong lighting), under
// ParaView's light kit (vtkLightKit's defaults) and under a headlight. The
// table gives, per candidate and lighting, the mean luminance over the
// open pixels against Phong's (goal: within 10 %), and over the occluded
// ones (how much darkening is left where it belongs). The first candidate
// is the library's defaults. It writes <output>/open-<case>-<lighting>.png:
// Phong, the defaults, and the classes (open white, occluded grey).

#include "vtkVarianceOcclusionFidelityReport.h"

#include "vtkVarianceOcclusionReferenceRenderer.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkLightKit.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkRenderer.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>

namespace vtkVarianceOcclusionFidelity
{
namespace
{
using Parameters = vtkVarianceOcclusionParameters;

enum class Lighting
{
  LightKit,
  Headlight
};

const char* LightingName(Lighting lighting)
{
  return lighting == Lighting::LightKit ? "light kit" : "headlight";
}

void AddLights(vtkRenderer* renderer, Lighting lighting)
{
  if (lighting == Lighting::LightKit)
  {
    vtkNew<vtkLightKit> kit; // its defaults are ParaView's
    kit->AddLightsToRenderer(renderer);
    return;
  }
  vtkNew<vtkLight> light;
  light->SetLightTypeToHeadlight();
  renderer->AddLight(light);
}

/// The world directions toward the lights of the lighting that face the
/// viewer, as the camera places them.
std::vector<std::array<double, 3>> FrontLightDirections(vtkCamera* camera, Lighting lighting)
{
  vtkNew<vtkRenderer> renderer;
  renderer->GetActiveCamera()->DeepCopy(camera);
  AddLights(renderer, lighting);
  renderer->UpdateLightsGeometryToFollowCamera();
  double towardCamera[3];
  camera->GetDirectionOfProjection(towardCamera);
  vtkMath::MultiplyScalar(towardCamera, -1.0);
  std::vector<std::array<double, 3>> directions;
  vtkLightCollection* lights = renderer->GetLights();
  lights->InitTraversal();
  while (vtkLight* light = lights->GetNextItem())
  {
    std::array<double, 3> toLight;
    const double* position = light->GetTransformedPosition();
    const double* focalPoint = light->GetTransformedFocalPoint();
    for (int a = 0; a < 3; ++a)
    {
      toLight[a] = position[a] - focalPoint[a];
    }
    vtkMath::Normalize(toLight.data());
    if (vtkMath::Dot(toLight.data(), towardCamera) > 0.0)
    {
      directions.push_back(toLight);
    }
  }
  return directions;
}

/// The mapper's color picture under the lighting, as luminance per pixel
/// (Rec. 709 weights, over black).
bool RenderLuminance(vtkImageData* volume, vtkVolumeProperty* property, vtkCamera* camera, int size,
  Parameters* parameters, double sampleDistance, Lighting lighting, std::vector<float>& luminance,
  std::vector<unsigned char>& rgb)
{
  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  mapper->SetOcclusionParameters(parameters);
  rgb = RenderComposite(volume, property, camera, size, mapper, sampleDistance,
    [lighting](vtkRenderer* renderer) { AddLights(renderer, lighting); });
  luminance.assign(rgb.size() / 3, 0.0f);
  for (size_t p = 0; p < luminance.size(); ++p)
  {
    const unsigned char* c = &rgb[3 * p];
    luminance[p] = static_cast<float>((0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]) / 255.0);
  }
  return !rgb.empty();
}

/// The reference's visibilities at each pixel's visible surface: ambient,
/// and toward each direction; the composited alpha.
struct Truth
{
  std::vector<float> Alpha;
  std::vector<float> Ambient;
  std::vector<std::vector<float>> Lights; // per direction
  std::vector<std::array<double, 3>> Directions;
  double Step = 0.0;
};

Truth TraceTruth(const Options& options, vtkImageData* volume, vtkVolumeProperty* property,
  vtkCamera* camera, const std::vector<std::array<double, 3>>& directions)
{
  Truth truth;
  truth.Directions = directions;
  vtkNew<Parameters> parameters;
  parameters->DeepCopy(options.Defaults);
  parameters->SetShadowModeToSoft(); // over the light's area
  for (const auto& direction : directions)
  {
    auto reference =
      NewCompositeReference(volume, property, camera, parameters, options.DvrSize, options.Rays);
    // Only the visible surface's rays, which are always traced.
    reference->ComputeRayTracedOcclusionOff();
    reference->ComputeShadowVisibilityOff();
    reference->SetLightDirection(direction[0], direction[1], direction[2]);
    reference->Update();
    vtkImageData* image = reference->GetOutput();
    if (truth.Alpha.empty())
    {
      truth.Alpha = ArrayValues(image, "CompositeAlpha");
      truth.Ambient = ArrayValues(image, "CompositeSurfaceVisibility");
      truth.Step = reference->GetLastSampleDistance();
    }
    truth.Lights.push_back(ArrayValues(image, "CompositeSurfaceShadowVisibility"));
  }
  return truth;
}

/// A candidate set of parameters: the library's defaults with changes.
struct Candidate
{
  std::string Name;
  std::function<void(Parameters*)> Change;
};

std::vector<Candidate> Candidates()
{
  return {
    { "defaults", [](Parameters*) {} },
    { "occlusion only", [](Parameters* p) { p->SetShadowModeToNone(); } },
    { "soft shadows only", [](Parameters* p) { p->AmbientOcclusionOff(); } },
    { "per-sample effects", [](Parameters* p) { p->CompositeLayerEntryOcclusionOff(); } },
    { "opacity level 0.05", [](Parameters* p) { p->SetCompositeOpacityLevel(0.05); } },
    { "opacity level 0.25", [](Parameters* p) { p->SetCompositeOpacityLevel(0.25); } },
    { "opacity level 0.75", [](Parameters* p) { p->SetCompositeOpacityLevel(0.75); } },
    { "threshold SampleValue",
      [](Parameters* p)
      { p->SetCompositeThresholdMode(Parameters::CompositeThresholdSampleValue); } },
    { "model OpacityMap",
      [](Parameters* p) { p->SetCompositeOcclusionModel(Parameters::CompositeOpacityMap); } },
    // Less occlusion everywhere: brighter open surfaces, and occluded ones.
    { "occlusion strength 0.7", [](Parameters* p) { p->SetOcclusionStrength(0.7); } },
    { "estimator midpoint",
      [](Parameters* p) { p->SetOcclusionEstimator(Parameters::EstimatorFourMomentMidpoint); } },
    { "estimator Chebyshev",
      [](Parameters* p) { p->SetOcclusionEstimator(Parameters::EstimatorChebyshev); } },
    { "midpoint, level 0.75",
      [](Parameters* p)
      {
        p->SetOcclusionEstimator(Parameters::EstimatorFourMomentMidpoint);
        p->SetCompositeOpacityLevel(0.75);
      } },
  };
}

double MeanOver(const std::vector<float>& values, const std::vector<bool>& mask)
{
  double sum = 0.0;
  int n = 0;
  for (size_t p = 0; p < values.size(); ++p)
  {
    if (mask[p])
    {
      sum += values[p];
      ++n;
    }
  }
  return n ? sum / n : std::nan("");
}

bool WritePicture(
  const std::string& path, const std::vector<std::vector<unsigned char>>& panels, int size)
{
  vtkNew<vtkImageData> picture;
  const int count = static_cast<int>(panels.size());
  picture->SetDimensions(size * count, size, 1);
  picture->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* out = static_cast<unsigned char*>(picture->GetScalarPointer());
  for (int k = 0; k < count; ++k)
  {
    for (int j = 0; j < size; ++j)
    {
      for (int i = 0; i < size; ++i)
      {
        for (int c = 0; c < 3; ++c)
        {
          out[3 * ((static_cast<size_t>(j) * count + k) * size + i) + c] =
            panels[k][3 * (static_cast<size_t>(j) * size + i) + c];
        }
      }
    }
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(picture);
  writer->SetFileName(path.c_str());
  writer->Write();
  return writer->GetErrorCode() == 0;
}
} // namespace

int RunOpenSurfaceTable(const Options& options, bool gpu)
{
  std::vector<DvrCase> cases = DvrCases();
  cases.push_back({ "headsq", 400.0, 600.0, 1000.0, 1300.0 });
  const int size = options.DvrSize;
  std::printf("\nDVR open surfaces, %d x %d, %d rays per pixel: mean luminance "
              "with occlusion and soft shadows against Phong, over the pixels the rays call open "
              "(ambient and front lights' visibility > 0.9 at the visible surface, where the "
              "alpha reaches 0.5) and occluded (ambient visibility < 0.6 there)\n",
    size, size, options.Rays);
  if (!gpu)
  {
    std::printf("  skipped: the mapper needs a display\n");
    return 0;
  }
  const std::vector<Candidate> candidates = Candidates();
  const Lighting lightings[2] = { Lighting::LightKit, Lighting::Headlight };
  // Per lighting, candidate and case: the open and the occluded ratios.
  std::vector<std::string> names;
  std::vector<std::vector<std::array<double, 2>>> ratios[2];
  for (auto& perLighting : ratios)
  {
    perLighting.resize(candidates.size());
  }
  int failures = 0;
  for (const DvrCase& entry : cases)
  {
    vtkSmartPointer<vtkImageData> volume = LoadCase(entry.Name, options);
    if (!volume)
    {
      std::printf("  %-8s skipped: no data\n", entry.Name.c_str());
      continue;
    }
    auto property = BoneAndTissue(entry, volume);
    property->ShadeOn();
    vtkNew<vtkCamera> camera;
    FrameVolume(camera, volume);
    // The light kit's front lights include the headlight's direction.
    const Truth truth = TraceTruth(
      options, volume, property, camera, FrontLightDirections(camera, Lighting::LightKit));
    const std::vector<std::array<double, 3>> head =
      FrontLightDirections(camera, Lighting::Headlight);
    for (int l = 0; l < 2; ++l)
    {
      std::vector<bool> openMask(truth.Alpha.size()), occludedMask(truth.Alpha.size());
      int openPixels = 0, occludedPixels = 0;
      for (size_t p = 0; p < truth.Alpha.size(); ++p)
      {
        bool isOpen = truth.Alpha[p] >= 0.5f && truth.Ambient[p] > 0.9f;
        for (size_t d = 0; d < truth.Directions.size(); ++d)
        {
          const bool isHead = vtkMath::Dot(truth.Directions[d].data(), head[0].data()) > 0.999;
          if (lightings[l] == Lighting::LightKit || isHead)
          {
            isOpen = isOpen && truth.Lights[d][p] > 0.9f;
          }
        }
        openMask[p] = isOpen;
        occludedMask[p] = truth.Alpha[p] >= 0.5f && truth.Ambient[p] < 0.6f;
        openPixels += isOpen ? 1 : 0;
        occludedPixels += occludedMask[p] ? 1 : 0;
      }
      vtkNew<Parameters> phong;
      phong->DeepCopy(options.Defaults);
      phong->AmbientOcclusionOff();
      phong->SetShadowModeToNone();
      std::vector<float> phongLuminance, luminance;
      std::vector<unsigned char> phongRgb, rgb;
      if (!RenderLuminance(volume, property, camera, size, phong, truth.Step, lightings[l],
            phongLuminance, phongRgb))
      {
        ++failures;
        for (auto& perCandidate : ratios[l])
        {
          perCandidate.push_back({ std::nan(""), std::nan("") });
        }
        continue;
      }
      std::vector<std::vector<unsigned char>> panels = { phongRgb };
      const double phongOpen = MeanOver(phongLuminance, openMask);
      const double phongOccluded = MeanOver(phongLuminance, occludedMask);
      std::printf("  %-8s %-10s %5d open and %5d occluded pixels of %zu\n", entry.Name.c_str(),
        LightingName(lightings[l]), openPixels, occludedPixels, truth.Alpha.size());
      if (l == 0)
      {
        names.push_back(entry.Name);
      }
      for (size_t c = 0; c < candidates.size(); ++c)
      {
        vtkNew<Parameters> parameters;
        parameters->DeepCopy(options.Defaults);
        parameters->AmbientOcclusionOn();
        parameters->SetShadowModeToSoft();
        candidates[c].Change(parameters);
        if (!RenderLuminance(
              volume, property, camera, size, parameters, truth.Step, lightings[l], luminance, rgb))
        {
          ++failures;
          ratios[l][c].push_back({ std::nan(""), std::nan("") });
          continue;
        }
        if (c == 0)
        {
          panels.push_back(rgb);
        }
        ratios[l][c].push_back({ MeanOver(luminance, openMask) / phongOpen,
          MeanOver(luminance, occludedMask) / phongOccluded });
      }
      // The open pixels white, the occluded grey, the rest black.
      std::vector<unsigned char> classes(3 * openMask.size(), 0);
      for (size_t p = 0; p < openMask.size(); ++p)
      {
        const unsigned char v = openMask[p] ? 255 : occludedMask[p] ? 96 : 0;
        classes[3 * p] = classes[3 * p + 1] = classes[3 * p + 2] = v;
      }
      panels.push_back(classes);
      const std::string png = options.OutputDirectory + "/open-" + entry.Name + "-" +
        (lightings[l] == Lighting::LightKit ? "kit" : "headlight") + ".png";
      if (!WritePicture(png, panels, size))
      {
        std::fprintf(stderr, "Cannot write %s.\n", png.c_str());
        ++failures;
      }
    }
  }
  // Per lighting: a row per candidate, open and occluded ratios per case.
  for (int l = 0; l < 2; ++l)
  {
    std::printf("  %s: luminance against Phong, open / occluded\n  %-22s",
      LightingName(lightings[l]), "candidate");
    for (const std::string& name : names)
    {
      std::printf(" %13s", name.c_str());
    }
    std::printf(" %13s\n", "median");
    for (size_t c = 0; c < candidates.size(); ++c)
    {
      std::printf("  %-22s", candidates[c].Name.c_str());
      std::vector<double> open, occluded;
      for (const auto& ratio : ratios[l][c])
      {
        std::printf("   %5.3f %5.3f", ratio[0], ratio[1]);
        if (std::isfinite(ratio[0]))
        {
          open.push_back(ratio[0]);
        }
        if (std::isfinite(ratio[1]))
        {
          occluded.push_back(ratio[1]);
        }
      }
      const double medianOpen = Median(open);
      std::printf("   %5.3f %5.3f%s\n", medianOpen, Median(occluded),
        c == 0 ? (std::abs(medianOpen - 1.0) <= 0.1 ? "  (goal: open within 10 %: met)"
                                                    : "  (goal: open within 10 %: not met)")
               : "");
    }
  }
  return failures;
}
} // namespace vtkVarianceOcclusionFidelity
