// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// How occlusion and soft shadows attenuate VTK's lighting, against VTK's
// own lighting, in the composite and the isosurface blend modes, on the
// synthetic scene (its shapes at 110, air 0, solid 255) under a key light.
//
// The rule: with A = 1 - occlusion and V the shadows' visibility, a sample
// is lit A x ambient + A V x diffuse + V x specular, clamped after the
// attenuation, with VTK's own terms. The oracle takes each term from VTK
// with occlusion and shadows off and one coefficient of the material at a
// time (in composite mode that is VTK's own shader, untouched), and A and V
// from the mapper's occlusion-only and shadow-only outputs. It then predicts,
// pixel by pixel, the pictures with occlusion and shadows on: each term
// alone (A x ambient, A V x diffuse, V x specular) and a material whose
// terms add up past 1 on the lit faces (0.6, 0.8, 0.5), where only an
// attenuation before VTK's clamp is right. An opacity step at the isovalue
// makes the first sample in the surface end the ray, so a pixel is one
// lit sample.
//
// Tolerances, from 8-bit rounding: every input picture is off by up to half
// a level, so a product of two or three of them by up to 2 levels; the
// prediction must hold within 3 levels on at least 99% of the surface's
// pixels (composite rays that meet a partly opaque sample in the 0.2 under
// the isovalue mix two samples' terms and factors), with a mean error of
// at most 0.75 levels. NaN fails. The mapper must also report that it
// scaled VTK's terms (GetLightingTermsScaled) in both modes.

#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
using Picture = std::vector<unsigned char>;

Picture DrawMaterial(vtkRenderWindow* window, vtkVolumeProperty* property, double ambient,
  double diffuse, double specular)
{
  property->SetAmbient(ambient);
  property->SetDiffuse(diffuse);
  property->SetSpecular(specular);
  return vtkVarianceOcclusionTest::RenderAndRead(window);
}

// Observed against predicted over the surface's pixels: the mean error and
// the share of pixels whose worst channel is off by more than 3 levels.
struct Agreement
{
  double Mean = 0.0;
  double Off = 0.0;
};

template <typename Predict>
Agreement Compare(const Picture& observed, const std::vector<bool>& surface, Predict predict)
{
  Agreement agreement;
  size_t pixels = 0, off = 0;
  for (size_t p = 0; p < surface.size(); ++p)
  {
    if (!surface[p])
    {
      continue;
    }
    ++pixels;
    double worst = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      const double predicted = 255.0 * std::min(std::max(predict(3 * p + c), 0.0), 1.0);
      const double error = std::abs(observed[3 * p + c] - predicted);
      agreement.Mean += error;
      // Written to keep NaN: std::max(worst, NaN) would drop it.
      worst = error > worst || std::isnan(error) ? error : worst;
    }
    off += !(worst <= 3.0) ? 1 : 0;
  }
  agreement.Mean = pixels ? agreement.Mean / (3.0 * pixels) : std::nan("");
  agreement.Off = pixels ? double(off) / pixels : std::nan("");
  return agreement;
}
}

int TestVarianceOcclusionMapperLightingTerms(int, char*[])
{
  auto scene = vtkVarianceOcclusionTest::NewPaddedScene();
  vtkNew<vtkRenderWindow> window;
  window->SetSize(200, 200);
  window->SetMultiSamples(0);
  auto property = vtkVarianceOcclusionTest::MakeProperty(110.0, 0.0, 255.0);
  property->SetScalarOpacity(vtkVarianceOcclusionTest::NewIsovalueStep());
  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  mapper->SetInputConnection(scene->GetOutputPort());
  mapper->SetSampleDistance(0.01);
  mapper->AutoAdjustSampleDistancesOff();
  const double viewport[4] = { 0.0, 0.0, 1.0, 1.0 };
  auto renderer = vtkVarianceOcclusionTest::AddView(window, mapper, property, viewport);
  renderer->SetBackground(0.0, 0.0, 0.0);
  vtkVarianceOcclusionTest::SetSceneCamera(renderer);
  vtkVarianceOcclusionTest::AddKeyLight(renderer, -1.0, -0.6, 2.0);

  bool ok = true;
  for (const int blend : { vtkVolumeMapper::COMPOSITE_BLEND, vtkVolumeMapper::ISOSURFACE_BLEND })
  {
    const char* name = blend == vtkVolumeMapper::COMPOSITE_BLEND ? "composite" : "isosurface";
    mapper->SetBlendMode(blend);

    // VTK's terms, unattenuated.
    mapper->GetOcclusionParameters()->AmbientOcclusionOff();
    mapper->GetOcclusionParameters()->SetShadowModeToNone();
    const Picture ambient = DrawMaterial(window, property, 1.0, 0.0, 0.0);
    const Picture diffuse = DrawMaterial(window, property, 0.0, 1.0, 0.0);
    const Picture specular = DrawMaterial(window, property, 0.0, 0.0, 1.0);

    // The factors.
    mapper->GetOcclusionParameters()->AmbientOcclusionOn();
    mapper->GetOcclusionParameters()->SetShadowModeToSoft();
    mapper->SetOutputModeToOcclusionOnly();
    const Picture occlusionOnly = DrawMaterial(window, property, 0.6, 0.8, 0.5);
    mapper->SetOutputModeToShadowOnly();
    const Picture shadowOnly = DrawMaterial(window, property, 0.6, 0.8, 0.5);
    mapper->SetOutputModeToShaded();

    // Attenuated.
    const Picture attenuatedAmbient = DrawMaterial(window, property, 1.0, 0.0, 0.0);
    const Picture attenuatedDiffuse = DrawMaterial(window, property, 0.0, 1.0, 0.0);
    const Picture attenuatedSpecular = DrawMaterial(window, property, 0.0, 0.0, 1.0);
    const Picture combined = DrawMaterial(window, property, 0.6, 0.8, 0.5);
    const bool scaled = mapper->GetLightingTermsScaled();

    // The surface: where VTK's ambient term is drawn (the light's ambient
    // color is at least 0.65 in every channel).
    std::vector<bool> surface(ambient.size() / 3);
    size_t covered = 0, saturated = 0;
    for (size_t p = 0; p < surface.size(); ++p)
    {
      surface[p] = ambient[3 * p] > 100;
      covered += surface[p] ? 1 : 0;
      const double sum = 0.6 * ambient[3 * p] + 0.8 * diffuse[3 * p] + 0.5 * specular[3 * p];
      saturated += surface[p] && sum > 270.0 ? 1 : 0;
    }
    auto value = [](const Picture& picture, size_t i) { return picture[i] / 255.0; };
    auto factor = [](const Picture& picture, size_t i) { return picture[i - i % 3] / 255.0; };
    const Agreement a = Compare(attenuatedAmbient, surface,
      [&](size_t i) { return factor(occlusionOnly, i) * value(ambient, i); });
    const Agreement d = Compare(attenuatedDiffuse, surface,
      [&](size_t i)
      { return factor(occlusionOnly, i) * factor(shadowOnly, i) * value(diffuse, i); });
    const Agreement s = Compare(attenuatedSpecular, surface,
      [&](size_t i) { return factor(shadowOnly, i) * value(specular, i); });
    const Agreement all = Compare(combined, surface,
      [&](size_t i)
      {
        const double A = factor(occlusionOnly, i), V = factor(shadowOnly, i);
        return 0.6 * A * value(ambient, i) + 0.8 * A * V * value(diffuse, i) +
          0.5 * V * value(specular, i);
      });
    // The factors must do something, or the oracle proves nothing.
    double meanOcclusion = 0.0, meanShadow = 0.0;
    for (size_t p = 0; p < surface.size(); ++p)
    {
      meanOcclusion += surface[p] ? 1.0 - occlusionOnly[3 * p] / 255.0 : 0.0;
      meanShadow += surface[p] ? 1.0 - shadowOnly[3 * p] / 255.0 : 0.0;
    }
    meanOcclusion /= std::max<size_t>(covered, 1);
    meanShadow /= std::max<size_t>(covered, 1);

    bool modeOk =
      scaled && covered > 4000 && saturated > 100 && meanOcclusion > 0.02 && meanShadow > 0.02;
    for (const Agreement* agreement : { &a, &d, &s, &all })
    {
      modeOk = modeOk && agreement->Mean <= 0.75 && agreement->Off <= 0.01;
    }
    std::printf("%s: %zu surface pixels (%zu saturated), mean occlusion %.3f, mean shadow %.3f, "
                "terms scaled inside VTK's lighting: %s\n"
                "  A ambient: mean %.3f levels, %.2f%% off by > 3\n"
                "  A V diffuse: mean %.3f, %.2f%%\n"
                "  V specular: mean %.3f, %.2f%%\n"
                "  all three, clamped after: mean %.3f, %.2f%%\n"
                "  %s\n",
      name, covered, saturated, meanOcclusion, meanShadow, scaled ? "yes" : "no", a.Mean,
      100.0 * a.Off, d.Mean, 100.0 * d.Off, s.Mean, 100.0 * s.Off, all.Mean, 100.0 * all.Off,
      modeOk ? "ok" : "FAILED");
    ok = ok && modeOk;
  }
  return ok ? 0 : 1;
}
