// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// The analytic cases of the map (vtkVarianceOcclusionTestHalfSpace.h: a
// half-space's M1 is the Gaussian CDF of the level's sigma, which a sigma
// 10% off fails; vtkVarianceOcclusionTestBimodal.h: Chebyshev's bound is
// exact on two-valued data, to 1e-4) on levels built by
// vtkVarianceOcclusionGPUMapBuilder and read back from its textures into
// images laid out like the CPU map's levels. Same cases and tolerances as
// TestVarianceOcclusionMapHalfSpace and TestVarianceOcclusionMapBimodal.

#include "vtkVarianceOcclusionGPUMapBuilder.h"
#include "vtkVarianceOcclusionTestBimodal.h"
#include "vtkVarianceOcclusionTestHalfSpace.h"
#include "vtkVarianceOcclusionTestLevels.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cstdio>

int TestVarianceOcclusionGPUMapAnalytic(int, char*[])
{
  vtkNew<vtkRenderWindow> renderWindow;
  vtkNew<vtkRenderer> renderer;
  renderWindow->AddRenderer(renderer);
  renderWindow->SetSize(32, 32);
  renderWindow->Render();
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderWindow);
  if (!window)
  {
    std::printf("FAIL: no OpenGL render window\n");
    return EXIT_FAILURE;
  }
  vtkNew<vtkVarianceOcclusionGPUMapBuilder> builder;
  // The GPU levels, placed where the CPU map places its own.
  auto buildOnGPU = [&](vtkVarianceOcclusionMap* map, vtkImageData* image)
  {
    vtkVarianceOcclusionTest::Levels levels;
    window->MakeCurrent();
    if (!builder->Build(window, map, image))
    {
      std::printf("GPU build failed: %s\n", builder->GetFailureReason().c_str());
      return levels;
    }
    int extent[6];
    image->GetExtent(extent);
    const double first[3] = { static_cast<double>(extent[0]), static_cast<double>(extent[2]),
      static_cast<double>(extent[4]) };
    double origin[3];
    image->TransformContinuousIndexToPhysicalPoint(first, origin);
    for (int level = 0; level < builder->GetNumberOfLevels(); ++level)
    {
      auto built = vtkSmartPointer<vtkImageData>::New();
      int dims[3];
      double spacing[3];
      map->GetLevelDimensions(level, dims);
      map->GetLevelSpacing(level, spacing);
      built->SetDimensions(dims);
      built->SetSpacing(spacing);
      built->SetOrigin(origin);
      built->GetPointData()->SetScalars(builder->DownloadLevel(level));
      levels.push_back(built);
    }
    return levels;
  };
  std::printf("Half-space cases on the GPU:\n");
  const bool halfSpace = vtkVarianceOcclusionTest::HalfSpace::RunCases(buildOnGPU);
  std::printf("Bimodal cases on the GPU:\n");
  const bool bimodal = vtkVarianceOcclusionTest::Bimodal::RunCases(buildOnGPU);
  builder->ReleaseGraphicsResources(window);
  return halfSpace && bimodal ? EXIT_SUCCESS : EXIT_FAILURE;
}
