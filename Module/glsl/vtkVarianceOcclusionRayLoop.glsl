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

// A crossing of isovalue index iso between the previous sample and this
// one. One that ends the ray (opaque enough to saturate it) is shaded after
// the loop, once per ray: shading inside the loop would run for every sample
// at which any ray of a SIMD group or warp hits, and its code alone slows
// the loop of every ray. So translucent crossings, and any crossing when
// gradient opacity may lower the alpha, are shaded and composited here only
// in the shader built for them (VO_TRANSLUCENT_CROSSINGS, which the mapper
// sets when some isovalue's opacity cannot saturate the ray).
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
  if (VO_GRADIENT_OPACITY == 1 ||
    g_fragColor.a + (1.0 - g_fragColor.a) * opacity <= g_opacityThreshold)
  {
    vo_composite(
      vo_shadeCrossing(vo_previousPosition, g_dataPos, vo_previousSampled, iso, downward));
    return;
  }
#endif
  vo_hitFound = true;
  vo_hitIsovalue = iso;
  vo_hitPosition = g_dataPos;
  vo_hitPrevious = vo_previousPosition;
  vo_hitBracketed = vo_previousSampled;
  vo_hitDownward = downward;
  g_exit = true;
}

// After the ray loop: shade the crossing that ended the ray, if any.
void vo_finish()
{
  if (vo_hitFound)
  {
    vo_composite(vo_shadeCrossing(
      vo_hitPrevious, vo_hitPosition, vo_hitBracketed, vo_hitIsovalue, vo_hitDownward));
    vo_hitFound = false;
  }
}
