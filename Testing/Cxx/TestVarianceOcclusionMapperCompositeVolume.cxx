// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// The composite blend mode's precomputed occlusion volume
// (vtkVarianceOcclusionAmbientVolume) against an analytic half-space, and
// its rebuild rules.
//
// The oracle. A volume of 0 and 255, filled below the plane z = planeZ, with
// an opacity function whose threshold (the lowest value above opacity 0.05)
// lies between the two; the paper's sampling along the normal, the
// four-moment midpoint estimator, which is exact for two materials at any
// threshold. A level then holds, at its voxel centres, the filled fraction
// Phi(-d / sigma) at signed distance d above the plane (within 0.0062, see
// vtkVarianceOcclusionTestHalfSpace.h), and GL interpolates it linearly
// between them. The expected occlusion of a lattice voxel is therefore
// known without the shipped formula: the maximum over the levels of that
// interpolated fraction at the voxel moved by OffsetScale * sigma along
// the neighbourhood's outward normal, away from the gradient of level 0's
// fraction one level-0 voxel each way (+z near the plane, -z at the bottom
// face, past which the level's border is empty); the mean of the two ways
// along z where level 0 is flat (a plateau: no surface, the whole
// sphere). Tolerance 0.01, the map's own
// step-response bound; sampling at 1.1 times the offset fails it (checked
// below). Voxels whose neighbourhood holds only empty space, which no drawn
// sample reads, are not computed and must hold 0.
//
// The rules: the camera, the light and the colors never rebuild the
// volume; a threshold that moves, an occlusion parameter, or opacity that
// reveals new material do; view-dependent occlusion and
// PrecomputeCompositeOcclusionOff go back to the per-sample estimate. NaN
// fails.

#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionParameters.h"
#include "vtkVarianceOcclusionTestCompare.h"
#include "vtkVarianceOcclusionTestCompositeHalfSpace.h"
#include "vtkVarianceOcclusionTestHalfSpace.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
using vtkVarianceOcclusionTest::HalfSpace::InterpolatedFraction;
using vtkVarianceOcclusionTest::HalfSpace::NeighbourhoodWays;

/// The oracle's occlusion along one way (+1 or -1 along z) from height z.
double AlongZ(
  vtkVarianceOcclusionMap* map, int levels, double scale, double z, double way, double planeZ)
{
  double occlusion = 0.0;
  for (int level = 0; level < levels; ++level)
  {
    occlusion = std::max(occlusion,
      InterpolatedFraction(map, level, z + way * scale * map->GetLevelSigma(level), planeZ));
  }
  return occlusion;
}

/// The oracle's occlusion of the lattice voxel at height z along a way: the
/// outward normal, or both ways on a plateau (0).
double Expected(
  vtkVarianceOcclusionMap* map, int levels, double scale, double z, double way, double planeZ)
{
  return way != 0.0 ? AlongZ(map, levels, scale, z, way, planeZ)
                    : 0.5 *
      (AlongZ(map, levels, scale, z, 1.0, planeZ) + AlongZ(map, levels, scale, z, -1.0, planeZ));
}

/// |value - the oracle| at height z, against the nearest of its readings.
double Error(
  vtkVarianceOcclusionMap* map, int levels, double scale, double z, double planeZ, double value)
{
  return vtkVarianceOcclusionTest::HalfSpace::NearestWayError(map, z, planeZ, value,
    [&](double way) { return Expected(map, levels, scale, z, way, planeZ); });
}
}

int TestVarianceOcclusionMapperCompositeVolume(int, char*[])
{
  vtkVarianceOcclusionTest::CompositeHalfSpace halfSpace(48, 21); // layer 20 on the lattice
  vtkImageData* image = halfSpace.Image;
  vtkPiecewiseFunction* opacity = halfSpace.Opacity;
  vtkColorTransferFunction* color = halfSpace.Color;
  vtkVolumeProperty* property = halfSpace.Property;
  const double h = halfSpace.Spacing;
  const int filledLayers = halfSpace.FilledLayers;
  const double planeZ = halfSpace.PlaneZ;

  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  mapper->SetInputData(image);
  mapper->SetBlendModeToComposite();
  mapper->SetMapBuildModeToCPU();
  vtkVarianceOcclusionParameters* parameters = mapper->GetOcclusionParameters();
  parameters->SetOcclusionSamplingToNormal();
  parameters->SetOcclusionEstimator(vtkVarianceOcclusionParameters::EstimatorFourMomentMidpoint);
  const double offsetScale = 1.0;
  parameters->SetOcclusionOffsetScale(offsetScale);
  // Two levels: the coarser ones span the whole volume in a few voxels,
  // where few lattice voxels would see only interior centres.
  parameters->SetNumberOfOcclusionLevels(2);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkNew<vtkLight> light;
  light->SetLightTypeToCameraLight();
  light->SetPosition(-0.5, 0.8, 1.0);
  renderer->AddLight(light);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(64, 64);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Elevation(30.0);
  window->Render();

  bool ok = true;
  const auto check = [&](bool condition, const char* what)
  {
    std::printf("%s: %s\n", what, condition ? "ok" : "FAILED");
    ok = ok && condition;
  };
  check(mapper->GetCompositeOcclusionPrecomputed(), "the first frame reads the volume");

  // The analytic oracle, at the lattice voxels of one column (the plane is
  // uniform in x and y), and at 1.1 times the offset, which must fail.
  vtkVarianceOcclusionMap* map = mapper->GetOcclusionMap();
  const int levels =
    std::min(parameters->GetNumberOfOcclusionLevels(), map->GetNumberOfBuiltLevels());
  vtkImageData* occlusion = mapper->GetCompositeOcclusionVolume();
  vtkDataArray* computed = occlusion ? occlusion->GetPointData()->GetArray("Occlusion") : nullptr;
  const vtkVarianceOcclusionTest::LatticeColumn column(occlusion);
  check(computed != nullptr && column.Size() > 4, "the volume is on level 0's lattice");
  double worst = 0.0, worstWide = 0.0, skipped = 0.0;
  int checked = 0, empty = 0;
  for (int k = 0; computed && k < column.Size(); ++k)
  {
    const double z = column.Z(k);
    const vtkIdType voxel = column.Voxel(k);
    const double value = computed->GetComponent(voxel, 0);
    const bool read = column.Read(k, halfSpace);
    if (!read)
    {
      skipped = vtkVarianceOcclusionTest::Worse(skipped, std::abs(value));
      ++empty;
      continue;
    }
    for (const double scale : { offsetScale, 1.1 * offsetScale })
    {
      const double error = Error(map, levels, scale, z, planeZ, value);
      double& w = scale == offsetScale ? worst : worstWide;
      w = vtkVarianceOcclusionTest::Worse(w, error);
      checked += scale == offsetScale ? 1 : 0;
      if (scale == offsetScale)
      {
        const std::vector<double> ways = NeighbourhoodWays(map, z, planeZ);
        std::printf("  z %+.3f, normal %s: volume %.4f, |volume - analytic| %.4f\n", z,
          ways.size() > 1   ? "either"
            : ways[0] > 0.0 ? "+z"
            : ways[0] < 0.0 ? "-z"
                            : "none",
          value, error);
      }
    }
  }
  std::printf("worst |volume - analytic| %.4f over %d voxels; at 1.1 x the offset %.4f\n", worst,
    checked, worstWide);
  check(checked >= 4 && worst <= 0.01, "the volume equals the analytic half-space");
  check(worstWide > 0.01, "a 10% longer offset fails the same bound");
  std::printf("worst value of the %d voxels no drawn sample reads: %g\n", empty, skipped);
  check(empty >= 2 && skipped == 0.0, "what no drawn sample reads is not computed");

  // The GPU build (MapBuildGPU) runs the ray caster's own GLSL on the
  // GPU-built map: the same analytic values, every voxel computed.
  {
    vtkNew<vtkVarianceOcclusionVolumeMapper> gpuMapper;
    gpuMapper->SetInputData(image);
    gpuMapper->SetBlendModeToComposite();
    gpuMapper->SetMapBuildModeToGPU();
    gpuMapper->SetOcclusionParameters(parameters);
    volume->SetMapper(gpuMapper);
    window->Render();
    vtkImageData* gpuVolume = gpuMapper->GetCompositeOcclusionVolume();
    vtkDataArray* gpuValues =
      gpuVolume ? gpuVolume->GetPointData()->GetArray("Occlusion") : nullptr;
    double worstGPU = 0.0, worstAgainstCPU = 0.0;
    int compared = 0;
    for (int k = 0; gpuValues && computed && k < column.Size(); ++k)
    {
      const double z = column.Z(k);
      const vtkIdType voxel = column.Voxel(k);
      const double value = gpuValues->GetComponent(voxel, 0);
      worstGPU = vtkVarianceOcclusionTest::Worse(
        worstGPU, Error(map, levels, offsetScale, z, planeZ, value));
      ++compared;
      if (column.Read(k, halfSpace))
      {
        worstAgainstCPU = vtkVarianceOcclusionTest::Worse(
          worstAgainstCPU, std::abs(value - computed->GetComponent(voxel, 0)));
      }
    }
    std::printf("GPU build: worst |volume - analytic| %.4f over %d voxels, |GPU - CPU| %.4f\n",
      worstGPU, compared, worstAgainstCPU);
    check(gpuMapper->GetMapBuiltOnGPU() && gpuMapper->GetCompositeOcclusionPrecomputed(),
      "MapBuildGPU builds the volume on the GPU");
    check(compared >= 4 && worstGPU <= 0.01, "the GPU volume equals the analytic half-space");
    check(worstAgainstCPU <= 0.01, "the GPU volume equals the CPU one");
    const int gpuBuilds = gpuMapper->GetNumberOfCompositeOcclusionBuilds();
    renderer->GetActiveCamera()->Azimuth(10.0);
    window->Render();
    check(gpuBuilds == 1 && gpuMapper->GetNumberOfCompositeOcclusionBuilds() == 1,
      "the GPU volume is built once");
    volume->SetMapper(mapper);
    gpuMapper->ReleaseGraphicsResources(window);
  }

  // The rules.
  const int first = mapper->GetNumberOfCompositeOcclusionBuilds();
  check(first == 1, "one build for the first frame");
  renderer->GetActiveCamera()->Azimuth(20.0);
  window->Render();
  light->SetPosition(0.8, 0.2, 1.0);
  window->Render();
  color->AddRGBPoint(128.0, 0.2, 0.5, 0.9);
  window->Render();
  check(mapper->GetNumberOfCompositeOcclusionBuilds() == first,
    "the camera, the light and the colors rebuild nothing");
  opacity->AddPoint(100.0, 0.0);
  opacity->AddPoint(60.0, 0.0);
  window->Render();
  check(mapper->GetNumberOfCompositeOcclusionBuilds() == first,
    "opacity that keeps the threshold and reveals nothing rebuilds nothing");
  opacity->RemovePoint(100.0);
  opacity->AddPoint(130.0, 0.0);
  window->Render();
  check(mapper->GetNumberOfCompositeOcclusionBuilds() == first + 1, "a moved threshold rebuilds");
  parameters->SetOcclusionOffsetScale(2.0);
  window->Render();
  check(
    mapper->GetNumberOfCompositeOcclusionBuilds() == first + 2, "an occlusion parameter rebuilds");
  parameters->ViewDependentOcclusionOn();
  window->Render();
  check(!mapper->GetCompositeOcclusionPrecomputed(), "view-dependent occlusion is per sample");
  parameters->ViewDependentOcclusionOff();
  window->Render();
  check(mapper->GetCompositeOcclusionPrecomputed() &&
      mapper->GetNumberOfCompositeOcclusionBuilds() == first + 2,
    "back from view-dependent occlusion without a build");
  mapper->PrecomputeCompositeOcclusionOff();
  window->Render();
  check(!mapper->GetCompositeOcclusionPrecomputed(), "PrecomputeCompositeOcclusionOff");

  // Every value finite and in [0, 1].
  bool bounded = computed != nullptr;
  occlusion = mapper->GetCompositeOcclusionVolume();
  computed = occlusion ? occlusion->GetPointData()->GetArray("Occlusion") : nullptr;
  for (vtkIdType t = 0; computed && t < computed->GetNumberOfTuples(); ++t)
  {
    const double v = computed->GetComponent(t, 0);
    bounded = bounded && v >= 0.0 && v <= 1.0;
  }
  check(bounded && computed, "every value finite and in [0, 1]");
  return ok ? 0 : 1;
}
