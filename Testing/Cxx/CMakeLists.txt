find_package(glm REQUIRED)

# Numeric tests of the map: no rendering, no baselines.
vtk_add_test_cxx(vtkVarianceOcclusionMapCxxTests map_tests
  NO_DATA NO_VALID NO_OUTPUT
  TestVarianceOcclusionMapReference.cxx
  TestVarianceOcclusionMapBadInput.cxx
  TestVarianceOcclusionMapPipeline.cxx
  TestVarianceOcclusionMapBimodal.cxx
  TestVarianceOcclusionMapHalfSpace.cxx
  TestVarianceOcclusionMapAnisotropic.cxx
  )
vtk_test_cxx_executable(vtkVarianceOcclusionMapCxxTests map_tests)
target_link_libraries(vtkVarianceOcclusionMapCxxTests PRIVATE glm::glm)
# The same reference test on the baseline (non-AVX2) loops.
add_test(NAME VTK::RenderingVarianceOcclusionCxx-TestVarianceOcclusionMapReferenceNoSIMD
  COMMAND vtkVarianceOcclusionMapCxxTests TestVarianceOcclusionMapReference)
set_tests_properties(VTK::RenderingVarianceOcclusionCxx-TestVarianceOcclusionMapReferenceNoSIMD
  PROPERTIES ENVIRONMENT "VTK_VARIANCE_OCCLUSION_NO_SIMD=1")
# The map's Python test (Testing/Python/TestVarianceOcclusionMapNumpy.py).
# Registered here because Testing/CMakeLists.txt enters Testing/Python only
# if TARGET VarianceOcclusion::Python exists, and vtk_module_build processes
# the tests before CMake/Python.cmake creates that target.
if (VARIANCE_OCCLUSION_WRAP_PYTHON AND TARGET VTK::WrappingPythonCore)
  vtk_module_python_default_destination(_map_python_destination)
  add_test(NAME VTK::RenderingVarianceOcclusionPython-TestVarianceOcclusionMapNumpy
    COMMAND "${Python3_EXECUTABLE}"
      "${CMAKE_CURRENT_LIST_DIR}/../Python/TestVarianceOcclusionMapNumpy.py")
  set_tests_properties(VTK::RenderingVarianceOcclusionPython-TestVarianceOcclusionMapNumpy
    PROPERTIES ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/${_map_python_destination};LD_LIBRARY_PATH=${CMAKE_LIBRARY_OUTPUT_DIRECTORY}")
endif ()

# Numeric tests of the CPU reference renderer: no rendering, no baselines.
vtk_add_test_cxx(vtkVarianceOcclusionReferenceCxxTests reference_tests
  NO_DATA NO_VALID NO_OUTPUT
  TestVarianceOcclusionReferenceAPI.cxx
  TestVarianceOcclusionReferenceMap.cxx
  TestVarianceOcclusionReferenceRays.cxx
  TestVarianceOcclusionReferenceShadow.cxx
  )
vtk_test_cxx_executable(vtkVarianceOcclusionReferenceCxxTests reference_tests)
target_link_libraries(vtkVarianceOcclusionReferenceCxxTests PRIVATE glm::glm)

# The mapper's tests are listed beside their sources.
include(vtkVarianceOcclusionMapperTests.cmake)
