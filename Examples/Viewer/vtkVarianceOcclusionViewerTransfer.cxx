// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVarianceOcclusionViewerTransfer.h"

#include "vtkColorTransferFunction.h"
#include "vtkPiecewiseFunction.h"

#if VARIANCE_OCCLUSION_VIEWER_JSON
#include "vtk_jsoncpp.h"
#endif

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

namespace
{
// A point of a preset: where (Hounsfield units, or a fraction of the range),
// the color and the opacity.
struct PresetPoint
{
  double Hounsfield;
  double Fraction;
  double Rgb[3];
  double Opacity;
};

// bone: nothing below soft bone, then a ramp to nearly opaque dense bone.
const std::vector<PresetPoint>& BonePoints()
{
  static const std::vector<PresetPoint> points{
    { 150.0, 0.30, { 0.55, 0.25, 0.15 }, 0.0 },
    { 300.0, 0.40, { 0.88, 0.72, 0.55 }, 0.15 },
    { 700.0, 0.60, { 0.98, 0.94, 0.86 }, 0.7 },
    { 1500.0, 1.00, { 1.0, 1.0, 0.97 }, 0.9 },
  };
  return points;
}

// skin-and-bone: a thin translucent skin layer, clear soft tissue, then bone.
const std::vector<PresetPoint>& SkinAndBonePoints()
{
  static const std::vector<PresetPoint> points{
    { -700.0, 0.10, { 0.70, 0.40, 0.30 }, 0.0 },
    { -500.0, 0.15, { 0.85, 0.55, 0.45 }, 0.08 },
    { -200.0, 0.22, { 0.90, 0.62, 0.52 }, 0.08 },
    { 0.0, 0.27, { 0.90, 0.62, 0.52 }, 0.0 },
    { 150.0, 0.32, { 0.88, 0.72, 0.55 }, 0.0 },
    { 400.0, 0.45, { 0.95, 0.90, 0.80 }, 0.5 },
    { 1500.0, 1.00, { 1.0, 1.0, 0.97 }, 0.9 },
  };
  return points;
}

bool IsHounsfield(const double range[2])
{
  return range[0] <= -500.0 && range[1] >= 500.0;
}

#if VARIANCE_OCCLUSION_VIEWER_JSON
// The numbers of member key of entry, a multiple of stride; false with the
// reason in failure.
bool ReadNumbers(const Json::Value& entry, const char* key, size_t stride,
  std::vector<double>& numbers, std::string& failure)
{
  const Json::Value& array = entry[key];
  if (!array.isArray())
  {
    failure = std::string("\"") + key + "\" is not an array";
    return false;
  }
  if (array.size() == 0 || array.size() % stride != 0)
  {
    failure = std::string("\"") + key + "\" has " + std::to_string(array.size()) +
      " numbers, expected a positive multiple of " + std::to_string(stride);
    return false;
  }
  numbers.clear();
  for (Json::ArrayIndex i = 0; i < array.size(); ++i)
  {
    if (!array[i].isNumeric() || !std::isfinite(array[i].asDouble()))
    {
      failure = std::string("\"") + key + "\"[" + std::to_string(i) + "] is not a finite number";
      return false;
    }
    numbers.push_back(array[i].asDouble());
  }
  for (size_t i = stride; i < numbers.size(); i += stride)
  {
    if (numbers[i] < numbers[i - stride])
    {
      failure = std::string("\"") + key + "\": the x values decrease at point " +
        std::to_string(i / stride);
      return false;
    }
  }
  return true;
}

// True when every value at offsets first.. of each stride lies in [0, 1].
bool InUnitInterval(const std::vector<double>& numbers, size_t stride, size_t first, size_t count)
{
  for (size_t i = 0; i < numbers.size(); i += stride)
  {
    for (size_t k = first; k < first + count; ++k)
    {
      if (numbers[i + k] < 0.0 || numbers[i + k] > 1.0)
      {
        return false;
      }
    }
  }
  return true;
}
#endif
} // namespace

//------------------------------------------------------------------------------
const vtkVarianceOcclusionCliWordTable& vtkVarianceOcclusionViewerPresetWords()
{
  static const vtkVarianceOcclusionCliWordTable table{
    { "bone", vtkVarianceOcclusionViewerPresetBone },
    { "skin-and-bone", vtkVarianceOcclusionViewerPresetSkinAndBone },
  };
  return table;
}

//------------------------------------------------------------------------------
const char* vtkVarianceOcclusionViewerPresetHelp()
{
  return "With --blend composite: the transfer function, bone (default) or skin-and-bone. "
         "In Hounsfield units when the range looks like CT in HU (from <= -500 to >= 500), "
         "else at fractions f of the range. bone: opacity 0 at 150 HU (f 0.3), 0.15 at 300 "
         "(0.4), 0.7 at 700 (0.6), 0.9 at 1500 (1). skin-and-bone: skin 0.08 from -500 to "
         "-200 HU (f 0.15-0.22), clear from 0 to 150 HU (0.27-0.32), bone 0.5 at 400 HU "
         "(0.45), 0.9 at 1500 (1). Opacities are per voxel (the smallest spacing).";
}

//------------------------------------------------------------------------------
std::string vtkVarianceOcclusionViewerApplyPreset(
  int preset, const double range[2], vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity)
{
  const std::vector<PresetPoint>& points =
    preset == vtkVarianceOcclusionViewerPresetSkinAndBone ? SkinAndBonePoints() : BonePoints();
  const bool hounsfield = IsHounsfield(range);
  color->RemoveAllPoints();
  opacity->RemoveAllPoints();
  for (const PresetPoint& p : points)
  {
    const double x = hounsfield ? p.Hounsfield : range[0] + p.Fraction * (range[1] - range[0]);
    color->AddRGBPoint(x, p.Rgb[0], p.Rgb[1], p.Rgb[2]);
    opacity->AddPoint(x, p.Opacity);
  }
  return hounsfield ? "Hounsfield units" : "fractions of the range";
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionReadViewerColorMap(const std::string& fileName,
  vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity, bool& hasOpacity,
  std::string& name, std::string& failure)
{
  hasOpacity = false;
  const std::string prefix = "cannot read the color map '" + fileName + "': ";
#if VARIANCE_OCCLUSION_VIEWER_JSON
  if (!vtksys::SystemTools::FileExists(fileName, true))
  {
    failure = prefix + "no such file";
    return false;
  }
  std::ifstream file(fileName, std::ios::binary);
  if (!file)
  {
    failure = prefix + "cannot open it";
    return false;
  }
  Json::CharReaderBuilder builder;
  builder["collectComments"] = false;
  Json::Value root;
  std::string errors;
  if (!Json::parseFromStream(builder, file, &root, &errors))
  {
    // jsoncpp's message spans lines ("* Line 3, Column 1\n  Missing ..."):
    // its first error on one line.
    std::string first;
    std::istringstream lines(errors);
    std::string line;
    for (int n = 0; n < 2 && std::getline(lines, line); ++n)
    {
      const size_t start = line.find_first_not_of("* ");
      if (start != std::string::npos)
      {
        first += (first.empty() ? "" : ": ") + line.substr(start);
      }
    }
    if (first.empty())
    {
      first = "a syntax error";
    }
    failure = prefix + "not valid JSON: " + first;
    return false;
  }
  const Json::Value* entry = &root;
  if (root.isArray())
  {
    if (root.size() == 0)
    {
      failure = prefix + "an empty array, expected color map objects";
      return false;
    }
    entry = &root[0];
  }
  if (!entry->isObject())
  {
    failure = prefix + "expected an array of color map objects (ParaView's Export color map)";
    return false;
  }
  name = (*entry)["Name"].isString() ? (*entry)["Name"].asString() : std::string();
  if (!entry->isMember("RGBPoints"))
  {
    failure = prefix + "no \"RGBPoints\"";
    return false;
  }
  std::vector<double> rgb;
  if (!ReadNumbers(*entry, "RGBPoints", 4, rgb, failure))
  {
    failure = prefix + failure;
    return false;
  }
  if (!InUnitInterval(rgb, 4, 1, 3))
  {
    failure = prefix + "\"RGBPoints\" has a color component outside [0, 1]";
    return false;
  }
  std::vector<double> points;
  if (entry->isMember("Points"))
  {
    if (!ReadNumbers(*entry, "Points", 4, points, failure))
    {
      failure = prefix + failure;
      return false;
    }
    if (!InUnitInterval(points, 4, 1, 3))
    {
      failure = prefix + "\"Points\" has an opacity, midpoint or sharpness outside [0, 1]";
      return false;
    }
    hasOpacity = true;
  }
  std::string space = "RGB";
  if (entry->isMember("ColorSpace"))
  {
    if (!(*entry)["ColorSpace"].isString())
    {
      failure = prefix + "\"ColorSpace\" is not a string";
      return false;
    }
    space = (*entry)["ColorSpace"].asString();
  }
  color->RemoveAllPoints();
  if (space == "RGB")
  {
    color->SetColorSpaceToRGB();
  }
  else if (space == "HSV")
  {
    color->SetColorSpaceToHSV();
  }
  else if (space == "Lab" || space == "CIELAB")
  {
    color->SetColorSpaceToLab();
  }
  else if (space == "Diverging")
  {
    color->SetColorSpaceToDiverging();
  }
  else if (space == "Lab/CIEDE2000")
  {
    color->SetColorSpaceToLabCIEDE2000();
  }
  else if (space == "Step")
  {
    color->SetColorSpaceToStep();
  }
  else
  {
    failure = prefix + "unknown \"ColorSpace\" '" + space +
      "' (RGB, HSV, Lab, CIELAB, Diverging, Lab/CIEDE2000 or Step)";
    return false;
  }
  for (size_t i = 0; i < rgb.size(); i += 4)
  {
    color->AddRGBPoint(rgb[i], rgb[i + 1], rgb[i + 2], rgb[i + 3]);
  }
  if (hasOpacity)
  {
    opacity->RemoveAllPoints();
    for (size_t i = 0; i < points.size(); i += 4)
    {
      opacity->AddPoint(points[i], points[i + 1], points[i + 2], points[i + 3]);
    }
  }
  return true;
#else
  (void)color;
  (void)opacity;
  (void)name;
  failure = prefix + "this viewer was built without VTK's jsoncpp";
  return false;
#endif
}
