// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVarianceOcclusionCliProgram
 * @brief   The top level the programs share: errors in one line, never an abort.
 *
 * Run calls the program's own function with VTK's messages kept from the
 * terminal and every exception that escapes it (a reader's bad_alloc, a
 * length_error) turned into one line and a failure. Fail and Warn print
 * "program: message" on stderr, after what is pending on stdout.
 *
 * VTK's messages are dropped (MessagesHidden: the program reports the
 * errors it observes itself) or printed one line each (MessagesOneLine).
 * VTK's logger, which writes errors to stderr besides the output window, is
 * silenced either way.
 *
 * @sa
 * vtkVarianceOcclusionCliArguments vtkVarianceOcclusionCliErrorObserver
 */
#ifndef vtkVarianceOcclusionCliProgram_h
#define vtkVarianceOcclusionCliProgram_h

#include <string>

class vtkVarianceOcclusionCliProgram
{
public:
  enum VTKMessages
  {
    MessagesHidden,
    MessagesOneLine
  };

  /// Runs run(argc, argv) as the program called name; returns its exit status.
  static int Run(
    const char* name, int argc, char* argv[], int (*run)(int, char*[]), VTKMessages messages);

  /// Prints "name: message" on stderr and returns EXIT_FAILURE.
  static int Fail(const std::string& message);

  /// Prints "name: message" on stderr.
  static void Warn(const std::string& message);

  /// The name given to Run.
  static const std::string& GetName();

  /// Whether there is an X display: Debian's VTK aborts without one.
  static bool HasDisplay();

  /// Fails saying how to run the program with a display (under xvfb-run).
  static int FailWithoutDisplay();

  /// The CT scans' folder, ../shared/data beside the source tree.
  static std::string GetDefaultDataDirectory();
};

#endif
