# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# find_package(ParaView) for the plugin, on any ParaView from 5.11 to 6.1,
# whatever part of ParaView's Python is installed.
#
# Where python3-paraview cannot be installed (Debian 12 and 13: it
# Conflicts with python3-vtk9, on which the system VTK's libvtk9-dev
# depends), it is only extracted into the build tree
# (scripts/fetch-pvpython.sh). Two things of ParaView's CMake package live
# in it:
#  - the files of some export sets (VTKPython, ParaViewPython,
#    ParaViewPythonIncubator, ParaViewTools, ...), which find_package checks
#    exist. Their generated target files return early when every target
#    they define exists already, so the targets of any export set whose
#    files are missing are declared first, empty: this plugin uses none.
#  - the wrapping hierarchy files of ParaView's modules, which
#    vtkWrapHierarchy and vtkWrapClientServer read for the plugin's module.
#    Each imported module's INTERFACE_vtk_module_hierarchy is pointed at the
#    extracted copy.
# A hierarchy file that no package ships (Debian's VTK 9.6 has none for
# VTK::RenderingQt) is replaced by an empty one in the build tree, with a
# message: the plugin wraps none of those modules' classes.
cmake_minimum_required(VERSION 3.21) # DIRECTORY IMPORTED_TARGETS, cmake_language(EVAL)

if (NOT ParaView_DIR OR NOT EXISTS "${ParaView_DIR}/paraview-config.cmake")
  message(FATAL_ERROR "ParaView_DIR must name the folder of ParaView's CMake package (paraview-dev)")
endif ()

# Debian's own python3, as the main build, before ParaView looks for one.
if (NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif ()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)

# The export sets whose files are not all installed: declare their targets.
get_filename_component(_vo_prefix "${ParaView_DIR}/../../../.." ABSOLUTE)
file(GLOB _vo_targets_files "${ParaView_DIR}/*-targets.cmake" "${ParaView_DIR}/vtk/*-targets.cmake")
foreach (_vo_targets_file IN LISTS _vo_targets_files)
  string(REGEX REPLACE "-targets\\.cmake$" "-targets-debug.cmake" _vo_locations_file "${_vo_targets_file}")
  if (NOT EXISTS "${_vo_locations_file}")
    continue ()
  endif ()
  file(STRINGS "${_vo_locations_file}" _vo_locations
    REGEX "IMPORTED_LOCATION_DEBUG \"\\\${_IMPORT_PREFIX}/")
  set(_vo_missing FALSE)
  foreach (_vo_location IN LISTS _vo_locations)
    string(REGEX REPLACE ".*\\\${_IMPORT_PREFIX}/([^\"]+)\".*" "\\1" _vo_location "${_vo_location}")
    if (NOT EXISTS "${_vo_prefix}/${_vo_location}")
      set(_vo_missing TRUE)
      break ()
    endif ()
  endforeach ()
  if (_vo_missing)
    file(STRINGS "${_vo_targets_file}" _vo_imports
      REGEX "^add_(library|executable)\\([^ ]+ ([A-Z]+ )?IMPORTED\\)$")
    foreach (_vo_import IN LISTS _vo_imports)
      string(REGEX REPLACE "^add_[a-z]+\\(([^ ]+) .*" "\\1" _vo_target "${_vo_import}")
      if (NOT TARGET "${_vo_target}")
        cmake_language(EVAL CODE "${_vo_import}")
      endif ()
    endforeach ()
  endif ()
endforeach ()

find_package(ParaView 5.11 REQUIRED CONFIG COMPONENTS RemotingViews RemotingServerManager RemotingCore)
message(STATUS "ParaView ${ParaView_VERSION} with VTK ${VTK_VERSION} from ${VTK_DIR}")

# The hierarchy files: the installed ones, else the extracted package's,
# else an empty one.
get_property(_vo_imported DIRECTORY PROPERTY IMPORTED_TARGETS)
set(_vo_empty "")
foreach (_vo_target IN LISTS _vo_imported)
  get_target_property(_vo_hierarchy "${_vo_target}" INTERFACE_vtk_module_hierarchy)
  if (NOT _vo_hierarchy OR EXISTS "${_vo_hierarchy}")
    continue ()
  endif ()
  set(_vo_extracted "${VARIANCE_OCCLUSION_PYTHON3_PARAVIEW}${_vo_hierarchy}")
  if (VARIANCE_OCCLUSION_PYTHON3_PARAVIEW AND EXISTS "${_vo_extracted}")
    set_property(TARGET "${_vo_target}" PROPERTY INTERFACE_vtk_module_hierarchy "${_vo_extracted}")
  else ()
    get_filename_component(_vo_name "${_vo_hierarchy}" NAME)
    set(_vo_placeholder "${CMAKE_BINARY_DIR}/missing-hierarchy/${_vo_name}")
    file(WRITE "${_vo_placeholder}" "")
    set_property(TARGET "${_vo_target}" PROPERTY INTERFACE_vtk_module_hierarchy "${_vo_placeholder}")
    list(APPEND _vo_empty "${_vo_target}")
  endif ()
endforeach ()
if (_vo_empty)
  message(STATUS "No wrapping hierarchy file is installed for ${_vo_empty}: empty ones stand in "
    "(the plugin wraps none of their classes)")
endif ()
