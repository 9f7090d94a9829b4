// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVarianceOcclusionCliProgress.h"

#include "vtkObject.h"

#include <cstdio>

//------------------------------------------------------------------------------
vtkVarianceOcclusionCliProgress* vtkVarianceOcclusionCliProgress::New()
{
  return new vtkVarianceOcclusionCliProgress;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionCliProgress::Execute(vtkObject*, unsigned long event, void* callData)
{
  if (event == vtkCommand::ProgressEvent)
  {
    const int percent = static_cast<int>(100.0 * *static_cast<double*>(callData));
    if (percent != this->Last)
    {
      this->Last = percent;
      std::printf("\r%-16s %3d%%", this->Label.c_str(), percent);
      std::fflush(stdout);
    }
  }
  else if (event == vtkCommand::EndEvent && this->Last >= 0)
  {
    std::printf("\r%-16s done\n", this->Label.c_str());
    this->Last = -1;
  }
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionCliProgress::Watch(vtkObject* object, const std::string& label)
{
  this->Label = label;
  object->AddObserver(vtkCommand::ProgressEvent, this);
  object->AddObserver(vtkCommand::EndEvent, this);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionCliProgress::EndLine()
{
  if (this->Last >= 0)
  {
    std::printf("\n");
    this->Last = -1;
  }
}
