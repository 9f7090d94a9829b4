// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVarianceOcclusionShaderDialect.h"

#include "vtkShaderProgram.h"

#include <algorithm>
#include <bitset>

VTK_ABI_NAMESPACE_BEGIN
// Every string below is VTK's: a form a supported VTK writes in its
// generated fragment shader. docs/vtk-dialects.md tabulates them.
//
// The declarations go at Picking::Dec, after VTK's color and lighting
// functions, and keep the tag for VTK (DepthPeeling::Dec, the last one, is
// consumed by vtkDualDepthPeelingPass before VTK sees it).
const char* const vtkVarianceOcclusionShaderDialect::DeclarationTag = "//VTK::Picking::Dec";
const char* const vtkVarianceOcclusionShaderDialect::InitializationTag = "//VTK::Shading::Init";
const char* const vtkVarianceOcclusionShaderDialect::SampleTag = "//VTK::Shading::Impl";
const char* const vtkVarianceOcclusionShaderDialect::ExitTag = "//VTK::Shading::Exit";

namespace
{
std::bitset<vtkVarianceOcclusionShaderDialect::NumberOfPieces> ForcedFallbacks;

// VTK's globals, uniforms and functions the injected code reads (every one
// in VTK 9.1 to 9.6).
constexpr const char* RequiredIdentifiers[] = { "g_opacityThreshold", "in_scalarsRange",
  "in_cellStep", "in_cellSpacing", "ip_inverseTextureDataAdjusted", "computeLighting",
  "computeColor", "computeOpacity", "g_dataPos", "g_dirStep", "g_fragColor", "g_skip", "g_exit",
  "g_currentT", "g_terminatePointMax", "in_volume", "in_volume_scale", "in_volume_bias",
  "in_texMin", "in_texMax", "g_rayOrigin" };

// The index of the material coefficients in computeLighting: 9.1 to 9.3
// index them by the function's component, 9.4 and later by a local that
// is 0 for dependent components.
constexpr const char* CoefficientIndices[] = { "component", "lightingComponent" };
constexpr const char* CoefficientNames[] = { "in_ambient", "in_diffuse", "in_specular" };

// The light model. A lone headlight declares arrays of one in every VTK;
// other lights declare VTK 9.1's fixed arrays of six with a uniform count,
// or, from 9.2, arrays sized by a #define.
constexpr const char* HeadlightDeclaration = "uniform vec3 in_lightAmbientColor[1];";
constexpr const char* FixedLightsDeclaration = "uniform vec3 in_lightAmbientColor[6];";
constexpr const char* FixedLightsCount = "uniform int in_numberOfLights;";
constexpr const char* SizedLightsDeclaration =
  "uniform vec3 in_lightAmbientColor[TOTAL_NUMBER_LIGHTS];";
constexpr const char* SizedLightsCount = "#define TOTAL_NUMBER_LIGHTS ";
constexpr const char* AnyLightDeclaration = "uniform vec3 in_lightAmbientColor[";

// Around the code the injection adds.
constexpr const char* InjectedBegin = "//VO::InjectedBegin\n";
constexpr const char* InjectedEnd = "//VO::InjectedEnd\n";

/// The shader without the injected code.
std::string VTKCode(const std::string& shader)
{
  std::string code;
  size_t from = 0;
  for (size_t begin = shader.find(InjectedBegin); begin != std::string::npos;
       begin = shader.find(InjectedBegin, from))
  {
    const size_t end = shader.find(InjectedEnd, begin);
    code += shader.substr(from, begin - from);
    from = end == std::string::npos ? shader.size() : end + std::string(InjectedEnd).size();
  }
  return code + shader.substr(std::min(from, shader.size()));
}

// The view position: VTK 9.1's light kit mirrors the sample; its
// positional lights and every later VTK transform the sample itself.
constexpr const char* MirroredViewPosition = "vec4(-g_dataPos, 1.0)";
constexpr const char* ExactViewPositions[] = { "g_texToView * vec4(g_dataPos, 1.0)",
  "in_textureDatasetMatrix[0] * vec4(g_dataPos, 1.0)" };

constexpr const char* NormalTransform = "in_textureToEye[0] * vec4(";
// VTK 9.4+ opens computeLighting with the index of its coefficients, lit or
// not.
constexpr const char* LightingComponentDeclaration = "int lightingComponent";
constexpr const char* LightingSignature = "vec4 computeLighting(";

/// The body of computeLighting, braces included: [open, close].
bool FindLightingBody(const std::string& shader, size_t& open, size_t& close)
{
  const size_t start = shader.find(LightingSignature);
  open = start == std::string::npos ? start : shader.find('{', start);
  if (open == std::string::npos)
  {
    return false;
  }
  int depth = 0;
  for (close = open; close < shader.size(); ++close)
  {
    depth += shader[close] == '{' ? 1 : shader[close] == '}' ? -1 : 0;
    if (depth == 0)
    {
      return true;
    }
  }
  return false;
}

bool Contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}
}

//------------------------------------------------------------------------------
const char* vtkVarianceOcclusionShaderDialect::GetPieceName(int piece)
{
  static const char* const names[NumberOfPieces] = { "tags", "identifiers",
    "composite computeColor", "lighting coefficients", "light model", "lighting normals",
    "lighting view position" };
  return piece >= 0 && piece < NumberOfPieces ? names[piece] : "unknown piece";
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionShaderDialect::ForceFallback(Piece piece)
{
  ForcedFallbacks.set(piece);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionShaderDialect::ClearForcedFallbacks()
{
  ForcedFallbacks.reset();
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionShaderDialect::CheckTags(
  const std::string& fragmentShader, std::string& missing) const
{
  for (const char* tag : { DeclarationTag, InitializationTag, SampleTag, ExitTag })
  {
    if (!Contains(fragmentShader, tag) || ForcedFallbacks.test(Tags))
    {
      missing = tag;
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionShaderDialect::Missing(Piece piece, bool found, const std::string& loss)
{
  found = found && !ForcedFallbacks.test(piece);
  this->Found[piece] = found;
  if (!found)
  {
    this->Problems.push_back(std::string(GetPieceName(piece)) + " not found: " + loss);
  }
  return !found;
}

//------------------------------------------------------------------------------
std::string vtkVarianceOcclusionShaderDialect::Injected(const std::string& glsl)
{
  return InjectedBegin + glsl + (glsl.empty() || glsl.back() == '\n' ? "" : "\n") + InjectedEnd;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionShaderDialect::Detect(const std::string& generated, bool composite,
  const char* compositeBegin, const char* compositeEnd)
{
  *this = vtkVarianceOcclusionShaderDialect();
  const std::string shader = VTKCode(generated);
  this->Found[Tags] = true;

  std::string missingIdentifiers;
  for (const char* identifier : RequiredIdentifiers)
  {
    if (!Contains(shader, identifier))
    {
      missingIdentifiers += std::string(missingIdentifiers.empty() ? "" : ", ") + identifier;
    }
  }
  this->Missing(Identifiers, missingIdentifiers.empty() && !ForcedFallbacks.test(Identifiers),
    "VTK declares no " + (missingIdentifiers.empty() ? "(forced)" : missingIdentifiers) +
      ", which the injected code reads: the shader cannot compile");

  if (composite)
  {
    const size_t begin = shader.find(compositeBegin);
    const size_t end = shader.find(compositeEnd);
    const bool calls = begin != std::string::npos && end != std::string::npos && end > begin &&
      Contains(shader.substr(begin, end - begin), "computeColor(");
    this->Missing(CompositeColor, calls,
      "the composite sample calls no computeColor: composite samples render without occlusion "
      "and shadows");
  }
  else
  {
    this->Found[CompositeColor] = true;
  }

  // The light model, from the declarations.
  const bool sized = Contains(shader, SizedLightsDeclaration) && Contains(shader, SizedLightsCount);
  const bool fixed = Contains(shader, FixedLightsDeclaration) && Contains(shader, FixedLightsCount);
  const bool headlight = Contains(shader, HeadlightDeclaration);
  const bool anyLight = Contains(shader, AnyLightDeclaration);
  std::string lights;
  if ((sized || fixed) && !ForcedFallbacks.test(LightModel))
  {
    this->Ambient = AmbientFromLights;
    this->LightCount = sized ? "TOTAL_NUMBER_LIGHTS" : "in_numberOfLights";
    this->FixedLightArraySize = fixed ? 6 : 0;
    this->Found[LightModel] = true;
    lights = sized ? "lights sized by TOTAL_NUMBER_LIGHTS" : "six fixed lights";
  }
  else if (headlight && !ForcedFallbacks.test(LightModel))
  {
    this->Ambient = AmbientFromMaterial;
    this->LightCount = "1";
    this->Found[LightModel] = true;
    lights = "headlight";
  }
  else if (!anyLight && !ForcedFallbacks.test(LightModel))
  {
    this->Found[LightModel] = true;
    lights = "no lights";
  }
  else
  {
    this->Missing(LightModel, false,
      "the lights' declarations are in no known form: the ambient term is taken as the "
      "material's, as for a headlight");
    this->Ambient = AmbientFromMaterial;
    this->LightCount = "1";
    lights = "unknown lights";
  }

  // The coefficients in computeLighting, where there is lighting to scale.
  size_t open = 0;
  size_t close = 0;
  const std::string body =
    FindLightingBody(shader, open, close) ? shader.substr(open, close + 1 - open) : std::string();
  bool coefficients = false;
  for (const char* index : CoefficientIndices)
  {
    bool all = true;
    for (const char* name : CoefficientNames)
    {
      all = all && Contains(body, std::string(name) + "[" + index + "]");
    }
    if (all)
    {
      this->CoefficientIndex = index;
      coefficients = true;
      break;
    }
  }
  // VTK declares its lights whether or not the volume is shaded; an
  // unshaded computeLighting reads no coefficient at all.
  bool lit = false;
  for (const char* name : CoefficientNames)
  {
    lit = lit || Contains(body, std::string(name) + "[");
  }
  if (!lit && !ForcedFallbacks.test(LightingCoefficients))
  {
    this->Ambient = NoLights;
  }
  if (this->Ambient != NoLights || !this->Found[LightModel])
  {
    if (this->Missing(LightingCoefficients, coefficients,
          "the lighting is split from VTK's lit color by a second lighting call a sample, which "
          "is slower and darkens a lit color that saturates"))
    {
      this->CoefficientIndex.clear();
    }
  }
  else
  {
    this->Found[LightingCoefficients] = true;
  }

  // What a brick of a distributed volume corrects, where VTK's lighting of
  // lights other than a headlight reads it.
  if (this->Ambient == AmbientFromLights || !this->Found[LightModel])
  {
    bool exact = false;
    for (const char* form : ExactViewPositions)
    {
      exact = exact || Contains(shader, form);
    }
    const bool mirrored = Contains(shader, MirroredViewPosition);
    if (!this->Missing(LightingViewPosition, mirrored || exact,
          "the view direction is read from an unknown position: bricks of a distributed volume "
          "may light their specular term differently from the whole volume"))
    {
      this->View = mirrored ? ViewPositionMirrored : ViewPositionExact;
    }
    this->Missing(LightingNormals, Contains(body, NormalTransform),
      "normals reach eye space in an unknown way: bricks of a distributed volume are lit with "
      "their own texture's axes, which may show at their seams");
  }
  else
  {
    this->Found[LightingViewPosition] = true;
    this->Found[LightingNormals] = true;
  }

  // Which VTKs write what was found: 9.4 indexes the coefficients by
  // lightingComponent, 9.2 sizes the lights by a #define, 9.1 fixes six.
  const bool lightingComponent = Contains(body, LightingComponentDeclaration);
  const char* writer = lightingComponent        ? "VTK 9.4+"
    : this->LightCount == "TOTAL_NUMBER_LIGHTS" ? "VTK 9.2 to 9.3"
    : this->FixedLightArraySize == 6            ? "VTK 9.1"
                                                : "VTK 9.1 to 9.3";
  const std::string terms = this->Ambient == NoLights ? std::string("unused")
    : this->CoefficientIndex.empty()                  ? std::string("split")
                                                      : "[" + this->CoefficientIndex + "] scaled";
  this->Name = std::string(writer) + " lighting: " + lights + ", coefficients " + terms +
    ", view position " +
    (this->View == ViewPositionMirrored   ? "mirrored"
        : this->View == ViewPositionExact ? "exact"
                                          : "unused");
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionShaderDialect::ScaleLightingCoefficients(
  std::string& shader, const char* const scales[3]) const
{
  size_t open = 0;
  size_t close = 0;
  if (this->CoefficientIndex.empty() || !FindLightingBody(shader, open, close))
  {
    return false;
  }
  std::string body = shader.substr(open, close + 1 - open);
  std::string declarations;
  for (int term = 0; term < 3; ++term)
  {
    const std::string coefficient =
      std::string(CoefficientNames[term]) + "[" + this->CoefficientIndex + "]";
    vtkShaderProgram::Substitute(
      body, coefficient, "(" + std::string(scales[term]) + " * " + coefficient + ")", true);
    declarations += "float " + std::string(scales[term]) + " = 1.0;\n";
  }
  shader.replace(open, close + 1 - open, body);
  shader.insert(shader.find(LightingSignature), declarations);
  return true;
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionShaderDialect::SubstituteViewPosition(
  std::string& shader, const std::string& replacement) const
{
  if (this->View != ViewPositionMirrored)
  {
    return false;
  }
  return vtkShaderProgram::Substitute(
    shader, MirroredViewPosition, "vec4(" + replacement + ", 1.0)", true);
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionShaderDialect::SubstituteNormalTransform(
  std::string& shader, const std::string& matrix) const
{
  if (!this->Found[LightingNormals] || !Contains(shader, NormalTransform))
  {
    return false;
  }
  return vtkShaderProgram::Substitute(
    shader, NormalTransform, matrix + " * " + std::string(NormalTransform), true);
}
VTK_ABI_NAMESPACE_END
