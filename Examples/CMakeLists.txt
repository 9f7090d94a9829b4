# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# Example programs and benchmarks, built against the module.

# What the programs share: options, errors, progress (Cli/).
add_subdirectory(Cli)

# The header check the programs run before a VTK reader sees a file.
add_library(vtkVarianceOcclusionVolumeCheck STATIC
  VolumeCheck/vtkVarianceOcclusionVolumeHeaderCheck.cxx)
target_include_directories(vtkVarianceOcclusionVolumeCheck PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# zlib: the check inflates compressed data to count its voxels.
target_link_libraries(vtkVarianceOcclusionVolumeCheck PUBLIC VTK::vtksys PRIVATE VTK::zlib)

# The main program: renders a volume (or the built-in scene) to a PNG or in a
# window. scripts/run-demo.sh runs it. Options, loading, scene and window
# each have their own source in Viewer/.
add_executable(vtkVarianceOcclusionViewer
  Viewer/vtkVarianceOcclusionViewer.cxx
  Viewer/vtkVarianceOcclusionViewerLoading.cxx
  Viewer/vtkVarianceOcclusionViewerOptions.cxx
  Viewer/vtkVarianceOcclusionViewerScene.cxx
  Viewer/vtkVarianceOcclusionViewerTransfer.cxx
  Viewer/vtkVarianceOcclusionViewerWindow.cxx)
target_link_libraries(vtkVarianceOcclusionViewer PRIVATE
  VTK::RenderingVarianceOcclusion VTK::TestingVarianceOcclusion VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem
  VTK::IOImage VTK::IOXML VTK::ImagingCore VTK::ImagingStatistics VTK::InteractionStyle
  VTK::RenderingCore VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::vtksys
  vtkVarianceOcclusionCli vtkVarianceOcclusionVolumeCheck)
# --colormap reads ParaView's color map JSON through VTK's jsoncpp (Debian's
# VTK uses the system's); without it the option says so.
if (TARGET VTK::jsoncpp)
  target_link_libraries(vtkVarianceOcclusionViewer PRIVATE VTK::jsoncpp)
  target_compile_definitions(vtkVarianceOcclusionViewer PRIVATE VARIANCE_OCCLUSION_VIEWER_JSON=1)
endif ()
vtk_module_autoinit(TARGETS vtkVarianceOcclusionViewer MODULES
  VTK::RenderingVarianceOcclusion VTK::InteractionStyle VTK::RenderingFreeType
  VTK::RenderingOpenGL2)

# The shortest use of the mapper in a pipeline (Examples/Python has the same).
add_executable(VarianceOcclusionPipeline Cxx/VarianceOcclusionPipeline.cxx)
target_link_libraries(VarianceOcclusionPipeline PRIVATE
  VTK::RenderingVarianceOcclusion VTK::TestingVarianceOcclusion VTK::IOImage VTK::InteractionStyle VTK::RenderingCore
  VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS VarianceOcclusionPipeline MODULES
  VTK::RenderingVarianceOcclusion VTK::InteractionStyle VTK::RenderingOpenGL2)

# The programs are installed beside the library, which they find through
# their RUNPATH.
set_target_properties(vtkVarianceOcclusionViewer PROPERTIES
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS vtkVarianceOcclusionViewer RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

add_subdirectory(Benchmarks)
add_subdirectory(FidelityReport)

# Tests of the programs above (Testing/CLI: runs them, compares images).
if (BUILD_TESTING)
  add_subdirectory("${CMAKE_SOURCE_DIR}/Testing/CLI" "${CMAKE_CURRENT_BINARY_DIR}/Testing")
endif ()
