# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# Python package "vtkvarianceocclusion": the wrapped module plus an
# __init__.py that loads the vtkmodules it depends on first, so that
# `import vtkvarianceocclusion` works on its own from /usr/bin/python3.
find_package(Python3 3.7 REQUIRED COMPONENTS Interpreter Development.Module)
# VARIANCE_OCCLUSION_PYTHON_DESTINATION and VARIANCE_OCCLUSION_PYTHONPATH
# come from PythonDestination.cmake, included before the module is built.
set(_variance_occlusion_python_destination "${VARIANCE_OCCLUSION_PYTHON_DESTINATION}")

vtk_module_wrap_python(
  MODULES         ${variance_occlusion_modules}
  TARGET          VarianceOcclusion::Python
  INSTALL_EXPORT  VarianceOcclusionPython
  PYTHON_PACKAGE  "vtkvarianceocclusion"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/VarianceOcclusion"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  MODULE_DESTINATION  "${_variance_occlusion_python_destination}"
  BUILD_STATIC    OFF)

configure_file("${CMAKE_SOURCE_DIR}/CMake/__init__.py.in"
  "${VARIANCE_OCCLUSION_PYTHONPATH}/vtkvarianceocclusion/__init__.py" @ONLY)
install(
  FILES       "${VARIANCE_OCCLUSION_PYTHONPATH}/vtkvarianceocclusion/__init__.py"
  DESTINATION "${_variance_occlusion_python_destination}/vtkvarianceocclusion")
