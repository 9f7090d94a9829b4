# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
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
  TestVarianceOcclusionMapFuzz.cxx
  )
vtk_test_cxx_executable(vtkVarianceOcclusionMapCxxTests map_tests)
target_compile_definitions(vtkVarianceOcclusionMapCxxTests PRIVATE
  "VARIANCE_OCCLUSION_FUZZ_CORPUS_DIRECTORY=\"${CMAKE_CURRENT_SOURCE_DIR}/../Data/Fuzz\"")
# A hang (the kernel loops on extreme spacings) fails rather than stalls CI.
set_tests_properties(VTK::RenderingVarianceOcclusionCxx-TestVarianceOcclusionMapBadInput
  PROPERTIES TIMEOUT 120)
target_link_libraries(vtkVarianceOcclusionMapCxxTests PRIVATE glm::glm)
# The same reference test on the baseline (non-AVX2) loops.
add_test(NAME VTK::RenderingVarianceOcclusionCxx-TestVarianceOcclusionMapReferenceNoSIMD
  COMMAND vtkVarianceOcclusionMapCxxTests TestVarianceOcclusionMapReference)
set_tests_properties(VTK::RenderingVarianceOcclusionCxx-TestVarianceOcclusionMapReferenceNoSIMD
  PROPERTIES ENVIRONMENT "VTK_VARIANCE_OCCLUSION_NO_SIMD=1")

# Numeric tests of the CPU reference renderer: no rendering, no baselines.
vtk_add_test_cxx(vtkVarianceOcclusionReferenceCxxTests reference_tests
  NO_DATA NO_VALID NO_OUTPUT
  TestVarianceOcclusionReferenceAPI.cxx
  TestVarianceOcclusionReferenceMap.cxx
  TestVarianceOcclusionReferenceRays.cxx
  TestVarianceOcclusionReferenceShadow.cxx
  TestVarianceOcclusionReferenceCut.cxx
  TestVarianceOcclusionReferenceComposite.cxx
  TestVarianceOcclusionEstimators.cxx
  TestVarianceOcclusionFidelityRegression.cxx
  )
vtk_test_cxx_executable(vtkVarianceOcclusionReferenceCxxTests reference_tests)
target_link_libraries(vtkVarianceOcclusionReferenceCxxTests PRIVATE glm::glm)
set_tests_properties(VTK::RenderingVarianceOcclusionCxx-TestVarianceOcclusionFidelityRegression
  PROPERTIES SKIP_RETURN_CODE 125)

# The mapper's estimators, the shipped GLSL (VariancePass/glsl/*Bounds.glsl)
# compiled as C++ by vtkVarianceOcclusionTestOracle.h: arithmetic only, no
# rendering, no baselines.
vtk_add_test_cxx(vtkVarianceOcclusionBoundCxxTests bound_tests
  NO_DATA NO_VALID NO_OUTPUT
  TestVarianceOcclusionMomentBound.cxx
  )
vtk_test_cxx_executable(vtkVarianceOcclusionBoundCxxTests bound_tests)
target_link_libraries(vtkVarianceOcclusionBoundCxxTests PRIVATE glm::glm)
target_include_directories(vtkVarianceOcclusionBoundCxxTests PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}/../../VariancePass/glsl")

# The mapper's tests are listed beside their sources.
include(vtkVarianceOcclusionMapperTests.cmake)

# The tests that read the CT scans get their folder from CTest (none is
# compiled in); they skip where it is missing.
get_property(_variance_occlusion_tests DIRECTORY PROPERTY TESTS)
set_property(TEST ${_variance_occlusion_tests} APPEND PROPERTY
  ENVIRONMENT "VARIANCE_OCCLUSION_DATA=${VARIANCE_OCCLUSION_DATA_DIRECTORY}")
