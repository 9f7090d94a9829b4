# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# VTK::RenderingVarianceOcclusion: the mapper, its shader injection, its
# per-frame record, the GPU builder of the map, and the GLSL, kept in .glsl
# files that vtk_encode_string turns into C strings at build time.
set(classes
  vtkVarianceOcclusionVolumeMapper)
# The render pass, the GPU builder and the composite occlusion volume (their
# APIs take GL objects) and the per-frame record are not wrapped.
set(sources
  vtkVarianceOcclusionAmbientVolume.cxx
  vtkVarianceOcclusionGPUMapBuilder.cxx
  vtkVarianceOcclusionLatticePass.cxx
  vtkVarianceOcclusionLightVolume.cxx
  vtkVarianceOcclusionPass.cxx
  vtkVarianceOcclusionShaderDialect.cxx
  vtkVarianceOcclusionStandIn.cxx
  vtkVarianceOcclusionVisibleLattice.cxx)
set(private_headers
  vtkVarianceOcclusionAmbientVolume.h
  vtkVarianceOcclusionAmbientVolumeKernel.inl
  vtkVarianceOcclusionFrameUniforms.h
  vtkVarianceOcclusionGPUMapBuilder.h
  vtkVarianceOcclusionLatticePass.h
  vtkVarianceOcclusionLightVolume.h
  vtkVarianceOcclusionOpenGL.h
  vtkVarianceOcclusionPass.h
  vtkVarianceOcclusionShaderDialect.h
  vtkVarianceOcclusionStandIn.h
  vtkVarianceOcclusionVisibleLattice.h)

# The estimators and cones are the filters module's, shared with C++.
set(shaders
  ../VariancePass/glsl/vtkVarianceOcclusionBounds
  ../VariancePass/glsl/vtkVarianceOcclusionCones
  glsl/vtkVarianceOcclusionFields
  glsl/vtkVarianceOcclusionDistributed
  glsl/vtkVarianceOcclusionAmbient
  glsl/vtkVarianceOcclusionCuts
  glsl/vtkVarianceOcclusionShadows
  glsl/vtkVarianceOcclusionShading
  glsl/vtkVarianceOcclusionRayLoop
  glsl/vtkVarianceOcclusionComposite
  glsl/vtkVarianceOcclusionImpl
  glsl/vtkVarianceOcclusionMapPassFS
  glsl/vtkVarianceOcclusionLatticeFields
  glsl/vtkVarianceOcclusionAmbientVolumeFS
  glsl/vtkVarianceOcclusionLightVolumeFS)
foreach (shader IN LISTS shaders)
  vtk_encode_string(
    INPUT         "${CMAKE_CURRENT_SOURCE_DIR}/${shader}.glsl"
    HEADER_OUTPUT shader_header
    SOURCE_OUTPUT shader_source)
  list(APPEND sources ${shader_source})
  list(APPEND private_headers ${shader_header})
endforeach ()

vtk_module_add_module(VTK::RenderingVarianceOcclusion
  CLASSES ${classes}
  SOURCES ${sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_find_package(PRIVATE CONFIG_MODE PACKAGE glm)
vtk_module_link(VTK::RenderingVarianceOcclusion PRIVATE "$<BUILD_INTERFACE:glm::glm>")
# The occlusion volume's CPU build estimates many moments at once in loops
# without branches; without errno and trapping math (which change no result)
# GCC and Clang vectorize them. Its baseline and AVX2 kernels give the same
# floats only without fused multiply-adds, even under -march=native.
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(vtkVarianceOcclusionAmbientVolume.cxx
    PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-ffp-contract=off")
endif ()
