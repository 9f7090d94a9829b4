# The ParaView 5.11 plugin (ParaView/), built by its own CMake configure
# into build/paraview: ParaView's VTK 9.2 cannot share this project with
# the VTK 9.1 targets. Enabled when ParaView 5.11's CMake package
# (paraview-dev) is installed; its tests are registered here either way and
# skip (return code 125) where the plugin was not built.
set(VARIANCE_OCCLUSION_PARAVIEW_PLUGIN "AUTO" CACHE STRING
  "Build the ParaView 5.11 plugin: AUTO (when paraview-dev is installed), ON or OFF")
set_property(CACHE VARIANCE_OCCLUSION_PARAVIEW_PLUGIN PROPERTY STRINGS AUTO ON OFF)

set(_vo_paraview_binary "${CMAKE_BINARY_DIR}/paraview")
set(_vo_python3_paraview "${CMAKE_BINARY_DIR}/python3-paraview")
set(_vo_paraview_enabled FALSE)
if (NOT VARIANCE_OCCLUSION_PARAVIEW_PLUGIN STREQUAL "OFF")
  find_path(VARIANCE_OCCLUSION_PARAVIEW_DIR paraview-config.cmake
    HINTS "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-5.11"
    DOC "ParaView 5.11's CMake package, for the plugin")
  if (NOT VARIANCE_OCCLUSION_PARAVIEW_DIR)
    set(_vo_paraview_reason "ParaView 5.11's CMake package was not found (install paraview-dev, or set VARIANCE_OCCLUSION_PARAVIEW_DIR)")
  else ()
    # pvpython and the wrapping hierarchy files, extracted, never installed.
    execute_process(
      COMMAND "${CMAKE_SOURCE_DIR}/scripts/fetch-pvpython.sh" "${_vo_python3_paraview}"
      RESULT_VARIABLE _vo_fetch_result
      OUTPUT_VARIABLE _vo_fetch_output ERROR_VARIABLE _vo_fetch_output)
    if (_vo_fetch_result EQUAL 0)
      set(_vo_paraview_enabled TRUE)
    else ()
      set(_vo_paraview_reason "python3-paraview could not be extracted: ${_vo_fetch_output}")
    endif ()
  endif ()
  if (_vo_paraview_enabled)
    message(STATUS "ParaView plugin: enabled, built into ${_vo_paraview_binary}")
  elseif (VARIANCE_OCCLUSION_PARAVIEW_PLUGIN STREQUAL "ON")
    message(FATAL_ERROR "ParaView plugin: ${_vo_paraview_reason}")
  else ()
    message(STATUS "ParaView plugin: disabled, ${_vo_paraview_reason}; its tests will skip")
  endif ()
endif ()

if (_vo_paraview_enabled)
  include(ExternalProject)
  ExternalProject_Add(VarianceOcclusionParaViewPlugin
    SOURCE_DIR   "${CMAKE_SOURCE_DIR}/ParaView"
    BINARY_DIR   "${_vo_paraview_binary}"
    CMAKE_ARGS
      "-DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}"
      "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
      "-DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}"
      "-DParaView_DIR=${VARIANCE_OCCLUSION_PARAVIEW_DIR}"
      "-DPython3_EXECUTABLE=${Python3_EXECUTABLE}"
      "-DVARIANCE_OCCLUSION_PYTHON3_PARAVIEW=${_vo_python3_paraview}/root"
    INSTALL_COMMAND ""
    # The sources it shares with the main build (Module/, VariancePass/) are
    # outside its source folder: let its own build decide what changed.
    BUILD_ALWAYS TRUE
    USES_TERMINAL_BUILD FALSE)
endif ()

if (BUILD_TESTING)
  set(_vo_paraview_tests "${CMAKE_SOURCE_DIR}/ParaView/Testing")
  set(_vo_paraview_env
    "VO_PARAVIEW_ENV=${_vo_paraview_binary}/variance-occlusion-paraview.env"
    "VO_DATA=${CMAKE_SOURCE_DIR}/../shared/data"
    "VO_BASELINE=${_vo_paraview_tests}/Data/TestVarianceOcclusionParaViewRender.png"
    "VO_VTK91_PYTHONPATH=${VARIANCE_OCCLUSION_PYTHONPATH}"
    "VO_VTK91_LIBDIR=${CMAKE_LIBRARY_OUTPUT_DIRECTORY}")
  # Distributed: mpirun -np 2 pvbatch against -np 1; Server: mpirun -np 2
  # pvserver with a pvpython client against pvbatch -np 1 (pvbatch,
  # pvserver, mpirun and xvfb-run; skipped where one is missing).
  foreach (_vo_test IN ITEMS Render State Distributed Server)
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
  set_tests_properties(TestVarianceOcclusionParaViewState PROPERTIES
    PASS_REGULAR_EXPRESSION "paraview state ok.*paraview state ok")
  set_tests_properties(TestVarianceOcclusionParaViewDistributed PROPERTIES
    PASS_REGULAR_EXPRESSION "paraview distributed ok" FAIL_REGULAR_EXPRESSION "FAILED"
    PROCESSORS 2)
  set_tests_properties(TestVarianceOcclusionParaViewServer PROPERTIES
    PASS_REGULAR_EXPRESSION "Client connected.*paraview distributed ok"
    FAIL_REGULAR_EXPRESSION "FAILED" PROCESSORS 2)
  # The XML against the C++ mapper: VTK 9.1's Python, no ParaView needed.
  if (VARIANCE_OCCLUSION_WRAP_PYTHON AND TARGET VTK::WrappingPythonCore)
    add_test(NAME TestVarianceOcclusionParaViewXML
      COMMAND "${Python3_EXECUTABLE}" "${_vo_paraview_tests}/TestVarianceOcclusionParaViewXML.py")
    set_tests_properties(TestVarianceOcclusionParaViewXML PROPERTIES
      ENVIRONMENT "PYTHONPATH=${VARIANCE_OCCLUSION_PYTHONPATH};LD_LIBRARY_PATH=${CMAKE_LIBRARY_OUTPUT_DIRECTORY}"
      PASS_REGULAR_EXPRESSION "paraview xml ok")
  endif ()
endif ()
