# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.12...3.25)

# Three VTK modules, each in its folder with its vtk.module:
#  - VariancePass/: VTK::FiltersVarianceOcclusion, the map and its
#    parameters, no OpenGL;
#  - Module/: VTK::RenderingVarianceOcclusion, the mapper and its GLSL
#    (the top-level vtk.module is a link to its module file);
#  - Testing/Reference/: VTK::TestingVarianceOcclusion, the CPU reference
#    renderer and the scene source, for the tests, the fidelity report and
#    Python.
# Testing/ holds the tests of all three (docs/building.md).
project(VarianceOcclusion VERSION 0.1.0 LANGUAGES C CXX)

include(GNUInstallDirs)
include(CTest)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
# The real CT scans some tests and examples read; they skip where it is missing.
set(VARIANCE_OCCLUSION_DATA_DIRECTORY "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
  "Folder of the CT scans (README.md, *.mha) that some tests read")

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(VARIANCE_OCCLUSION_WRAP_PYTHON "Build the Python package" ON)
option(VARIANCE_OCCLUSION_BUILD_EXAMPLES "Build the example programs and benchmarks" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonSystem ParallelCore
  RenderingCore RenderingOpenGL2 RenderingVolume RenderingVolumeOpenGL2
  RenderingFreeType InteractionStyle IOImage IOXML IOLegacy
  ImagingCore ImagingGeneral ImagingMath ImagingSources ImagingStatistics
  FiltersSources CommonColor TestingCore TestingRendering
  OPTIONAL_COMPONENTS Python WrappingPythonCore jsoncpp ParallelMPI glad glew)
# VTK's OpenGL loader: GLEW up to 9.3, glad from 9.4 (vtkVarianceOcclusionOpenGL.h).
if (NOT TARGET VTK::glad AND NOT TARGET VTK::glew)
  message(FATAL_ERROR "VTK ${VTK_VERSION} exports neither VTK::glad nor VTK::glew, its OpenGL loader")
endif ()
message(STATUS "VTK ${VTK_VERSION} from ${VTK_DIR}")

if (VARIANCE_OCCLUSION_WRAP_PYTHON AND TARGET VTK::WrappingPythonCore)
  include("${CMAKE_SOURCE_DIR}/CMake/PythonDestination.cmake")
endif ()

vtk_module_scan(
  MODULE_FILES
    "${CMAKE_SOURCE_DIR}/VariancePass/vtk.module"
    "${CMAKE_SOURCE_DIR}/Testing/Reference/vtk.module"
    "${CMAKE_SOURCE_DIR}/Module/vtk.module"
  REQUEST_MODULES
    VTK::FiltersVarianceOcclusion
    VTK::RenderingVarianceOcclusion
    VTK::TestingVarianceOcclusion
  PROVIDES_MODULES variance_occlusion_modules
  ENABLE_TESTS     "${BUILD_TESTING}")

# Baselines are plain files in Testing/Data/Baseline; ExternalData only links
# them into the build tree and never downloads anything.
include(ExternalData)
set(ExternalData_OBJECT_STORES "${CMAKE_BINARY_DIR}/ExternalData/Objects")
set(_variance_occlusion_build_arguments
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/vtk-${VTK_MAJOR_VERSION}.${VTK_MINOR_VERSION}"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/VarianceOcclusion"
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           "1"
  TEST_DATA_TARGET    VarianceOcclusionData
  TEST_INPUT_DATA_DIRECTORY  "${CMAKE_SOURCE_DIR}/Testing"
  TEST_OUTPUT_DATA_DIRECTORY "${CMAKE_BINARY_DIR}/Testing")
# The filters and testing modules first, without tests of their own; then
# the rendering module, whose tests are the top-level Testing/ folder
# (Module/../Testing): they use all three.
list(REMOVE_ITEM variance_occlusion_modules VTK::RenderingVarianceOcclusion)
vtk_module_build(
  MODULES             ${variance_occlusion_modules}
  PACKAGE             VarianceOcclusionFilters
  INSTALL_EXPORT      VarianceOcclusionFilters
  TEST_DIRECTORY_NAME "NONE"
  ${_variance_occlusion_build_arguments})
vtk_module_build(
  MODULES             VTK::RenderingVarianceOcclusion
  PACKAGE             VarianceOcclusion
  INSTALL_EXPORT      VarianceOcclusion
  TEST_DIRECTORY_NAME "../Testing"
  # Else the default, CMAKE_BINARY_DIR/TEST_DIRECTORY_NAME, leaves the tree.
  TEST_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary"
  ${_variance_occlusion_build_arguments})
list(APPEND variance_occlusion_modules VTK::RenderingVarianceOcclusion)

# find_package(VarianceOcclusion) for downstream projects.
include(CMakePackageConfigHelpers)
set(_variance_occlusion_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/VarianceOcclusion")
configure_file(CMake/VarianceOcclusionConfig.cmake.in
  "${CMAKE_BINARY_DIR}/VarianceOcclusionConfig.cmake" @ONLY)
# The same package in the build tree, beside vtk_module_build's export of
# it (the ParaView plugin on the system VTK links the module through it).
configure_file(CMake/VarianceOcclusionConfig.cmake.in
  "${CMAKE_BINARY_DIR}/${_variance_occlusion_cmake_destination}/VarianceOcclusionConfig.cmake" @ONLY)
write_basic_package_version_file("${CMAKE_BINARY_DIR}/VarianceOcclusionConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/VarianceOcclusionConfig.cmake"
  "${CMAKE_BINARY_DIR}/VarianceOcclusionConfigVersion.cmake"
  DESTINATION "${_variance_occlusion_cmake_destination}")

if (VARIANCE_OCCLUSION_WRAP_PYTHON AND TARGET VTK::WrappingPythonCore)
  include("${CMAKE_SOURCE_DIR}/CMake/Python.cmake")
endif ()

if (VARIANCE_OCCLUSION_BUILD_EXAMPLES)
  add_subdirectory(Examples)
endif ()

# The ParaView plugin: a separate configure of ParaView/ into
# build/paraview, when paraview-dev is installed (CMake/ParaViewPlugin.cmake).
include("${CMAKE_SOURCE_DIR}/CMake/ParaViewPlugin.cmake")

# LICENSE is installed here, not named in vtk.module: Debian's VTK 9.1 vtk_module_scan has no LICENSE_FILES key.
# The package holds it as /usr/share/doc/variance-occlusion/copyright, where Debian keeps licenses.
install(FILES LICENSE DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/doc/variance-occlusion"
  RENAME copyright)

# A Debian package of the install tree: `cpack -G DEB` in a build configured
# with -DCMAKE_INSTALL_PREFIX=/usr (see the README). Its dependencies come
# from the libraries' own (dpkg-shlibdeps), plus VTK's Python modules.
set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "variance-occlusion")
set(CPACK_PACKAGE_VENDOR "VarianceOcclusion")
set(CPACK_PACKAGE_CONTACT "VarianceOcclusion developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "VTK volume mapper with ambient occlusion and soft shadows for isosurfaces and DVR")
set(CPACK_PACKAGING_INSTALL_PREFIX "${CMAKE_INSTALL_PREFIX}")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3-vtk9, libvtk9-dev")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
include(CPack)

if (BUILD_TESTING)
  ExternalData_Add_Target(VarianceOcclusionData)
  # The install tree, used by another project and by Python.
  add_test(NAME TestVarianceOcclusionInstall
    COMMAND "${CMAKE_SOURCE_DIR}/Testing/Install/run-install-test.sh" "${CMAKE_BINARY_DIR}")
  set_tests_properties(TestVarianceOcclusionInstall PROPERTIES
    PASS_REGULAR_EXPRESSION "downstream ok.*viewer runs.*fidelity report runs.*imported ok" TIMEOUT 600 RUN_SERIAL TRUE)
endif ()
