// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// The mapper's MapBuildMode: one mapper renders the synthetic scene's
// occlusion (OutputOcclusionOnly) with its map built on the CPU and then on
// the GPU, for float32 levels of four moments (the default map) and float16
// levels of two; the pictures must agree pixel by pixel within a mean of
// 1/255 (the GPU levels are the CPU's to 2.4e-7, float16 to an ulp; what
// is left is the odd sample that lands on the other side of a
// threshold). Also checked: the default (automatic) mode takes the GPU,
// except on a software GL (llvmpipe), where the CPU builder is much faster
// and automatic mode renders what the CPU mode does; mode changes build no shader and, on a path
// already built, no map; a map given by SetOcclusionMap keeps the CPU path even in MapBuildGPU,
// with a warning; the count of builds covers both paths; PrintSelf names the mode; a map whose
// kernels do not fit a GPU pass falls back to the CPU, with one warning in MapBuildGPU and none in
// automatic mode.

#include "vtkVarianceOcclusionSceneSource.h"
#include "vtkVarianceOcclusionTestCompare.h"
#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTestErrorObserver.h"

#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>

namespace
{
/// Whether the window renders with a software rasteriser, where Automatic
/// builds the map on the CPU (its renderer string, as VTK reports it).
bool IsSoftwareGL(vtkRenderWindow* window)
{
  const std::string capabilities = window->ReportCapabilities();
  return capabilities.find("llvmpipe") != std::string::npos ||
    capabilities.find("softpipe") != std::string::npos ||
    capabilities.find("SwiftShader") != std::string::npos;
}

struct Setup
{
  const char* Name;
  int Storage;
  int Moments;
  int Estimator;
};
}

int TestVarianceOcclusionMapperGPUBuild(int, char*[])
{
  vtkNew<vtkVarianceOcclusionSceneSource> scene;
  scene->SetResolution(64);
  scene->Update();
  vtkNew<vtkImageData> image;
  image->ShallowCopy(scene->GetOutput());

  vtkNew<vtkRenderWindow> window;
  window->SetSize(240, 200);
  window->SetMultiSamples(0);
  const double full[4] = { 0.0, 0.0, 1.0, 1.0 };
  vtkSmartPointer<vtkVolumeProperty> property =
    vtkVarianceOcclusionTest::MakeProperty(127.5, 0.0, 255.0);

  bool ok = true;
  const Setup setups[] = {
    { "float32, 4 moments", vtkVarianceOcclusionMap::Float32, 4,
      vtkVarianceOcclusionParameters::EstimatorFourMomentUpper },
    { "float16, 2 moments", vtkVarianceOcclusionMap::Float16, 2,
      vtkVarianceOcclusionParameters::EstimatorChebyshev },
  };
  for (const Setup& setup : setups)
  {
    vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
    mapper->SetBlendModeToIsoSurface();
    mapper->SetInputData(image);
    mapper->SetSampleDistance(0.01);
    mapper->AutoAdjustSampleDistancesOff();
    mapper->SetOutputModeToOcclusionOnly();
    mapper->GetOcclusionParameters()->SetOcclusionEstimator(setup.Estimator);
    mapper->GetOcclusionMap()->SetStorageType(setup.Storage);
    mapper->GetOcclusionMap()->SetNumberOfMoments(setup.Moments);
    vtkSmartPointer<vtkRenderer> renderer =
      vtkVarianceOcclusionTest::AddView(window, mapper, property, full);
    vtkVarianceOcclusionTest::SetSceneCamera(renderer);

    if (mapper->GetMapBuildMode() != vtkVarianceOcclusionVolumeMapper::MapBuildAutomatic ||
      std::strcmp(mapper->GetMapBuildModeAsString(), "Automatic") != 0)
    {
      std::printf("FAIL: the default mode is %s\n", mapper->GetMapBuildModeAsString());
      ok = false;
    }
    const std::vector<unsigned char> automatic = vtkVarianceOcclusionTest::RenderAndRead(window);
    const bool automaticOnGPU = mapper->GetMapBuiltOnGPU();
    // Automatic takes the GPU unless the GL is a software rasteriser.
    const bool software = IsSoftwareGL(window);
    const int shaders = mapper->GetNumberOfShaderBuilds();

    mapper->SetMapBuildModeToCPU();
    const std::vector<unsigned char> cpu = vtkVarianceOcclusionTest::RenderAndRead(window);
    const bool cpuOnGPU = mapper->GetMapBuiltOnGPU();
    const int buildsAfterCPU = mapper->GetNumberOfMapBuilds();

    mapper->SetMapBuildModeToGPU();
    const std::vector<unsigned char> gpu = vtkVarianceOcclusionTest::RenderAndRead(window);
    const bool gpuOnGPU = mapper->GetMapBuiltOnGPU();
    // Back and forth: both maps are current, nothing is built again.
    mapper->SetMapBuildModeToCPU();
    const std::vector<unsigned char> cpuAgain = vtkVarianceOcclusionTest::RenderAndRead(window);
    mapper->SetMapBuildModeToGPU();
    const std::vector<unsigned char> gpuAgain = vtkVarianceOcclusionTest::RenderAndRead(window);

    const vtkVarianceOcclusionTest::PictureDifference d =
      vtkVarianceOcclusionTest::ComparePictures(cpu, gpu, 1);
    const vtkVarianceOcclusionTest::PictureDifference again =
      vtkVarianceOcclusionTest::ComparePictures(cpuAgain, gpuAgain, 1);
    const vtkVarianceOcclusionTest::PictureDifference first =
      vtkVarianceOcclusionTest::ComparePictures(automatic, software ? cpu : gpu, 0);
    // Enough occlusion in the picture for the comparison to mean something.
    double darkened = 0.0;
    for (size_t p = 0; p < cpu.size(); p += 3)
    {
      darkened += cpu[p] < 200 ? 1.0 : 0.0;
    }
    darkened /= cpu.size() / 3.0;
    std::printf("%s: GPU vs CPU mean %.4f/255, %.4f%% of pixels off by more than 1/255; "
                "%.1f%% of pixels occluded; map builds %d, shader builds %d\n",
      setup.Name, 255.0 * d.Mean, 100.0 * d.Off, 100.0 * darkened, mapper->GetNumberOfMapBuilds(),
      mapper->GetNumberOfShaderBuilds());
    double worst = vtkVarianceOcclusionTest::Worse(0.0, d.Mean);
    worst = vtkVarianceOcclusionTest::Worse(worst, again.Mean);
    if (!(worst <= 1.0 / 255.0) || !(first.Mean == 0.0) || !(darkened > 0.05))
    {
      std::printf("FAIL: the GPU-built map renders differently (mean %g, again %g, automatic "
                  "vs GPU %g) or the picture shows no occlusion\n",
        d.Mean, again.Mean, first.Mean);
      ok = false;
    }
    if (automaticOnGPU == software || cpuOnGPU || !gpuOnGPU)
    {
      std::printf("FAIL: paths taken: automatic %d (software GL %d), CPU %d, GPU %d (1 = on the "
                  "GPU)\n",
        automaticOnGPU, software, cpuOnGPU, gpuOnGPU);
      ok = false;
    }
    // Automatic and CPU share the CPU map on a software GL; there the GPU
    // build comes after it and re-plans the map (PlanBuild drops the CPU
    // levels), so going back to the CPU builds it once more.
    const int expectedAfterCPU = software ? 1 : 2;
    const int expectedBuilds = software ? 3 : 2;
    if (buildsAfterCPU != expectedAfterCPU || mapper->GetNumberOfMapBuilds() != expectedBuilds ||
      mapper->GetNumberOfShaderBuilds() != shaders)
    {
      std::printf("FAIL: %d map builds (%d expected; %d after the CPU render: %d), %d shader "
                  "builds after %d\n",
        mapper->GetNumberOfMapBuilds(), expectedBuilds, expectedAfterCPU, buildsAfterCPU,
        mapper->GetNumberOfShaderBuilds(), shaders);
      ok = false;
    }
    std::ostringstream printed;
    mapper->Print(printed);
    if (printed.str().find("MapBuildMode: GPU") == std::string::npos)
    {
      std::printf("FAIL: PrintSelf does not print the mode\n");
      ok = false;
    }
    window->RemoveRenderer(renderer);
  }

  // A shared map keeps the CPU path, with one warning.
  vtkNew<vtkVarianceOcclusionMap> shared;
  shared->SetInputData(image);
  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  mapper->SetBlendModeToIsoSurface();
  mapper->SetInputData(image);
  mapper->SetOcclusionMap(shared);
  mapper->SetMapBuildModeToGPU();
  vtkNew<vtkTest::ErrorObserver> warnings;
  mapper->AddObserver(vtkCommand::WarningEvent, warnings);
  vtkSmartPointer<vtkRenderer> renderer =
    vtkVarianceOcclusionTest::AddView(window, mapper, property, full);
  vtkVarianceOcclusionTest::SetSceneCamera(renderer);
  window->Render();
  window->Render();
  const std::string messages = warnings->GetWarningMessage();
  int warned = 0;
  for (size_t at = messages.find("MapBuildGPU"); at != std::string::npos;
       at = messages.find("MapBuildGPU", at + 1))
  {
    ++warned;
  }
  if (mapper->GetMapBuiltOnGPU() || shared->GetNumberOfBuiltLevels() == 0 || warned != 1)
  {
    std::printf(
      "FAIL: a shared map was built on the GPU, or not built, or warned %d times\n", warned);
    ok = false;
  }
  window->RemoveRenderer(renderer);

  // Very anisotropic data: blur kernels longer than a pass takes. MapBuildGPU
  // warns once and builds on the CPU; MapBuildAutomatic does so silently.
  vtkNew<vtkImageData> thin;
  thin->SetDimensions(128, 6, 6);
  thin->SetSpacing(1.0, 1.0, 60.0);
  thin->SetOrigin(-64.0, -3.0, -100.0);
  thin->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  for (vtkIdType v = 0; v < thin->GetNumberOfPoints(); ++v)
  {
    thin->GetPointData()->GetScalars()->SetComponent(v, 0, (v % 128) < 64 ? 255 : 0);
  }
  for (int mode : { vtkVarianceOcclusionVolumeMapper::MapBuildGPU,
         vtkVarianceOcclusionVolumeMapper::MapBuildAutomatic })
  {
    vtkNew<vtkVarianceOcclusionVolumeMapper> limited;
    limited->SetBlendModeToIsoSurface();
    limited->SetInputData(thin);
    limited->SetMapBuildMode(mode);
    vtkNew<vtkTest::ErrorObserver> limitWarnings;
    limited->AddObserver(vtkCommand::WarningEvent, limitWarnings);
    vtkSmartPointer<vtkRenderer> view =
      vtkVarianceOcclusionTest::AddView(window, limited, property, full);
    view->ResetCamera();
    window->Render();
    window->Render();
    const std::string text = limitWarnings->GetWarningMessage();
    int count = 0;
    for (size_t at = text.find("does not fit this GPU"); at != std::string::npos;
         at = text.find("does not fit this GPU", at + 1))
    {
      ++count;
    }
    const int expected = mode == vtkVarianceOcclusionVolumeMapper::MapBuildGPU ? 1 : 0;
    std::printf("%s, 128 x 6 x 6 at spacing (1, 1, 60): on the GPU %d, %d warning(s), CPU "
                "levels %d, map builds %d\n",
      limited->GetMapBuildModeAsString(), limited->GetMapBuiltOnGPU(), count,
      limited->GetOcclusionMap()->GetNumberOfBuiltLevels(), limited->GetNumberOfMapBuilds());
    if (limited->GetMapBuiltOnGPU() || count != expected ||
      limited->GetOcclusionMap()->GetNumberOfBuiltLevels() == 0 ||
      limited->GetNumberOfMapBuilds() != 1)
    {
      std::printf("FAIL: the map that does not fit the GPU did not fall back to the CPU once\n");
      ok = false;
    }
    window->RemoveRenderer(view);
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
