// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
//VTK::VarianceOcclusion::Bounds
// Estimators of the occluding fraction from a neighbourhood's moments.
//
// This file is compiled twice: as GLSL inside the ray caster's shader, and
// as C++ with GLM by the tests' oracle (Testing/Cxx/
// vtkVarianceOcclusionTestOracle.h), so that the oracle checks the code that
// ships. It keeps to what both languages share: float literals with an f,
// the functions GLM names as GLSL does, no overloads, and VO_SHARED before
// each function (inline in C++, nothing in GLSL).

// Smallest pivot of the four-moment Hankel system: float32 rounding of the
// biased moments is about 1e-7, and a two-material mixture's last pivot is
// at that level; dividing by it gives garbage or NaN.
#define VO_PIVOT_FLOOR 1e-9f
#define VO_DENOMINATOR_FLOOR 1e-7f

// a / b, with b kept at least VO_DENOMINATOR_FLOOR from 0, its sign kept.
VO_SHARED float vo_safeDivide(float a, float b)
{
  return a / (abs(b) < VO_DENOMINATOR_FLOOR ? (b < 0.0f ? -VO_DENOMINATOR_FLOOR : VO_DENOMINATOR_FLOOR) : b);
}

// Rounding of the stored moments, per storage: the four-moment bias toward
// the uniform distribution's moments must stay well above it (a bias that
// rounds away in float32 leaves the Hankel matrix singular), and the
// variance of a uniform region, E[x^2] - E[x]^2, is this rounding times
// E[x^2], not spread (3 e: each moment is off by up to e relative).
#define VO_MOMENT_BIAS_FLOAT32 2e-5f
#define VO_MOMENT_BIAS_FLOAT16 1e-3f
#define VO_VARIANCE_NOISE_FLOAT32 1.7881393e-7f
#define VO_VARIANCE_NOISE_FLOAT16 1.4648438e-3f

// The moments of y = 1 - x from those of x: the fraction of y at or above
// 1 - t is the fraction of x at or below t. A surface seen from its
// occluding side is occluded by the lower values.
VO_SHARED vec4 vo_mirroredMoments(vec4 m)
{
  return vec4(1.0f - m.x, 1.0f - 2.0f * m.x + m.y, 1.0f - 3.0f * m.x + 3.0f * m.y - m.z,
    1.0f - 4.0f * m.x + 6.0f * m.y - 4.0f * m.z + m.w);
}

// Chebyshev's one-sided bounds (eq. 12) on the fraction of a distribution
// with moments m at or above t, blended: blend 1 gives the upper bound (the
// paper's), 0 the lower one (Cantelli's, 0 above the mean). The variance
// loses its storage's rounding noise and keeps at least minimumVariance.
VO_SHARED float vo_chebyshevEstimate(vec2 m, float t, float minimumVariance, float noise, float blend)
{
  float variance = max(m.y - m.x * m.x - noise * m.y, minimumVariance);
  float d = t - m.x;
  float tail = variance / (variance + d * d);
  float upper = t <= m.x ? 1.0f : tail;
  float lower = t <= m.x ? 1.0f - tail : 0.0f;
  return lower + blend * (upper - lower);
}

// The paper's estimator: Chebyshev's upper bound.
VO_SHARED float vo_chebyshevBound(vec2 m, float t, float minimumVariance, float noise)
{
  return vo_chebyshevEstimate(m, t, minimumVariance, noise, 1.0f);
}

// The sharp bounds of P(x >= t) given E[x], E[x^2], E[x^3], E[x^4] (the
// Hamburger moment problem, as in moment shadow mapping): of the
// distributions with these moments, the one of three atoms with one at t
// puts the most mass at or above t (the upper bound, its atom at t
// counted) and the least (the lower bound, not counted). blend 1 gives the
// upper bound, 0 the lower, 0.5 their midpoint. Exact for two materials at
// any threshold (the atom at t then has no weight), and for three only where
// t is one of the values (the upper bound).
VO_SHARED float vo_fourMomentEstimate(vec4 m, float t, float bias, float blend)
{
  // Mirror (y = 1 - x) so that occluders lie at or below z0, and bias toward
  // the moments of the uniform distribution to keep the Hankel matrix
  // invertible when the distribution has fewer than three atoms.
  vec4 b = mix(vo_mirroredMoments(m), vec4(1.0f / 2.0f, 1.0f / 3.0f, 1.0f / 4.0f, 1.0f / 5.0f), bias);
  float z0 = 1.0f - t;
  // Solve H c = (1, z0, z0^2), H = [1 b1 b2; b1 b2 b3; b2 b3 b4], by L D L^T,
  // with the pivots kept above float32 rounding.
  float d2 = max(b.y - b.x * b.x, VO_PIVOT_FLOOR);
  float l32 = (b.z - b.x * b.y) / d2;
  float d3 = max(b.w - b.y * b.y - l32 * l32 * d2, VO_PIVOT_FLOOR);
  float y2 = z0 - b.x;
  float y3 = z0 * z0 - b.y - l32 * y2;
  float c2 = y3 / d3;
  float c1 = y2 / d2 - l32 * c2;
  float c0 = 1.0f - b.x * c1 - b.y * c2;
  // The other two atoms: the roots of c0 + c1 z + c2 z^2.
  float centre = -0.5f * c1 / c2;
  float root = sqrt(max(centre * centre - c0 / c2, 0.0f));
  float z1 = centre - root;
  float z2 = centre + root;
  // Their weights, from the first three moments (a Vandermonde system).
  float w0 = (b.y - b.x * (z1 + z2) + z1 * z2) / ((z0 - z1) * (z0 - z2));
  float w1 = (b.y - b.x * (z0 + z2) + z0 * z2) / ((z1 - z0) * (z1 - z2));
  float w2 = 1.0f - w0 - w1;
  float lower = (z1 < z0 ? w1 : 0.0f) + (z2 < z0 ? w2 : 0.0f);
  float estimate = lower + blend * w0;
  // Where rounding still wins (an atom at z0, 0 / 0), the two-moment
  // estimate with the same blend stands in.
  return isnan(estimate) || isinf(estimate)
    ? vo_chebyshevEstimate(vec2(m.x, m.y), t, 1e-6f, 0.0f, blend)
    : clamp(estimate, 0.0f, 1.0f);
}

// The sharp four-moment upper bound.
VO_SHARED float vo_hamburgerBound(vec4 m, float t, float bias)
{
  return vo_fourMomentEstimate(m, t, bias, 1.0f);
}

// The opacity map's estimate (composite blend mode): a level holds the
// moments of the normalised opacity (a - shift) scale, so its first moment
// gives the mean occluding opacity of the neighbourhood exactly, with no
// threshold. Outside the volume the moments are zero: the lowest opacity.
VO_SHARED float vo_opacityMapFraction(float firstMoment, float shift, float scale)
{
  return clamp(firstMoment / max(scale, 1e-30f) + shift, 0.0f, 1.0f);
}

// The opacity map's second moment, E[a^2], from a level's normalised moments.
VO_SHARED float vo_opacityMapMeanSquare(vec2 m, float shift, float scale)
{
  float s = max(scale, 1e-30f);
  float mean = m.x / s + shift;
  return max(m.y / (s * s) + 2.0f * shift * mean - shift * shift, 0.0f);
}

// The occlusion an opacity map level gives a path of the given length
// through its neighbourhood, in units of the transfer function's
// ScalarOpacityUnitDistance. The level's opacities, of mean E[a] (here
// after the tangent plane's share) and second moment E[a^2], are read as
// two atoms: empty space, and material of opacity E[a^2] / E[a] that fills
// E[a]^2 / E[a^2] of the neighbourhood. The path is blocked where it meets
// that material, as much as the material blocks over the path's length. A
// uniform medium of opacity a then composites over the levels to
// 1 - (1 - a)^(reach / unit), as rays accumulate it, and opaque material
// (a = 1) to its fraction, as the scalar model estimates it.
VO_SHARED float vo_opacityPathOcclusion(float mean, float meanSquare, float length, float unit)
{
  if (!(mean > 1e-7f))
  {
    return 0.0f;
  }
  float material = clamp(meanSquare / mean, mean, 1.0f);
  float share = mean / material;
  float blocked = 1.0f - pow(max(1.0f - material, 0.0f), length / max(unit, 1e-30f));
  return clamp(share * blocked, 0.0f, 1.0f);
}

