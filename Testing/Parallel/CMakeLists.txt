# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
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
  VTK::RenderingVarianceOcclusion VTK::TestingVarianceOcclusion VTK::ParallelMPI VTK::ImagingCore VTK::ImagingSources)
add_test(NAME VarianceOcclusion-MapDistributed
  COMMAND "${VARIANCE_OCCLUSION_MPIEXEC}" ${_variance_occlusion_mpi_flags} -np 2
    $<TARGET_FILE:TestVarianceOcclusionMapDistributed>)
set_tests_properties(VarianceOcclusion-MapDistributed PROPERTIES
  PASS_REGULAR_EXPRESSION "distributed map ok" FAIL_REGULAR_EXPRESSION "FAILED" TIMEOUT 300
  PROCESSORS 2)

add_executable(TestVarianceOcclusionMapperDistributed TestVarianceOcclusionMapperDistributed.cxx)
target_link_libraries(TestVarianceOcclusionMapperDistributed PRIVATE
  VTK::RenderingVarianceOcclusion VTK::TestingVarianceOcclusion VTK::ParallelMPI VTK::ImagingCore VTK::IOImage
  VTK::RenderingOpenGL2 VTK::CommonSystem VTK::vtksys)
vtk_module_autoinit(TARGETS TestVarianceOcclusionMapperDistributed
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
# One np=2 run of TestVarianceOcclusionMapperDistributed against np=1 on the
# same camera, its pictures in Testing/Temporary.
function (variance_occlusion_add_distributed_render_test name)
  add_test(NAME VarianceOcclusion-MapperDistributed-${name}
    COMMAND "${VARIANCE_OCCLUSION_MPIEXEC}" ${_variance_occlusion_mpi_flags} -np 2
      $<TARGET_FILE:TestVarianceOcclusionMapperDistributed> ${ARGN}
      --png "${CMAKE_BINARY_DIR}/Testing/Temporary/MapperDistributed-${name}")
  set_tests_properties(VarianceOcclusion-MapperDistributed-${name} PROPERTIES
    PASS_REGULAR_EXPRESSION "distributed render ok" FAIL_REGULAR_EXPRESSION "FAILED"
    TIMEOUT 600 PROCESSORS 2 SKIP_RETURN_CODE 125)
endfunction ()
# The issue's goals, one test per mode, with the mapper's defaults: soft
# shadows march past the brick and its ghost layers, so the mapper makes
# every level of its map global for them (about 8 MB all-reduced per map
# build at 128^3); occlusion and hard shadows keep levels 0 and 1 local (the
# reach rule). --first-global 8 keeps the reach rule for soft shadows,
# measured by hand (see Examples/Benchmarks/README.md).
foreach (_mode IN ITEMS occlusion soft both hard)
  variance_occlusion_add_distributed_render_test(${_mode} ${_mode})
endforeach ()
# ParaView's layout of its 96^3 Wavelet at np 2 (slabs meeting at z = -1,
# the 23 ghost layers its representation asks for), seen from above and
# aside, where the slabs' shared face meets the volume's outer faces: the
# case that showed ParaView's seam (ghost arrays, see the mapper's
# SetPieceExtent) and that the scene's camera above does not reach.
set(_variance_occlusion_wavelet_layout --wavelet 96 --iso 130 --sample-distance 1 --ghost 23
  --split-at -1 --camera 1.26,1.05,1.302)
variance_occlusion_add_distributed_render_test(wavelet occlusion --occlusion-only
  ${_variance_occlusion_wavelet_layout})
# The composite blend mode on the same layout (occlusion and soft shadows,
# per sample): a ray's layers go on across the slabs' shared face.
variance_occlusion_add_distributed_render_test(composite both --composite
  ${_variance_occlusion_wavelet_layout})
