// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVarianceOcclusionCliProgram.h"

#include "vtkVarianceOcclusionCliErrorObserver.h"

#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <new>

namespace
{
std::string ProgramName = "vtkVarianceOcclusion";
}

/// VTK's messages kept from the terminal, or one line each. Errors still
/// reach the observers that report them (vtkObject::GlobalWarningDisplayOff
/// would stop the error macros from firing them at all).
class vtkVarianceOcclusionCliOutputWindow : public vtkOutputWindow
{
public:
  static vtkVarianceOcclusionCliOutputWindow* New();
  vtkTypeMacro(vtkVarianceOcclusionCliOutputWindow, vtkOutputWindow);
  void DisplayText(const char* text) override
  {
    if (this->OneLine && text)
    {
      std::fputs(text, stdout);
    }
  }
  void DisplayErrorText(const char* text) override { this->Say("VTK error: ", text); }
  void DisplayWarningText(const char* text) override { this->Say("VTK warning: ", text); }
  void DisplayGenericWarningText(const char* text) override { this->Say("VTK warning: ", text); }
  void DisplayDebugText(const char*) override {}

  bool OneLine = false;

private:
  void Say(const char* kind, const char* text)
  {
    if (this->OneLine && text)
    {
      vtkVarianceOcclusionCliProgram::Warn(
        kind + vtkVarianceOcclusionCliErrorObserver::GetMessageOf(text));
    }
  }
};
vtkStandardNewMacro(vtkVarianceOcclusionCliOutputWindow);

//------------------------------------------------------------------------------
int vtkVarianceOcclusionCliProgram::Run(
  const char* name, int argc, char* argv[], int (*run)(int, char*[]), VTKMessages messages)
{
  ProgramName = name;
  vtkNew<vtkVarianceOcclusionCliOutputWindow> window;
  window->OneLine = messages == MessagesOneLine;
  vtkOutputWindow::SetInstance(window);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  try
  {
    return run(argc, argv);
  }
  catch (const std::bad_alloc&)
  {
    return Fail("out of memory while reading or rendering the volume");
  }
  catch (const std::exception& exception)
  {
    return Fail(std::string("internal error: ") + exception.what());
  }
  catch (...)
  {
    return Fail("internal error (an unknown exception)");
  }
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionCliProgram::Fail(const std::string& message)
{
  Warn(message);
  return EXIT_FAILURE;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionCliProgram::Warn(const std::string& message)
{
  std::fflush(stdout); // progress first, then the message
  std::fprintf(stderr, "%s: %s\n", ProgramName.c_str(), message.c_str());
}

//------------------------------------------------------------------------------
const std::string& vtkVarianceOcclusionCliProgram::GetName()
{
  return ProgramName;
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionCliProgram::HasDisplay()
{
#if defined(__linux__)
  const char* display = std::getenv("DISPLAY");
  return display && *display;
#else
  return true;
#endif
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionCliProgram::FailWithoutDisplay()
{
  return Fail("no X display (DISPLAY is unset): run it under xvfb-run -a -s \"-screen 0 "
              "1280x1024x24\" or in a desktop session");
}

//------------------------------------------------------------------------------
std::string vtkVarianceOcclusionCliProgram::GetDefaultDataDirectory()
{
  // No folder is compiled in: the programs are installed.
  const char* fromEnvironment = std::getenv("VARIANCE_OCCLUSION_DATA");
  return fromEnvironment && *fromEnvironment ? fromEnvironment : "../shared/data";
}
