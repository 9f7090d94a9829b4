// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVarianceOcclusionCliArguments.h"

#include "vtkVarianceOcclusionParameters.h"

#include "vtkVarianceOcclusionCliProgram.h"
#include "vtkVarianceOcclusionCliWordTable.h"
#include "vtkVarianceOcclusionCliWords.h"

#include "vtkVarianceOcclusionVolumeMapper.h"

#include <vtksys/SystemTools.hxx>

#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace
{
constexpr double Unbounded = std::numeric_limits<double>::infinity();

// " from 1 to 8", " >= 0", " <= 1" or "": what a range adds to "expects a number".
std::string RangeText(double minimum, double maximum)
{
  char text[96] = "";
  if (minimum > -Unbounded && maximum < Unbounded)
  {
    std::snprintf(text, sizeof(text), " from %.15g to %.15g", minimum, maximum);
  }
  else if (minimum > -Unbounded)
  {
    std::snprintf(text, sizeof(text), " >= %.15g", minimum);
  }
  else if (maximum < Unbounded)
  {
    std::snprintf(text, sizeof(text), " <= %.15g", maximum);
  }
  return text;
}

double Bound(int limit)
{
  return limit == INT_MIN ? -Unbounded : limit == INT_MAX ? Unbounded : limit;
}

bool ToInteger(const std::string& text, int minimum, int maximum, int& value)
{
  double number;
  if (!vtkVarianceOcclusionCliArguments::ToNumber(text, number) || number != std::floor(number) ||
    number < minimum || number > maximum)
  {
    return false;
  }
  value = static_cast<int>(number);
  return true;
}

std::string Got(const std::string& value)
{
  return ", got '" + value + "'";
}
}

//------------------------------------------------------------------------------
vtkVarianceOcclusionCliArguments::vtkVarianceOcclusionCliArguments(int argc, char* argv[])
{
  this->Arguments.Initialize(argc, argv);
  // What vtksys does not know is kept: positional arguments, or a mistyped
  // option, which Parse reports.
  this->Arguments.StoreUnusedArguments(true);
  this->Arguments.SetLineLength(100);
  this->LastArgument = argc > 1 ? argv[argc - 1] : "";
  this->AddFlag("--help", &this->Help, "Print this help and exit.");
  this->AddFlag("-h", &this->Help, "Same as --help.");
}

//------------------------------------------------------------------------------
vtkVarianceOcclusionCliArguments::~vtkVarianceOcclusionCliArguments() = default;

//------------------------------------------------------------------------------
void vtkVarianceOcclusionCliArguments::SetUsage(const std::string& usage)
{
  this->Usage = usage;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionCliArguments::AddFlag(const char* option, bool* value, const char* help)
{
  this->Arguments.AddBooleanArgument(option, value, help);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionCliArguments::AddString(
  const char* option, std::string* value, const char* help)
{
  this->Arguments.AddArgument(option, vtksys::CommandLineArguments::SPACE_ARGUMENT, value, help);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionCliArguments::AddNumber(
  const char* option, double* value, const char* help)
{
  this->AddNumber(option, value, -Unbounded, Unbounded, help);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionCliArguments::AddNumber(
  const char* option, double* value, double minimum, double maximum, const char* help)
{
  this->AddReader(
    option,
    [=](const std::string& text) -> std::string
    {
      double number;
      if (!ToNumber(text, number) || number < minimum || number > maximum)
      {
        return "expects a number" + RangeText(minimum, maximum) + Got(text);
      }
      *value = number;
      return "";
    },
    help);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionCliArguments::AddInteger(const char* option, int* value, const char* help)
{
  this->AddInteger(option, value, INT_MIN, INT_MAX, help);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionCliArguments::AddInteger(
  const char* option, int* value, int minimum, int maximum, const char* help)
{
  this->AddReader(
    option,
    [=](const std::string& text) -> std::string
    {
      if (!ToInteger(text, minimum, maximum, *value))
      {
        return "expects an integer" + RangeText(Bound(minimum), Bound(maximum)) + Got(text);
      }
      return "";
    },
    help);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionCliArguments::AddNumbers(
  const char* option, std::vector<double>* values, const char* help)
{
  this->AddReader(
    option,
    [=](const std::string& text) -> std::string
    {
      std::vector<double> numbers;
      for (const std::string& item : vtksys::SystemTools::SplitString(text, ','))
      {
        double number;
        if (!ToNumber(item, number))
        {
          numbers.clear();
          break;
        }
        numbers.push_back(number);
      }
      if (numbers.size() != values->size())
      {
        return "expects " + std::to_string(values->size()) + " comma-separated numbers" + Got(text);
      }
      *values = numbers;
      return "";
    },
    help);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionCliArguments::AddIntegers(
  const char* option, std::vector<int>* values, int minimum, int maximum, const char* help)
{
  this->AddReader(
    option,
    [=](const std::string& text) -> std::string
    {
      // SplitString gives no item for "": a bad list too.
      std::vector<int> integers;
      for (const std::string& item : vtksys::SystemTools::SplitString(text, ','))
      {
        int integer;
        if (!ToInteger(item, minimum, maximum, integer))
        {
          integers.clear();
          break;
        }
        integers.push_back(integer);
      }
      if (integers.empty())
      {
        return "expects comma-separated integers" + RangeText(Bound(minimum), Bound(maximum)) +
          Got(text);
      }
      *values = integers;
      return "";
    },
    help);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionCliArguments::AddSize(
  const char* option, int size[2], int minimum, int maximum, const char* help)
{
  this->AddReader(
    option,
    [=](const std::string& text) -> std::string
    {
      const std::vector<std::string> items = vtksys::SystemTools::SplitString(text, ',');
      int width, height;
      if (items.empty() || items.size() > 2 || !ToInteger(items[0], minimum, maximum, width) ||
        !ToInteger(items.back(), minimum, maximum, height))
      {
        return "expects N or W,H in pixels" + RangeText(minimum, maximum) + Got(text);
      }
      size[0] = width;
      size[1] = height;
      return "";
    },
    help);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionCliArguments::AddWord(
  const char* option, const vtkVarianceOcclusionCliWordTable& words, int* value, const char* help)
{
  this->AddReader(
    option,
    [=, &words](const std::string& text) -> std::string
    { return words.Find(text, *value) ? "" : "expects " + words.ListWords() + Got(text); },
    help);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionCliArguments::AddWordOrNumber(const char* option,
  const vtkVarianceOcclusionCliWordTable& words, int* value, int numberValue, double* number,
  const char* help)
{
  this->AddReader(
    option,
    [=, &words](const std::string& text) -> std::string
    {
      if (words.Find(text, *value))
      {
        return "";
      }
      if (ToNumber(text, *number))
      {
        *value = numberValue;
        return "";
      }
      return "expects " + words.ListWords("a number") + Got(text);
    },
    help);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionCliArguments::AddLevels(int* levels)
{
  this->AddInteger("--levels", levels, 1,
    vtkVarianceOcclusionParameters::MaximumNumberOfOcclusionLevels,
    "Map levels the occlusion samples, 1 to 8. Default 4.");
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionCliArguments::AddCombine(int* combine)
{
  this->AddWord("--combine", vtkVarianceOcclusionCliWords::Combine(), combine,
    "Along the normal, how levels combine: maximum (default) or average.");
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionCliArguments::AddPerSampleEffects(bool* perSample)
{
  this->AddFlag("--per-sample-effects", perSample,
    "Composite blend mode: each sample estimates its own occlusion and shadows, even inside "
    "a layer of material (default: the layer's first sample's, where its surface is seen).");
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionCliArguments::AddThreshold(int* mode, double* value)
{
  this->AddWordOrNumber("--threshold", vtkVarianceOcclusionCliWords::Threshold(), mode,
    vtkVarianceOcclusionParameters::ThresholdFixedValue, value,
    "Occluder threshold: half-voxel-below (default), isovalue, or a value in data units.");
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionCliArguments::AddEstimator(int* estimator, const char* help)
{
  const char* text = help ? help
                          : "Estimator of the occluding fraction: four-moment-upper (default), "
                            "four-moment-midpoint, four-moment-lower, four-moment-blend or "
                            "chebyshev (the paper's).";
  this->AddWord("--estimator", vtkVarianceOcclusionCliWords::Estimator(), estimator, text);
  this->AddWord(
    "--bound", vtkVarianceOcclusionCliWords::Estimator(), estimator, "Same as --estimator.");
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionCliArguments::AddSampling(int* sampling, int* cones)
{
  this->AddWord("--sampling", vtkVarianceOcclusionCliWords::Sampling(), sampling,
    "Where the levels are sampled: cones (default) over the hemisphere, or normal (the "
    "paper's).");
  this->AddInteger("--cones", cones, 1,
    vtkVarianceOcclusionParameters::MaximumNumberOfOcclusionCones,
    "Cones of --sampling cones, 1 to 16. Default 6.");
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionCliArguments::AddDataDirectory(std::string* directory)
{
  *directory = vtkVarianceOcclusionCliProgram::GetDefaultDataDirectory();
  this->AddString("--data", directory,
    "The CT scans' folder. Default: $VARIANCE_OCCLUSION_DATA, else ../shared/data from the "
    "working folder.");
  this->AddString("--data-dir", directory, "Same as --data.");
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionCliArguments::AddReader(const char* option, Reader read, const char* help)
{
  this->Bindings.emplace_back(new Binding{ this, std::move(read) });
  this->Arguments.AddCallback(option, vtksys::CommandLineArguments::SPACE_ARGUMENT,
    &vtkVarianceOcclusionCliArguments::ReadValue, this->Bindings.back().get(), help);
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionCliArguments::ReadValue(
  const char* option, const char* value, void* binding)
{
  auto* self = static_cast<Binding*>(binding);
  const std::string problem = self->Read(value ? value : "");
  if (!problem.empty())
  {
    self->Self->Failure = std::string(option) + " " + problem;
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionCliArguments::Parse()
{
  if (!this->Arguments.Parse())
  {
    if (this->Failure.empty())
    {
      // vtksys says nothing when the last option lacks its value.
      this->Failure = "option '" + this->LastArgument + "' needs a value (see --help)";
    }
    return vtkVarianceOcclusionCliProgram::Fail(this->Failure);
  }
  int unusedCount = 0;
  char** unused = nullptr;
  this->Arguments.GetUnusedArguments(&unusedCount, &unused);
  for (int i = 1; i < unusedCount && this->Failure.empty(); ++i) // unused[0] is the program
  {
    const std::string argument = unused[i];
    if (argument.size() > 1 && argument[0] == '-')
    {
      this->Failure = "unknown option '" + argument + "' (see --help)";
    }
    else if (!this->AcceptsPositionals)
    {
      this->Failure = "unexpected argument '" + argument + "' (see --help)";
    }
    this->Positionals.push_back(argument);
  }
  this->Arguments.DeleteRemainingArguments(unusedCount, &unused);
  if (!this->Failure.empty())
  {
    return vtkVarianceOcclusionCliProgram::Fail(this->Failure);
  }
  if (this->Help)
  {
    std::printf("%s\n%s", this->Usage.c_str(), this->GetHelp().c_str());
    return EXIT_SUCCESS;
  }
  return -1;
}

//------------------------------------------------------------------------------
std::string vtkVarianceOcclusionCliArguments::GetHelp()
{
  // vtksys separates the options by blank lines; one option a line reads better.
  std::istringstream lines(this->Arguments.GetHelp());
  std::string help, line;
  while (std::getline(lines, line))
  {
    help += line.empty() ? "" : line + "\n";
  }
  return help;
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionCliArguments::ToNumber(const std::string& text, double& value)
{
  char* end = nullptr;
  const double number = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(number))
  {
    return false;
  }
  value = number;
  return true;
}
