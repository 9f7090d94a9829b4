# The mapper: shader oracles, build counts, and image baselines.
vtk_add_test_cxx(vtkVarianceOcclusionMapperCxxTests mapper_tests
  NO_DATA NO_VALID NO_OUTPUT
  TestVarianceOcclusionMapperHalfSpace.cxx
  TestVarianceOcclusionMapperShadows.cxx
  )
vtk_add_test_cxx(vtkVarianceOcclusionMapperCxxTests mapper_tests
  TestVarianceOcclusionMapperScene.cxx
  )
vtk_test_cxx_executable(vtkVarianceOcclusionMapperCxxTests mapper_tests
  RENDERING_FACTORY DISABLE_FLOATING_POINT_EXCEPTIONS)
target_link_libraries(vtkVarianceOcclusionMapperCxxTests PRIVATE glm::glm)
