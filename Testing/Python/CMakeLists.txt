# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# Python tests run the build tree's package with /usr/bin/python3 (Debian's
# VTK exports no vtkpython target, and rtImageTest.py is not installed).
function (variance_occlusion_add_python_test name)
  add_test(NAME "VTK::RenderingVarianceOcclusionPython-${name}"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${name}.py")
  set_tests_properties("VTK::RenderingVarianceOcclusionPython-${name}"
    PROPERTIES ENVIRONMENT
      "PYTHONPATH=${VARIANCE_OCCLUSION_PYTHONPATH};LD_LIBRARY_PATH=${CMAKE_LIBRARY_OUTPUT_DIRECTORY}")
endfunction ()

variance_occlusion_add_python_test(TestVarianceOcclusionMapper)
# The map against numpy, from numpy data and vtkRTAnalyticSource.
variance_occlusion_add_python_test(TestVarianceOcclusionMapNumpy)
