# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# VTK::FiltersVarianceOcclusion: the map, its parameters, and what the
# shader and C++ share (the estimators and cones, written once in glsl/,
# and the cut rule). No OpenGL.
set(classes
  vtkVarianceOcclusionMap
  vtkVarianceOcclusionParameters)
# Installed: every module's headers include it.
set(headers
  vtkVarianceOcclusionABINamespace.h)
# Compiled as C++ by the rendering and testing modules and by the tests;
# not installed.
set(private_headers
  vtkVarianceOcclusionCutRule.h
  vtkVarianceOcclusionMapInputs.h
  vtkVarianceOcclusionMapKernels.inl
  vtkVarianceOcclusionShaderFunctions.h
  glsl/vtkVarianceOcclusionBounds.glsl
  glsl/vtkVarianceOcclusionCones.glsl)
vtk_module_add_module(VTK::FiltersVarianceOcclusion
  CLASSES ${classes}
  NOWRAP_HEADERS ${headers}
  PRIVATE_HEADERS ${private_headers})
vtk_module_find_package(PRIVATE CONFIG_MODE PACKAGE glm)
vtk_module_link(VTK::FiltersVarianceOcclusion PRIVATE "$<BUILD_INTERFACE:glm::glm>")
vtk_module_compile_options(VTK::FiltersVarianceOcclusion
  PRIVATE "$<$<CXX_COMPILER_ID:GNU,Clang>:-ftree-vectorize>")
