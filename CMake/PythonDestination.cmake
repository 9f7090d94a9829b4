# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# Where the Python package goes, relative to the prefix: where Debian's
# python3 looks for it. /usr keeps its packages in lib/python3/dist-packages,
# /usr/local in lib/python3.X/dist-packages (X: the interpreter's minor
# version). Included before the module is built, so that its Python tests
# and the build tree agree with the install tree.
find_package(Python3 3.7 REQUIRED COMPONENTS Interpreter)
if (CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(_variance_occlusion_python_default "lib/python3/dist-packages")
else ()
  set(_variance_occlusion_python_default
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages")
endif ()
set(VARIANCE_OCCLUSION_PYTHON_DESTINATION "${_variance_occlusion_python_default}" CACHE STRING
  "Where the Python package is installed, relative to the prefix")
set(VARIANCE_OCCLUSION_PYTHONPATH "${CMAKE_BINARY_DIR}/${VARIANCE_OCCLUSION_PYTHON_DESTINATION}")
