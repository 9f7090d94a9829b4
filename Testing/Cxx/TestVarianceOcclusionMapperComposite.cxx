// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// Direct volume rendering with occlusion (the paper's Figure 11) on the
// engine and foot CTs of ../shared/data, with a bone-and-tissue transfer
// function: translucent tissue (engine: the lighter metal 60-100; foot: skin
// 30-60) around opaque bone (engine: the dense parts 150-190; foot: bone
// 90-150). Four views per scan: DVR with VTK's shading only (top left), with
// ambient occlusion (top right), occlusion only (bottom left), occlusion and
// soft shadows (bottom right). Skipped when the data folder is missing.
// A correct picture: the same DVR in the four views, darkened in the
// engine's bores and between its ribs, in the foot between the bones and
// the toes, where the tissue folds; the occlusion-only view is white where
// the material is open to the sky and grey in those crevices.
// Checked besides the baseline: occlusion never brightens a pixel (the
// shading-only view against the occlusion view), the mean darkening over
// the drawn pixels lies in (0.5, 60)/255 (an occlusion that does nothing,
// or darkens everything, fails), and no pixel turns black (a NaN) where
// the shading-only view is lit. TestVarianceOcclusionMapperCompositeFoot
// runs the foot through the same code.

#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkMetaImageReader.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTesting.h"

#include <cstdio>
#include <string>

namespace
{
// A bone-and-tissue transfer function: tissue in [tissueLow, tissueHigh] at
// opacity tissueOpacity, bone from boneLow up, opaque enough to end rays.
vtkSmartPointer<vtkVolumeProperty> BoneAndTissue(
  double tissueLow, double tissueHigh, double boneLow, double boneHigh, double tissueOpacity)
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(tissueLow, 0.75, 0.45, 0.35);
  color->AddRGBPoint(tissueHigh, 0.9, 0.6, 0.5);
  color->AddRGBPoint(boneLow, 0.95, 0.92, 0.85);
  color->AddRGBPoint(boneHigh, 1.0, 1.0, 0.95);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(tissueLow - 0.5 * (tissueHigh - tissueLow), 0.0);
  opacity->AddPoint(tissueLow, tissueOpacity);
  opacity->AddPoint(tissueHigh, tissueOpacity);
  opacity->AddPoint(0.5 * (tissueHigh + boneLow), 0.5 * tissueOpacity);
  opacity->AddPoint(boneLow, 0.6);
  opacity->AddPoint(boneHigh, 0.9);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  property->ShadeOn();
  property->SetAmbient(0.3);
  property->SetDiffuse(0.7);
  property->SetSpecular(0.2);
  property->SetSpecularPower(20.0);
  return property;
}
}

int vtkVarianceOcclusionRunCompositeScan(const std::string& scan, int argc, char* argv[]);

int TestVarianceOcclusionMapperComposite(int argc, char* argv[])
{
  return vtkVarianceOcclusionRunCompositeScan("engine", argc, argv);
}

int vtkVarianceOcclusionRunCompositeScan(const std::string& scan, int argc, char* argv[])
{
  const std::string data = vtkVarianceOcclusionTest::DataDirectory();
  if (data.empty())
  {
    std::printf("../shared/data is missing: skipped\n");
    return 125;
  }
  const bool engine = scan == "engine";
  vtkNew<vtkMetaImageReader> reader;
  reader->SetFileName((data + "/" + scan + ".mha").c_str());
  reader->Update();
  auto property = engine ? BoneAndTissue(60.0, 100.0, 150.0, 190.0, 0.04)
                         : BoneAndTissue(30.0, 60.0, 90.0, 150.0, 0.03);
  vtkNew<vtkVarianceOcclusionMap> map;
  vtkNew<vtkRenderWindow> window;
  window->SetSize(300, 300);
  window->SetMultiSamples(0);
  vtkVarianceOcclusionTest::FourViews views(window, reader, map, property, 0.5);
  auto& mappers = views.Mappers;
  double center[3];
  reader->GetOutput()->GetCenter(center);
  for (auto& renderer : views.Renderers)
  {
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetFocalPoint(center);
    if (engine)
    {
      camera->SetPosition(center[0] - 300.0, center[1] - 420.0, center[2] + 330.0);
    }
    else
    {
      camera->SetPosition(center[0] + 350.0, center[1] - 250.0, center[2] + 250.0);
    }
    camera->SetViewUp(0.0, 0.0, 1.0);
    renderer->ResetCamera();
    camera->Zoom(1.25);
    vtkVarianceOcclusionTest::AddKeyLight(renderer, -0.8, -1.0, 1.6);
  }
  for (auto& mapper : mappers)
  {
    mapper->SetBlendModeToComposite();
  }
  mappers[0]->GetOcclusionParameters()->AmbientOcclusionOff();
  mappers[2]->SetOutputModeToOcclusionOnly();
  mappers[3]->GetOcclusionParameters()->SetShadowModeToSoft();
  window->Render();

  int size[2];
  std::vector<unsigned char> pixels = vtkVarianceOcclusionTest::ReadPixels(window, size);
  const int half = size[0] / 2, rows = size[1] / 2;
  int brighter = 0, drawn = 0, black = 0;
  double darkening = 0.0;
  // The background, as the views clear it.
  const int background[3] = { 51, 64, 77 };
  for (int j = 0; j < rows; ++j)
  {
    for (int i = 0; i < half; ++i)
    {
      const unsigned char* shaded = &pixels[3 * ((j + rows) * size[0] + i)];
      const unsigned char* ao = &pixels[3 * ((j + rows) * size[0] + i + half)];
      const unsigned char* only = &pixels[3 * (j * size[0] + i)];
      bool isBackground = true;
      for (int c = 0; c < 3; ++c)
      {
        isBackground = isBackground && std::abs(shaded[c] - background[c]) <= 2;
      }
      if (isBackground)
      {
        continue;
      }
      ++drawn;
      for (int c = 0; c < 3; ++c)
      {
        brighter += ao[c] > shaded[c] + 1 ? 1 : 0;
      }
      black += (ao[0] + ao[1] + ao[2] == 0 && shaded[0] + shaded[1] + shaded[2] > 30) ? 1 : 0;
      darkening += (shaded[0] + shaded[1] + shaded[2] - ao[0] - ao[1] - ao[2]) / 3.0;
      black += (only[0] + only[1] + only[2] == 0) ? 1 : 0;
    }
  }
  const double mean = drawn ? darkening / drawn : std::nan("");
  std::printf("%s: %d drawn pixels, channels brighter with occlusion: %d, black: %d, mean "
              "darkening %.2f/255, map builds %d\n",
    scan.c_str(), drawn, brighter, black, mean, map->GetNumberOfBuilds());
  // Written to fail on NaN: !(x > a) is true for NaN.
  const bool ok = drawn > 2000 && brighter == 0 && black == 0 && mean > 0.5 && mean < 60.0;
  const int result = vtkRegressionTestImageThreshold(window, 0.05);
  return (ok && result != vtkRegressionTester::FAILED) ? 0 : 1;
}
