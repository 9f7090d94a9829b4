// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// A time series through the GPU-built map: 20 steps of a sphere moving over
// a floor, written into the same scalars array (Modified() each step), as a
// reader of time steps does. The mapper must build the map once per step
// (and not again for a second render of a step) on the GPU, reusing its
// textures, and every frame must equal, within 1/255 on average, the frame
// of a fresh mapper that builds the map of that step on the CPU.

#include "vtkVarianceOcclusionTestCompare.h"
#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"

#include <cmath>
#include <cstdio>

namespace
{
/// The floor and a sphere of radius 0.35 centred at x = @a centre, smooth
/// over a voxel, in unsigned char.
void FillStep(vtkImageData* image, double centre)
{
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  auto* values = static_cast<unsigned char*>(scalars->GetVoidPointer(0));
  const double h = image->GetSpacing()[0];
  vtkIdType id = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i, ++id)
      {
        double p[3];
        image->GetPoint(id, p);
        const double sphere = 0.35 -
          std::sqrt((p[0] - centre) * (p[0] - centre) + p[1] * p[1] + (p[2] + 0.2) * (p[2] + 0.2));
        const double floor = -0.6 - p[2];
        const double inside = std::max(sphere, floor) / h;
        values[id] = static_cast<unsigned char>(
          std::lround(255.0 * std::min(1.0, std::max(0.0, 0.5 + inside))));
      }
    }
  }
  scalars->Modified();
}
}

int TestVarianceOcclusionMapperTimeSeries(int, char*[])
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(40, 40, 40);
  image->SetOrigin(-1.0, -1.0, -1.0);
  image->SetSpacing(2.0 / 39, 2.0 / 39, 2.0 / 39);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);

  vtkNew<vtkRenderWindow> window;
  window->SetSize(160, 140);
  window->SetMultiSamples(0);
  vtkSmartPointer<vtkVolumeProperty> property =
    vtkVarianceOcclusionTest::MakeProperty(127.5, 0.0, 255.0);
  auto configure = [&](vtkVarianceOcclusionVolumeMapper* mapper)
  {
    mapper->SetBlendModeToIsoSurface();
    mapper->SetInputData(image);
    mapper->SetSampleDistance(0.02);
    mapper->AutoAdjustSampleDistancesOff();
    mapper->SetOutputModeToOcclusionOnly();
  };
  vtkNew<vtkVarianceOcclusionVolumeMapper> series;
  configure(series);
  // The GPU path, which Automatic leaves to the CPU on a software GL.
  series->SetMapBuildModeToGPU();
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.2, 0.25, 0.3);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(series);
  volume->SetProperty(property);
  renderer->AddVolume(volume);
  window->AddRenderer(renderer);
  vtkVarianceOcclusionTest::SetSceneCamera(renderer);

  bool ok = true;
  double worst = 0.0;
  const int steps = 20;
  for (int step = 0; step < steps; ++step)
  {
    FillStep(image, -0.45 + 0.9 * step / (steps - 1));
    volume->SetMapper(series);
    const std::vector<unsigned char> frame = vtkVarianceOcclusionTest::RenderAndRead(window);
    window->Render(); // the same step again: no build
    const int builds = series->GetNumberOfMapBuilds();

    vtkNew<vtkVarianceOcclusionVolumeMapper> fresh;
    configure(fresh);
    fresh->SetMapBuildModeToCPU();
    volume->SetMapper(fresh);
    const std::vector<unsigned char> reference = vtkVarianceOcclusionTest::RenderAndRead(window);
    volume->SetMapper(series);
    fresh->ReleaseGraphicsResources(window);

    const vtkVarianceOcclusionTest::PictureDifference d =
      vtkVarianceOcclusionTest::ComparePictures(reference, frame, 1);
    worst = vtkVarianceOcclusionTest::Worse(worst, d.Mean);
    if (builds != step + 1 || !series->GetMapBuiltOnGPU() || !(d.Mean <= 1.0 / 255.0))
    {
      std::printf("FAIL step %d: %d map builds, on the GPU %d, mean difference %.4f/255\n", step,
        builds, series->GetMapBuiltOnGPU(), 255.0 * d.Mean);
      ok = false;
    }
  }
  std::printf("%d steps, %d map builds, worst mean difference from a fresh CPU-built mapper "
              "%.4f/255\n",
    steps, series->GetNumberOfMapBuilds(), 255.0 * worst);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
