// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// A regression guard on the fidelity of the default occlusion: on the
// shared headsq scan (../shared/data, skipped where it is missing) at
// isovalues 500 (skin), 800 and 1150 (bone), the reference renderer's map
// occlusion with the default parameters against its ray-traced occlusion
// (64 x 64 pixels, 128 rays, the fidelity report's camera). The median
// Pearson r over the three was 0.837 when the defaults were chosen (cones
// and the four-moment upper bound, README "How good is the
// approximation"); the test fails if it drops by more than 0.02, or is NaN.
// The reference is deterministic (seeded per pixel), so the figure moves
// only when the method does.

#include "vtkVarianceOcclusionTestCompare.h"
#include "vtkVarianceOcclusionTestFidelityCamera.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMetaImageReader.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkVarianceOcclusionReferenceRenderer.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
double Pearson(vtkImageData* image)
{
  vtkDataArray* hits = image->GetPointData()->GetArray("HitMask");
  vtkDataArray* map = image->GetPointData()->GetArray("MapOcclusion");
  vtkDataArray* rays = image->GetPointData()->GetArray("RayTracedOcclusion");
  double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    if (hits->GetComponent(p, 0) < 0.5)
    {
      continue;
    }
    const double x = map->GetComponent(p, 0), y = rays->GetComponent(p, 0);
    n += 1;
    sx += x;
    sy += y;
    sxx += x * x;
    syy += y * y;
    sxy += x * y;
  }
  const double covariance = sxy / n - sx * sy / (n * n);
  return covariance / std::sqrt((sxx / n - sx * sx / (n * n)) * (syy / n - sy * sy / (n * n)));
}
}

int TestVarianceOcclusionFidelityRegression(int, char*[])
{
  vtkNew<vtkMetaImageReader> reader;
  // CTest sets the folder (the cache's VARIANCE_OCCLUSION_DATA_DIRECTORY).
  const char* data = std::getenv("VARIANCE_OCCLUSION_DATA");
  const std::string path = std::string(data ? data : "") + "/headsq.mha";
  if (!vtksys::SystemTools::FileExists(path) || !reader->CanReadFile(path.c_str()))
  {
    std::printf("no %s: skipped\n", path.c_str());
    return 125;
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkNew<vtkCamera> camera;
  vtkVarianceOcclusionTest::FrameVolume(camera, reader->GetOutput());
  vtkNew<vtkVarianceOcclusionReferenceRenderer> reference;
  reference->SetInputConnection(reader->GetOutputPort());
  reference->SetCamera(camera);
  reference->SetImageSize(64, 64);
  reference->SetNumberOfRays(128);
  reference->ComputeNeighbourhoodOcclusionOff();
  reference->ComputeShadowVisibilityOff();
  std::vector<double> correlations;
  for (double isovalue : { 500.0, 800.0, 1150.0 })
  {
    reference->SetIsovalue(isovalue);
    reference->Update();
    correlations.push_back(Pearson(reference->GetOutput()));
    std::printf("headsq %g: r = %.3f\n", isovalue, correlations.back());
  }
  std::sort(correlations.begin(), correlations.end());
  const double median = correlations[1];
  const double recorded = 0.837;
  const double drop = vtkVarianceOcclusionTest::Worse(0.0, recorded - median);
  const bool ok = std::isfinite(median) && drop <= 0.02;
  std::printf("median r %.3f, recorded %.3f: %s\n", median, recorded, ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
