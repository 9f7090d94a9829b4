// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// The fidelity regression's noisy scan: the mapper must draw the occlusion
// the reference renderer computes where the isosurface lies in noise, as
// it does on smooth scans. The case: the shared foot CT (../shared/data,
// skipped where it is missing) at isovalue 40, the skin, where air noise
// makes a thin, speckled surface; the fidelity report's camera, 64 x 64
// pixels, the default parameters, the occlusion-only output.
//
// On such a surface a ray's first crossing depends on every sample before
// it, so the two must sample alike: VTK's first sample lies one step past
// the volume's entry, and the reference sampled the entry itself. That
// found crossings the mapper did not on 5% of the rays (RMSE 0.097 on the
// float copy below; 0.003 on smooth scans).
//
// The check runs on a float copy of the scan: an 8-bit texture is filtered
// to 8-bit values on software GL (a surface of a ramp 0 to 255 snaps to
// half voxels), and VTK scales 8-bit texels by 256/255, which the exact
// reference does not reproduce (docs/fidelity.md). On the copy the two
// may differ only by float against double arithmetic: RMSE at most 0.01
// over the pixels both cover, and at most 0.5% of the surface pixels
// covered by one only. The 8-bit scan's figure is printed beside it.

#include "vtkVarianceOcclusionTestCompare.h"
#include "vtkVarianceOcclusionTestFidelityCamera.h"
#include "vtkVarianceOcclusionTestScene.h"

#include "vtkVarianceOcclusionReferenceRenderer.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkImageCast.h"
#include "vtkImageData.h"
#include "vtkMetaImageReader.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <vtksys/SystemTools.hxx>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
const int Size = 64;
const double Isovalue = 40.0;

struct Agreement
{
  double RMSE = 0.0;
  int Covered = 0;
  int OneOnly = 0;
};

/// The mapper's occlusion-only picture against the reference's map
/// occlusion, over the pixels both cover.
Agreement Compare(vtkImageData* volume)
{
  vtkNew<vtkCamera> camera;
  vtkVarianceOcclusionTest::FrameVolume(camera, volume);

  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  mapper->SetBlendModeToIsoSurface();
  mapper->SetInputData(volume);
  mapper->SetSampleDistance(0.5 * volume->GetSpacing()[0]);
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetOutputModeToOcclusionOnly();
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 1.0);
  opacity->AddPoint(255.0, 1.0);
  vtkNew<vtkColorTransferFunction> white;
  white->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
  white->AddRGBPoint(255.0, 1.0, 1.0, 1.0);
  property->SetScalarOpacity(opacity);
  property->SetColor(white);
  property->ShadeOn();
  property->SetInterpolationTypeToLinear();
  property->GetIsoSurfaceValues()->SetValue(0, Isovalue);
  vtkNew<vtkVolume> actor;
  actor->SetMapper(mapper);
  actor->SetProperty(property);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(Size, Size);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 0.0, 1.0); // magenta: no surface
  renderer->AddVolume(actor);
  renderer->GetActiveCamera()->DeepCopy(camera);
  window->AddRenderer(renderer);
  const std::vector<unsigned char> picture = vtkVarianceOcclusionTest::RenderAndRead(window);

  vtkNew<vtkVarianceOcclusionReferenceRenderer> reference;
  reference->SetInputData(volume);
  reference->SetOcclusionParameters(mapper->GetOcclusionParameters());
  reference->SetCamera(camera);
  reference->SetImageSize(Size, Size);
  reference->SetIsovalue(Isovalue);
  reference->SetSampleDistance(0.5 * volume->GetSpacing()[0]);
  reference->ComputeRayTracedOcclusionOff();
  reference->ComputeNeighbourhoodOcclusionOff();
  reference->ComputeShadowVisibilityOff();
  reference->Update();
  vtkDataArray* hits = reference->GetOutput()->GetPointData()->GetArray("HitMask");
  vtkDataArray* occlusion = reference->GetOutput()->GetPointData()->GetArray("MapOcclusion");

  Agreement a;
  double squares = 0.0;
  if (!hits || !occlusion || picture.size() != 3u * Size * Size)
  {
    a.RMSE = std::nan("");
    return a;
  }
  for (vtkIdType p = 0; p < Size * Size; ++p)
  {
    const unsigned char* c = &picture[3 * p];
    const bool drawn = c[0] == c[1] && c[1] == c[2];
    const bool hit = hits->GetComponent(p, 0) > 0.5;
    a.OneOnly += drawn != hit ? 1 : 0;
    if (drawn && hit)
    {
      const double difference = (1.0 - c[0] / 255.0) - occlusion->GetComponent(p, 0);
      squares += difference * difference;
      ++a.Covered;
    }
  }
  a.RMSE = a.Covered > 0 ? std::sqrt(squares / a.Covered) : std::nan("");
  return a;
}
}

int TestVarianceOcclusionMapperFidelityNoisy(int, char*[])
{
  const std::string data = vtkVarianceOcclusionTest::DataDirectory();
  const std::string path = data + "/foot.mha";
  vtkNew<vtkMetaImageReader> reader;
  if (data.empty() || !vtksys::SystemTools::FileExists(path) || !reader->CanReadFile(path.c_str()))
  {
    std::printf("no foot.mha in the data folder: skipped\n");
    return 125;
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkNew<vtkImageCast> cast;
  cast->SetInputConnection(reader->GetOutputPort());
  cast->SetOutputScalarTypeToFloat();
  cast->Update();

  const Agreement exact = Compare(cast->GetOutput());
  const Agreement bytes = Compare(reader->GetOutput());
  // Written to fail on NaN.
  const bool ok =
    exact.RMSE <= 0.01 && exact.Covered > 500 && exact.OneOnly <= 0.005 * exact.Covered;
  std::printf("foot at 40, float copy: mapper - reference RMSE %.4f over %d pixels, %d covered by "
              "one only: %s\n",
    exact.RMSE, exact.Covered, exact.OneOnly, ok ? "ok" : "FAILED");
  std::printf("foot at 40, 8-bit as read (texture precision, not checked): RMSE %.4f over %d "
              "pixels, %d covered by one only\n",
    bytes.RMSE, bytes.Covered, bytes.OneOnly);
  return ok ? 0 : 1;
}
