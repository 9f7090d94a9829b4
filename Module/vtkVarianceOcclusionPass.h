// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVarianceOcclusionPass
 * @brief   Injects variance occlusion into VTK's GPU ray caster.
 *
 * A vtkOpenGLRenderPass that vtkVarianceOcclusionVolumeMapper places in the
 * property keys of the volume its superclass renders. VTK's ray caster calls
 * a pass found there at each shader build (PreReplaceShaderValues,
 * PostReplaceShaderValues) and each draw (SetShaderParameters), the way
 * vtkDualDepthPeelingPass reaches it.
 *
 * At a build it replaces VTK's isosurface sample with its own crossing and
 * shading code. Every tag it needs is checked first: if one is missing (a
 * VTK whose template differs), it reports the tag, leaves the shader as VTK
 * wrote it and sets InjectionFailed, and the mapper then renders exactly as
 * its superclass. At a draw it uploads a vtkVarianceOcclusionFrameUniforms,
 * the only state of the mapper it reads.
 *
 * @sa vtkVarianceOcclusionVolumeMapper vtkVarianceOcclusionFrameUniforms
 */

#ifndef vtkVarianceOcclusionPass_h
#define vtkVarianceOcclusionPass_h

#include "vtkOpenGLRenderPass.h"
#include "vtkVarianceOcclusionABINamespace.h"  // For VTK_ABI_NAMESPACE_BEGIN
#include "vtkVarianceOcclusionShaderDialect.h" // For vtkVarianceOcclusionShaderDialect

#include <string> // For std::string
#include <vector> // For the light volumes' levels

VTK_ABI_NAMESPACE_BEGIN
class vtkShaderProgram;
struct vtkVarianceOcclusionFrameUniforms;

class vtkVarianceOcclusionPass : public vtkOpenGLRenderPass
{
public:
  static vtkVarianceOcclusionPass* New();
  vtkTypeMacro(vtkVarianceOcclusionPass, vtkOpenGLRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void Render(const vtkRenderState*) override {}

  bool PreReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool PostReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
    vtkOpenGLVertexArrayObject* vao = nullptr) override;
  vtkMTimeType GetShaderStageMTime() override { return this->StructureTime.GetMTime(); }

  /// The mapper the pass serves; other mappers' shaders are left alone.
  vtkAbstractMapper* Mapper = nullptr;
  /// The uniforms of the frame being drawn, owned by the mapper.
  const vtkVarianceOcclusionFrameUniforms* Uniforms = nullptr;

  /**
   * What the shader's structure depends on. A change rebuilds the shader.
   */
  struct Structure
  {
    int Levels = 0;
    bool IndependentComponents = false;
    bool GradientOpacity = false;
    int CrossingComponent = 0;
    int MapComponent = 0;
    /// Some crossing may not saturate the ray: compile the keeping of
    /// translucent crossings for their shading after the loop.
    bool TranslucentCrossings = false;
    /// Occlusion or shadows are on: compile their steps into the shading
    /// of a crossing. Off, a crossing costs what VTK's own does (a
    /// translucent scene took 9 times stock's frame with them compiled in).
    bool CrossingEffects = true;
    // Composite blend mode: VTK's composite sample, its color ours.
    bool Composite = false;
    // Dependent components of three or four: the scalars are the color.
    bool ColorFromScalars = false;
    // What the composite sample computes, compiled in or out: a software
    // GL runs every branch of every sample, taken or not.
    bool CompositeOcclusion = false;
    int CompositeSampling = 0;
    // The shadow mode (vtkVarianceOcclusionParameters::ShadowModes): only its
    // march is compiled in.
    int CompositeShadowMode = 0;
    // Composite blend mode: the property's isovalues drawn as shaded
    // surfaces among the composited samples.
    bool CompositeIsosurfaces = false;
    // Composite blend mode: the occlusion read from the precomputed volume
    // (vtkVarianceOcclusionAmbientVolume) instead of estimated per sample.
    bool CompositeOcclusionVolume = false;
    // Composite blend mode: the soft shadows read from this many textures of
    // light volumes (vtkVarianceOcclusionLightVolume, four lights each); 0
    // marches them per sample.
    int CompositeShadowVolumes = 0;
    // The map level whose lattice (and matrix) each texture of light
    // volumes is on.
    std::vector<int> CompositeLightVolumeLevels;
    // Composite blend mode: a layer (a run of samples of occluding, or of
    // translucent, material) takes its first sample's occlusion and shadows
    // (CompositeLayerEntryOcclusion).
    bool CompositeLayerEntry = false;
    bool operator!=(const Structure& other) const;
  };
  void SetShaderStructure(const Structure& structure);

  /// Shader builds with the injection, since creation.
  int GetNumberOfShaderBuilds() const { return this->ShaderBuilds; }
  /// True once a build found a tag missing; the mapper then renders stock.
  bool GetInjectionFailed() const { return this->InjectionFailed; }
  /// Where the last build injected the code, true until a build fails.
  bool GetShaderInjected() const { return this->ShaderInjected; }
  /// Whether the last build scales the terms inside VTK's computeLighting
  /// (one lighting call a sample) rather than splitting its lit color.
  bool GetLightingTermsScaled() const { return this->LightingTermsScaled; }
  /// What the last build found in VTK's generated shader.
  const vtkVarianceOcclusionShaderDialect& GetShaderDialect() const { return this->Dialect; }

  /// The frame's uniforms, into any program that declares the shared GLSL
  /// (vtkVarianceOcclusionFields.glsl): the ray caster's, or the composite
  /// occlusion volume's build.
  static void UploadFrameUniforms(
    vtkShaderProgram* program, const vtkVarianceOcclusionFrameUniforms& frame);
  /// Writes the per-level lines of the shared GLSL (its //VO::Levels tags):
  /// GLSL cannot index sampler arrays with a loop counter.
  static void ExpandLevels(std::string& source, int levels);

protected:
  // VTK sizes the reduced-resolution target of ImageSampleDistance > 1 (and
  // of automatic sample distances) by the last render pass's draw buffers;
  // the default, 0, leaves that framebuffer without a color attachment.
  vtkVarianceOcclusionPass() { this->SetActiveDrawBuffers(1); }
  ~vtkVarianceOcclusionPass() override = default;

private:
  vtkVarianceOcclusionPass(const vtkVarianceOcclusionPass&) = delete;
  void operator=(const vtkVarianceOcclusionPass&) = delete;

  void RestoreIsovalues(vtkProp* prop);

  vtkTimeStamp StructureTime;
  Structure Shader;
  int ShaderBuilds = 0;
  bool InjectionFailed = false;
  bool ShaderInjected = false;
  bool LightingTermsScaled = false;
  vtkVarianceOcclusionShaderDialect Dialect;
  std::string ReportedProblems;
};

VTK_ABI_NAMESPACE_END
#endif
// VTK-HeaderTest-Exclude: vtkVarianceOcclusionPass.h
