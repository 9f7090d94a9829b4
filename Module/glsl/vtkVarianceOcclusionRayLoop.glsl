// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
//VTK::VarianceOcclusion::RayLoop
// The ray loop's side: compositing, and when crossings are shaded.

// Front-to-back compositing, as VTK's isosurface mode does.
void vo_composite(vec4 color)
{
  color.rgb *= color.a;
  g_fragColor = (1.0 - g_fragColor.a) * color + g_fragColor;
}

// A crossing that does not end the ray (a translucent one) is not shaded in
// the loop either: its position, isovalue and compositing weight are kept,
// and vo_finish shades them all after it. Shading inside the loop would run
// for every sample at which any ray of a SIMD group or warp hits, and on
// software GL its code alone slows every sample (a translucent scene took
// 1.4 times stock's frame, and 6.9 times that with occlusion on). Only the
// alpha is composited in the loop, so that VTK's early termination and its
// composite samples in between see it; the colors, weighted by the
// transmittance before each crossing, add up afterwards in any order.
// A ray keeps VO_DEFERRED_CROSSINGS; those past the last share its shading.
#define VO_DEFERRED_CROSSINGS 16
vec4 vo_deferred[VO_DEFERRED_CROSSINGS]; // the sample after, its weight
int vo_deferredCodes[VO_DEFERRED_CROSSINGS]; // 4 iso + 2 downward + bracketed
int vo_numberOfDeferred = 0;

void vo_deferCrossing(int iso, bool downward, float opacity)
{
  float weight = (1.0 - g_fragColor.a) * opacity;
  g_fragColor.a += weight;
  if (vo_numberOfDeferred < VO_DEFERRED_CROSSINGS)
  {
    vo_deferred[vo_numberOfDeferred] = vec4(g_dataPos, weight);
    vo_deferredCodes[vo_numberOfDeferred] =
      4 * iso + (downward ? 2 : 0) + (vo_previousSampled ? 1 : 0);
    ++vo_numberOfDeferred;
  }
  else
  {
    vo_deferred[VO_DEFERRED_CROSSINGS - 1].w += weight;
  }
}

// A crossing of isovalue index iso between the previous sample and this
// one. One that ends the ray (opaque enough to saturate it) is shaded after
// the loop, once per ray, and so are the translucent ones before it, in the
// shader built for them (VO_TRANSLUCENT_CROSSINGS, which the mapper sets
// when some isovalue's opacity cannot saturate the ray). Gradient opacity
// may lower a crossing's alpha, which only its shading knows: with it, a
// crossing is shaded and composited here.
// A downward crossing (to lower values) is a surface seen from its
// occluding side: the ray started inside the material, at a clipping plane
// or the volume's boundary, and what it crossed is drawn as open space.
void vo_crossing(int iso, bool downward)
{
  float opacity = VO_COMPUTE_OPACITY(vec4(vo_isoBound(iso + 1)));
  if (opacity <= 0.0)
  {
    return;
  }
#if VO_TRANSLUCENT_CROSSINGS
#if VO_GRADIENT_OPACITY
  vo_composite(
    vo_shadeCrossing(vo_previousPosition, g_dataPos, vo_previousSampled, iso, downward));
  return;
#else
  if (g_fragColor.a + (1.0 - g_fragColor.a) * opacity <= g_opacityThreshold)
  {
    vo_deferCrossing(iso, downward, opacity);
    return;
  }
#endif
#endif
  vo_hitFound = true;
  vo_hitIsovalue = iso;
  vo_hitPosition = g_dataPos;
  vo_hitPrevious = vo_previousPosition;
  vo_hitBracketed = vo_previousSampled;
  vo_hitDownward = downward;
  g_exit = true;
}

// After the ray loop: shade the translucent crossings kept, then the one
// that ended the ray, if any. The translucent ones' alpha is composited
// already; the premultiplied color is their weight times their shading.
void vo_finish()
{
#if VO_TRANSLUCENT_CROSSINGS && !VO_GRADIENT_OPACITY
  // A constant bound and a break: the portable form of a loop over a
  // variable count.
  for (int i = 0; i < VO_DEFERRED_CROSSINGS; ++i)
  {
    if (i >= vo_numberOfDeferred)
    {
      break;
    }
    vec4 crossing = vo_deferred[i];
    int code = vo_deferredCodes[i];
    // The sample before lies one step back: the ray advances by g_dirStep.
    vec4 color = vo_shadeCrossing(
      crossing.xyz - g_dirStep, crossing.xyz, (code & 1) != 0, code >> 2, (code & 2) != 0);
    g_fragColor.rgb += crossing.w * color.rgb;
  }
  vo_numberOfDeferred = 0;
#endif
  if (vo_hitFound)
  {
    vo_composite(vo_shadeCrossing(
      vo_hitPrevious, vo_hitPosition, vo_hitBracketed, vo_hitIsovalue, vo_hitDownward));
    vo_hitFound = false;
  }
}
