# Python package "vtkvarianceocclusion": the wrapped module plus an
# __init__.py that loads the vtkmodules it depends on first, so that
# `import vtkvarianceocclusion` works on its own from /usr/bin/python3.
find_package(Python3 3.7 REQUIRED COMPONENTS Interpreter Development.Module)
vtk_module_python_default_destination(_variance_occlusion_python_destination)

vtk_module_wrap_python(
  MODULES         ${variance_occlusion_modules}
  TARGET          VarianceOcclusion::Python
  INSTALL_EXPORT  VarianceOcclusionPython
  PYTHON_PACKAGE  "vtkvarianceocclusion"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/VarianceOcclusion"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  MODULE_DESTINATION  "${_variance_occlusion_python_destination}"
  BUILD_STATIC    OFF)

set(VARIANCE_OCCLUSION_PYTHONPATH "${CMAKE_BINARY_DIR}/${_variance_occlusion_python_destination}"
  CACHE INTERNAL "Where the built Python package lives")
configure_file("${CMAKE_SOURCE_DIR}/CMake/__init__.py.in"
  "${VARIANCE_OCCLUSION_PYTHONPATH}/vtkvarianceocclusion/__init__.py" @ONLY)
install(
  FILES       "${VARIANCE_OCCLUSION_PYTHONPATH}/vtkvarianceocclusion/__init__.py"
  DESTINATION "${_variance_occlusion_python_destination}/vtkvarianceocclusion")
