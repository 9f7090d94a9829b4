// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVarianceOcclusionCliArguments
 * @brief   The programs' command line, on vtksys::CommandLineArguments.
 *
 * Each Add binds an option to a variable, which keeps its value (the
 * default) unless the option is given. Values are read strictly, where
 * vtksys would read "abc" as 0: numbers must be finite numbers, integers
 * whole, lists have their count, sizes are "N" (N x N) or "W,H", words are
 * in their table. Parse reads argv, prints the help for --help or -h (one
 * option a line), and reports the first bad option, an unknown option or a
 * missing value in one line through vtkVarianceOcclusionCliProgram::Fail.
 * What is not an option is kept as a positional argument, where the program
 * takes any (AcceptPositionalArguments), and refused otherwise.
 *
 * @sa
 * vtkVarianceOcclusionCliWordTable vtkVarianceOcclusionCliProgram
 */
#ifndef vtkVarianceOcclusionCliArguments_h
#define vtkVarianceOcclusionCliArguments_h

#include <vtksys/CommandLineArguments.hxx>

#include <functional>
#include <memory>
#include <string>
#include <vector>

class vtkVarianceOcclusionCliWordTable;

class vtkVarianceOcclusionCliArguments
{
public:
  /// argv as main has it; --help and -h are options from the start.
  vtkVarianceOcclusionCliArguments(int argc, char* argv[]);
  ~vtkVarianceOcclusionCliArguments();

  /// What --help prints before the options: the usage line and what the
  /// program does, each line ending in a newline.
  void SetUsage(const std::string& usage);

  void AddFlag(const char* option, bool* value, const char* help);
  void AddString(const char* option, std::string* value, const char* help);
  void AddNumber(const char* option, double* value, const char* help);
  /// A number from minimum to maximum, both included.
  void AddNumber(
    const char* option, double* value, double minimum, double maximum, const char* help);
  void AddInteger(const char* option, int* value, const char* help);
  /// An integer from minimum to maximum, both included.
  void AddInteger(const char* option, int* value, int minimum, int maximum, const char* help);
  /// "a,b,c": exactly as many numbers as values holds now.
  void AddNumbers(const char* option, std::vector<double>* values, const char* help);
  /// "a,b,c": one or more integers, each from minimum to maximum.
  void AddIntegers(
    const char* option, std::vector<int>* values, int minimum, int maximum, const char* help);
  /// "N" for N x N or "W,H", each from minimum to maximum pixels.
  void AddSize(const char* option, int size[2], int minimum, int maximum, const char* help);
  /// One of the table's words, as its value.
  void AddWord(const char* option, const vtkVarianceOcclusionCliWordTable& words, int* value,
    const char* help);
  /// One of the table's words, or a number: then *value is numberValue and
  /// the number goes to *number.
  void AddWordOrNumber(const char* option, const vtkVarianceOcclusionCliWordTable& words,
    int* value, int numberValue, double* number, const char* help);

  ///@{
  /// The occlusion options of vtkVarianceOcclusionParameters, spelled, read
  /// and explained alike in every program: --levels 1 to 8, --combine,
  /// --threshold (a word or a value), --estimator (also spelled --bound),
  /// --sampling and --cones, and the composite blend mode's
  /// --per-sample-effects (CompositeLayerEntryOcclusion off).
  void AddLevels(int* levels);
  void AddCombine(int* combine);
  void AddThreshold(int* mode, double* value);
  void AddEstimator(int* estimator, const char* help = nullptr);
  void AddSampling(int* sampling, int* cones);
  void AddPerSampleEffects(bool* perSample);
  ///@}

  /// --data DIR, also spelled --data-dir: the CT scans' folder. Sets
  /// *directory to the default, vtkVarianceOcclusionCliProgram's.
  void AddDataDirectory(std::string* directory);

  /// Whether the program takes arguments besides the options. Default false.
  void AcceptPositionalArguments(bool accept) { this->AcceptsPositionals = accept; }

  /**
   * Reads the command line. Returns -1 for the program to go on, or the
   * exit status after printing the help (EXIT_SUCCESS) or the failure.
   */
  int Parse();

  /// What was neither an option nor an option's value, in order.
  const std::vector<std::string>& GetPositionalArguments() const { return this->Positionals; }

  /// The options' help as --help prints it.
  std::string GetHelp();

  /// Whole-string and finite: "1e3" is, "1e3x", "" and "nan" are not.
  static bool ToNumber(const std::string& text, double& value);

  vtkVarianceOcclusionCliArguments(const vtkVarianceOcclusionCliArguments&) = delete;
  vtkVarianceOcclusionCliArguments& operator=(const vtkVarianceOcclusionCliArguments&) = delete;

private:
  // An option's reader: the value's problem ("expects ..."), empty if none.
  using Reader = std::function<std::string(const std::string& value)>;
  struct Binding
  {
    vtkVarianceOcclusionCliArguments* Self;
    Reader Read;
  };
  void AddReader(const char* option, Reader read, const char* help);
  static int ReadValue(const char* option, const char* value, void* binding);

  vtksys::CommandLineArguments Arguments;
  std::vector<std::unique_ptr<Binding>> Bindings;
  std::vector<std::string> Positionals;
  std::string Usage;
  std::string Failure;
  std::string LastArgument;
  bool Help = false;
  bool AcceptsPositionals = false;
};

#endif
