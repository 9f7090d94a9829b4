find_package(glm REQUIRED)

# Numeric tests of the map: no rendering, no baselines.
vtk_add_test_cxx(vtkVarianceOcclusionMapCxxTests map_tests
  NO_DATA NO_VALID NO_OUTPUT
  TestVarianceOcclusionMapReference.cxx
  )
vtk_test_cxx_executable(vtkVarianceOcclusionMapCxxTests map_tests)
target_link_libraries(vtkVarianceOcclusionMapCxxTests PRIVATE glm::glm)
