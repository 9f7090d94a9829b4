// With occlusion off, the mapper draws what VTK's stock ray caster draws for
// the same isosurface scene, up to the refinement of the hit (the stock one
// shades the sample after the crossing): the synthetic scene, stock on the
// left, this mapper on the right, same property, camera and headlight.
// Checked: the mean absolute difference over the window and the share of
// pixels that differ visibly (more than 24/255 in a channel). Measured 0.018
// and 4.2%, spread thinly over curved surfaces: besides the refinement, VTK
// 9.1's shader lights its headlight from the camera position toward the
// ray's entry point on the bounding box, where this mapper uses the
// vtkLight's own direction and the view vector at the refined hit. A wrong
// normal, a missing term or a wrong coefficient gives several times more.
// A correct picture: two nearly identical renderings side by side.

#include "vtkVarianceOcclusionSceneSource.h"
#include "vtkVarianceOcclusionTestScene.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkNew.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cstdio>
#include <cstdlib>

int TestVarianceOcclusionMapperStock(int argc, char* argv[])
{
  vtkNew<vtkVarianceOcclusionSceneSource> scene;
  scene->SetResolution(96);
  auto property = vtkVarianceOcclusionTest::MakeProperty(110.0, 0.0, 255.0);

  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> stock;
  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  mapper->SetBlendModeToIsoSurface();
  vtkGPUVolumeRayCastMapper* mappers[2] = { stock, mapper };
  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 200);
  window->SetMultiSamples(0);
  const double viewports[2][4] = { { 0, 0, 0.5, 1 }, { 0.5, 0, 1, 1 } };
  for (int v = 0; v < 2; ++v)
  {
    mappers[v]->SetInputConnection(scene->GetOutputPort());
    mappers[v]->SetBlendModeToIsoSurface();
    mappers[v]->SetSampleDistance(0.01);
    mappers[v]->AutoAdjustSampleDistancesOff();
    auto renderer = vtkVarianceOcclusionTest::AddView(window, mappers[v], property, viewports[v]);
    vtkVarianceOcclusionTest::SetSceneCamera(renderer);
  }
  mapper->AmbientOcclusionOff();
  window->Render();

  int size[2];
  std::vector<unsigned char> pixels = vtkVarianceOcclusionTest::ReadPixels(window, size);
  double mean = 0.0, visibleFraction = 0.0;
  vtkVarianceOcclusionTest::CompareHalves(pixels, size, 24, mean, visibleFraction);
  std::printf("stock vs Phong-only: mean |difference| %.4f, visibly different pixels %.4f\n", mean,
    visibleFraction);
  const bool ok = mean < 0.025 && visibleFraction < 0.06;
  const int result = vtkRegressionTestImageThreshold(window, 0.05);
  return (ok && result != vtkRegressionTester::FAILED) ? 0 : 1;
}
