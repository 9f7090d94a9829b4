# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# The fidelity report: the mapper and the CPU references on the shared scans.
add_executable(vtkVarianceOcclusionFidelityReport vtkVarianceOcclusionFidelityReport.cxx
  vtkVarianceOcclusionFidelityOpenSurfaces.cxx)
target_link_libraries(vtkVarianceOcclusionFidelityReport PRIVATE
  VTK::RenderingVarianceOcclusion VTK::TestingVarianceOcclusion VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem
  VTK::IOImage VTK::ImagingCore VTK::RenderingCore VTK::RenderingOpenGL2
  VTK::RenderingVolume VTK::RenderingVolumeOpenGL2 VTK::vtksys vtkVarianceOcclusionCli)
vtk_module_autoinit(TARGETS vtkVarianceOcclusionFidelityReport
  MODULES VTK::RenderingVarianceOcclusion VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
# The example programs' shared property helper.
target_include_directories(vtkVarianceOcclusionFidelityReport PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")

set_target_properties(vtkVarianceOcclusionFidelityReport PROPERTIES
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS vtkVarianceOcclusionFidelityReport RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
