// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// A program of another project, built against the installed module.
#include "vtkNew.h"
#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include <cstdio>

int main()
{
  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  vtkNew<vtkVarianceOcclusionMap> map;
  std::printf("%s with %s: downstream ok\n", mapper->GetClassName(), map->GetClassName());
  return 0;
}
