// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// Shadows on the synthetic scene, lit by one scene light from the upper
// left: Phong only (top left), hard shadows (top right), soft shadows
// (bottom left), and ambient occlusion with soft shadows (bottom right), the
// combination of the paper's Figure 10.
// A correct picture: the slab, the post, the bowl and the box cast shadows
// onto the floor away from the light; hard-edged at top right, with
// penumbrae widening away from the caster at bottom left; at bottom right
// the creases darken as well. The shadow oracles themselves are in
// TestVarianceOcclusionMapperShadows; this test keeps the look from
// drifting, and checks that shadows only darken.

#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionSceneSource.h"
#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkNew.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cstdio>

int TestVarianceOcclusionMapperSceneShadows(int argc, char* argv[])
{
  vtkNew<vtkVarianceOcclusionSceneSource> scene;
  scene->SetResolution(96);
  vtkNew<vtkVarianceOcclusionMap> map;
  vtkNew<vtkRenderWindow> window;
  window->SetSize(300, 300);
  window->SetMultiSamples(0);
  auto property = vtkVarianceOcclusionTest::MakeProperty(110.0, 0.0, 255.0);
  vtkVarianceOcclusionTest::FourViews views(window, scene, map, property, 0.01);
  auto& mappers = views.Mappers;
  for (auto& mapper : mappers)
  {
    mapper->GetOcclusionParameters()->AmbientOcclusionOff();
  }
  for (auto& renderer : views.Renderers)
  {
    vtkVarianceOcclusionTest::SetSceneCamera(renderer);
    vtkVarianceOcclusionTest::AddKeyLight(renderer, -1.0, -0.6, 2.0);
  }
  mappers[1]->GetOcclusionParameters()->SetShadowModeToHard();
  mappers[2]->GetOcclusionParameters()->SetShadowModeToSoft();
  mappers[3]->GetOcclusionParameters()->SetShadowModeToSoft();
  mappers[3]->GetOcclusionParameters()->AmbientOcclusionOn();
  window->Render();

  int size[2];
  std::vector<unsigned char> pixels = vtkVarianceOcclusionTest::ReadPixels(window, size);
  // Shadows only remove light: no view is brighter than Phong anywhere.
  const int half = size[0] / 2, rows = size[1] / 2;
  int brighter = 0, darker = 0;
  for (int j = 0; j < rows; ++j)
  {
    for (int i = 0; i < half; ++i)
    {
      const unsigned char* phong = &pixels[3 * ((j + rows) * size[0] + i)];
      const unsigned char* others[3] = { &pixels[3 * ((j + rows) * size[0] + i + half)],
        &pixels[3 * (j * size[0] + i)], &pixels[3 * (j * size[0] + i + half)] };
      for (const unsigned char* other : others)
      {
        brighter += (other[0] > phong[0] + 1 || other[1] > phong[1] + 1) ? 1 : 0;
        darker += (other[0] + 8 < phong[0]) ? 1 : 0;
      }
    }
  }
  std::printf("pixels brighter than Phong: %d, visibly darker: %d\n", brighter, darker);
  // A handful of silhouette pixels round differently between views (4 of
  // 67500 comparisons measured); a shadow that brightened would show in
  // thousands.
  const bool ok = brighter <= 20 && darker > 1000;
  const int result = vtkRegressionTestImageThreshold(window, 0.05);
  return (ok && result != vtkRegressionTester::FAILED) ? 0 : 1;
}
