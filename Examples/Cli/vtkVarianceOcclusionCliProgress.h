// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVarianceOcclusionCliProgress
 * @brief   Prints an algorithm's progress as "label  42%" on one terminal line.
 *
 * Watch an algorithm with a label: each new percent rewrites the line, and
 * the algorithm's end turns it into "label  done".
 *
 * @sa
 * vtkVarianceOcclusionCliProgram
 */
#ifndef vtkVarianceOcclusionCliProgress_h
#define vtkVarianceOcclusionCliProgress_h

#include "vtkCommand.h"

#include <string>

class vtkVarianceOcclusionCliProgress : public vtkCommand
{
public:
  static vtkVarianceOcclusionCliProgress* New();
  vtkTypeMacro(vtkVarianceOcclusionCliProgress, vtkCommand);

  void Execute(vtkObject* caller, unsigned long event, void* callData) override;

  /// Observes the object's progress and end under this label.
  void Watch(vtkObject* object, const std::string& label);

  /// Ends a line the algorithm left open (it aborted before its end).
  void EndLine();

protected:
  vtkVarianceOcclusionCliProgress() = default;
  ~vtkVarianceOcclusionCliProgress() override = default;

private:
  std::string Label;
  int Last = -1; // the percent shown; -1 when no line is open

  vtkVarianceOcclusionCliProgress(const vtkVarianceOcclusionCliProgress&) = delete;
  void operator=(const vtkVarianceOcclusionCliProgress&) = delete;
};

#endif
