# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# The ParaView plugin (ParaView/), built by its own CMake configure into
# build/paraview, with whichever ParaView development package is installed
# (ParaView 5.11 to 6.1). Two kinds of ParaView:
#  - with a VTK of its own (Debian 12's 5.11, Debian 13's 5.13, whose CMake
#    package holds vtk/): the plugin build compiles the module again
#    against that VTK. Their pvpython (python3-paraview) conflicts with the
#    system VTK's Python, so it is extracted into the build tree.
#  - built on the system VTK (Debian unstable's 6.1): the plugin links the
#    module this build makes, and the installed pvpython runs it.
# The plugin's tests are registered either way; they skip (return code 125)
# where the plugin was not built, and say why.
set(VARIANCE_OCCLUSION_PARAVIEW_PLUGIN "AUTO" CACHE STRING
  "Build the ParaView plugin: AUTO (when a ParaView development package is found), ON or OFF")
set_property(CACHE VARIANCE_OCCLUSION_PARAVIEW_PLUGIN PROPERTY STRINGS AUTO ON OFF)
# Configure reaches no network unless asked: pvpython's .deb comes from apt's
# cache (scripts/setup-debian.sh) or PYTHON3_PARAVIEW_DEB.
option(VARIANCE_OCCLUSION_DOWNLOAD_PVPYTHON
  "Let configure download python3-paraview's .deb (apt-get download) when it is not in apt's cache" OFF)

set(_vo_paraview_binary "${CMAKE_BINARY_DIR}/paraview")
set(_vo_python3_paraview "${CMAKE_BINARY_DIR}/python3-paraview")
set(_vo_paraview_enabled FALSE)
set(_vo_paraview_reason "VARIANCE_OCCLUSION_PARAVIEW_PLUGIN is OFF")
if (NOT VARIANCE_OCCLUSION_PARAVIEW_PLUGIN STREQUAL "OFF")
  # ParaView's CMake package, the newest of those installed, where CMake
  # looks for packages (<prefix>/lib/<arch>/cmake/paraview-X.Y).
  if (NOT VARIANCE_OCCLUSION_PARAVIEW_DIR)
    set(_vo_candidates "")
    foreach (_vo_prefix IN LISTS CMAKE_PREFIX_PATH CMAKE_SYSTEM_PREFIX_PATH)
      file(GLOB _vo_found
        "${_vo_prefix}/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-*/paraview-config.cmake"
        "${_vo_prefix}/lib*/cmake/paraview-*/paraview-config.cmake")
      list(APPEND _vo_candidates ${_vo_found})
    endforeach ()
    if (_vo_candidates)
      list(SORT _vo_candidates COMPARE NATURAL ORDER DESCENDING)
      list(GET _vo_candidates 0 _vo_config)
      get_filename_component(_vo_config "${_vo_config}" DIRECTORY)
      set(VARIANCE_OCCLUSION_PARAVIEW_DIR "${_vo_config}" CACHE PATH
        "The folder of ParaView's CMake package (paraview-config.cmake), for the plugin")
    endif ()
  endif ()
  if (NOT VARIANCE_OCCLUSION_PARAVIEW_DIR OR
      NOT EXISTS "${VARIANCE_OCCLUSION_PARAVIEW_DIR}/paraview-config.cmake")
    set(_vo_paraview_reason "no ParaView CMake package was found (install paraview-dev, or set VARIANCE_OCCLUSION_PARAVIEW_DIR)")
  elseif (EXISTS "${VARIANCE_OCCLUSION_PARAVIEW_DIR}/vtk/vtk-config.cmake")
    set(_vo_paraview_own_vtk TRUE)
    # pvpython and the wrapping hierarchy files, extracted from the .deb
    # that scripts/setup-debian.sh put into apt's cache; never installed.
    set(_vo_fetch_download "")
    if (VARIANCE_OCCLUSION_DOWNLOAD_PVPYTHON)
      set(_vo_fetch_download "--download")
    endif ()
    execute_process(
      COMMAND "${CMAKE_SOURCE_DIR}/scripts/fetch-pvpython.sh" ${_vo_fetch_download} "${_vo_python3_paraview}"
      RESULT_VARIABLE _vo_fetch_result
      OUTPUT_VARIABLE _vo_fetch_output ERROR_VARIABLE _vo_fetch_output)
    if (_vo_fetch_result EQUAL 0)
      set(_vo_paraview_enabled TRUE)
      set(_vo_paraview_python_root "${_vo_python3_paraview}/root")
    else ()
      string(STRIP "${_vo_fetch_output}" _vo_fetch_output)
      set(_vo_paraview_reason "python3-paraview could not be extracted: ${_vo_fetch_output}")
    endif ()
  else ()
    set(_vo_paraview_own_vtk FALSE)
    set(_vo_paraview_python_root "/")
    set(_vo_paraview_enabled TRUE)
    if (NOT EXISTS "/usr/bin/pvpython")
      message(STATUS "ParaView plugin: no /usr/bin/pvpython (python3-paraview); its tests will skip")
    endif ()
  endif ()
  if (_vo_paraview_enabled)
    if (_vo_paraview_own_vtk)
      message(STATUS "ParaView plugin: enabled for ${VARIANCE_OCCLUSION_PARAVIEW_DIR}, with its own VTK (the module is built again against it)")
    else ()
      message(STATUS "ParaView plugin: enabled for ${VARIANCE_OCCLUSION_PARAVIEW_DIR}, on this build's VTK")
    endif ()
  elseif (VARIANCE_OCCLUSION_PARAVIEW_PLUGIN STREQUAL "ON")
    message(FATAL_ERROR "ParaView plugin: ${_vo_paraview_reason}")
  else ()
    message(STATUS "ParaView plugin: disabled, ${_vo_paraview_reason}; its tests will skip")
  endif ()
endif ()

if (_vo_paraview_enabled)
  set(_vo_paraview_args
    "-DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}"
    "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
    "-DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}"
    "-DParaView_DIR=${VARIANCE_OCCLUSION_PARAVIEW_DIR}"
    "-DPython3_EXECUTABLE=${Python3_EXECUTABLE}"
    "-DVARIANCE_OCCLUSION_PYTHON3_PARAVIEW=${_vo_paraview_python_root}")
  set(_vo_paraview_depends "")
  if (NOT _vo_paraview_own_vtk)
    # The module of this build, through its build-tree package.
    list(APPEND _vo_paraview_args
      "-DVarianceOcclusion_DIR=${CMAKE_BINARY_DIR}/${_variance_occlusion_cmake_destination}")
    get_target_property(_vo_paraview_depends VTK::RenderingVarianceOcclusion ALIASED_TARGET)
  endif ()
  include(ExternalProject)
  ExternalProject_Add(VarianceOcclusionParaViewPlugin
    SOURCE_DIR   "${CMAKE_SOURCE_DIR}/ParaView"
    BINARY_DIR   "${_vo_paraview_binary}"
    CMAKE_ARGS   ${_vo_paraview_args}
    DEPENDS      ${_vo_paraview_depends}
    INSTALL_COMMAND ""
    # The sources it shares with the main build (Module/, VariancePass/) are
    # outside its source folder: let its own build decide what changed.
    BUILD_ALWAYS TRUE
    USES_TERMINAL_BUILD FALSE)
else ()
  # Why the plugin's tests skip, for them to say.
  file(WRITE "${_vo_paraview_binary}/not-built.txt" "${_vo_paraview_reason}\n")
endif ()

if (BUILD_TESTING)
  set(_vo_paraview_tests "${CMAKE_SOURCE_DIR}/ParaView/Testing")
  set(_vo_paraview_env
    "VO_PARAVIEW_ENV=${_vo_paraview_binary}/variance-occlusion-paraview.env"
    "VO_PARAVIEW_NOT_BUILT=${_vo_paraview_binary}/not-built.txt"
    "VO_DATA=${VARIANCE_OCCLUSION_DATA_DIRECTORY}"
    "VO_BASELINE=${_vo_paraview_tests}/Data/TestVarianceOcclusionParaViewRender.png"
    "VO_VTK_PYTHONPATH=${VARIANCE_OCCLUSION_PYTHONPATH}"
    "VO_VTK_LIBDIR=${CMAKE_LIBRARY_OUTPUT_DIRECTORY}")
  # Distributed: mpirun -np 2 pvbatch against -np 1; Server: mpirun -np 2
  # pvserver with a pvpython client against pvbatch -np 1 (pvbatch,
  # pvserver, mpirun and xvfb-run; skipped where one is missing).
  # GUI: the paraview GUI under Xvfb, screenshots of the whole window.
  foreach (_vo_test IN ITEMS Render State Distributed Server GUI)
    add_test(NAME "TestVarianceOcclusionParaView${_vo_test}"
      COMMAND "${_vo_paraview_tests}/run-pvpython-test.sh" "${_vo_test}")
    set_tests_properties("TestVarianceOcclusionParaView${_vo_test}" PROPERTIES
      ENVIRONMENT "${_vo_paraview_env};VO_OUT=${CMAKE_BINARY_DIR}/Testing/Temporary/ParaView${_vo_test}"
      SKIP_RETURN_CODE 125
      # Two pvpython processes on one Xvfb lost their X connection ("bad X
      # server connection") under -j2: one at a time.
      RESOURCE_LOCK VarianceOcclusionPvpython
      TIMEOUT 600)
  endforeach ()
  set_tests_properties(TestVarianceOcclusionParaViewRender PROPERTIES
    PASS_REGULAR_EXPRESSION "paraview render ok")
  set_tests_properties(TestVarianceOcclusionParaViewGUI PROPERTIES
    PASS_REGULAR_EXPRESSION "paraview gui ok" FAIL_REGULAR_EXPRESSION "FAILED")
  set_tests_properties(TestVarianceOcclusionParaViewState PROPERTIES
    PASS_REGULAR_EXPRESSION "paraview state ok.*paraview state ok")
  set_tests_properties(TestVarianceOcclusionParaViewDistributed PROPERTIES
    PASS_REGULAR_EXPRESSION "paraview distributed ok" FAIL_REGULAR_EXPRESSION "FAILED"
    PROCESSORS 2)
  set_tests_properties(TestVarianceOcclusionParaViewServer PROPERTIES
    PASS_REGULAR_EXPRESSION "Client connected.*paraview distributed ok"
    FAIL_REGULAR_EXPRESSION "FAILED" PROCESSORS 2)
  # The XML against the C++ mapper: this build's VTK Python, no ParaView.
  if (VARIANCE_OCCLUSION_WRAP_PYTHON AND TARGET VTK::WrappingPythonCore)
    add_test(NAME TestVarianceOcclusionParaViewXML
      COMMAND "${Python3_EXECUTABLE}" "${_vo_paraview_tests}/TestVarianceOcclusionParaViewXML.py")
    set_tests_properties(TestVarianceOcclusionParaViewXML PROPERTIES
      ENVIRONMENT "PYTHONPATH=${VARIANCE_OCCLUSION_PYTHONPATH};LD_LIBRARY_PATH=${CMAKE_LIBRARY_OUTPUT_DIRECTORY}"
      PASS_REGULAR_EXPRESSION "paraview xml ok")
  endif ()
endif ()
