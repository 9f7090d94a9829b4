# Tests of the distributed map and mapper, run under mpirun. They need
# VTK::ParallelMPI and an mpirun; where either is missing they are not added.
find_program(VARIANCE_OCCLUSION_MPIEXEC NAMES mpirun mpiexec)
if (NOT TARGET VTK::ParallelMPI OR NOT VARIANCE_OCCLUSION_MPIEXEC)
  message(STATUS "VarianceOcclusion: no VTK::ParallelMPI or mpirun, the MPI tests are skipped")
  return ()
endif ()
# OpenMPI refuses root without these, and this machine has fewer cores than ranks.
set(_variance_occlusion_mpi_flags --allow-run-as-root --oversubscribe)

add_executable(TestVarianceOcclusionMapDistributed TestVarianceOcclusionMapDistributed.cxx)
target_link_libraries(TestVarianceOcclusionMapDistributed PRIVATE
  VTK::RenderingVarianceOcclusion VTK::ParallelMPI VTK::ImagingCore VTK::ImagingSources)
add_test(NAME VarianceOcclusion-MapDistributed
  COMMAND "${VARIANCE_OCCLUSION_MPIEXEC}" ${_variance_occlusion_mpi_flags} -np 2
    $<TARGET_FILE:TestVarianceOcclusionMapDistributed>)
set_tests_properties(VarianceOcclusion-MapDistributed PROPERTIES
  PASS_REGULAR_EXPRESSION "distributed map ok" FAIL_REGULAR_EXPRESSION "FAILED" TIMEOUT 300
  PROCESSORS 2)

add_executable(TestVarianceOcclusionMapperDistributed TestVarianceOcclusionMapperDistributed.cxx)
target_link_libraries(TestVarianceOcclusionMapperDistributed PRIVATE
  VTK::RenderingVarianceOcclusion VTK::ParallelMPI VTK::ImagingCore VTK::IOImage
  VTK::RenderingOpenGL2 VTK::CommonSystem VTK::vtksys)
vtk_module_autoinit(TARGETS TestVarianceOcclusionMapperDistributed
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
# The issue's goals, np=2 against np=1 on the same camera, one test per mode.
# Soft shadows march past the brick and its ghost layers, where a local level
# can only be replaced by the first global one (a blurrier estimate): they
# match the serial picture with every level global (--first-global 0, about
# 8 MB all-reduced per map build at 128^3); the default keeps levels 0 and 1
# local and is measured by hand (see Examples/Benchmarks/README.md).
set(_variance_occlusion_args_soft --first-global 0)
set(_variance_occlusion_args_both --first-global 0)
foreach (_mode IN ITEMS occlusion soft both hard)
  add_test(NAME VarianceOcclusion-MapperDistributed-${_mode}
    COMMAND "${VARIANCE_OCCLUSION_MPIEXEC}" ${_variance_occlusion_mpi_flags} -np 2
      $<TARGET_FILE:TestVarianceOcclusionMapperDistributed> ${_mode}
      ${_variance_occlusion_args_${_mode}}
      --png "${CMAKE_BINARY_DIR}/Testing/Temporary/MapperDistributed-${_mode}")
  set_tests_properties(VarianceOcclusion-MapperDistributed-${_mode} PROPERTIES
    PASS_REGULAR_EXPRESSION "distributed render ok" FAIL_REGULAR_EXPRESSION "FAILED"
    TIMEOUT 600 PROCESSORS 2 SKIP_RETURN_CODE 125)
endforeach ()
