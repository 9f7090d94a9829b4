// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
//VTK::VarianceOcclusion::Fields
// Declarations of the variance occlusion isosurface shading (Penner and
// Mitchell 2008), inserted after VTK's own declarations, so that VTK's
// computeOpacity, computeColor and computeLighting are in scope. Everything
// here is prefixed vo_. The VO_ constants are defined by
// vtkVarianceOcclusionFrameUniforms from its C++ constants.
//
// This file: the uniforms every step reads, the fields sampled from VTK's
// volume texture, positions, and VTK's intervals of isovalues. The other
// steps follow in vtkVarianceOcclusionAmbient (ambient occlusion),
// vtkVarianceOcclusionCuts, vtkVarianceOcclusionShadows,
// vtkVarianceOcclusionShading and vtkVarianceOcclusionRayLoop.
uniform sampler3D vo_levels[VO_NUMBER_OF_LEVELS];
// Dataset coordinates to each level's texture coordinates.
uniform mat4 vo_levelMatrix[VO_NUMBER_OF_LEVELS];
uniform float vo_levelSigma[VO_NUMBER_OF_LEVELS];
// Index-axis gradients to dataset axes: the image's direction matrix.
uniform mat3 vo_indexToDataset;
uniform sampler2D vo_colorTable;
uniform vec2 vo_colorRange;
uniform vec2 vo_mapNormalization; // map value = (data - x) * y
uniform int vo_numberOfIsovalues;
uniform float vo_isovalues[VO_MAXIMUM_ISOVALUES]; // data units, ascending
uniform vec3 vo_cameraPosition;
uniform int vo_parallelProjection;
uniform vec3 vo_viewDirection;
uniform int vo_numberOfLights;
uniform vec3 vo_lightVector[VO_MAXIMUM_LIGHTS]; // position, or direction toward the light
uniform int vo_lightPositional[VO_MAXIMUM_LIGHTS];
uniform float vo_lightLuminance[VO_MAXIMUM_LIGHTS];
uniform vec3 vo_lightAttenuation[VO_MAXIMUM_LIGHTS];
uniform vec3 vo_lightAxis[VO_MAXIMUM_LIGHTS]; // spot axis, from the light
uniform float vo_lightConeCosine[VO_MAXIMUM_LIGHTS]; // -2: not a spot
uniform float vo_lightExponent[VO_MAXIMUM_LIGHTS];
uniform int vo_shade;
uniform int vo_refinementSteps;
uniform int vo_ambientOcclusion;
uniform float vo_occlusionStrength;
uniform int vo_occlusionLevels;
uniform float vo_offsetScale;
uniform int vo_combineMode;
uniform int vo_thresholdMode;
uniform float vo_thresholdValue;
uniform int vo_viewDependent;
uniform int vo_outputMode;
uniform vec3 vo_inverseSpacing; // 1 / the input's spacing, along its index axes
uniform float vo_minimumVariance;
uniform float vo_momentBias;
uniform float vo_varianceNoise; // relative rounding noise of the stored E[x^2]
uniform int vo_estimator;
uniform float vo_estimatorBlend; // the four-moment estimate's weight of the upper bound
uniform int vo_sampling;
uniform int vo_numberOfCones;
uniform int vo_shadowMode;
uniform float vo_shadowStrength;
uniform float vo_lightSize;
uniform float vo_shadowStep; // dataset units
uniform float vo_shadowMaximumDistance;
uniform float vo_shadowStart;
uniform int vo_shadowMaximumSteps; // a cap computed on the CPU from the volume's extent
// What cropping and clipping planes cut away, in dataset coordinates.
uniform int vo_respectCuts;
uniform int vo_cropping;
uniform float vo_croppingPlanes[6];
uniform int vo_croppingFlags;
uniform int vo_numberOfClipPlanes;
uniform vec4 vo_clipPlanes[VO_MAXIMUM_CLIP_PLANES]; // kept where dot(xyz, p) + w >= 0
// Composite blend mode (vtkVarianceOcclusionComposite.glsl).
uniform int vo_opacityMap; // the levels are an opacity map's
uniform int vo_compositeThresholdMode;
uniform float vo_compositeThreshold; // the opacity level's scalar, data units
uniform int vo_opacityWeightedShadows;
uniform float vo_opacityUnitDistance; // the scalar opacity's unit distance, dataset units

mat4 vo_textureToDataset;
int vo_interval;
vec3 vo_previousPosition;
bool vo_previousSampled;
bool vo_hitFound;
vec3 vo_hitPosition;
vec3 vo_hitPrevious;
bool vo_hitBracketed;
bool vo_hitDownward;
int vo_hitIsovalue;
int vo_shadedIsovalue; // the isovalue index of the crossing being shaded
// Whether the crossing being shaded is seen from its occluding side: its
// open side is then the higher values, and the estimators read the map's
// moments mirrored (vo_mirroredMoments).
bool vo_seenFromInside = false;
// What the composite sample changes in the shared steps: the opacity that
// fills the tangent plane's half-space, the weight of the shadows, and the
// side of the threshold the hard-shadow march starts on (0: the origin's).
float vo_planeFill = 1.0;
float vo_shadowWeight = 1.0;
float vo_hardShadowSide = 0.0;

// VTK's opacity and color functions take a component for independent
// components and none otherwise.
// VO_CROSSING_COMPONENT is the component VTK tests the isovalues on,
// VO_MAP_COMPONENT the one the map was built from.
#if VO_INDEPENDENT_COMPONENTS
#define VO_COMPUTE_OPACITY(s) computeOpacity(s, VO_CROSSING_COMPONENT)
#define VO_COMPUTE_COLOR(s, a) computeColor(s, a, VO_CROSSING_COMPONENT)
#define VO_LIGHTING_COMPONENT VO_CROSSING_COMPONENT
#else
#define VO_COMPUTE_OPACITY(s) computeOpacity(s)
#define VO_COMPUTE_COLOR(s, a) computeColor(s, a)
#define VO_LIGHTING_COMPONENT 0
#endif

// The sample as VTK's isosurface reads it: normalised over
// in_scalarsRange[0], as VTK normalises the isovalues.
float vo_crossingValue(vec3 texturePosition)
{
  vec4 s = texture(in_volume[0], texturePosition);
  return s[VO_CROSSING_COMPONENT] * in_volume_scale[0][VO_CROSSING_COMPONENT] +
    in_volume_bias[0][VO_CROSSING_COMPONENT];
}

// The map's component in data units.
float vo_scalar(vec3 texturePosition)
{
  vec4 s = texture(in_volume[0], texturePosition);
  float normalized =
    s[VO_MAP_COMPONENT] * in_volume_scale[0][VO_MAP_COMPONENT] + in_volume_bias[0][VO_MAP_COMPONENT];
  vec2 range = in_scalarsRange[VO_MAP_COMPONENT];
  return range.x + (range.y - range.x) * normalized;
}

vec3 vo_datasetPosition(vec3 texturePosition)
{
  return (vo_textureToDataset * vec4(texturePosition, 1.0)).xyz;
}

vec3 vo_texturePosition(vec3 datasetPosition)
{
  return (ip_inverseTextureDataAdjusted * vec4(datasetPosition, 1.0)).xyz;
}

// The outward normal of the map's field at a texture position, in dataset
// coordinates (toward lower values, where the unoccluded space is), or
// fallback where it has no gradient.
vec3 vo_outwardNormal(vec3 hit, vec3 fallback)
{
  vec3 step = in_cellStep[0];
  vec3 gradient = vec3(
    vo_scalar(hit + vec3(step.x, 0.0, 0.0)) - vo_scalar(hit - vec3(step.x, 0.0, 0.0)),
    vo_scalar(hit + vec3(0.0, step.y, 0.0)) - vo_scalar(hit - vec3(0.0, step.y, 0.0)),
    vo_scalar(hit + vec3(0.0, 0.0, step.z)) - vo_scalar(hit - vec3(0.0, 0.0, step.z))) /
    (2.0 * abs(in_cellSpacing[0]));
  gradient = vo_indexToDataset * gradient;
  return length(gradient) > 1e-12 ? -normalize(gradient) : fallback;
}

// Half a voxel along dataset direction n: the distance along n that moves
// half a voxel in index space (half the spacing when it is isotropic; on a
// thin anisotropic volume, half its thin spacing along a normal across it).
float vo_halfVoxelAlong(vec3 n)
{
  return 0.5 / max(length((transpose(vo_indexToDataset) * n) * vo_inverseSpacing), 1e-30);
}

// The color of the transfer function at a value in data units, from the
// mapper's table; its alpha is the scalar opacity before VTK's correction
// for the sample distance.
vec4 vo_transferFunction(float value)
{
  float u = (value - vo_colorRange.x) / max(vo_colorRange.y - vo_colorRange.x, 1e-30);
  return texture(vo_colorTable, vec2(clamp(u, 0.0, 1.0), 0.5));
}

bool vo_insideTexture(vec3 texturePosition)
{
  return all(greaterThanEqual(texturePosition, vec3(0.0))) &&
    all(lessThanEqual(texturePosition, vec3(1.0)));
}

// Bound i of the isovalue intervals, as VTK's l_normValues: -inf, the
// normalised isovalues, +inf. Computed from the uniforms: a local array
// indexed by a variable is slow on software GL.
float vo_isoBound(int i)
{
  return i <= 0 ? -1e20
                : (i > vo_numberOfIsovalues
                      ? 1e20
                      : (vo_isovalues[i - 1] - in_scalarsRange[0].x) /
                          (in_scalarsRange[0].y - in_scalarsRange[0].x));
}

// VTK's isovalue search (findIsoSurfaceIndex), on our bounds.
int vo_findInterval(float value)
{
  int index = vo_numberOfIsovalues >> 1;
  while (value > vo_isoBound(index))
  {
    ++index;
  }
  while (value < vo_isoBound(index))
  {
    --index;
  }
  return index;
}

void vo_initialize()
{
  vo_textureToDataset = inverse(ip_inverseTextureDataAdjusted);
  vo_interval = 0;
  vo_previousSampled = false;
  vo_hitFound = false;
}

