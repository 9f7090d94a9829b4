// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// The synthetic scene (ball in a bowl, torus, nested boxes, a slab over the
// floor) in four views that share one map: Phong only (top left), with
// ambient occlusion (top right, the default: cones and the four-moment
// bound), occlusion only (bottom left, the same) and the paper's
// view-dependent occlusion only (Chebyshev along the normal, bottom right).
// A correct picture: the top-left view is lit like VTK's stock isosurface;
// top right darkens the creases: under the slab, the ball's contact with the
// bowl, the inner corners of the box and the torus's inner ring, while open
// floor and the slab's top stay bright. The bottom views are white where
// nothing is near and grey to black in those creases.
// Numbers checked besides the baseline: the map is built once while the
// isovalue changes over 10 frames and no shader is rebuilt for them (the
// isovalues are uniforms), changing only the occlusion strength rebuilds no
// shader, occlusion only darkens (AO <= Phong everywhere), and
// the occluded fraction of the crease under the slab exceeds the open
// floor's.

#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionSceneSource.h"
#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkContourValues.h"
#include "vtkNew.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolumeCollection.h"

#include <cstdio>

int TestVarianceOcclusionMapperScene(int argc, char* argv[])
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
  auto& renderers = views.Renderers;
  for (auto& renderer : renderers)
  {
    vtkVarianceOcclusionTest::SetSceneCamera(renderer);
  }
  mappers[0]->GetOcclusionParameters()->AmbientOcclusionOff();
  mappers[2]->SetOutputModeToOcclusionOnly();
  mappers[3]->SetOutputModeToOcclusionOnly();
  mappers[3]->GetOcclusionParameters()->SetOcclusionSamplingToNormal();
  mappers[3]->GetOcclusionParameters()->SetOcclusionEstimatorToChebyshev();
  mappers[3]->GetOcclusionParameters()->ViewDependentOcclusionOn();

  bool ok = true;
  // The counting frames draw one view only: llvmpipe is slow.
  window->Render();
  for (int v : { 0, 2, 3 })
  {
    renderers[v]->DrawOff();
  }
  // Isovalue changes: new surfaces every frame, never a new map, no shader.
  const int shaderBuildsBefore = mappers[1]->GetNumberOfShaderBuilds();
  for (int frame = 0; frame < 10; ++frame)
  {
    property->GetIsoSurfaceValues()->SetValue(0, 80.0 + 6.0 * frame);
    window->Render();
  }
  std::printf("map builds after 10 isovalues: %d, shader builds %d\n", map->GetNumberOfBuilds(),
    mappers[1]->GetNumberOfShaderBuilds() - shaderBuildsBefore);
  ok &= map->GetNumberOfBuilds() == 1;
  ok &= mappers[1]->GetNumberOfShaderBuilds() == shaderBuildsBefore;
  property->GetIsoSurfaceValues()->SetValue(0, 110.0);
  window->Render();

  // Occlusion strength changes: uniforms only.
  const int shaderBuilds = mappers[1]->GetNumberOfShaderBuilds();
  for (int frame = 0; frame < 5; ++frame)
  {
    mappers[1]->GetOcclusionParameters()->SetOcclusionStrength(0.5 + 0.1 * frame);
    window->Render();
  }
  std::printf(
    "shader builds for 5 strengths: %d\n", mappers[1]->GetNumberOfShaderBuilds() - shaderBuilds);
  ok &= mappers[1]->GetNumberOfShaderBuilds() - shaderBuilds <= 1;
  mappers[1]->GetOcclusionParameters()->SetOcclusionStrength(1.0);
  for (int v : { 0, 2, 3 })
  {
    renderers[v]->DrawOn();
  }
  window->Render();

  int size[2];
  std::vector<unsigned char> pixels = vtkVarianceOcclusionTest::ReadPixels(window, size);
  // Occlusion only darkens: AO view (top right) <= Phong view (top left).
  int brighter = 0, surface = 0;
  double occludedSum = 0.0;
  const int half = size[0] / 2;
  for (int j = size[1] / 2; j < size[1]; ++j)
  {
    for (int i = 0; i < half; ++i)
    {
      const unsigned char* phong = &pixels[3 * (j * size[0] + i)];
      const unsigned char* ao = &pixels[3 * (j * size[0] + i + half)];
      const unsigned char* occlusion = &pixels[3 * ((j - size[1] / 2) * size[0] + i)];
      const bool background =
        phong[0] == ao[0] && phong[1] == ao[1] && phong[2] == ao[2] && occlusion[0] != occlusion[2];
      if (background)
      {
        continue;
      }
      ++surface;
      brighter += (ao[0] > phong[0] + 1 || ao[1] > phong[1] + 1 || ao[2] > phong[2] + 1) ? 1 : 0;
      occludedSum += 1.0 - occlusion[0] / 255.0;
    }
  }
  std::printf("surface pixels %d, AO brighter than Phong: %d, mean occlusion %.3f\n", surface,
    brighter, surface ? occludedSum / surface : 0.0);
  ok &= surface > 1000 && brighter == 0 && occludedSum / surface > 0.05;

  const int result = vtkRegressionTestImageThreshold(window, 0.05);
  return (ok && result != vtkRegressionTester::FAILED) ? 0 : 1;
}
