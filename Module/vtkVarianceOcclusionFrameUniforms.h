// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVarianceOcclusionFrameUniforms
 * @brief   What vtkVarianceOcclusionPass hands the shader on one frame.
 *
 * A plain record that vtkVarianceOcclusionVolumeMapper fills before each
 * render and vtkVarianceOcclusionPass uploads as uniforms; the pass reads
 * nothing else of the mapper. Its constants are also the GLSL's: the
 * pass emits them as VO_ definitions (GetShaderDefinitions), so that array
 * sizes and mode numbers are written once.
 *
 * @sa vtkVarianceOcclusionPass vtkVarianceOcclusionVolumeMapper
 */

#ifndef vtkVarianceOcclusionFrameUniforms_h
#define vtkVarianceOcclusionFrameUniforms_h

#include "vtkVarianceOcclusionABINamespace.h" // For VTK_ABI_NAMESPACE_BEGIN
#include "vtkVarianceOcclusionParameters.h"   // For the level limit

#include <string> // For std::string

VTK_ABI_NAMESPACE_BEGIN
struct vtkVarianceOcclusionFrameUniforms
{
  /// The lights whose shadows are marched. VTK 9.2+ draws any number; its
  /// lights past these share their visibility. VTK 9.1 draws at most six
  /// (vtkVarianceOcclusionVolumeMapper switches the others off).
  static constexpr int MaximumLights = 16;
  static constexpr int MaximumIsovalues = 32;
  static constexpr int MaximumLevels =
    vtkVarianceOcclusionParameters::MaximumNumberOfOcclusionLevels;
  /// VTK's ray caster takes at most six clipping planes.
  static constexpr int MaximumClipPlanes = 6;

  /// The VO_ preprocessor definitions of these constants, the parameters'
  /// enums and the mapper's output modes, for the GLSL (vtkVarianceOcclusionPass.cxx).
  static std::string GetShaderDefinitions();

  // The map.
  int NumberOfLevels = 0;
  int LevelTextureUnit[MaximumLevels] = {};
  float LevelMatrix[MaximumLevels][16] = {}; // dataset point to level texture, column-major
  float LevelSigma[MaximumLevels] = {};
  float MapNormalization[2] = { 0.0f, 1.0f }; // map value = (data - [0]) * [1]
  int MapComponent = 0;
  float IndexToDataset[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 }; // column-major
  float InverseSpacing[3] = { 1.0f, 1.0f, 1.0f };          // along the index axes
  int ColorTableUnit = 0;
  float ColorRange[2] = { 0.0f, 1.0f };

  // The isosurfaces.
  int NumberOfIsovalues = 0;
  float Isovalues[MaximumIsovalues] = {}; // data units, ascending
  int CrossingComponent = 0;
  int RefinementSteps = 8;
  int Shade = 1;

  // Camera and lights, in the volume's dataset coordinates.
  float CameraPosition[3] = { 0.0f, 0.0f, 0.0f };
  float ViewDirection[3] = { 0.0f, 0.0f, -1.0f };
  int ParallelProjection = 0;
  int NumberOfLights = 0;
  float LightVector[MaximumLights][3] = {}; // position, or direction toward the light
  int LightPositional[MaximumLights] = {};
  float LightLuminance[MaximumLights] = {};
  float LightAttenuation[MaximumLights][3] = {};
  float LightAxis[MaximumLights][3] = {};
  float LightConeCosine[MaximumLights] = {};
  float LightExponent[MaximumLights] = {};

  // Occlusion.
  int AmbientOcclusion = 1;
  float OcclusionStrength = 1.0f;
  int OcclusionLevels = 4;
  float OffsetScale = 2.0f;
  int CombineMode = 0;
  int ThresholdMode = 0;
  float ThresholdValue = 0.0f; // map units
  int ViewDependent = 0;
  int Estimator = 0;
  float EstimatorBlend = 1.0f; // the four-moment estimate's weight of the upper bound
  int Sampling = 0;
  int NumberOfCones = 6;
  float MomentBias = 2e-5f;
  float MinimumVariance = 1e-6f;
  float VarianceNoise = 0.0f; // relative rounding noise of the stored E[x^2]
  int OutputMode = 0;

  // What cropping and clipping planes cut away, in dataset coordinates:
  // hard shadows pass through it (the map is built without it).
  int RespectCuts = 0;
  int Cropping = 0;
  float CroppingPlanes[6] = {};
  int CroppingFlags = 0;
  int NumberOfClipPlanes = 0;
  float ClipPlanes[MaximumClipPlanes][4] = {}; // kept where dot(n, p) + w >= 0

  // Shadows.
  int ShadowMode = 0;
  float ShadowStrength = 1.0f;
  float LightSize = 0.1f;
  float ShadowStep = 1.0f;
  float ShadowMaximumDistance = 0.0f;
  float ShadowStart = 0.0f;
  int ShadowMaximumSteps = 0;

  // A brick of a distributed volume (the mapper's Controller): corners of
  // point extents in dataset coordinates; levels from FirstGlobalLevel on
  // cover the whole volume, the finer ones are exact in their valid boxes.
  int Distributed = 0;
  float OwnedCorners[2][3] = {};
  float WholeCorners[2][3] = {};
  float WholeTextureCorners[2][3] = {}; // half a voxel out from WholeCorners
  int FirstGlobalLevel = MaximumLevels;
  float LevelValidCorners[2 * MaximumLevels][3] = {};
  // VTK 9.1's in_textureToEye is texture-to-dataset times volume times
  // world-to-eye, its factors in reverse order: the normal goes to eye space
  // and is then scaled per axis by the texture's lengths, which is harmless
  // for a cube and tilts the normals of any other shape. A brick is shaped
  // unlike the whole volume, so its lighting would differ; this diagonal
  // (whole length over brick length per axis, identity when serial),
  // applied after in_textureToEye, makes a brick light as the whole
  // volume's texture does.
  float LightingAxes[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };

  // The composite blend mode.
  int OpacityMap = 0; // the levels are an opacity map's
  int CompositeThresholdMode = 0;
  float CompositeThreshold = 0.0f; // data units; 1e30 where nothing occludes
  int OpacityWeightedShadows = 1;
  float OpacityUnitDistance = 1.0f; // dataset units
  int AmbientVolumeUnit = 0;        // the precomputed occlusion, on level 0's lattice
  /// The light volumes' textures: four lights' soft shadows each.
  static constexpr int MaximumLightVolumes = (MaximumLights + 3) / 4;
  int LightVolumeUnit[MaximumLightVolumes] = {};
  int LightVolumeSlot[MaximumLights] = {}; // 4 times a light's texture plus its channel
};

VTK_ABI_NAMESPACE_END
#endif
// VTK-HeaderTest-Exclude: vtkVarianceOcclusionFrameUniforms.h
