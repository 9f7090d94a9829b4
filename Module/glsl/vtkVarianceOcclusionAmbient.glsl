// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
//VTK::VarianceOcclusion::Ambient
// Ambient occlusion from the map's levels (section 4.2), and the
// estimator on the level pyramid that soft shadows read.

// The estimate of the occluding fraction from a level's moments: at or
// above t, or at or below it while a shadow is marched for a surface seen
// from inside. The estimators are in vtkVarianceOcclusionBounds.glsl,
// shared with the C++ reference renderer.
float vo_estimate(vec4 m, float t)
{
  if (vo_opacityMap == 1)
  {
    return vo_opacityMapFraction(m.x, vo_mapNormalization.x, vo_mapNormalization.y);
  }
  if (vo_seenFromInside)
  {
    m = vo_mirroredMoments(m);
    t = 1.0 - t;
  }
  return vo_estimator == VO_ESTIMATOR_CHEBYSHEV
    ? vo_chebyshevBound(m.xy, t, vo_minimumVariance, vo_varianceNoise)
    : vo_fourMomentEstimate(m, t, vo_momentBias, vo_estimatorBlend);
}

vec4 vo_levelMoments(sampler3D levelTexture, int level, vec3 p)
{
  return texture(levelTexture, (vo_levelMatrix[level] * vec4(p, 1.0)).xyz);
}

// The outward normal of the neighbourhood at p (dataset coordinates), or
// fallback where it has none: away from the gradient of level 0's mean,
// the field blurred at the finest neighbourhood's scale, from central
// differences one level-0 voxel each way. A composite sample's occlusion
// is oriented by it: the scalars' own gradient, one data voxel each way,
// follows a scan's noise, and tilts the hemisphere into the material.
// Where the mean hardly changes (vo_flatNeighbourhood) it has none.
vec3 vo_neighbourhoodNormal(vec3 p, vec3 fallback)
{
  vec3 t = (vo_levelMatrix[0] * vec4(p, 1.0)).xyz;
  vec3 d = vec3(1.0) / vec3(textureSize(vo_levels[0], 0));
  vec3 dx = vec3(d.x, 0.0, 0.0), dy = vec3(0.0, d.y, 0.0), dz = vec3(0.0, 0.0, d.z);
  vec3 difference = vec3(texture(vo_levels[0], t + dx).x - texture(vo_levels[0], t - dx).x,
    texture(vo_levels[0], t + dy).x - texture(vo_levels[0], t - dy).x,
    texture(vo_levels[0], t + dz).x - texture(vo_levels[0], t - dz).x);
  vec3 gradient = transpose(mat3(vo_levelMatrix[0])) * (difference / (2.0 * d));
  return length(difference) > vo_flatNeighbourhood() ? -normalize(gradient) : fallback;
}

// The paper's sampling: the estimate on each level at p moved along n by the
// level's offset. GLSL forbids indexing sampler arrays with a loop counter:
// the mapper writes one VO_LEVEL(i) line per level.
#define VO_LEVEL(i)                                                                                \
  if (i < vo_occlusionLevels)                                                                      \
  {                                                                                                \
    vec3 q = p + n * (vo_offsetScale * vo_levelSigma[i]);                                          \
    vec4 m = vo_levelMoments(vo_levels[i], i, q);                                                  \
    float o = vo_estimate(m, t);                                                                   \
    if (vo_opacityMap == 1)                                                                        \
    {                                                                                              \
      o = vo_opacityPathOcclusion(o, vo_opacityMapMeanSquare(m.xy, vo_mapNormalization.x,         \
        vo_mapNormalization.y), vo_offsetScale * vo_levelSigma[i], vo_opacityUnitDistance);        \
    }                                                                                              \
    combined = vo_combineLevels(combined, o, vo_combineMode == VO_COMBINE_MAXIMUM);                \
    ++used;                                                                                        \
  }
float vo_normalOcclusion(vec3 p, vec3 n, float t)
{
  float combined = 0.0;
  int used = 0;
  //VO::Levels
  return vo_combinedOcclusion(combined, used, vo_combineMode == VO_COMBINE_MAXIMUM);
}

// Cone-traced occlusion (vtkVarianceOcclusionCones.glsl): along each cone,
// level i where the cone is as wide as its sigma, less the share of the
// tangent plane (planeOffset under p: where the field reaches t), composited
// front to back; the cones weighted by the cosine.
// With an opacity map, each level's opacities are taken over the stretch of
// the cone it stands for: from the apex to its sample for the first level,
// from the previous level's sample (half as far) to its own after.
#define VO_CONE_LEVEL(i)                                                                           \
  if (i < vo_occlusionLevels)                                                                      \
  {                                                                                                \
    float s = vo_coneDistance(vo_numberOfCones, vo_levelSigma[i]);                                 \
    vec4 m = vo_levelMoments(vo_levels[i], i, p + axis * s);                                       \
    float f = vo_estimate(m, t);                                                                   \
    f = vo_beyondFilledTangentPlane(                                                               \
      f, s * dot(axis, n) + planeOffset, vo_levelSigma[i], vo_planeFill);                          \
    if (vo_opacityMap == 1)                                                                        \
    {                                                                                              \
      f = vo_opacityPathOcclusion(f, vo_opacityMapMeanSquare(m.xy, vo_mapNormalization.x,         \
        vo_mapNormalization.y), i == 0 ? s : 0.5 * s, vo_opacityUnitDistance);                     \
    }                                                                                              \
    cone = vo_accumulateCone(cone, f);                                                             \
  }
float vo_coneOcclusion(vec3 p, vec3 n, float t, float planeOffset)
{
  // The cones' ring is laid out around the normal in the image's index
  // frame, so that it turns with the data when the direction matrix (a
  // rotation) does.
  vec3 indexNormal = transpose(vo_indexToDataset) * n;
  float occlusion = 0.0;
  for (int k = 0; k < vo_numberOfCones; ++k)
  {
    vec3 axis = vo_indexToDataset * vo_coneAxis(indexNormal, k, vo_numberOfCones);
    float cone = 0.0;
    //VO::ConeLevels
    occlusion += vo_coneWeight(k, vo_numberOfCones) * cone;
  }
  return occlusion;
}

// The estimate on the level pyramid at a continuous level: the two nearest
// levels' moments, blended, so that the footprint grows smoothly. The
// blend is the moments of the mixture of both neighbourhoods, estimated
// once: with the four-moment estimators, as exact for two materials as
// either level alone, and one estimator per step of a soft-shadow march
// instead of two.
#define VO_BLEND_LEVEL(i)                                                                          \
  if (i == lower || i == lower + 1)                                                                \
  {                                                                                                \
    moments += (i == lower ? 1.0 - blend : blend) * vo_levelMoments(vo_levels[i], i, q);           \
  }
float vo_pyramidOcclusion(vec3 q, float level, float t)
{
  level = clamp(vo_validLevel(q, level), 0.0, float(VO_NUMBER_OF_LEVELS - 1));
  int lower = min(int(floor(level)), VO_NUMBER_OF_LEVELS - 1);
  float blend = level - float(lower);
  vec4 moments = vec4(0.0);
  //VO::BlendLevels
  return vo_estimate(moments, t);
}
