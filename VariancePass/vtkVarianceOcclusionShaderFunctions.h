// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkVarianceOcclusionShaderFunctions.h
 * @brief   The shader's pure functions, compiled as C++.
 *
 * The estimators (glsl/vtkVarianceOcclusionBounds.glsl) and the cone
 * geometry (glsl/vtkVarianceOcclusionCones.glsl) are written once, in the
 * subset of GLSL that C++ with GLM also compiles. The ray caster's shader
 * includes them as text; the CPU reference renderer and the tests' oracle
 * include them here, so that both run the code that ships. Not installed.
 */
#ifndef vtkVarianceOcclusionShaderFunctions_h
#define vtkVarianceOcclusionShaderFunctions_h

#include "vtkVarianceOcclusionABINamespace.h" // For VTK_ABI_NAMESPACE_BEGIN
#include <glm/glm.hpp>

VTK_ABI_NAMESPACE_BEGIN
namespace vtkVarianceOcclusionGLSL
{
using glm::abs;
using glm::clamp;
using glm::cos;
using glm::exp;
using glm::isinf;
using glm::isnan;
using glm::max;
using glm::mix;
using glm::normalize;
using glm::pow;
using glm::sin;
using glm::sqrt;
using glm::vec2;
using glm::vec3;
using glm::vec4;
// A user may inline them always (vtkVarianceOcclusionAmbientVolume.cxx,
// whose loops of estimates vectorize only so).
#ifdef VO_SHARED_ALWAYS_INLINE
#define VO_SHARED inline __attribute__((always_inline))
#else
#define VO_SHARED inline
#endif
#include "glsl/vtkVarianceOcclusionBounds.glsl"
#include "glsl/vtkVarianceOcclusionCones.glsl"
#undef VO_SHARED
}

VTK_ABI_NAMESPACE_END
#endif
// VTK-HeaderTest-Exclude: vtkVarianceOcclusionShaderFunctions.h
