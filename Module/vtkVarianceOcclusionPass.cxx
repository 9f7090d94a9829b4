// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVarianceOcclusionPass.h"

#include "vtkVarianceOcclusionAmbient.h"
#include "vtkVarianceOcclusionBounds.h"
#include "vtkVarianceOcclusionComposite.h"
#include "vtkVarianceOcclusionCones.h"
#include "vtkVarianceOcclusionCuts.h"
#include "vtkVarianceOcclusionDistributed.h"
#include "vtkVarianceOcclusionFields.h"
#include "vtkVarianceOcclusionFrameUniforms.h"
#include "vtkVarianceOcclusionImpl.h"
#include "vtkVarianceOcclusionRayLoop.h"
#include "vtkVarianceOcclusionShaderDialect.h"
#include "vtkVarianceOcclusionShading.h"
#include "vtkVarianceOcclusionShadows.h"
#include "vtkVarianceOcclusionVolumeMapper.h" // For the output modes

#include "vtkContourValues.h"
#include "vtkObjectFactory.h"
#include "vtkShaderProgram.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <sstream>

VTK_ABI_NAMESPACE_BEGIN
vtkStandardNewMacro(vtkVarianceOcclusionPass);

namespace
{
using Dialect = vtkVarianceOcclusionShaderDialect;
constexpr const char* LightModelTag = "//VO::LightModel";
// Around VTK's composite sample, whose computeColor calls are renamed.
constexpr const char* CompositeBegin = "//VO::CompositeSampleBegin";
constexpr const char* CompositeEnd = "//VO::CompositeSampleEnd";
// The per-sample scales of VTK's ambient, diffuse and specular terms.
constexpr const char* const LightingScales[3] = { "vo_ambientScale", "vo_diffuseScale",
  "vo_specularScale" };
}

//------------------------------------------------------------------------------
std::string vtkVarianceOcclusionFrameUniforms::GetShaderDefinitions()
{
  using Mapper = vtkVarianceOcclusionVolumeMapper;
  using Parameters = vtkVarianceOcclusionParameters;
  std::ostringstream s;
  s << "#define VO_MAXIMUM_LIGHTS " << MaximumLights << "\n"
    << "#define VO_MAXIMUM_CLIP_PLANES " << MaximumClipPlanes << "\n"
    << "#define VO_MAXIMUM_ISOVALUES " << MaximumIsovalues << "\n"
    << "#define VO_COMBINE_MAXIMUM " << Parameters::CombineMaximum << "\n"
    << "#define VO_THRESHOLD_HALF_VOXEL_BELOW " << Parameters::ThresholdHalfVoxelBelow << "\n"
    << "#define VO_THRESHOLD_ISOVALUE " << Parameters::ThresholdIsovalue << "\n"
    << "#define VO_OUTPUT_OCCLUSION_ONLY " << Mapper::OutputOcclusionOnly << "\n"
    << "#define VO_OUTPUT_SHADOW_ONLY " << Mapper::OutputShadowOnly << "\n"
    << "#define VO_ESTIMATOR_CHEBYSHEV " << Parameters::EstimatorChebyshev << "\n"
    << "#define VO_SAMPLING_CONES " << Parameters::SamplingCones << "\n"
    << "#define VO_SHADOW_NONE " << Parameters::ShadowNone << "\n"
    << "#define VO_SHADOW_HARD " << Parameters::ShadowHard << "\n"
    << "#define VO_SHADOW_SOFT " << Parameters::ShadowSoft << "\n"
    << "#define VO_COMPOSITE_THRESHOLD_SAMPLE_VALUE " << Parameters::CompositeThresholdSampleValue
    << "\n";
  return s.str();
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionPass::Structure::operator!=(const Structure& other) const
{
  return this->Levels != other.Levels ||
    this->IndependentComponents != other.IndependentComponents ||
    this->GradientOpacity != other.GradientOpacity ||
    this->CrossingComponent != other.CrossingComponent ||
    this->MapComponent != other.MapComponent ||
    this->TranslucentCrossings != other.TranslucentCrossings ||
    this->CrossingEffects != other.CrossingEffects || this->Composite != other.Composite ||
    this->ColorFromScalars != other.ColorFromScalars ||
    this->CompositeOcclusion != other.CompositeOcclusion ||
    this->CompositeSampling != other.CompositeSampling ||
    this->CompositeShadowMode != other.CompositeShadowMode ||
    this->CompositeIsosurfaces != other.CompositeIsosurfaces ||
    this->CompositeOcclusionVolume != other.CompositeOcclusionVolume ||
    this->CompositeShadowVolumes != other.CompositeShadowVolumes ||
    this->CompositeLightVolumeLevels != other.CompositeLightVolumeLevels ||
    this->CompositeLayerEntry != other.CompositeLayerEntry;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionPass::SetShaderStructure(const Structure& structure)
{
  if (structure != this->Shader)
  {
    this->Shader = structure;
    this->StructureTime.Modified();
  }
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionPass::PreReplaceShaderValues(
  std::string&, std::string&, std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop)
{
  if (mapper != this->Mapper)
  {
    return true;
  }
  this->ShaderInjected = false;
  std::string missing;
  if (!this->Dialect.CheckTags(fragmentShader, missing))
  {
    vtkErrorWithObjectMacro(this->Mapper,
      "The ray caster's fragment shader has no "
        << missing << " tag: variance occlusion is off, and the volume renders as VTK renders it.");
    this->InjectionFailed = true;
    this->RestoreIsovalues(prop);
    return true;
  }

  std::ostringstream declarations;
  declarations << vtkVarianceOcclusionFrameUniforms::GetShaderDefinitions()
               << "#define VO_NUMBER_OF_LEVELS " << this->Shader.Levels << "\n"
               << "#define VO_INDEPENDENT_COMPONENTS "
               << (this->Shader.IndependentComponents ? 1 : 0) << "\n"
               << "#define VO_GRADIENT_OPACITY " << (this->Shader.GradientOpacity ? 1 : 0) << "\n"
               << "#define VO_CROSSING_COMPONENT " << this->Shader.CrossingComponent << "\n"
               << "#define VO_MAP_COMPONENT " << this->Shader.MapComponent << "\n"
               << "#define VO_CROSSING_EFFECTS " << (this->Shader.CrossingEffects ? 1 : 0) << "\n"
               << "#define VO_TRANSLUCENT_CROSSINGS " << (this->Shader.TranslucentCrossings ? 1 : 0)
               << "\n"
               << "#define VO_COLOR_FROM_SCALARS " << (this->Shader.ColorFromScalars ? 1 : 0)
               << "\n"
               << "#define VO_COMPOSITE_OCCLUSION " << (this->Shader.CompositeOcclusion ? 1 : 0)
               << "\n"
               << "#define VO_COMPOSITE_OCCLUSION_VOLUME "
               << (this->Shader.CompositeOcclusionVolume ? 1 : 0) << "\n"
               << "#define VO_COMPOSITE_SHADOW_VOLUMES " << this->Shader.CompositeShadowVolumes
               << "\n"
               << "#define VO_COMPOSITE_SAMPLING " << this->Shader.CompositeSampling << "\n"
               << "#define VO_COMPOSITE_SHADOWS " << this->Shader.CompositeShadowMode << "\n"
               << "#define VO_COMPOSITE_LAYER_ENTRY " << (this->Shader.CompositeLayerEntry ? 1 : 0)
               << "\n"
               << LightModelTag << "\n"
               << "#define VO_SHARED\n"
               << vtkVarianceOcclusionBounds << "\n"
               << vtkVarianceOcclusionCones << "\n"
               << vtkVarianceOcclusionFields << "\n"
               << vtkVarianceOcclusionDistributed << "\n"
               << vtkVarianceOcclusionCuts << "\n"
               << vtkVarianceOcclusionAmbient << "\n"
               << vtkVarianceOcclusionShadows << "\n"
               << vtkVarianceOcclusionShading << "\n"
               << vtkVarianceOcclusionRayLoop << "\n"
               << (this->Shader.Composite ? vtkVarianceOcclusionComposite : "") << "\n";
  std::string source = fragmentShader;
  vtkShaderProgram::Substitute(source, Dialect::DeclarationTag,
    Dialect::Injected(declarations.str()) + Dialect::DeclarationTag + "\n", false);
  ExpandLevels(source, this->Shader.Levels);
  std::string lightVolumes;
  for (int i = 0; i < this->Shader.CompositeShadowVolumes; ++i)
  {
    const int level = i < static_cast<int>(this->Shader.CompositeLightVolumeLevels.size())
      ? this->Shader.CompositeLightVolumeLevels[i]
      : 0;
    lightVolumes += "volumeShadows[" + std::to_string(i) + "] = texture(vo_lightVolumes[" +
      std::to_string(i) + "], vo_lightVolumePosition(p, n, " + std::to_string(level) + "));\n  ";
  }
  vtkShaderProgram::Substitute(source, "//VO::LightVolumes", lightVolumes, false);
  vtkShaderProgram::Substitute(source, Dialect::InitializationTag,
    std::string(Dialect::InitializationTag) + "\n" +
      Dialect::Injected("  vo_initialize();\n  vo_distributedRayStart();\n"),
    false);
  if (this->Shader.Composite)
  {
    // VTK writes its composite sample here; PostReplaceShaderValues renames
    // its computeColor calls. With isosurfaces, a crossing between the last
    // sample and this one is composited first, and one that ends the ray
    // hides the sample behind it.
    const std::string crossings = this->Shader.CompositeIsosurfaces
      ? Dialect::Injected(std::string(vtkVarianceOcclusionImpl) +
          "\n    if (vo_hitFound)\n    {\n      g_skip = true;\n    }\n")
      : std::string();
    vtkShaderProgram::Substitute(source, Dialect::SampleTag,
      std::string(CompositeBegin) + "\n" + crossings + Dialect::SampleTag + "\n" + CompositeEnd +
        "\n",
      false);
  }
  else
  {
    // Replaces VTK's isosurface sample: the crossing and its shading are ours.
    vtkShaderProgram::Substitute(
      source, Dialect::SampleTag, Dialect::Injected(vtkVarianceOcclusionImpl), false);
  }
  vtkShaderProgram::Substitute(source, Dialect::ExitTag,
    std::string(Dialect::ExitTag) + "\n" + Dialect::Injected("  vo_finish();\n"), false);
  fragmentShader = source;
  this->ShaderInjected = true;
  ++this->ShaderBuilds;
  return true;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionPass::ExpandLevels(std::string& source, int levels)
{
  std::ostringstream lines;
  for (int level = 0; level < levels; ++level)
  {
    lines << "VO_LEVEL(" << level << ")\n  ";
  }
  std::string blended = lines.str();
  vtkShaderProgram::Substitute(blended, "VO_LEVEL(", "VO_BLEND_LEVEL(", true);
  std::string cones = lines.str();
  vtkShaderProgram::Substitute(cones, "VO_LEVEL(", "VO_CONE_LEVEL(", true);
  vtkShaderProgram::Substitute(source, "//VO::Levels", lines.str(), false);
  vtkShaderProgram::Substitute(source, "//VO::BlendLevels", blended, false);
  vtkShaderProgram::Substitute(source, "//VO::ConeLevels", cones, false);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionPass::RestoreIsovalues(vtkProp* prop)
{
  // The stand-in property holds placeholder isovalues (ours are uniforms);
  // VTK's own shader, left as it is, needs the real ones on this frame.
  vtkVolume* volume = vtkVolume::SafeDownCast(prop);
  if (volume && volume->GetProperty() && this->Uniforms)
  {
    vtkContourValues* values = volume->GetProperty()->GetIsoSurfaceValues();
    for (int i = 0; i < this->Uniforms->NumberOfIsovalues; ++i)
    {
      values->SetValue(i, this->Uniforms->Isovalues[i]);
    }
  }
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionPass::PostReplaceShaderValues(
  std::string&, std::string&, std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp*)
{
  if (mapper != this->Mapper || !this->ShaderInjected)
  {
    return true;
  }
  this->Dialect.Detect(fragmentShader, this->Shader.Composite, CompositeBegin, CompositeEnd);
  if (!this->Dialect.Has(Dialect::Identifiers))
  {
    vtkErrorWithObjectMacro(
      this->Mapper, "The ray caster's fragment shader: " << this->Dialect.GetProblems().front());
    this->InjectionFailed = true;
  }
  std::string problems;
  for (const std::string& problem : this->Dialect.GetProblems())
  {
    problems += "\n  " + problem;
  }
  // VTK 9.2+ composes its shader again whenever a light changes (a headlight
  // on every camera move): say each set of problems once.
  if (!problems.empty() && problems != this->ReportedProblems &&
    this->Dialect.Has(Dialect::Identifiers))
  {
    vtkWarningWithObjectMacro(this->Mapper,
      "VTK's ray caster shader (" << this->Dialect.GetName() << ") lacks what variance occlusion "
                                  << "reads:" << problems);
  }
  this->ReportedProblems = problems;

  if (this->Shader.Composite && this->Dialect.Has(Dialect::CompositeColor))
  {
    const size_t begin = fragmentShader.find(CompositeBegin);
    const size_t end = fragmentShader.find(CompositeEnd);
    std::string sample = fragmentShader.substr(begin, end - begin);
    vtkShaderProgram::Substitute(sample, "computeColor(", "vo_compositeColor(", true);
    fragmentShader.replace(begin, end - begin, sample);
  }
  // VTK's lighting of more than a headlight depends on the texture's shape
  // and place, which differ between a brick of a distributed volume and the
  // whole volume: it takes normals to eye space by in_textureToEye, whose
  // texture scale is the brick's, and (VTK 9.1) its view direction from the
  // mirror of the sample through the texture's origin. A brick corrects
  // both to what the whole volume's texture gives (vo_lightingAxes,
  // vo_lightingDataPosition in vtkVarianceOcclusionDistributed.glsl);
  // serial, they leave VTK's as is.
  if (this->Dialect.GetAmbientSource() == Dialect::AmbientFromLights &&
    this->Dialect.Has(Dialect::LightingNormals))
  {
    vtkShaderProgram::Substitute(fragmentShader, "vec4 computeLighting(",
      "uniform mat4 vo_lightingAxes;\nvec3 vo_lightingDataPosition();\nvec4 computeLighting(",
      false);
    this->Dialect.SubstituteNormalTransform(fragmentShader, "vo_lightingAxes");
    this->Dialect.SubstituteViewPosition(fragmentShader, "vo_lightingDataPosition()");
  }
  this->LightingTermsScaled =
    this->Dialect.ScaleLightingCoefficients(fragmentShader, LightingScales);
  const bool fromLights = this->Dialect.GetAmbientSource() == Dialect::AmbientFromLights;
  vtkShaderProgram::Substitute(fragmentShader, LightModelTag,
    std::string("#define VO_LIGHT_AMBIENT_FROM_LIGHTS ") + (fromLights ? "1" : "0") +
      "\n#define VO_VTK_NUMBER_OF_LIGHTS " + this->Dialect.GetLightCountExpression() +
      "\n#define VO_SCALED_LIGHTING " + (this->LightingTermsScaled ? "1" : "0"),
    false);
  return true;
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionPass::SetShaderParameters(
  vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp*, vtkOpenGLVertexArrayObject*)
{
  if (mapper != this->Mapper || !this->ShaderInjected)
  {
    return true;
  }
  const vtkVarianceOcclusionFrameUniforms* u = this->Uniforms;
  if (!u || u->NumberOfLevels != this->Shader.Levels)
  {
    vtkErrorWithObjectMacro(this->Mapper,
      "No occlusion map levels for this frame (" << (u ? u->NumberOfLevels : 0) << " of "
                                                 << this->Shader.Levels << ").");
    return false;
  }
  UploadFrameUniforms(program, *u);
  return true;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionPass::UploadFrameUniforms(
  vtkShaderProgram* program, const vtkVarianceOcclusionFrameUniforms& frame)
{
  using Frame = vtkVarianceOcclusionFrameUniforms;
  const Frame* u = &frame;
  for (int level = 0; level < u->NumberOfLevels; ++level)
  {
    const std::string index = "[" + std::to_string(level) + "]";
    program->SetUniformi(("vo_levels" + index).c_str(), u->LevelTextureUnit[level]);
    program->SetUniformf(("vo_levelSigma" + index).c_str(), u->LevelSigma[level]);
  }
  program->SetUniformMatrix4x4v(
    "vo_levelMatrix", u->NumberOfLevels, const_cast<float*>(&u->LevelMatrix[0][0]));
  program->SetUniformMatrix3x3("vo_indexToDataset", const_cast<float*>(u->IndexToDataset));
  program->SetUniformi("vo_colorTable", u->ColorTableUnit);
  if (program->IsUniformUsed("vo_ambientVolume"))
  {
    program->SetUniformi("vo_ambientVolume", u->AmbientVolumeUnit);
  }
  if (program->IsUniformUsed("vo_lightVolumeSlot"))
  {
    program->SetUniform1iv("vo_lightVolumeSlot", Frame::MaximumLights, u->LightVolumeSlot);
  }
  for (int i = 0; i < Frame::MaximumLightVolumes; ++i)
  {
    const std::string name = "vo_lightVolumes[" + std::to_string(i) + "]";
    if (program->IsUniformUsed(name.c_str()))
    {
      program->SetUniformi(name.c_str(), u->LightVolumeUnit[i]);
    }
  }
  program->SetUniform2f("vo_colorRange", u->ColorRange);
  program->SetUniform2f("vo_mapNormalization", u->MapNormalization);
  program->SetUniformi("vo_numberOfIsovalues", u->NumberOfIsovalues);
  program->SetUniform1fv("vo_isovalues", Frame::MaximumIsovalues, u->Isovalues);
  program->SetUniform3f("vo_cameraPosition", u->CameraPosition);
  program->SetUniform3f("vo_viewDirection", u->ViewDirection);
  program->SetUniformi("vo_parallelProjection", u->ParallelProjection);
  program->SetUniformi("vo_numberOfLights", u->NumberOfLights);
  program->SetUniform3fv("vo_lightVector", Frame::MaximumLights, u->LightVector);
  program->SetUniform1iv("vo_lightPositional", Frame::MaximumLights, u->LightPositional);
  program->SetUniform1fv("vo_lightLuminance", Frame::MaximumLights, u->LightLuminance);
  program->SetUniform3fv("vo_lightAttenuation", Frame::MaximumLights, u->LightAttenuation);
  program->SetUniform3fv("vo_lightAxis", Frame::MaximumLights, u->LightAxis);
  program->SetUniform1fv("vo_lightConeCosine", Frame::MaximumLights, u->LightConeCosine);
  program->SetUniform1fv("vo_lightExponent", Frame::MaximumLights, u->LightExponent);
  program->SetUniformi("vo_shade", u->Shade);
  program->SetUniformi("vo_refinementSteps", u->RefinementSteps);
  program->SetUniformi("vo_ambientOcclusion", u->AmbientOcclusion);
  program->SetUniformf("vo_occlusionStrength", u->OcclusionStrength);
  program->SetUniformi("vo_occlusionLevels", u->OcclusionLevels);
  program->SetUniformf("vo_offsetScale", u->OffsetScale);
  program->SetUniformi("vo_combineMode", u->CombineMode);
  program->SetUniformi("vo_thresholdMode", u->ThresholdMode);
  program->SetUniformf("vo_thresholdValue", u->ThresholdValue);
  program->SetUniformi("vo_viewDependent", u->ViewDependent);
  program->SetUniformi("vo_outputMode", u->OutputMode);
  program->SetUniform3f("vo_inverseSpacing", u->InverseSpacing);
  program->SetUniformf("vo_minimumVariance", u->MinimumVariance);
  program->SetUniformi("vo_estimator", u->Estimator);
  program->SetUniformf("vo_estimatorBlend", u->EstimatorBlend);
  program->SetUniformi("vo_sampling", u->Sampling);
  program->SetUniformi("vo_numberOfCones", u->NumberOfCones);
  program->SetUniformf("vo_momentBias", u->MomentBias);
  program->SetUniformf("vo_varianceNoise", u->VarianceNoise);
  program->SetUniformi("vo_shadowMode", u->ShadowMode);
  program->SetUniformf("vo_shadowStrength", u->ShadowStrength);
  program->SetUniformf("vo_lightSize", u->LightSize);
  program->SetUniformf("vo_shadowStep", u->ShadowStep);
  program->SetUniformf("vo_shadowMaximumDistance", u->ShadowMaximumDistance);
  program->SetUniformf("vo_shadowStart", u->ShadowStart);
  program->SetUniformi("vo_shadowMaximumSteps", u->ShadowMaximumSteps);
  // A brick of a distributed volume.
  program->SetUniformi("vo_distributed", u->Distributed);
  program->SetUniform3fv("vo_ownedCorners", 2, u->OwnedCorners);
  program->SetUniform3fv("vo_wholeCorners", 2, u->WholeCorners);
  program->SetUniform3fv("vo_wholeTextureCorners", 2, u->WholeTextureCorners);
  program->SetUniformi("vo_firstGlobalLevel", u->FirstGlobalLevel);
  if (program->IsUniformUsed("vo_lightingAxes"))
  {
    program->SetUniformMatrix4x4("vo_lightingAxes", const_cast<float*>(u->LightingAxes));
  }
  program->SetUniform3fv("vo_levelValidCorners", 2 * u->NumberOfLevels, u->LevelValidCorners);
  program->SetUniformi("vo_respectCuts", u->RespectCuts);
  program->SetUniformi("vo_cropping", u->Cropping);
  program->SetUniform1fv("vo_croppingPlanes", 6, u->CroppingPlanes);
  program->SetUniformi("vo_croppingFlags", u->CroppingFlags);
  program->SetUniformi("vo_numberOfClipPlanes", u->NumberOfClipPlanes);
  program->SetUniform4fv("vo_clipPlanes", Frame::MaximumClipPlanes, u->ClipPlanes);
  program->SetUniformi("vo_opacityMap", u->OpacityMap);
  program->SetUniformi("vo_compositeThresholdMode", u->CompositeThresholdMode);
  program->SetUniformf("vo_compositeThreshold", u->CompositeThreshold);
  program->SetUniformi("vo_opacityWeightedShadows", u->OpacityWeightedShadows);
  program->SetUniformf("vo_opacityUnitDistance", u->OpacityUnitDistance);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Levels: " << this->Shader.Levels << "\n";
  os << indent << "IndependentComponents: " << this->Shader.IndependentComponents << "\n";
  os << indent << "GradientOpacity: " << this->Shader.GradientOpacity << "\n";
  os << indent << "CrossingComponent: " << this->Shader.CrossingComponent << "\n";
  os << indent << "MapComponent: " << this->Shader.MapComponent << "\n";
  os << indent << "TranslucentCrossings: " << this->Shader.TranslucentCrossings << "\n";
  os << indent << "CrossingEffects: " << this->Shader.CrossingEffects << "\n";
  os << indent << "Composite: " << this->Shader.Composite << "\n";
  os << indent << "ColorFromScalars: " << this->Shader.ColorFromScalars << "\n";
  os << indent << "CompositeOcclusion: " << this->Shader.CompositeOcclusion << "\n";
  os << indent << "CompositeSampling: " << this->Shader.CompositeSampling << "\n";
  os << indent << "CompositeShadowMode: " << this->Shader.CompositeShadowMode << "\n";
  os << indent << "CompositeIsosurfaces: " << this->Shader.CompositeIsosurfaces << "\n";
  os << indent << "CompositeOcclusionVolume: " << this->Shader.CompositeOcclusionVolume << "\n";
  os << indent << "CompositeShadowVolumes: " << this->Shader.CompositeShadowVolumes << "\n";
  os << indent << "CompositeLightVolumeLevels:";
  for (const int level : this->Shader.CompositeLightVolumeLevels)
  {
    os << " " << level;
  }
  os << "\n";
  os << indent << "CompositeLayerEntry: " << this->Shader.CompositeLayerEntry << "\n";
  os << indent << "ShaderBuilds: " << this->ShaderBuilds << "\n";
  os << indent << "ShaderInjected: " << this->ShaderInjected << "\n";
  os << indent << "InjectionFailed: " << this->InjectionFailed << "\n";
  os << indent << "LightingTermsScaled: " << this->LightingTermsScaled << "\n";
  os << indent << "ShaderDialect: " << this->Dialect.GetName() << "\n";
}
VTK_ABI_NAMESPACE_END
