// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
//VTK::VarianceOcclusion::Shadows
// Shadows. Both marches stop after vo_shadowMaximumSteps steps, a bound the
// mapper computes from the volume's extent and the step.

// The unit direction from origin toward a light, and how far its shadow
// ray reaches: to a positional light, or ShadowMaximumDistance if shorter.
vec3 vo_towardLight(int light, vec3 origin, out float reach)
{
  vec3 toLight = vo_lightPositional[light] == 1 ? vo_lightVector[light] - origin
                                                : vo_lightVector[light];
  reach = vo_lightPositional[light] == 1 ? length(toLight) : 1e30;
  reach = vo_shadowMaximumDistance > 0.0 ? min(reach, vo_shadowMaximumDistance) : reach;
  return normalize(toLight);
}

// Hard shadow: march from the origin (outside the surface) toward the light
// through the field VTK tests the isovalues on; any visible sample on the
// other side of the isovalue than the origin occludes.
float vo_hardShadow(vec3 origin, vec3 toLight, float distance, float iso)
{
  float side =
    vo_hardShadowSide != 0.0 ? vo_hardShadowSide : vo_crossingValue(vo_texturePosition(origin)) - iso;
  float d = vo_shadowStep;
  for (int s = 0; s < vo_shadowMaximumSteps && d < distance; ++s, d += vo_shadowStep)
  {
    vec3 q = origin + toLight * d;
    vec3 t = vo_texturePosition(q);
    if (!vo_insideTexture(t))
    {
      // Past a brick and its ghost layers: the global level decides.
      return vo_distributed != 0 ? vo_hardShadowBeyondBrick(q, toLight, distance - d, iso) : 0.0;
    }
    if ((vo_crossingValue(t) - iso) * side <= 0.0 && vo_visible(q))
    {
      return 1.0;
    }
  }
  return 0.0;
}

// The soft march's step at distance d: the shadow step, or, once the
// penumbra's footprint (LightSize d, the sigma of the level read there)
// is wider, that footprint, as a cone tracer steps, up to the coarsest
// level's sigma, the widest footprint there is. A march across the volume
// then takes tens of steps, not hundreds; the fidelity report's soft
// shadows against rays do not change (docs/dvr.md).
float vo_softShadowStep(float d)
{
  return max(vo_shadowStep, min(vo_lightSize * d, vo_levelSigma[VO_NUMBER_OF_LEVELS - 1]));
}

// Soft shadow (section 4.3): one ray toward the light, four steps
// (vo_softShadowStep) at a time; at each step the bound on the map, at a
// level whose footprint grows with the distance travelled as an area
// light's penumbra does. The strongest
// occlusion wins; the ray stops where it leaves the volume or is fully
// occluded. Seen from inside, it also stops where it enters cut-away space.
float vo_softShadow(vec3 p, vec3 toLight, float distance, float t)
{
  float strongest = 0.0;
  float sigma0 = vo_levelSigma[0];
  float d = vo_shadowStart;
  for (int s = 0; s < vo_shadowMaximumSteps && d < distance; s += 4)
  {
    vec4 o = vec4(0.0);
    float dk = d;
    for (int k = 0; k < 4; ++k)
    {
      vec3 q = p + toLight * dk;
      // The penumbra of a light of size s at distance d is ~ s d wide.
      float level = log2(max(vo_lightSize * dk / sigma0, 1.0));
      if (dk < distance && vo_insideVolume(q) && vo_readable(q, sigma0 * exp2(level)))
      {
        o[k] = vo_pyramidOcclusion(q, level, t);
      }
      dk += vo_softShadowStep(dk);
    }
    strongest = max(strongest, max(max(o.x, o.y), max(o.z, o.w)));
    vec3 batchStart = p + toLight * d;
    if (strongest >= 0.999 || !vo_insideVolume(batchStart) ||
      (vo_seenFromInside && !vo_visible(batchStart)))
    {
      break;
    }
    d = dk;
  }
  return strongest;
}
