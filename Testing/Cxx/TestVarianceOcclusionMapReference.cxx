// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// Every level of the fast separable map matches a brute-force 3-D convolution
// plus decimation within float32 rounding, for every scalar type VTK has, odd
// and tiny sizes, each start level, 2 and 4 moments, a selected component of
// multi-component data, a non-AOS (SOA) array, and float16 storage within
// half precision.

#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionTestMapReference.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSOADataArrayTemplate.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
vtkSmartPointer<vtkImageData> MakeVolume(int nx, int ny, int nz, int type, int components)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  image->SetSpacing(0.7, 0.7, 0.7);
  image->SetOrigin(-3.0, 2.0, 1.0);
  image->AllocateScalars(type, components);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  vtkIdType t = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i, ++t)
      {
        // A ball plus a ramp: structure at several scales, values in [0, 100].
        const double r = std::sqrt((i - nx / 2.0) * (i - nx / 2.0) +
          (j - ny / 3.0) * (j - ny / 3.0) + (k - nz / 2.0) * (k - nz / 2.0));
        const double value = (r < nx / 3.0 ? 80.0 : 10.0) + (i * 7 + j * 3 + k * 5) % 20;
        for (int c = 0; c < components; ++c)
        {
          scalars->SetComponent(t, c, c == 1 ? 100.0 - value : value);
        }
      }
  return image;
}

bool Check(const char* what, vtkImageData* image, vtkVarianceOcclusionMap* map, double tolerance)
{
  map->SetInputData(image);
  map->Update();
  const double error = vtkVarianceOcclusionTest::MaximumError(image, map);
  const bool ok = error <= tolerance;
  std::printf(
    "%-48s max error %.3g (tolerance %.3g) %s\n", what, error, tolerance, ok ? "ok" : "FAILED");
  return ok;
}
} // namespace

int TestVarianceOcclusionMapReference(int, char*[])
{
  bool ok = true;
  const int types[] = { VTK_CHAR, VTK_SIGNED_CHAR, VTK_UNSIGNED_CHAR, VTK_SHORT, VTK_UNSIGNED_SHORT,
    VTK_INT, VTK_UNSIGNED_INT, VTK_LONG, VTK_UNSIGNED_LONG, VTK_LONG_LONG, VTK_UNSIGNED_LONG_LONG,
    VTK_FLOAT, VTK_DOUBLE };
  for (int type : types)
  {
    vtkNew<vtkVarianceOcclusionMap> map;
    auto image = MakeVolume(19, 14, 11, type, 1);
    char what[96];
    std::snprintf(what, sizeof(what), "type %s 19x14x11 half", vtkImageScalarTypeNameMacro(type));
    ok &= Check(what, image, map, 2e-6);
  }

  const char* starts[] = { "full", "half", "quarter" };
  for (int start = 0; start < 3; ++start)
  {
    for (int moments : { 2, 4 })
    {
      vtkNew<vtkVarianceOcclusionMap> map;
      map->SetStartLevel(start);
      map->SetNumberOfMoments(moments);
      map->SetNumberOfLevels(start == 0 ? 3 : 4);
      auto image = MakeVolume(23, 17, 20, VTK_UNSIGNED_SHORT, 1);
      char what[96];
      std::snprintf(what, sizeof(what), "23x17x20 %s start, %d moments", starts[start], moments);
      ok &= Check(what, image, map, 2e-6);
    }
  }

  {
    vtkNew<vtkVarianceOcclusionMap> map;
    map->SetInputComponent(1);
    ok &= Check("3 components, component 1", MakeVolume(12, 9, 7, VTK_FLOAT, 3), map, 2e-6);
  }
  {
    // A non-AOS array (structure of arrays): read through the generic API.
    auto image = MakeVolume(13, 10, 9, VTK_FLOAT, 2);
    vtkDataArray* aos = image->GetPointData()->GetScalars();
    vtkNew<vtkSOADataArrayTemplate<double>> soa;
    soa->SetNumberOfComponents(2);
    soa->SetNumberOfTuples(aos->GetNumberOfTuples());
    for (vtkIdType t = 0; t < aos->GetNumberOfTuples(); ++t)
    {
      soa->SetComponent(t, 0, aos->GetComponent(t, 0));
      soa->SetComponent(t, 1, aos->GetComponent(t, 1));
    }
    image->GetPointData()->SetScalars(soa);
    vtkNew<vtkVarianceOcclusionMap> map;
    map->SetInputComponent(1);
    ok &= Check("SOA double array, component 1", image, map, 2e-6);
  }
  for (auto dims :
    std::vector<std::vector<int>>{ { 1, 1, 1 }, { 2, 1, 3 }, { 5, 2, 1 }, { 3, 3, 2 } })
  {
    vtkNew<vtkVarianceOcclusionMap> map;
    char what[96];
    std::snprintf(what, sizeof(what), "tiny %dx%dx%d", dims[0], dims[1], dims[2]);
    ok &= Check(what, MakeVolume(dims[0], dims[1], dims[2], VTK_UNSIGNED_CHAR, 1), map, 2e-6);
  }
  {
    vtkNew<vtkVarianceOcclusionMap> map;
    map->SetStorageTypeToFloat16();
    // Half precision keeps 11 significant bits: 2^-11 relative on [0, 1].
    ok &= Check("float16 storage", MakeVolume(19, 14, 11, VTK_UNSIGNED_CHAR, 1), map, 1.0 / 2048);
  }

  // The kernels themselves: normalised, and the footprint doubles per level.
  {
    vtkNew<vtkVarianceOcclusionMap> map;
    map->SetInputData(MakeVolume(32, 32, 32, VTK_UNSIGNED_CHAR, 1));
    map->Update();
    for (int level = 0; level < map->GetNumberOfBuiltLevels(); ++level)
    {
      double weights[64];
      const int n = map->GetLevelKernel(level, 0, weights, 64);
      double sum = 0.0;
      for (int i = 0; i < n; ++i)
      {
        sum += weights[i];
      }
      const double expectedSigma = 0.7 * std::ldexp(1.0, 1 + level);
      if (n != 5 || std::abs(sum - 1.0) > 1e-6 ||
        std::abs(map->GetLevelSigma(level) - expectedSigma) > 1e-12)
      {
        std::printf("level %d kernel: %d taps, sum %g, sigma %g (expected 5, 1, %g) FAILED\n",
          level, n, sum, map->GetLevelSigma(level), expectedSigma);
        ok = false;
      }
    }
  }
  return ok ? 0 : 1;
}
