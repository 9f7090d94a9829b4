# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# What the example programs share: argument parsing, the top-level error
# handling, the progress line and the words of the options.
add_library(vtkVarianceOcclusionCli STATIC
  vtkVarianceOcclusionCliArguments.cxx
  vtkVarianceOcclusionCliErrorObserver.cxx
  vtkVarianceOcclusionCliMedian.cxx
  vtkVarianceOcclusionCliProgram.cxx
  vtkVarianceOcclusionCliProgress.cxx
  vtkVarianceOcclusionCliWordTable.cxx
  vtkVarianceOcclusionCliWords.cxx)
target_include_directories(vtkVarianceOcclusionCli PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(vtkVarianceOcclusionCli
  PUBLIC VTK::CommonCore VTK::vtksys
  PRIVATE VTK::RenderingVarianceOcclusion)
