# find_package(ParaView) on Debian 12 without python3-paraview installed.
#
# python3-paraview Conflicts with python3-vtk9 (and so with libvtk9-dev, the
# main build's VTK 9.1), so it is only extracted into the build tree
# (scripts/fetch-pvpython.sh). Two things of ParaView's CMake package live in
# it:
#  - the files of the VTKPython, ParaViewPython and ParaViewTools export
#    sets, which find_package checks exist. Their generated target files
#    return early when every target they define exists already, so those
#    targets are declared first, empty: this plugin uses none of them.
#  - the wrapping hierarchy files of ParaView's modules, which
#    vtkWrapHierarchy and vtkWrapClientServer read for the plugin's module.
#    Each imported module's INTERFACE_vtk_module_hierarchy is pointed at the
#    extracted copy.
cmake_minimum_required(VERSION 3.21) # DIRECTORY IMPORTED_TARGETS, cmake_language(EVAL)

if (NOT ParaView_DIR)
  find_path(ParaView_DIR paraview-config.cmake
    HINTS "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-5.11"
    DOC "Folder of ParaView 5.11's CMake package")
endif ()
if (NOT ParaView_DIR OR NOT EXISTS "${ParaView_DIR}/paraview-config.cmake")
  message(FATAL_ERROR "ParaView 5.11's CMake package (paraview-dev) is not installed")
endif ()

# Debian's own python3, as the main build, before ParaView looks for one.
if (NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif ()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)

# The export sets python3-paraview ships: declare their targets empty where
# the package is not installed.
foreach (_vo_targets_file IN ITEMS
    "${ParaView_DIR}/ParaViewPython-targets.cmake"
    "${ParaView_DIR}/ParaViewTools-targets.cmake"
    "${ParaView_DIR}/vtk/VTKPython-targets.cmake")
  if (NOT EXISTS "${_vo_targets_file}")
    continue ()
  endif ()
  file(STRINGS "${_vo_targets_file}" _vo_imports
    REGEX "^add_(library|executable)\\([^ ]+ ([A-Z]+ )?IMPORTED\\)$")
  # Every file the targets name must be there, else declare them all.
  string(REGEX REPLACE "-targets\\.cmake$" "-targets-debug.cmake" _vo_locations_file "${_vo_targets_file}")
  get_filename_component(_vo_prefix "${ParaView_DIR}/../../../.." ABSOLUTE)
  set(_vo_missing FALSE)
  if (EXISTS "${_vo_locations_file}")
    file(STRINGS "${_vo_locations_file}" _vo_locations
      REGEX "IMPORTED_LOCATION_DEBUG \"\\\${_IMPORT_PREFIX}/")
    foreach (_vo_location IN LISTS _vo_locations)
      string(REGEX REPLACE ".*\\\${_IMPORT_PREFIX}/([^\"]+)\".*" "\\1" _vo_location "${_vo_location}")
      if (NOT EXISTS "${_vo_prefix}/${_vo_location}")
        set(_vo_missing TRUE)
      endif ()
    endforeach ()
  endif ()
  if (_vo_missing)
    foreach (_vo_import IN LISTS _vo_imports)
      string(REGEX REPLACE "^add_[a-z]+\\(([^ ]+) .*" "\\1" _vo_target "${_vo_import}")
      if (NOT TARGET "${_vo_target}")
        cmake_language(EVAL CODE "${_vo_import}")
      endif ()
    endforeach ()
  endif ()
endforeach ()

find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingViews RemotingServerManager RemotingCore)

# The hierarchy files: the installed ones, else the extracted package's.
get_property(_vo_imported DIRECTORY PROPERTY IMPORTED_TARGETS)
set(_vo_unresolved "")
foreach (_vo_target IN LISTS _vo_imported)
  get_target_property(_vo_hierarchy "${_vo_target}" INTERFACE_vtk_module_hierarchy)
  if (NOT _vo_hierarchy OR EXISTS "${_vo_hierarchy}")
    continue ()
  endif ()
  set(_vo_extracted "${VARIANCE_OCCLUSION_PYTHON3_PARAVIEW}${_vo_hierarchy}")
  if (VARIANCE_OCCLUSION_PYTHON3_PARAVIEW AND EXISTS "${_vo_extracted}")
    set_property(TARGET "${_vo_target}" PROPERTY INTERFACE_vtk_module_hierarchy "${_vo_extracted}")
  else ()
    list(APPEND _vo_unresolved "${_vo_target}")
  endif ()
endforeach ()
if (_vo_unresolved)
  message(FATAL_ERROR
    "The wrapping hierarchy files of ParaView's modules are missing (they are in python3-paraview, "
    "which must not be installed next to VTK 9.1): run scripts/fetch-pvpython.sh DEST and pass "
    "-DVARIANCE_OCCLUSION_PYTHON3_PARAVIEW=DEST/root. First missing: ${_vo_unresolved}")
endif ()
