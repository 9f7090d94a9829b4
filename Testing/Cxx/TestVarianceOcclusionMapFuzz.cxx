// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// Fuzzing the map builder: random volumes (dimensions 1 to 24 per axis,
// every scalar type, 1 to 3 components, values with NaN, Inf and denormals,
// wild spacings from 1e-150 to 1e150, zero, negative and NaN) built with
// random start levels, levels, moments, storage and memory limits. Each
// build must end, with either an error or a map free of NaN. The corpus
// Testing/Data/Fuzz/map-corpus.txt (one seed a line: cases that once
// failed) runs first, then VARIANCE_OCCLUSION_FUZZ_ITERATIONS random seeds
// (200 by default; scripts/fuzz.sh runs as many as asked).

#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionTestMapReference.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace
{
const int ScalarTypes[] = { VTK_CHAR, VTK_SIGNED_CHAR, VTK_UNSIGNED_CHAR, VTK_SHORT,
  VTK_UNSIGNED_SHORT, VTK_INT, VTK_UNSIGNED_INT, VTK_LONG, VTK_UNSIGNED_LONG, VTK_LONG_LONG,
  VTK_UNSIGNED_LONG_LONG, VTK_FLOAT, VTK_DOUBLE };

double WildSpacing(std::mt19937_64& random)
{
  std::uniform_int_distribution<int> kind(0, 29);
  std::uniform_real_distribution<double> exponent(-150.0, 150.0), unit(0.1, 10.0);
  switch (kind(random))
  {
    case 0:
      return 0.0;
    case 1:
      return -unit(random);
    case 2:
      return std::numeric_limits<double>::quiet_NaN();
    case 3:
      return std::numeric_limits<double>::infinity();
    case 4:
    case 5:
    case 6:
    case 7:
      return std::pow(10.0, exponent(random));
    default:
      return unit(random);
  }
}

double WildValue(std::mt19937_64& random, bool floating)
{
  std::uniform_int_distribution<int> kind(0, 19);
  std::uniform_real_distribution<double> value(-300.0, 300.0);
  if (floating)
  {
    switch (kind(random))
    {
      case 0:
        return std::numeric_limits<double>::quiet_NaN();
      case 1:
        return std::numeric_limits<double>::infinity();
      case 2:
        return -std::numeric_limits<double>::infinity();
      case 3:
        return std::numeric_limits<float>::denorm_min();
      case 4:
        return std::numeric_limits<float>::max();
      default:
        break;
    }
  }
  return value(random);
}

/// One case; false when the build neither errs nor gives a clean map.
bool RunCase(std::uint64_t seed, std::string& description)
{
  std::mt19937_64 random(seed);
  std::uniform_int_distribution<int> size(1, 24), type(0, 12), components(1, 3), level(0, 2),
    levels(1, 8), moments(0, 1), storage(0, 1), coin(0, 3);
  int dims[3] = { size(random), size(random), size(random) };
  const int scalarType = ScalarTypes[type(random)];
  const int comps = components(random);
  const double spacing[3] = { WildSpacing(random), WildSpacing(random), WildSpacing(random) };
  vtkNew<vtkImageData> image;
  image->SetDimensions(dims);
  image->SetSpacing(spacing[0], spacing[1], spacing[2]);
  image->AllocateScalars(scalarType, comps);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const bool floating = scalarType == VTK_FLOAT || scalarType == VTK_DOUBLE;
  for (vtkIdType t = 0; t < scalars->GetNumberOfTuples(); ++t)
  {
    for (int c = 0; c < comps; ++c)
    {
      scalars->SetComponent(t, c, WildValue(random, floating));
    }
  }
  vtkNew<vtkVarianceOcclusionMap> map;
  vtkNew<vtkTest::ErrorObserver> errors;
  map->AddObserver(vtkCommand::ErrorEvent, errors);
  map->AddObserver(vtkCommand::WarningEvent, errors);
  map->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  map->SetStartLevel(level(random));
  map->SetNumberOfLevels(levels(random));
  map->SetNumberOfMoments(moments(random) ? 4 : 2);
  map->SetStorageType(storage(random));
  map->SetInputComponent(coin(random) == 0 ? comps : 0);
  if (coin(random) == 0)
  {
    map->SetMaximumMemorySize(1e-3 * size(random));
  }
  map->SetInputData(image);
  map->Update();
  char text[256];
  std::snprintf(text, sizeof(text), "%d x %d x %d %s x%d, spacing %g %g %g", dims[0], dims[1],
    dims[2], vtkImageScalarTypeNameMacro(scalarType), comps, spacing[0], spacing[1], spacing[2]);
  description = text;
  // (Warnings, such as non-finite voxels or a limited footprint, still
  // leave a map.)
  const bool erred = errors->GetError();
  const bool built = map->GetNumberOfBuiltLevels() > 0;
  return erred ? !built : (built && !vtkVarianceOcclusionTest::HasNonFinite(map));
}
}

int TestVarianceOcclusionMapFuzz(int, char*[])
{
  std::vector<std::uint64_t> seeds;
  std::ifstream corpus(VARIANCE_OCCLUSION_FUZZ_CORPUS_DIRECTORY "/map-corpus.txt");
  std::string line;
  while (std::getline(corpus, line))
  {
    if (!line.empty() && line[0] != '#')
    {
      seeds.push_back(std::strtoull(line.c_str(), nullptr, 10));
    }
  }
  const size_t corpusSize = seeds.size();
  const char* count = std::getenv("VARIANCE_OCCLUSION_FUZZ_ITERATIONS");
  const int iterations = count ? std::atoi(count) : 200;
  const char* base = std::getenv("VARIANCE_OCCLUSION_FUZZ_SEED");
  const std::uint64_t first = base ? std::strtoull(base, nullptr, 10) : 1;
  for (int i = 0; i < iterations; ++i)
  {
    seeds.push_back(first + static_cast<std::uint64_t>(i));
  }
  int failures = 0;
  for (size_t i = 0; i < seeds.size(); ++i)
  {
    std::string description;
    if (!RunCase(seeds[i], description))
    {
      std::printf(
        "FAILED seed %llu: %s\n", static_cast<unsigned long long>(seeds[i]), description.c_str());
      ++failures;
    }
  }
  std::printf("map fuzz: %zu corpus cases and %d random cases, %d failed\n", corpusSize, iterations,
    failures);
  return failures == 0 ? 0 : 1;
}
