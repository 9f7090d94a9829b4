// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// Every bad input gets a clear error (or, for non-finite voxels, a warning),
// never a crash, and a map that exists is free of NaN: no input, an empty
// extent, no scalars, a component out of range, bad spacing (zero, NaN,
// infinite, squares that under- or overflow), extreme anisotropy (a
// warning, and a finite map at once), too few tuples,
// a map larger than MaximumMemorySize or than any memory, no finite value.
// A constant volume is no error: its map is valid and all zero.

#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionTestMapReference.h"

#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace
{
vtkSmartPointer<vtkImageData> Ramp(int n, int type = VTK_FLOAT, int components = 1)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->AllocateScalars(type, components);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  for (vtkIdType t = 0; t < scalars->GetNumberOfTuples(); ++t)
  {
    for (int c = 0; c < components; ++c)
    {
      scalars->SetComponent(t, c, (t * 7 + c) % 23);
    }
  }
  return image;
}

struct Checker
{
  bool Ok = true;

  /// Builds `map` from `image`, expects an error containing `expected`, and
  /// an empty output afterwards.
  void ExpectError(const char* what, vtkVarianceOcclusionMap* map, vtkImageData* image,
    const std::string& expected)
  {
    vtkNew<vtkTest::ErrorObserver> errors;
    const unsigned long id = map->AddObserver(vtkCommand::ErrorEvent, errors);
    const unsigned long executiveId =
      map->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
    map->SetInputData(image);
    map->Update();
    bool ok = errors->GetError() && errors->GetErrorMessage().find(expected) != std::string::npos;
    // The observer keeps the last message (ours is followed by the
    // executive's "returned failure"): show the line that says why.
    std::string message = errors->GetErrorMessage();
    const size_t at = message.find(expected);
    if (at != std::string::npos)
    {
      const size_t begin = message.rfind('\n', at);
      const size_t end = message.find('\n', at);
      message = message.substr(begin == std::string::npos ? 0 : begin + 1,
        end == std::string::npos ? std::string::npos : end - begin - 1);
    }
    ok = ok && map->GetNumberOfBuiltLevels() == 0 && map->GetOutput()->GetNumberOfBlocks() == 0;
    std::printf("%-40s %s\n  %s\n", what, ok ? "ok" : "FAILED", message.c_str());
    map->RemoveObserver(id);
    map->GetExecutive()->RemoveObserver(executiveId);
    this->Ok &= ok;
  }

  /// Builds `map` from `image` and expects a map with no NaN and no error.
  void ExpectMap(const char* what, vtkVarianceOcclusionMap* map, vtkImageData* image)
  {
    vtkNew<vtkTest::ErrorObserver> errors;
    const unsigned long id = map->AddObserver(vtkCommand::ErrorEvent, errors);
    map->SetInputData(image);
    map->Update();
    const bool ok = !errors->GetError() && map->GetNumberOfBuiltLevels() > 0 &&
      !vtkVarianceOcclusionTest::HasNonFinite(map);
    std::printf("%-40s %s\n", what, ok ? "ok" : "FAILED");
    map->RemoveObserver(id);
    this->Ok &= ok;
  }
};
} // namespace

int TestVarianceOcclusionMapBadInput(int, char*[])
{
  Checker check;

  {
    vtkNew<vtkVarianceOcclusionMap> map;
    check.ExpectError("no input", map, nullptr, "No input image");
  }
  {
    vtkNew<vtkVarianceOcclusionMap> map;
    vtkNew<vtkImageData> empty;
    empty->SetExtent(0, -1, 0, -1, 0, -1);
    check.ExpectError("empty extent", map, empty, "is empty");
  }
  {
    vtkNew<vtkVarianceOcclusionMap> map;
    vtkNew<vtkImageData> bare;
    bare->SetDimensions(8, 8, 8);
    check.ExpectError("no scalars", map, bare, "no point scalars");
  }
  {
    vtkNew<vtkVarianceOcclusionMap> map;
    map->SetInputComponent(3);
    check.ExpectError("component out of range", map, Ramp(8, VTK_FLOAT, 3), "out of range");
  }
  {
    vtkNew<vtkVarianceOcclusionMap> map;
    auto image = Ramp(8);
    image->SetSpacing(1.0, 0.0, 1.0);
    check.ExpectError("zero spacing", map, image, "spacing must be positive");
    image->SetSpacing(1.0, 1.0, std::numeric_limits<double>::quiet_NaN());
    check.ExpectError("NaN spacing", map, image, "spacing must be positive");
    image->SetSpacing(1.0, std::numeric_limits<double>::infinity(), 1.0);
    check.ExpectError("infinite spacing", map, image, "spacing must be positive");
    // Squares that underflow or overflow a double.
    image->SetSpacing(1e-200, 1.0, 1.0);
    check.ExpectError("spacing 1e-200", map, image, "between 1e-100 and 1e100");
    image->SetSpacing(1.0, 1e200, 1.0);
    check.ExpectError("spacing 1e200", map, image, "between 1e-100 and 1e100");
  }
  // Extreme anisotropy: a blur wider than its axis is held at the axis'
  // length, with a warning, so the build ends at once (it used to loop for
  // ever past about 1.5e4) and the map is finite. The test's timeout
  // catches a hang.
  for (double anisotropy : { 1.5e4, 1e8, 1e90 })
  {
    vtkNew<vtkVarianceOcclusionMap> map;
    vtkNew<vtkTest::ErrorObserver> warnings;
    map->AddObserver(vtkCommand::WarningEvent, warnings);
    auto image = Ramp(12);
    image->SetSpacing(1.0, 1.0 / anisotropy, 1.0);
    const std::string what = "anisotropy " + std::to_string(anisotropy);
    check.ExpectMap(what.c_str(), map, image);
    const bool warned = warnings->GetWarning() &&
      warnings->GetWarningMessage().find("limited to the volume's extent") != std::string::npos;
    std::printf("  ... warned of the limited footprint: %s\n", warned ? "ok" : "FAILED");
    check.Ok &= warned;
  }
  {
    vtkNew<vtkVarianceOcclusionMap> map;
    vtkNew<vtkImageData> image;
    image->SetDimensions(16, 16, 16);
    vtkNew<vtkFloatArray> values;
    values->SetNumberOfTuples(100);
    values->FillValue(1.0f);
    image->GetPointData()->SetScalars(values);
    check.ExpectError("fewer tuples than points", map, image, "tuples but the image has");
  }
  {
    vtkNew<vtkVarianceOcclusionMap> map;
    map->SetMaximumMemorySize(100 << 10); // the levels alone need 300 KiB
    auto image = Ramp(64);
    check.ExpectError("map larger than MaximumMemorySize", map, image, "MaximumMemorySize");
    // The same volume builds once the limit allows it.
    map->SetMaximumMemorySize(64 << 20);
    check.ExpectMap("  ... and within a larger limit", map, image);
  }
  {
    // A volume that cannot exist: the check comes before any allocation and
    // before the scalars are read.
    vtkNew<vtkVarianceOcclusionMap> map;
    vtkNew<vtkImageData> image;
    image->SetDimensions(200000, 200000, 100000);
    vtkNew<vtkUnsignedCharArray> values;
    values->SetNumberOfTuples(8);
    values->FillValue(0);
    image->GetPointData()->SetScalars(values);
    check.ExpectError("dimensions beyond memory", map, image, "MiB allowed");
  }
  {
    vtkNew<vtkVarianceOcclusionMap> map;
    auto image = Ramp(8);
    vtkDataArray* scalars = image->GetPointData()->GetScalars();
    for (vtkIdType t = 0; t < scalars->GetNumberOfTuples(); ++t)
    {
      scalars->SetComponent(t, 0, std::numeric_limits<double>::quiet_NaN());
    }
    check.ExpectError("no finite value (all NaN)", map, image, "no finite value");
  }

  // A constant volume: zero variance is a valid map, all moments 0.
  {
    vtkNew<vtkVarianceOcclusionMap> map;
    auto image = Ramp(12, VTK_UNSIGNED_SHORT);
    image->GetPointData()->GetScalars()->Fill(1234.0);
    check.ExpectMap("constant volume", map, image);
    double largest = 0.0;
    for (int level = 0; level < map->GetNumberOfBuiltLevels(); ++level)
    {
      vtkDataArray* moments = map->GetLevel(level)->GetPointData()->GetArray("Moments");
      for (int c = 0; c < moments->GetNumberOfComponents(); ++c)
      {
        double range[2];
        moments->GetRange(range, c);
        largest = std::max({ largest, std::abs(range[0]), std::abs(range[1]) });
      }
    }
    const bool ok = largest == 0.0 && map->GetScalarScale() == 1.0 &&
      map->GetScalarShift() == 1234.0 && map->NormalizeValue(1234.0) == 0.0;
    std::printf("  ... all moments 0, scale 1, shift 1234 %s (largest |moment| %g)\n",
      ok ? "ok" : "FAILED", largest);
    check.Ok &= ok;
  }

  // NaN and +-Inf voxels: a warning, counted, and mapped as documented (the
  // reference treats them the same way), with no NaN in the map.
  for (int type : { VTK_FLOAT, VTK_DOUBLE })
  {
    vtkNew<vtkVarianceOcclusionMap> map;
    auto image = Ramp(13, type);
    vtkDataArray* scalars = image->GetPointData()->GetScalars();
    scalars->SetComponent(5, 0, std::numeric_limits<double>::quiet_NaN());
    scalars->SetComponent(700, 0, std::numeric_limits<double>::infinity());
    scalars->SetComponent(701, 0, -std::numeric_limits<double>::infinity());
    scalars->SetComponent(1500, 0, std::numeric_limits<double>::quiet_NaN());
    vtkNew<vtkTest::ErrorObserver> warnings;
    map->AddObserver(vtkCommand::WarningEvent, warnings);
    check.ExpectMap(
      type == VTK_FLOAT ? "NaN/Inf voxels (float)" : "NaN/Inf voxels (double)", map, image);
    const double error = vtkVarianceOcclusionTest::MaximumError(image, map);
    const bool ok = warnings->GetWarning() &&
      warnings->GetWarningMessage().find("4 non-finite") != std::string::npos &&
      map->GetNumberOfNonFiniteValues() == 4 && map->GetScalarShift() == 0.0 &&
      map->GetScalarScale() == 1.0 / 22.0 && error < 2e-6;
    std::printf("  ... warning \"%s\", 4 counted, range of the finite values, error %.3g %s\n",
      warnings->GetWarningMessage()
        .substr(warnings->GetWarningMessage().find("): ") + 3, 40)
        .c_str(),
      error, ok ? "ok" : "FAILED");
    check.Ok &= ok;
  }

  // After all these failures the same filter still builds a good map.
  {
    vtkNew<vtkVarianceOcclusionMap> map;
    vtkNew<vtkTest::ErrorObserver> errors;
    map->AddObserver(vtkCommand::ErrorEvent, errors);
    map->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
    map->SetInputData(Ramp(8, VTK_FLOAT, 1));
    map->SetInputComponent(2);
    map->Update();
    map->SetInputComponent(0);
    check.ExpectMap("recovers after an error", map, Ramp(8));
  }
  return check.Ok ? 0 : 1;
}
