// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// The engine CT of ../shared/data (volvis.org, General Electric; the paper's
// "Engine" data set) at isovalue 80: Phong only (top left), ambient
// occlusion (top right), occlusion only (bottom left) and occlusion with
// soft shadows (bottom right). Skipped when the data folder is missing.
// A correct picture: the two cylinders' metal; with occlusion the bores,
// the ribs' roots and the inner corners darken while outer faces keep their
// Phong brightness; the occlusion-only view is white on open faces.
// Checked besides the baseline: occlusion never brightens a pixel, and the
// mean occlusion on the surface lies in (0.05, 0.6): an occlusion that is
// everywhere 0 or everywhere 1 fails.

#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkMetaImageReader.h"
#include "vtkNew.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cstdio>

int TestVarianceOcclusionMapperEngine(int argc, char* argv[])
{
  const std::string data = vtkVarianceOcclusionTest::DataDirectory();
  if (data.empty())
  {
    std::printf("../shared/data is missing: skipped\n");
    return 125;
  }
  vtkNew<vtkMetaImageReader> reader;
  reader->SetFileName((data + "/engine.mha").c_str());
  reader->Update();
  vtkNew<vtkVarianceOcclusionMap> map;
  vtkNew<vtkRenderWindow> window;
  window->SetSize(300, 300);
  window->SetMultiSamples(0);
  auto property = vtkVarianceOcclusionTest::MakeProperty(80.0, 0.0, 255.0);
  vtkVarianceOcclusionTest::FourViews views(window, reader, map, property, 0.5);
  auto& mappers = views.Mappers;
  for (auto& renderer : views.Renderers)
  {
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetFocalPoint(127.5, 127.5, 63.5);
    camera->SetPosition(127.5 - 300.0, 127.5 - 420.0, 63.5 + 330.0);
    camera->SetViewUp(0.0, 0.0, 1.0);
    renderer->ResetCamera();
    camera->Zoom(1.25);
    vtkVarianceOcclusionTest::AddKeyLight(renderer, -0.8, -1.0, 1.6);
  }
  mappers[0]->GetOcclusionParameters()->AmbientOcclusionOff();
  mappers[2]->SetOutputModeToOcclusionOnly();
  mappers[3]->GetOcclusionParameters()->SetShadowModeToSoft();
  window->Render();

  int size[2];
  std::vector<unsigned char> pixels = vtkVarianceOcclusionTest::ReadPixels(window, size);
  const int half = size[0] / 2, rows = size[1] / 2;
  int brighter = 0, surface = 0;
  double occlusion = 0.0;
  for (int j = 0; j < rows; ++j)
  {
    for (int i = 0; i < half; ++i)
    {
      const unsigned char* phong = &pixels[3 * ((j + rows) * size[0] + i)];
      const unsigned char* ao = &pixels[3 * ((j + rows) * size[0] + i + half)];
      const unsigned char* only = &pixels[3 * (j * size[0] + i)];
      if (only[0] != only[1] || only[1] != only[2])
      {
        continue; // background
      }
      ++surface;
      brighter += (ao[0] > phong[0] + 1) ? 1 : 0;
      occlusion += 1.0 - only[0] / 255.0;
    }
  }
  const double mean = surface ? occlusion / surface : 0.0;
  std::printf("engine: %d surface pixels, AO brighter than Phong: %d, mean occlusion %.3f, map "
              "builds %d\n",
    surface, brighter, mean, map->GetNumberOfBuilds());
  const bool ok = surface > 2000 && brighter == 0 && mean > 0.05 && mean < 0.6;
  const int result = vtkRegressionTestImageThreshold(window, 0.05);
  return (ok && result != vtkRegressionTester::FAILED) ? 0 : 1;
}
