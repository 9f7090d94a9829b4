# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# The mapper: shader oracles, build counts, and image baselines.
vtk_add_test_cxx(vtkVarianceOcclusionMapperCxxTests mapper_tests
  NO_DATA NO_VALID NO_OUTPUT
  TestVarianceOcclusionMapperHalfSpace.cxx
  TestVarianceOcclusionMapperShadows.cxx
  TestVarianceOcclusionMapperBadInput.cxx
  TestVarianceOcclusionMapperDropIn.cxx
  TestVarianceOcclusionMapperBlendSwitch.cxx
  TestVarianceOcclusionMapperTwoWindows.cxx
  TestVarianceOcclusionMapperMissingTag.cxx
  TestVarianceOcclusionMapperInputs.cxx
  TestVarianceOcclusionMapperThinVolume.cxx
  TestVarianceOcclusionMapperCutAway.cxx
  TestVarianceOcclusionMapperClipHeadlight.cxx
  TestVarianceOcclusionMapperEstimators.cxx
  TestVarianceOcclusionGPUMapBuilder.cxx
  TestVarianceOcclusionGPUMapAnalytic.cxx
  TestVarianceOcclusionMapperGPUBuild.cxx
  TestVarianceOcclusionMapperTimeSeries.cxx
  TestVarianceOcclusionMapperCompositeIsosurfaces.cxx
  TestVarianceOcclusionMapperLightingTerms.cxx
  TestVarianceOcclusionMapperShaderDialect.cxx
  TestVarianceOcclusionMapperCompositeReference.cxx
  TestVarianceOcclusionMapperCompositeVolume.cxx
  TestVarianceOcclusionMapperCompositeLayers.cxx
  TestVarianceOcclusionMapperCompositeShadowVolume.cxx
  TestVarianceOcclusionMapperUserObjects.cxx
  TestVarianceOcclusionMapperTranslucentCrossings.cxx
  TestVarianceOcclusionMapperFidelityNoisy.cxx
  )
vtk_add_test_cxx(vtkVarianceOcclusionMapperCxxTests mapper_tests
  TestVarianceOcclusionMapperScene.cxx
  TestVarianceOcclusionMapperStock.cxx
  TestVarianceOcclusionMapperSceneShadows.cxx
  TestVarianceOcclusionMapperEngine.cxx
  TestVarianceOcclusionMapperCropClip.cxx
  TestVarianceOcclusionMapperComposite.cxx
  TestVarianceOcclusionMapperCompositeFoot.cxx
  )
vtk_test_cxx_executable(vtkVarianceOcclusionMapperCxxTests mapper_tests
  RENDERING_FACTORY DISABLE_FLOATING_POINT_EXCEPTIONS)
target_link_libraries(vtkVarianceOcclusionMapperCxxTests PRIVATE glm::glm)
set_tests_properties(VTK::RenderingVarianceOcclusionCxx-TestVarianceOcclusionMapperEngine
  VTK::RenderingVarianceOcclusionCxx-TestVarianceOcclusionMapperFidelityNoisy
  VTK::RenderingVarianceOcclusionCxx-TestVarianceOcclusionMapperComposite
  VTK::RenderingVarianceOcclusionCxx-TestVarianceOcclusionMapperCompositeFoot
  PROPERTIES SKIP_RETURN_CODE 125)
# The oracle compiles the shipped estimators (VariancePass/glsl/*Bounds.glsl).
target_include_directories(vtkVarianceOcclusionMapperCxxTests PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}/../../VariancePass/glsl")
