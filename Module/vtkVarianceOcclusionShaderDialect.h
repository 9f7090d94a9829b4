// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVarianceOcclusionShaderDialect
 * @brief   Everything the injection assumes about the fragment shader that
 *          VTK's GPU ray caster generates, for each form VTK writes it in.
 *
 * VTK 9.1, 9.2 to 9.3 and 9.4 to 9.6 write the ray caster's lighting in
 * three dialects. The injection reads a handful of pieces of that code;
 * this class is the one place that names them, in every form a supported
 * VTK writes, and finds which form a shader holds. It never guesses from a
 * version number: Detect reads the shader VTK generated for this build.
 *
 * A piece that is missing gets its fallback, and Detect says which with
 * a warning that names the piece and what is lost (Problems). Tags and
 * identifiers the injected code cannot do without are errors instead: the
 * volume then renders as VTK renders it. ForceFallback makes a piece
 * missing whatever the shader holds, as a VTK that wrote it differently
 * would; the tests use it to run every fallback. docs/vtk-dialects.md has the
 * table of pieces, forms and fallbacks.
 *
 * @sa vtkVarianceOcclusionPass
 */

#ifndef vtkVarianceOcclusionShaderDialect_h
#define vtkVarianceOcclusionShaderDialect_h

#include "vtkRenderingVarianceOcclusionModule.h" // For export macro
#include "vtkVarianceOcclusionABINamespace.h"    // For VTK_ABI_NAMESPACE_BEGIN

#include <string> // For std::string
#include <vector> // For std::vector

VTK_ABI_NAMESPACE_BEGIN
class VTKRENDERINGVARIANCEOCCLUSION_EXPORT vtkVarianceOcclusionShaderDialect
{
public:
  /// The pieces of VTK's generated shader the injection relies on.
  enum Piece
  {
    /// The four tags the injected code goes at (error: stock rendering).
    Tags = 0,
    /// VTK's globals and functions the injected code reads (error).
    Identifiers,
    /// computeColor in the composite sample (fallback: no composite occlusion).
    CompositeColor,
    /// The material coefficients inside computeLighting (fallback: the lit
    /// color split into terms, a second lighting call a sample).
    LightingCoefficients,
    /// How VTK lights the ambient term and counts its lights (fallback:
    /// ambient from the material, as for a headlight).
    LightModel,
    /// Normals taken to eye space in computeLighting (fallback: bricks of a
    /// distributed volume lit with their own texture's axes).
    LightingNormals,
    /// The point the view direction of computeLighting comes from
    /// (fallback: bricks lit with their own texture's view direction).
    LightingViewPosition,
    NumberOfPieces
  };
  static const char* GetPieceName(int piece);

  /// How VTK's lighting takes its ambient term.
  enum AmbientSource
  {
    /// No lighting code (unshaded, or shaded without a light).
    NoLights = 0,
    /// The material's color times the ambient coefficient (one headlight).
    AmbientFromMaterial,
    /// The lights' ambient colors times the coefficient (any other lights).
    AmbientFromLights
  };

  /// How computeLighting finds the point its view direction comes from.
  enum ViewPosition
  {
    /// No view direction read from a position (headlight, no lights).
    ViewPositionUnused = 0,
    /// The sample taken to eye space by the volume's own matrices: a brick
    /// of a distributed volume gets the same direction as the whole.
    ViewPositionExact,
    /// VTK 9.1's light kit: the mirror of the sample through the
    /// texture's origin, which a brick must correct (SubstituteViewPosition).
    ViewPositionMirrored
  };

  /// Checks the template's tags before VTK's replacements; false, and the
  /// first missing one in @a missing, when one is not there.
  bool CheckTags(const std::string& fragmentShader, std::string& missing) const;
  /// The four tags, in the order the injection uses them.
  static const char* const DeclarationTag;
  static const char* const InitializationTag;
  static const char* const SampleTag;
  static const char* const ExitTag;

  /**
   * @a glsl between two markers, so that Detect reads VTK's code alone
   * (the injected code names many of VTK's identifiers itself).
   */
  static std::string Injected(const std::string& glsl);

  /**
   * Finds which form of each piece @a fragmentShader, as VTK generated it
   * (after its replacements), holds; code marked by Injected is skipped. @a composite: the
   * composite sample, between the two markers, must call computeColor.
   */
  void Detect(const std::string& fragmentShader, bool composite, const char* compositeBegin,
    const char* compositeEnd);

  ///@{
  /// What Detect found.
  AmbientSource GetAmbientSource() const { return this->Ambient; }
  ViewPosition GetViewPosition() const { return this->View; }
  /// The size of VTK's light arrays where it is fixed (6 in VTK 9.1), else
  /// 0: they are sized by the number of lights.
  int GetFixedLightArraySize() const { return this->FixedLightArraySize; }
  /// GLSL for the number of lights VTK's arrays hold.
  const std::string& GetLightCountExpression() const { return this->LightCount; }
  /// Whether each piece was found, in a form that is known.
  bool Has(Piece piece) const { return this->Found[piece]; }
  /// A short name of the dialect found, e.g. "VTK 9.4+ lighting: headlight, ...".
  const std::string& GetName() const { return this->Name; }
  /// One line per missing piece: its name, and what its fallback loses.
  const std::vector<std::string>& GetProblems() const { return this->Problems; }
  ///@}

  /**
   * Scales VTK's ambient, diffuse and specular coefficients in the body of
   * computeLighting by the globals named in @a scales (three GLSL
   * identifiers, declared here). False, and the shader unchanged, where
   * the coefficients were not found.
   */
  bool ScaleLightingCoefficients(std::string& fragmentShader, const char* const scales[3]) const;

  /// Replaces VTK 9.1's mirrored view position by @a replacement (GLSL of a
  /// vec3); false where the shader takes its view direction otherwise.
  bool SubstituteViewPosition(std::string& fragmentShader, const std::string& replacement) const;

  /// Prefixes VTK's transform of normals to eye space by @a matrix; false
  /// where it was not found.
  bool SubstituteNormalTransform(std::string& fragmentShader, const std::string& matrix) const;

  /**
   * Makes Detect treat @a piece as missing from every shader, for the
   * tests of each fallback; ClearForcedFallbacks undoes it. Process-wide.
   */
  static void ForceFallback(Piece piece);
  static void ClearForcedFallbacks();

private:
  bool Missing(Piece piece, bool found, const std::string& loss);

  bool Found[NumberOfPieces] = {};
  AmbientSource Ambient = NoLights;
  ViewPosition View = ViewPositionUnused;
  int FixedLightArraySize = 0;
  std::string LightCount = "0";
  std::string CoefficientIndex;
  std::string Name;
  std::vector<std::string> Problems;
};

VTK_ABI_NAMESPACE_END
#endif
// VTK-HeaderTest-Exclude: vtkVarianceOcclusionShaderDialect.h
