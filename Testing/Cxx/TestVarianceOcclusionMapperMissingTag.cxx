// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// A VTK whose ray-casting template lacks a tag the injection needs: here the
// volume's shader property removes //VTK::Shading::Exit before the mapper
// sees the shader, as a different template would. The mapper must say so,
// naming the tag, through its own error event, and then draw exactly what
// the stock mapper draws with the same shader property, on the failing
// frame (its isovalues restored) and after it (mean difference at most
// 0.5/255 over the picture; a silently broken shader draws nothing or a
// surface at the wrong isovalue).

#include "vtkVarianceOcclusionTestDropInScenes.h"
#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkNew.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShaderProperty.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace
{
using vtkVarianceOcclusionTest::RenderAndRead;

double MeanDifference(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b)
{
  return vtkVarianceOcclusionTest::ComparePictures(a, b).Mean;
}
}

int TestVarianceOcclusionMapperMissingTag(int, char*[])
{
  using namespace vtkVarianceOcclusionDropIn;
  vtkNew<vtkRenderWindow> window;
  window->SetSize(160, 160);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  Headlight(renderer);
  auto image = Wavelet();
  auto property = IsoProperty({ 150.0 }, { 1.0 });

  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> stock;
  vtkNew<vtkVarianceOcclusionVolumeMapper> ours;
  vtkVolume* volume = AddVolume(renderer, stock, image, property);
  stock->SetBlendModeToIsoSurface();
  ours->SetBlendModeToIsoSurface();
  ours->SetInputData(image);
  ours->SetSampleDistance(0.5);
  ours->AutoAdjustSampleDistancesOff();
  volume->GetShaderProperty()->AddFragmentShaderReplacement(
    "//VTK::Shading::Exit", true, "", false);
  ThreeQuarterCamera(renderer);
  const auto reference = RenderAndRead(window);

  vtkNew<vtkTest::ErrorObserver> errors;
  ours->AddObserver(vtkCommand::ErrorEvent, errors);
  volume->SetMapper(ours);
  const auto failing = RenderAndRead(window);
  const bool named = errors->GetError() &&
    errors->GetErrorMessage().find("//VTK::Shading::Exit") != std::string::npos;
  const auto after = RenderAndRead(window);
  const double first = MeanDifference(reference, failing);
  const double second = MeanDifference(reference, after);
  const bool ok = named && ours->GetOcclusionInjectionFailed() && first <= 0.5 && second <= 0.5;
  std::printf(
    "error names the tag: %s; failing frame %.3f/255, next frame %.3f/255 from stock: %s\n",
    named ? "yes" : "no", first, second, ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
