// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// Translucent isosurfaces with occlusion and shadows: the crossings that do
// not end a ray are shaded after the ray loop, and their colors composited
// by the weights the loop kept (vtkVarianceOcclusionRayLoop.glsl).
//
// Each case is drawn in colour (red at 60, blue at 110) and in the
// occlusion-only or shadow-only output.
//
// The oracle is front-to-back compositing itself, not the shader's
// formulas. The scene is a bumpy terrain (solid 255 below a height field,
// air 0 above, a smooth step between them) seen straight down through a
// parallel camera, so that every ray that meets it crosses 60 once and
// then 110. Its hills shade its valleys and cast shadows. With 60
// at opacity a and 110 opaque, its pixel in the occlusion-only output is
//   a (1 - occlusion at the 60 crossing) + (1 - a) (1 - occlusion at 110),
// and the two terms are what the mapper draws with 60 alone, opaque (A),
// and with 110 alone (B): the same samples, crossings and estimates. So on
// the pixels B covers, the picture must be a A + (1 - a) B within the
// rounding of three 8-bit pictures: mean at most 0.5/255, and at most 0.5%
// of pixels off by more than 2/255 (a deferred crossing shaded at the wrong
// place, its weight lost or its isovalue taken from another crossing is
// several times that over most of the picture). The same for the shadow-only output with
// soft shadows from a key light, where the terms are the lights'
// visibility. Each colored picture must also differ from the opaque one
// (B) by more than 1/255: a mapper that drew 60 as if it were not there
// would otherwise pass where A and B are alike, as they are in the grey
// outputs (the two surfaces are 1.4 voxels apart).

#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
const double Translucent = 60.0;
const double Opaque = 110.0;
const double Alpha = 0.4;

/// Solid below z = h(x, y) on [-1, 1]^2 x [-0.75, 0.75], a logistic step
/// 0.05 wide from 255 to 0 across it, on 64 x 64 x 48 points.
vtkSmartPointer<vtkImageData> NewTerrain()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  const int n[3] = { 64, 64, 48 };
  image->SetDimensions(n[0], n[1], n[2]);
  image->SetOrigin(-1.0, -1.0, -0.75);
  image->SetSpacing(2.0 / (n[0] - 1), 2.0 / (n[1] - 1), 1.5 / (n[2] - 1));
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfTuples(n[0] * n[1] * n[2]);
  vtkIdType t = 0;
  for (int k = 0; k < n[2]; ++k)
  {
    for (int j = 0; j < n[1]; ++j)
    {
      for (int i = 0; i < n[0]; ++i, ++t)
      {
        double p[3];
        image->GetPoint(t, p);
        const double h =
          0.25 * std::sin(2.5 * p[0]) * std::cos(2.5 * p[1]) + 0.1 * std::sin(5.0 * p[0] + 1.0);
        values->SetValue(t, static_cast<float>(255.0 / (1.0 + std::exp((p[2] - h) / 0.05))));
      }
    }
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

/// Renders with the given isovalues, each with the given opacity.
std::vector<unsigned char> Draw(vtkRenderWindow* window, vtkVolumeProperty* property,
  const std::vector<double>& isovalues, const std::vector<double>& opacities)
{
  vtkNew<vtkPiecewiseFunction> opacity;
  property->GetIsoSurfaceValues()->SetNumberOfContours(0);
  for (size_t i = 0; i < isovalues.size(); ++i)
  {
    property->GetIsoSurfaceValues()->SetValue(static_cast<int>(i), isovalues[i]);
    opacity->AddPoint(isovalues[i] - 2.0, opacities[i]);
    opacity->AddPoint(isovalues[i] + 2.0, opacities[i]);
  }
  property->SetScalarOpacity(opacity);
  return vtkVarianceOcclusionTest::RenderAndRead(window);
}

bool Check(const char* name, vtkRenderWindow* window, vtkVolumeProperty* property, bool colored)
{
  const auto front = Draw(window, property, { Translucent }, { 1.0 });
  const auto back = Draw(window, property, { Opaque }, { 1.0 });
  const auto both = Draw(window, property, { Translucent, Opaque }, { Alpha, 1.0 });
  // The covered pixels: B's, drawn over a black background (its values are
  // 1 - occlusion or a visibility, above 0 wherever the surface is).
  std::vector<unsigned char> expected, drawn, opaque;
  for (size_t p = 0; p + 2 < back.size(); p += 3)
  {
    if (back[p] + back[p + 1] + back[p + 2] == 0)
    {
      continue;
    }
    for (int c = 0; c < 3; ++c)
    {
      const double value = Alpha * front[p + c] + (1.0 - Alpha) * back[p + c];
      expected.push_back(static_cast<unsigned char>(std::lround(value)));
      drawn.push_back(both[p + c]);
      opaque.push_back(back[p + c]);
    }
  }
  const auto d = vtkVarianceOcclusionTest::ComparePictures(expected, drawn, 2);
  const auto fromOpaque = vtkVarianceOcclusionTest::ComparePictures(opaque, drawn, 2);
  // Written to fail on NaN (an empty mask or picture).
  const bool ok = d.Mean <= 0.5 && d.Off <= 0.005 && (!colored || fromOpaque.Mean > 1.0) &&
    expected.size() * 10 >= back.size();
  std::printf("%s: %zu covered pixels; against a A + (1 - a) B: mean %.3f/255, %.2f%% off by "
              "more than 2/255; from B alone: mean %.3f/255: %s\n",
    name, expected.size() / 3, d.Mean, 100.0 * d.Off, fromOpaque.Mean, ok ? "ok" : "FAILED");
  return ok;
}
}

int TestVarianceOcclusionMapperTranslucentCrossings(int, char*[])
{
  auto terrain = NewTerrain();
  vtkNew<vtkRenderWindow> window;
  window->SetSize(200, 200);
  window->SetMultiSamples(0);
  auto property = vtkVarianceOcclusionTest::MakeProperty(Opaque, 0.0, 255.0);
  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  mapper->SetInputData(terrain);
  mapper->SetBlendModeToIsoSurface();
  mapper->SetSampleDistance(0.01);
  mapper->AutoAdjustSampleDistancesOff();
  const double viewport[4] = { 0.0, 0.0, 1.0, 1.0 };
  auto renderer = vtkVarianceOcclusionTest::AddView(window, mapper, property, viewport);
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->GetActiveCamera()->ParallelProjectionOn();
  renderer->ResetCamera();
  vtkVarianceOcclusionTest::AddKeyLight(renderer, -1.0, 1.0, 1.0);

  // Red at 60, blue at 110: the two terms differ in every pixel.
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.9, 0.3, 0.2);
  color->AddRGBPoint(80.0, 0.9, 0.3, 0.2);
  color->AddRGBPoint(90.0, 0.2, 0.5, 0.9);
  color->AddRGBPoint(255.0, 0.2, 0.5, 0.9);
  property->SetColor(color);

  vtkVarianceOcclusionParameters* parameters = mapper->GetOcclusionParameters();
  parameters->AmbientOcclusionOn();
  parameters->SetShadowModeToNone();
  bool ok = Check("occlusion", window, property, true);
  mapper->SetOutputModeToOcclusionOnly();
  ok = Check("occlusion only", window, property, false) && ok;
  mapper->SetOutputModeToShaded();
  parameters->AmbientOcclusionOff();
  parameters->SetShadowModeToSoft();
  ok = Check("soft shadows", window, property, true) && ok;
  mapper->SetOutputModeToShadowOnly();
  ok = Check("shadows only", window, property, false) && ok;
  return ok ? 0 : 1;
}
