# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# The rendering side of the module: classes, and GLSL kept in .glsl files
# that vtk_encode_string turns into C strings at build time.
set(_variance_occlusion_module_classes
  Module/vtkVarianceOcclusionParameters
  Module/vtkVarianceOcclusionSceneSource
  Module/vtkVarianceOcclusionReferenceRenderer
  Module/vtkVarianceOcclusionVolumeMapper
  )
# The render pass and its per-frame record are not wrapped.
set(_variance_occlusion_module_sources
  Module/vtkVarianceOcclusionPass.cxx
  Module/vtkVarianceOcclusionShaderDialect.cxx
  )
set(_variance_occlusion_module_private_headers
  Module/vtkVarianceOcclusionPass.h
  Module/vtkVarianceOcclusionShaderDialect.h
  Module/vtkVarianceOcclusionFrameUniforms.h
  Module/vtkVarianceOcclusionCutRule.h
  Module/vtkVarianceOcclusionShaderFunctions.h
  )

set(_variance_occlusion_shaders
  glsl/vtkVarianceOcclusionBounds
  glsl/vtkVarianceOcclusionCones
  glsl/vtkVarianceOcclusionFields
  glsl/vtkVarianceOcclusionDistributed
  glsl/vtkVarianceOcclusionAmbient
  glsl/vtkVarianceOcclusionCuts
  glsl/vtkVarianceOcclusionShadows
  glsl/vtkVarianceOcclusionShading
  glsl/vtkVarianceOcclusionRayLoop
  glsl/vtkVarianceOcclusionComposite
  glsl/vtkVarianceOcclusionImpl
  )
foreach (_shader IN LISTS _variance_occlusion_shaders)
  vtk_encode_string(
    INPUT         "${CMAKE_CURRENT_LIST_DIR}/${_shader}.glsl"
    HEADER_OUTPUT _shader_header
    SOURCE_OUTPUT _shader_source)
  list(APPEND _variance_occlusion_module_sources ${_shader_source})
  list(APPEND _variance_occlusion_module_private_headers ${_shader_header})
endforeach ()
