// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVarianceOcclusionCliErrorObserver.h"

#include "vtkObject.h"

#include <algorithm>

//------------------------------------------------------------------------------
vtkVarianceOcclusionCliErrorObserver* vtkVarianceOcclusionCliErrorObserver::New()
{
  return new vtkVarianceOcclusionCliErrorObserver;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionCliErrorObserver::Execute(vtkObject*, unsigned long event, void* callData)
{
  if (event == vtkCommand::ErrorEvent && callData && this->Message.empty())
  {
    this->Message = GetMessageOf(static_cast<const char*>(callData));
  }
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionCliErrorObserver::Watch(vtkObject* object)
{
  object->AddObserver(vtkCommand::ErrorEvent, this);
  object->AddObserver(vtkCommand::WarningEvent, this);
}

//------------------------------------------------------------------------------
std::string vtkVarianceOcclusionCliErrorObserver::GetMessageOf(const char* vtkText)
{
  std::string text = vtkText;
  const size_t start = text.find("): ");
  text = start == std::string::npos ? text : text.substr(start + 3);
  text.erase(std::remove(text.begin(), text.end(), '\n'), text.end());
  return text;
}
