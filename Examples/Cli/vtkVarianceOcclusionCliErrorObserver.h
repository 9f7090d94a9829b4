// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVarianceOcclusionCliErrorObserver
 * @brief   Keeps an object's first error, in one line, instead of VTK's several.
 *
 * Watch an object: its errors and warnings no longer reach the output
 * window; the first error's message is kept for the program to report.
 *
 * @sa
 * vtkVarianceOcclusionCliProgram
 */
#ifndef vtkVarianceOcclusionCliErrorObserver_h
#define vtkVarianceOcclusionCliErrorObserver_h

#include "vtkCommand.h"

#include <string>

class vtkVarianceOcclusionCliErrorObserver : public vtkCommand
{
public:
  static vtkVarianceOcclusionCliErrorObserver* New();
  vtkTypeMacro(vtkVarianceOcclusionCliErrorObserver, vtkCommand);

  void Execute(vtkObject* caller, unsigned long event, void* callData) override;

  /// Observes the object's errors and warnings.
  void Watch(vtkObject* object);

  /// The first error's message; empty when there was none.
  const std::string& GetMessage() const { return this->Message; }

  /// "ERROR: In file, line n\nclass (0x...): message\n\n" as "message".
  static std::string GetMessageOf(const char* vtkText);

protected:
  vtkVarianceOcclusionCliErrorObserver() = default;
  ~vtkVarianceOcclusionCliErrorObserver() override = default;

private:
  std::string Message;

  vtkVarianceOcclusionCliErrorObserver(const vtkVarianceOcclusionCliErrorObserver&) = delete;
  void operator=(const vtkVarianceOcclusionCliErrorObserver&) = delete;
};

#endif
