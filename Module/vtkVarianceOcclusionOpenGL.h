// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkVarianceOcclusionOpenGL.h
 * @brief   The OpenGL loader of whichever VTK this builds against, and what
 *          the module asks the driver about itself.
 *
 * VTK 9.1 to 9.3 load OpenGL through GLEW (vtk_glew.h, GLEW_<extension>);
 * VTK 9.4 and later through glad (vtk_glad.h, GLAD_GL_<extension>). This is
 * the one place that knows which. The driver's reports are read here too:
 * whether it is a software rasteriser, and how much memory it says is
 * free, where that report can be trusted.
 *
 * @sa vtkVarianceOcclusionGPUMapBuilder vtkVarianceOcclusionVolumeMapper
 */

#ifndef vtkVarianceOcclusionOpenGL_h
#define vtkVarianceOcclusionOpenGL_h

#if __has_include("vtk_glad.h")
#include "vtkVarianceOcclusionABINamespace.h" // For VTK_ABI_NAMESPACE_BEGIN
#include "vtk_glad.h"
/// Whether the current context has OpenGL extension @a name (no GL_ prefix).
#define vtkVarianceOcclusionHasExtension(name) (GLAD_GL_##name != 0)
#else
#include "vtk_glew.h"
#define vtkVarianceOcclusionHasExtension(name) (GLEW_##name != 0)
#endif

#include "vtkOpenGLState.h" // For ScopedSlicePassState

#include <string>

VTK_ABI_NAMESPACE_BEGIN
namespace vtkVarianceOcclusionOpenGL
{
/**
 * Whether the current context is a software rasteriser (Mesa's llvmpipe or
 * softpipe, SwiftShader, Microsoft's basic renderer): its "GPU" is the CPU.
 */
inline bool IsSoftwareRenderer()
{
  const char* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const std::string renderer = name ? name : "";
  for (const char* software :
    { "llvmpipe", "softpipe", "SwiftShader", "Software Rasterizer", "Microsoft Basic Render" })
  {
    if (renderer.find(software) != std::string::npos)
    {
      return true;
    }
  }
  return false;
}

/**
 * The free GPU memory the current context's driver reports, in KiB, or -1
 * where it reports none that can be trusted: no NVX_gpu_memory_info or
 * ATI_meminfo, a software rasteriser (Mesa 25's llvmpipe advertises both
 * and reports 0 or under 1 MiB free, though it allocates from system
 * memory), or a report of nothing free at all.
 */
inline double FreeMemoryKiB()
{
  if (IsSoftwareRenderer())
  {
    return -1.0;
  }
  double available = -1.0;
#if defined(GL_GPU_MEMORY_INFO_CURRENT_AVAILABLE_VIDMEM_NVX)
  if (vtkVarianceOcclusionHasExtension(NVX_gpu_memory_info))
  {
    GLint kib = 0;
    glGetIntegerv(GL_GPU_MEMORY_INFO_CURRENT_AVAILABLE_VIDMEM_NVX, &kib);
    available = kib;
  }
#endif
#if defined(GL_TEXTURE_FREE_MEMORY_ATI)
  if (available < 0.0 && vtkVarianceOcclusionHasExtension(ATI_meminfo))
  {
    GLint info[4] = { 0, 0, 0, 0 };
    glGetIntegerv(GL_TEXTURE_FREE_MEMORY_ATI, info);
    available = info[0];
  }
#endif
  return available > 0.0 ? available : -1.0;
}

/**
 * The state of a pass that renders a texture's slices with a full-screen
 * quad (the GPU map builder's, the lattice passes'): no blending, depth,
 * scissor or culling, every color channel written, the framebuffer
 * bindings pushed; all restored when it goes out of scope.
 */
class ScopedSlicePassState
{
public:
  explicit ScopedSlicePassState(vtkOpenGLState* state)
    : State(state)
    , Viewport(state)
    , ColorMask(state)
    , DepthMask(state)
    , Blend(state, GL_BLEND)
    , Depth(state, GL_DEPTH_TEST)
    , Scissor(state, GL_SCISSOR_TEST)
    , Cull(state, GL_CULL_FACE)
  {
    state->vtkglDisable(GL_BLEND);
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglDisable(GL_SCISSOR_TEST);
    state->vtkglDisable(GL_CULL_FACE);
    state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    state->vtkglDepthMask(GL_FALSE);
    state->PushFramebufferBindings();
  }
  ~ScopedSlicePassState() { this->State->PopFramebufferBindings(); }
  ScopedSlicePassState(const ScopedSlicePassState&) = delete;
  ScopedSlicePassState& operator=(const ScopedSlicePassState&) = delete;

private:
  vtkOpenGLState* State;
  vtkOpenGLState::ScopedglViewport Viewport;
  vtkOpenGLState::ScopedglColorMask ColorMask;
  vtkOpenGLState::ScopedglDepthMask DepthMask;
  vtkOpenGLState::ScopedglEnableDisable Blend;
  vtkOpenGLState::ScopedglEnableDisable Depth;
  vtkOpenGLState::ScopedglEnableDisable Scissor;
  vtkOpenGLState::ScopedglEnableDisable Cull;
};
}

VTK_ABI_NAMESPACE_END
#endif
// VTK-HeaderTest-Exclude: vtkVarianceOcclusionOpenGL.h
