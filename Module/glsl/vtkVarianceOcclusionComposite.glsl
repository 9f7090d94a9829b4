// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
//VTK::VarianceOcclusion::Composite
// Direct volume rendering with occlusion and shadows (the composite blend
// mode, the paper's Figure 11). VTK's own composite sample stays as it is
// (opacity, compositing, components, early termination); only its calls of
// computeColor are renamed vo_compositeColor, which lights the sample with
// VTK's own lighting and attenuates the ambient and diffuse terms by the
// occlusion around the sample and the direct light by its shadows.

#if VO_COMPOSITE_OCCLUSION_VOLUME
// The occlusion precomputed at each voxel of level 0's lattice
// (vtkVarianceOcclusionAmbientVolume), which shares level 0's matrix.
uniform sampler3D vo_ambientVolume;
#endif

// The threshold a neighbourhood value must exceed to occlude the sample of
// the given value, in data units: its own value, or the lowest value the
// opacity function makes more opaque than CompositeOpacityLevel.
float vo_compositeOcclusionThreshold(float value)
{
  return vo_compositeThresholdMode == VO_COMPOSITE_THRESHOLD_SAMPLE_VALUE ? value
                                                                           : vo_compositeThreshold;
}

// The occlusion around a sample at p and its lights' visibility: the
// shader is built for the occlusion, sampling and shadows in use, since
// software GL runs every branch of a sample, taken or not.
void vo_compositeEffects(vec3 p, vec3 n, vec3 facing, vec3 toEye, float thresholdValue,
  vec4 transfer, out float occlusion, out float visibility, out float meanVisibility)
{
  float threshold = (thresholdValue - vo_mapNormalization.x) * vo_mapNormalization.y;
  occlusion = 0.0;
#if VO_COMPOSITE_OCCLUSION && VO_COMPOSITE_OCCLUSION_VOLUME
  occlusion = texture(vo_ambientVolume, (vo_levelMatrix[0] * vec4(p, 1.0)).xyz).r;
#elif VO_COMPOSITE_OCCLUSION
  // The opacity map's tangent half-space holds the sample's own material.
  vo_planeFill = vo_opacityMap == 1 ? transfer.a : 1.0;
  vec3 neighbourhoodNormal = vo_neighbourhoodNormal(p, n);
#if VO_COMPOSITE_SAMPLING == VO_SAMPLING_CONES
  occlusion = vo_coneOcclusion(p, neighbourhoodNormal, threshold, 0.0);
#else
  occlusion = vo_normalOcclusion(p,
    vo_viewDependent == 1 ? normalize(neighbourhoodNormal + toEye) : neighbourhoodNormal,
    threshold);
#endif
  vo_planeFill = 1.0;
#endif
  meanVisibility = 1.0;
  visibility = 1.0;
#if VO_COMPOSITE_SHADOWS
  if (vo_shade == 1)
  {
    vo_shadowWeight = vo_opacityWeightedShadows == 1 ? transfer.a : 1.0;
    // A hard shadow is cast by whatever lies at or above the threshold.
    vo_hardShadowSide = -1.0;
    vec2 range = in_scalarsRange[VO_CROSSING_COMPONENT];
    float iso = (thresholdValue - range.x) / max(range.y - range.x, 1e-30);
    visibility = vo_visibility(p, n, facing, iso, threshold, meanVisibility);
    vo_shadowWeight = 1.0;
    vo_hardShadowSide = 0.0;
  }
#endif
}

#if VO_COMPOSITE_LAYER_ENTRY
// The layer the ray is in (CompositeLayerEntryOcclusion): its class, 2 for
// occluding material (at or above the threshold), 1 for translucent
// material under it, 0 for none yet; where its last sample colored in
// this draw lies; and what its first sample got. A fragment is one ray.
int vo_layerClass = 0;
vec3 vo_layerLastSample = vec3(-1.0e6);
vec3 vo_layerEffects = vec3(0.0, 1.0, 1.0); // occlusion, visibility, mean visibility

// The class of a value: 0 where the transfer function is transparent,
// whatever the value.
int vo_valueClass(float value, float opacity)
{
  return opacity > 0.0 ? (value >= vo_compositeThreshold ? 2 : 1) : 0;
}

// The first sample of the layer that the sample at start (of the given
// class) is in, where the sample a step back was not colored in this
// draw: the serial ray's samples before it are walked back while the
// layer would go on. A transparent sample is in no layer, and most often
// the walk stops at once (the sample a step back is of another class, or
// the ray starts there). It goes on where a
// ray is marched in several draws on one lattice of steps: a brick of a
// distributed volume (its samples before lie in the ghost layers, and a
// layer that began beyond them is taken to begin where they end), or the
// stretches between VTK's depth peels. value and transfer come in as the
// sample's and go out as the entry's.
vec3 vo_layerEntry(vec3 start, int sampleClass, inout float value, inout vec4 transfer)
{
  vec3 serialStart = vo_distributed != 0 ? vo_serialRayStart : g_rayOrigin;
  int before = sampleClass == 0
    ? 0
    : int(floor(dot(start - serialStart, g_dirStep) / dot(g_dirStep, g_dirStep) + 0.5));
  vec3 entry = start;
  for (int s = 0; s < before; ++s)
  {
    vec3 previous = entry - g_dirStep;
    if (!vo_insideTexture(previous))
    {
      break;
    }
    float previousValue = vo_scalar(previous);
    vec4 previousTransfer = vo_transferFunction(previousValue);
    if (vo_valueClass(previousValue, previousTransfer.a) != sampleClass ||
      vo_cutAway(vo_datasetPosition(previous)))
    {
      break;
    }
    entry = previous;
    value = previousValue;
    transfer = previousTransfer;
  }
  return entry;
}
#endif

// VTK's lit color of the sample, with occlusion and shadows; the sample is
// at VTK's g_dataPos. The occlusion and shadows come first, so that VTK's
// own color function lights the sample with its terms attenuated
// (VO_SCALED_LIGHTING); otherwise its lit color is split. The color for the
// split's ambient term under a lone headlight is the transfer function's,
// or the scalars' own with dependent RGB(A) components.
#if VO_INDEPENDENT_COMPONENTS
#define VO_COMPOSITE_COMPUTE_COLOR(s, a, c) computeColor(s, a, c)
#else
#define VO_COMPOSITE_COMPUTE_COLOR(s, a, c) computeColor(s, a)
#endif
// The effects of the sample at samplePosition (a texture position) of the
// given value and transfer function, estimated outward along its normal.
void vo_sampleEffects(vec3 samplePosition, float value, vec4 transfer, float outward,
  out float occlusion, out float visibility, out float meanVisibility)
{
  vec3 p = vo_datasetPosition(samplePosition);
  vec3 toEye = vo_parallelProjection == 1 ? -vo_viewDirection : normalize(vo_cameraPosition - p);
  vec3 n = vo_outwardNormal(samplePosition, toEye);
  vec3 facing = dot(n, toEye) < 0.0 ? -n : n;
  vo_compositeEffects(p + outward * n, n, facing, toEye, vo_compositeOcclusionThreshold(value),
    transfer, occlusion, visibility, meanVisibility);
}

vec4 vo_compositeShade(vec4 scalar, float opacity, int component)
{
  float value = vo_scalar(g_dataPos);
  vec4 transfer = vo_transferFunction(value);
  float occlusion, visibility, meanVisibility;
#if VO_COMPOSITE_LAYER_ENTRY
  // A sample inside a layer takes its first sample's occlusion and shadows:
  // its own would start inside the material whose surface the viewer sees.
  // A layer is a run of samples of one class; it goes on while the sample a
  // step back is of the same class and not cut away. VTK colors every
  // sample that is not transparent (with independent components, every
  // sample, once per component), so that the one colored a step back in
  // this draw tells; otherwise vo_layerEntry looks for the layer's first
  // sample. A component's call after the first is at the last sample.
  int sampleClass = vo_valueClass(value, transfer.a);
  vec3 previous = g_dataPos - g_dirStep;
  float halfStep = 0.5 * length(g_dirStep);
  bool sameSample = length(g_dataPos - vo_layerLastSample) < halfStep;
  bool stepBack = length(previous - vo_layerLastSample) < halfStep &&
    !vo_cutAway(vo_datasetPosition(previous));
  bool continued =
    sampleClass != 0 && sampleClass == vo_layerClass && (sameSample || stepBack);
  vo_layerClass = sampleClass;
  vo_layerLastSample = g_dataPos;
  if (continued)
  {
    occlusion = vo_layerEffects.x;
    visibility = vo_layerEffects.y;
    meanVisibility = vo_layerEffects.z;
  }
  else
  {
    float entryValue = value;
    vec4 entryTransfer = transfer;
    // Where the sample a step back was colored in this draw, it is of
    // another class or this one is transparent: the layer begins here, and
    // the walk would only read that sample again.
    vec3 entry = stepBack
      ? g_dataPos
      : vo_layerEntry(g_dataPos, sampleClass, entryValue, entryTransfer);
    // The entry's effects are taken half of level 0's sigma out of the
    // layer, at its surface rather than up to a step inside: they grow
    // with the depth, and the precomputed volumes' voxels under the surface
    // would mix into a read at the sample.
    vo_sampleEffects(entry, entryValue, entryTransfer, 0.5 * vo_levelSigma[0], occlusion,
      visibility, meanVisibility);
    vo_layerEffects = vec3(occlusion, visibility, meanVisibility);
  }
#else
  vo_sampleEffects(g_dataPos, value, transfer, 0.0, occlusion, visibility, meanVisibility);
#endif
  float ambientLight = 1.0 - vo_occlusionStrength * occlusion;

  vo_scaleLighting(ambientLight, visibility);
  vec4 lit = VO_COMPOSITE_COMPUTE_COLOR(scalar, opacity, component);
  vo_scaleLighting(1.0, 1.0);
  if (vo_outputMode == VO_OUTPUT_OCCLUSION_ONLY)
  {
    return vec4(vec3(1.0 - occlusion), lit.a);
  }
  if (vo_outputMode == VO_OUTPUT_SHADOW_ONLY)
  {
    return vec4(vec3(meanVisibility), lit.a);
  }
#if VO_COLOR_FROM_SCALARS
  vec3 color = scalar.rgb;
#else
  vec3 color = transfer.rgb;
#endif
  return vo_attenuatedColor(lit, color, opacity, component, ambientLight, visibility);
}

vec4 vo_compositeColor(vec4 scalar, float opacity)
{
  return vo_compositeShade(scalar, opacity, 0);
}

#if VO_INDEPENDENT_COMPONENTS
vec4 vo_compositeColor(vec4 scalar, float opacity, int component)
{
  return vo_compositeShade(scalar, opacity, component);
}
#endif
