# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.12...3.25)

# The ParaView plugin: its own CMake project, driven by the top-level
# CMakeLists.txt with ExternalProject into build/paraview (see
# CMake/ParaViewPlugin.cmake), for ParaView 5.11 to 6.1. It can also be
# configured alone:
#   cmake -S ParaView -B build/paraview -DParaView_DIR=... \
#     [-DVarianceOcclusion_DIR=build/lib/cmake/VarianceOcclusion] \
#     [-DVARIANCE_OCCLUSION_PYTHON3_PARAVIEW=build/python3-paraview/root]
# Where ParaView has a VTK of its own (5.11, 5.13: libraries *-pvX.Y), it
# builds the same VTK::FiltersVarianceOcclusion and
# VTK::RenderingVarianceOcclusion modules against that VTK (one
# vtk_module_build, the VTK:: namespace; not the testing module), then the
# plugin (a second
# vtk_module_build through paraview_add_plugin, the VarianceOcclusion::
# namespace): one build cannot mix namespaces. Both libraries land in one
# plugin folder and find each other through RUNPATH $ORIGIN. Where
# ParaView is built on the system VTK (6.1), VarianceOcclusion_DIR names
# the main build's module, and only the plugin is built.
project(VarianceOcclusionParaView VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
set(BUILD_SHARED_LIBS ON)

get_filename_component(VARIANCE_OCCLUSION_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)
set(VARIANCE_OCCLUSION_PYTHON3_PARAVIEW "" CACHE PATH
  "Root of python3-paraview (holds usr/bin/pvpython* and usr/lib/python3/dist-packages): / where it is installed, else its extracted copy from scripts/fetch-pvpython.sh")

include("${CMAKE_CURRENT_SOURCE_DIR}/CMake/VarianceOcclusionFindParaView.cmake")

include(GNUInstallDirs)
set(_plugin_subdirectory "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins")
set(_plugin_directory "${CMAKE_INSTALL_LIBDIR}/${_plugin_subdirectory}/VarianceOcclusion")
# Both libraries in one folder; each finds the other (and ParaView's, in the
# system folder) through $ORIGIN.
set(CMAKE_BUILD_RPATH "$ORIGIN")
set(CMAKE_INSTALL_RPATH "$ORIGIN")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${_plugin_directory}")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# 1. The VTK module: the main build's, where ParaView shares its VTK, else
# built again against ParaView's. vtk_module_build adds the folder that
# holds vtk.module (the repository root, whose CMakeLists.txt then only
# defines the library), so scan a copy from a folder that forwards there.
if (VarianceOcclusion_DIR)
  find_package(VarianceOcclusion REQUIRED CONFIG)
  if (NOT VTK_VERSION VERSION_EQUAL VarianceOcclusion_VTK_VERSION)
    message(FATAL_ERROR "ParaView's VTK ${VTK_VERSION} is not the VTK "
      "${VarianceOcclusion_VTK_VERSION} the module in ${VarianceOcclusion_DIR} was built against")
  endif ()
else ()
  # The module folders are outside this project's: VTK 9.2 and later (every
  # ParaView this plugin supports) build them under this build's folder.
  vtk_module_scan(
    MODULE_FILES
      "${VARIANCE_OCCLUSION_SOURCE_DIR}/VariancePass/vtk.module"
      "${VARIANCE_OCCLUSION_SOURCE_DIR}/Module/vtk.module"
    REQUEST_MODULES  VTK::RenderingVarianceOcclusion
    PROVIDES_MODULES _variance_occlusion_modules
    ENABLE_TESTS     OFF)
  vtk_module_build(
    MODULES             ${_variance_occlusion_modules}
    INSTALL_HEADERS     OFF
    LIBRARY_NAME_SUFFIX "pv${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}"
    LIBRARY_DESTINATION "${_plugin_directory}"
    VERSION             "${PROJECT_VERSION}"
    SOVERSION           "1")
endif ()

# 2. The plugin: the representation module, its server-manager XML.
# paraview_plugin_build puts both under lib/LIBRARY_SUBDIRECTORY/VarianceOcclusion.
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  _variance_occlusion_plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  PLUGINS              ${_variance_occlusion_plugins}
  LIBRARY_SUBDIRECTORY "${_plugin_subdirectory}"
  AUTOLOAD             "")

# What the tests in the main build read: where the plugin and pvpython are.
file(GENERATE OUTPUT "${CMAKE_BINARY_DIR}/variance-occlusion-paraview.env"
  CONTENT "plugin=$<TARGET_FILE:VarianceOcclusion>\npython3_paraview=${VARIANCE_OCCLUSION_PYTHON3_PARAVIEW}\nparaview_version=${ParaView_VERSION}\nshared_vtk=$<IF:$<BOOL:${VarianceOcclusion_DIR}>,1,0>\n")
