// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVarianceOcclusionLatticePass
 * @brief   Renders a volume on a map level's lattice with the ray caster's GLSL steps.
 *
 * The GPU half of the volumes that the composite blend mode precomputes
 * (vtkVarianceOcclusionAmbientVolume, vtkVarianceOcclusionLightVolume):
 * a fragment-shader pass over a 3-D texture, each fragment a voxel of a
 * map level's lattice (level 0's for the occlusion volume, the mapper's
 * CompositeLightVolumeLevel for the light volumes). A draw covers many
 * z-slices at once, stacked along y in a 2-D atlas that is then copied
 * into the texture's layers, so that a software rasteriser shares even a
 * small lattice's slices among its threads. The fragment
 * shader is the caller's; at its //VO::SharedSteps tag the pass inserts the
 * frame's definitions and the ray caster's own shared steps (estimators,
 * cones, fields, cuts, distributed bricks, ambient occlusion, shadows), and
 * the shader declares the few names of VTK's ray caster those steps read,
 * bound here to a scalars texture of the field (or a one-voxel stand-in).
 * It uploads the frame's uniforms as vtkVarianceOcclusionPass does, so that
 * each voxel computes exactly what a sample there would.
 *
 * @sa vtkVarianceOcclusionAmbientVolume vtkVarianceOcclusionLightVolume
 * vtkVarianceOcclusionPass
 */

#ifndef vtkVarianceOcclusionLatticePass_h
#define vtkVarianceOcclusionLatticePass_h

#include "vtkRenderingVarianceOcclusionModule.h" // For export macro
#include "vtkSmartPointer.h"                     // For the framebuffer
#include "vtkVarianceOcclusionABINamespace.h"    // For VTK_ABI_NAMESPACE_BEGIN

#include <functional> // For the caller's uniforms
#include <memory>     // For std::unique_ptr
#include <string>     // For the shader and the error
#include <vector>     // For the level textures

VTK_ABI_NAMESPACE_BEGIN
class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;
struct vtkVarianceOcclusionFrameUniforms;

class vtkVarianceOcclusionLatticePass
{
public:
  vtkVarianceOcclusionLatticePass();
  ~vtkVarianceOcclusionLatticePass();

  /// What a pass reads besides the frame.
  struct Sources
  {
    std::vector<vtkTextureObject*> LevelTextures;
    vtkTextureObject* ColorTable = nullptr;
    /// The field's scalars (one float channel on its voxels, normalised as
    /// (texel - shift) * scale), or nullptr where the pass reads none.
    vtkTextureObject* Scalars = nullptr;
    float ScalarsTexelShift = 0.0f;
    float ScalarsTexelScale = 1.0f;
    int FieldDimensions[3] = { 1, 1, 1 };
    double FieldOrigin[3] = { 0.0, 0.0, 0.0 };
    double FieldSpacing[3] = { 1.0, 1.0, 1.0 };
    /// Level 0's lattice, in the input's unrotated frame.
    double LatticeOrigin[3] = { 0.0, 0.0, 0.0 };
    double LatticeSpacing[3] = { 1.0, 1.0, 1.0 };
  };

  /**
   * Renders every z-slice of @a target (a float 3-D texture on the lattice),
   * through the atlas, with @a fragmentShader, after @a definitions (extra
   * #defines), in
   * @a window, whose context must be current. @a uniforms sets the
   * shader's own uniforms. False, with @a error, when the shader does not
   * compile, the framebuffer is incomplete or GL reports an error.
   */
  bool Render(vtkOpenGLRenderWindow* window, const std::string& fragmentShader,
    const std::string& definitions, const vtkVarianceOcclusionFrameUniforms& frame,
    const Sources& sources, vtkTextureObject* target,
    const std::function<void(vtkShaderProgram*)>& uniforms, std::string& error);

  void ReleaseGraphicsResources(vtkWindow* window);

  ///@{
  /**
   * The most voxels a draw renders, in whole z-slices (at least one): the
   * atlas's size. Tests lower it to draw a volume in several pieces.
   * Default is 4 Mi.
   */
  VTKRENDERINGVARIANCEOCCLUSION_EXPORT static void SetMaximumVoxelsPerDraw(int voxels);
  VTKRENDERINGVARIANCEOCCLUSION_EXPORT static int GetMaximumVoxelsPerDraw();
  ///@}

  /// The layout of a volume on the lattice, set before it is created:
  /// float channels (GL_R32F with GL_RED, GL_RGBA16F with GL_RGBA, ...),
  /// linear filtering, edges clamped.
  static void SetVolumeTextureLayout(
    vtkTextureObject* texture, unsigned int internalFormat, unsigned int format);

private:
  vtkVarianceOcclusionLatticePass(const vtkVarianceOcclusionLatticePass&) = delete;
  void operator=(const vtkVarianceOcclusionLatticePass&) = delete;

  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
  std::string QuadSource;
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  vtkSmartPointer<vtkTextureObject> NoScalars;
  vtkSmartPointer<vtkTextureObject> Atlas; // slices stacked along y
};

VTK_ABI_NAMESPACE_END
#endif
// VTK-HeaderTest-Exclude: vtkVarianceOcclusionLatticePass.h
