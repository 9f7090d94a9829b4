# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# Prints build times of the map against a bandwidth floor and stock VTK
# filters. Not a test: nothing here is timed by ctest.
add_executable(vtkVarianceOcclusionMapBenchmark vtkVarianceOcclusionMapBenchmark.cxx)
target_link_libraries(vtkVarianceOcclusionMapBenchmark PRIVATE
  VTK::RenderingVarianceOcclusion VTK::TestingVarianceOcclusion VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem
  VTK::ImagingCore VTK::ImagingGeneral VTK::ImagingMath VTK::IOImage VTK::RenderingOpenGL2
  vtkVarianceOcclusionCli)
# The OpenGL loader and library: GLEW and VTK::opengl before VTK 9.4, glad since
# (vtkVarianceOcclusionOpenGL.h).
foreach (_vo_loader IN ITEMS VTK::glad VTK::glew VTK::opengl)
  if (TARGET "${_vo_loader}")
    target_link_libraries(vtkVarianceOcclusionMapBenchmark PRIVATE "${_vo_loader}")
  endif ()
endforeach ()
vtk_module_autoinit(TARGETS vtkVarianceOcclusionMapBenchmark
  MODULES VTK::RenderingVarianceOcclusion VTK::IOImage VTK::RenderingOpenGL2)

# Frame times of the mapper against the stock ray caster.
add_executable(vtkVarianceOcclusionMapperBenchmark vtkVarianceOcclusionMapperBenchmark.cxx)
target_link_libraries(vtkVarianceOcclusionMapperBenchmark PRIVATE
  VTK::RenderingVarianceOcclusion VTK::TestingVarianceOcclusion VTK::CommonCore VTK::CommonSystem VTK::ImagingCore
  VTK::IOImage VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::vtksys
  vtkVarianceOcclusionCli)
vtk_module_autoinit(TARGETS vtkVarianceOcclusionMapperBenchmark
  MODULES VTK::RenderingVarianceOcclusion VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
# The example programs' shared property helper.
target_include_directories(vtkVarianceOcclusionMapperBenchmark PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
