// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
//VTK::VarianceOcclusion::Shading
// Shading of one crossing, in named steps.

// Step 1: the hit. Bisection between the samples around the crossing; with
// no steps, or when the sample before lay in skipped (cropped) space, the
// sample after the crossing, which is VTK's own rule.
vec3 vo_refineCrossing(vec3 before, vec3 after, bool bracketed, float iso)
{
  if (vo_refinementSteps == 0 || !bracketed)
  {
    return after;
  }
  vec3 low = before;
  vec3 high = after;
  float side = vo_crossingValue(before) - iso;
  for (int s = 0; s < vo_refinementSteps; ++s)
  {
    vec3 middle = 0.5 * (low + high);
    if ((vo_crossingValue(middle) - iso) * side > 0.0)
    {
      low = middle;
    }
    else
    {
      high = middle;
    }
  }
  return 0.5 * (low + high);
}

// Step 2, the outward normal of the map's field: vo_outwardNormal, in
// vtkVarianceOcclusionFields.glsl, beside vo_halfVoxelAlong (the light
// volumes' build takes that too). Composite occlusion is oriented by the
// neighbourhood's normal instead (vo_neighbourhoodNormal).

// Step 3: the threshold a neighbourhood value must exceed to occlude, in
// map units (or stay under, seen from inside).
float vo_occlusionThreshold(vec3 p, vec3 n, float iso)
{
  if (vo_thresholdMode == VO_THRESHOLD_HALF_VOXEL_BELOW && !vo_seenFromInside)
  {
    // The paper's threshold: the value half a voxel under the surface.
    return (vo_scalar(vo_texturePosition(p - n * vo_halfVoxelAlong(n))) - vo_mapNormalization.x) *
      vo_mapNormalization.y;
  }
  if (vo_thresholdMode == VO_THRESHOLD_ISOVALUE || vo_thresholdMode == VO_THRESHOLD_HALF_VOXEL_BELOW)
  {
    // Seen from inside, half a voxel over the surface often lies past the
    // last voxel of the material, at the range's end, where the estimators
    // are at their weakest: the isovalue stands in.
    return (iso - vo_mapNormalization.x) * vo_mapNormalization.y;
  }
  return vo_thresholdValue;
}

// Step 4: the ambient occlusion at p, by the paper's sampling along the
// normal or by cones over the hemisphere.
float vo_occlusion(vec3 p, vec3 n, vec3 toEye, float threshold)
{
  if (vo_sampling == VO_SAMPLING_CONES)
  {
    // How far under p the occluding voxels of a flat surface end: each voxel
    // stands for the half voxel around its centre, so those at or above the
    // value half a voxel under p end at p; at or above the isovalue, a
    // smooth field's end half a voxel above it.
    float planeOffset = vo_thresholdMode == VO_THRESHOLD_ISOVALUE ? -vo_halfVoxelAlong(n) : 0.0;
    return vo_coneOcclusion(p, n, threshold, planeOffset);
  }
  return vo_normalOcclusion(p, vo_viewDependent == 1 ? normalize(n + toEye) : n, threshold);
}

// Step 5: how much a light's direct term counts at p, the weight of its
// visibility when several lights share VTK's lighting result: its
// luminance, cosine, attenuation and spot cone.
float vo_lightWeight(int light, vec3 p, vec3 facing, vec3 toLight)
{
  float weight = vo_lightLuminance[light] * max(dot(facing, toLight), 0.0);
  if (vo_lightPositional[light] == 1)
  {
    float distance = length(vo_lightVector[light] - p);
    vec3 a = vo_lightAttenuation[light];
    weight /= max(a.x + a.y * distance + a.z * distance * distance, 1e-30);
    float coneDot = dot(-toLight, vo_lightAxis[light]);
    if (vo_lightConeCosine[light] > -1.5)
    {
      weight *= coneDot >= vo_lightConeCosine[light] ? pow(coneDot, vo_lightExponent[light]) : 0.0;
    }
  }
  return weight;
}

#if VO_COMPOSITE_SHADOW_VOLUMES > 0
uniform sampler3D vo_lightVolumes[VO_COMPOSITE_SHADOW_VOLUMES];
// Where each light's shadow lies: 4 times its texture plus its channel.
uniform int vo_lightVolumeSlot[VO_MAXIMUM_LIGHTS];

// Where a sample at p, of outward normal n, reads a light volume on the
// lattice of the given level. The voxels within a lattice spacing under
// the surface lie inside the material and are shadowed by it, and a
// coarser lattice's trilinear read reaches further under: the read moves
// out by the spacing beyond level 0's (sigma_l - sigma_0), so that it
// takes no more of them than level 0's lattice would (docs/dvr.md).
vec3 vo_lightVolumePosition(vec3 p, vec3 n, int level)
{
  float outward = max(vo_levelSigma[level] - vo_levelSigma[0], 0.0);
  return (vo_levelMatrix[level] * vec4(p + outward * n, 1.0)).xyz;
}
#endif

// Step 6: the lights' visibility, 1 where unshadowed, weighted by what each
// light contributes.
float vo_visibility(vec3 p, vec3 n, vec3 facing, float iso, float threshold,
  out float meanVisibility)
{
  float weighted = 0.0;
  float weights = 0.0;
  meanVisibility = 0.0;
#if VO_COMPOSITE_SHADOW_VOLUMES > 0
  // Four lights' soft shadows per texture, each texture precomputed on the
  // lattice of a level (vtkVarianceOcclusionLightVolume) and read through
  // that level's matrix.
  vec4 volumeShadows[VO_COMPOSITE_SHADOW_VOLUMES];
  //VO::LightVolumes
#endif
  for (int light = 0; light < vo_numberOfLights; ++light)
  {
    vec3 origin = p + n * (2.0 * vo_halfVoxelAlong(n));
    float reach;
    vec3 toLight = vo_towardLight(light, origin, reach);
    float shadow = 0.0;
    // The composite shader carries only its mode's march (software GL runs
    // both otherwise: a soft-shadow frame took 1.24 times as long), or reads
    // the soft shadow from the light volumes; the isosurface shader chooses
    // by the uniform, so that a mode switch needs no shader build.
#if VO_COMPOSITE_SHADOW_VOLUMES > 0
    int slot = vo_lightVolumeSlot[light];
    shadow = volumeShadows[slot / 4][slot - 4 * (slot / 4)];
#elif VO_COMPOSITE_SHADOWS == VO_SHADOW_HARD
    shadow = vo_hardShadow(origin, toLight, reach, iso);
#elif VO_COMPOSITE_SHADOWS == VO_SHADOW_SOFT
    shadow = vo_softShadow(origin, toLight, reach, threshold);
#else
    if (vo_shadowMode == VO_SHADOW_HARD)
    {
      shadow = vo_hardShadow(origin, toLight, reach, iso);
    }
    else if (vo_shadowMode == VO_SHADOW_SOFT)
    {
      shadow = vo_softShadow(origin, toLight, reach, threshold);
    }
#endif
    float visibility = 1.0 - vo_shadowStrength * vo_shadowWeight * shadow;
    float weight = vo_lightWeight(light, p, facing, toLight);
    weighted += weight * visibility;
    weights += weight;
    meanVisibility += visibility;
  }
  meanVisibility /= float(max(vo_numberOfLights, 1));
  return weights > 0.0 ? weighted / weights : meanVisibility;
}

// Step 7: VTK's own lighting of a sample with its ambient term multiplied
// by ambientLight (A), its diffuse by A times visibility (V) and its
// specular by V. Where the pass could scale the terms inside VTK's
// computeLighting (VO_SCALED_LIGHTING), VTK's color function called between
// vo_scaleLighting(A, V) and vo_scaleLighting(1, 1) does it. Otherwise
// vo_scaleLighting does nothing and vo_splitLighting splits lit, VTK's
// computeColor for color at the given opacity, into the three terms:
// computeLighting is affine in the color, and with the color zeroed only
// the light-colored ambient (VTK's model for more than a headlight) and
// the specular remain.
void vo_scaleLighting(float ambientLight, float visibility)
{
#if VO_SCALED_LIGHTING
  vo_ambientScale = ambientLight;
  vo_diffuseScale = ambientLight * visibility;
  vo_specularScale = visibility;
#endif
}

vec3 vo_splitLighting(vec4 lit, vec3 color, float opacity, int component, float ambientLight,
  float visibility)
{
  vec3 withoutColor =
    clamp(computeLighting(vec4(vec3(0.0), opacity), component, 0.0).rgb, 0.0, 1.0);
#if VO_LIGHT_AMBIENT_FROM_LIGHTS
  vec3 lightAmbient = vec3(0.0);
  for (int light = 0; light < VO_VTK_NUMBER_OF_LIGHTS; ++light)
  {
    lightAmbient += in_lightAmbientColor[light];
  }
  vec3 ambient = min(in_ambient[component] * lightAmbient, withoutColor);
  vec3 diffuse = lit.rgb - withoutColor;
#else
  vec3 ambient = min(in_ambient[component] * color, lit.rgb - withoutColor);
  vec3 diffuse = lit.rgb - withoutColor - ambient;
#endif
  vec3 specular = withoutColor - (VO_LIGHT_AMBIENT_FROM_LIGHTS == 1 ? ambient : vec3(0.0));
  return clamp(ambientLight * ambient + visibility * (ambientLight * diffuse + specular), 0.0, 1.0);
}

// The sample's color from lit, VTK's color computed between
// vo_scaleLighting(A, V) and vo_scaleLighting(1, 1): as it is where the
// terms were scaled, split otherwise; unshaded, A times it.
vec4 vo_attenuatedColor(
  vec4 lit, vec3 color, float opacity, int component, float ambientLight, float visibility)
{
  if (vo_shade == 0)
  {
    return vec4(ambientLight * lit.rgb, lit.a);
  }
#if VO_SCALED_LIGHTING
  return lit;
#else
  return vec4(vo_splitLighting(lit, color, opacity, component, ambientLight, visibility), lit.a);
#endif
}

vec4 vo_attenuatedLighting(vec4 scalar, float opacity, float ambientLight, float visibility)
{
  vo_scaleLighting(ambientLight, visibility);
  vec4 lit = VO_COMPUTE_COLOR(scalar, opacity);
  vo_scaleLighting(1.0, 1.0);
  vec3 color = vo_transferFunction(vo_isovalues[vo_shadedIsovalue]).rgb;
  return vo_attenuatedColor(lit, color, opacity, VO_LIGHTING_COMPONENT, ambientLight, visibility);
}

// The shaded crossing of isovalue index iso between texture positions
// before and after, as VTK composites it (color not yet premultiplied).
// A downward crossing is seen from inside: the light reaches it the way the
// ray did, so its shadows start on the higher side and count the lower
// values as occluders. Its occlusion stays the surface's own.
vec4 vo_shadeCrossing(vec3 before, vec3 after, bool bracketed, int iso, bool downward)
{
  float normalizedIso = vo_isoBound(iso + 1);
  vec4 scalar = vec4(normalizedIso);
  float opacity = VO_COMPUTE_OPACITY(scalar);
  vo_shadedIsovalue = iso;

  vec3 hit = vo_refineCrossing(before, after, bracketed, normalizedIso);
  vec3 p = vo_datasetPosition(hit);
  float occlusion = 0.0;
  float meanVisibility = 1.0;
  float visibility = 1.0;
  // Compiled in only while occlusion or shadows are on: a software GL runs
  // a branch not taken, for every crossing it shades.
#if VO_CROSSING_EFFECTS
  vec3 toEye = vo_parallelProjection == 1 ? -vo_viewDirection : normalize(vo_cameraPosition - p);
  vec3 n = vo_outwardNormal(hit, toEye);
  vec3 facing = dot(n, toEye) < 0.0 ? -n : n;

  float threshold = 1.0;
  if (vo_ambientOcclusion == 1 || vo_shadowMode == VO_SHADOW_SOFT)
  {
    threshold = vo_occlusionThreshold(p, n, vo_isovalues[iso]);
  }
  if (vo_ambientOcclusion == 1)
  {
    occlusion = vo_occlusion(p, n, toEye, threshold);
  }
  if (vo_shadowMode != VO_SHADOW_NONE && vo_shade == 1)
  {
    // The light's side of the surface: toward the eye where the normal is
    // the fallback (no gradient), else the side the ray came from.
    vec3 lightSide = downward && n != toEye ? -n : n;
    vo_seenFromInside = downward;
    float shadowThreshold =
      downward ? vo_occlusionThreshold(p, lightSide, vo_isovalues[iso]) : threshold;
    visibility =
      vo_visibility(p, lightSide, facing, normalizedIso, shadowThreshold, meanVisibility);
    vo_seenFromInside = false;
  }
#endif

  // VTK's color and lighting functions read the global sample position.
  vec3 samplePosition = g_dataPos;
  g_dataPos = hit;
  vec4 color = vo_attenuatedLighting(scalar, opacity, 1.0 - vo_occlusionStrength * occlusion,
    visibility);
  g_dataPos = samplePosition;

  if (vo_outputMode == VO_OUTPUT_OCCLUSION_ONLY)
  {
    return vec4(vec3(1.0 - occlusion), color.a);
  }
  if (vo_outputMode == VO_OUTPUT_SHADOW_ONLY)
  {
    return vec4(vec3(meanVisibility), color.a);
  }
  return color;
}

