// The main job, for now: build the variance occlusion map of the built-in
// synthetic scene and print its levels, memory and build time.
#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionSceneSource.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkTimerLog.h"

#include <cstdio>

int main(int, char*[])
{
  vtkNew<vtkVarianceOcclusionSceneSource> scene;
  scene->SetResolution(256);
  scene->Update();
  vtkImageData* volume = scene->GetOutput();
  int dims[3];
  volume->GetDimensions(dims);

  vtkNew<vtkVarianceOcclusionMap> map;
  map->SetInputData(volume);
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  map->Update();
  timer->StopTimer();
  if (map->GetNumberOfBuiltLevels() == 0)
  {
    return 1;
  }
  std::printf("synthetic scene %d x %d x %d uint8: map built in %.1f ms\n", dims[0], dims[1],
    dims[2], 1000.0 * timer->GetElapsedTime());
  for (int level = 0; level < map->GetNumberOfBuiltLevels(); ++level)
  {
    int levelDims[3];
    map->GetLevel(level)->GetDimensions(levelDims);
    std::printf("  level %d: %4d x %4d x %4d, sigma %.4f world units\n", level, levelDims[0],
      levelDims[1], levelDims[2], map->GetLevelSigma(level));
  }
  const double floatCopy = 4.0 * dims[0] * dims[1] * dims[2];
  std::printf("map memory %.2f MiB = %.3f x a float32 copy of the input\n",
    map->GetMapMemorySize() / (1024.0 * 1024.0), map->GetMapMemorySize() / floatCopy);
  return 0;
}
