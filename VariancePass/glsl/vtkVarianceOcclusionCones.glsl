// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
//VTK::VarianceOcclusion::Cones
// The geometry of cone-traced occlusion through the map (beyond the paper):
// count cones tile the hemisphere around the normal n, one around n and the
// others in a ring, each of the same solid angle 2 pi / count. Along a cone,
// level l is sampled where the cone is as wide as the level's Gaussian
// (three sigma), and the fractions found accumulate front to back as in
// voxel cone tracing; the
// cones are weighted by the cosine-weighted solid angle each stands for, so
// that the result estimates what cosine-weighted rays see (eq. 2).
//
// Shared with the C++ reference renderer and the tests, as
// vtkVarianceOcclusionBounds.glsl is (same subset of GLSL and GLM).

// The standard normal distribution function (Bowling et al. 2009; off by
// at most 1.4e-4).
VO_SHARED float vo_normalDistribution(float x)
{
  return 1.0f / (1.0f + exp(-1.5976f * x - 0.070566f * x * x * x));
}

// The least change of level 0's mean (in the map's normalised range) over
// the two voxels of a central difference that gives a neighbourhood a
// normal (vo_neighbourhoodNormal). Under it the direction is the rounding
// of the arithmetic (float32, a texel centre read an ulp off): the
// neighbourhood is flat, and a voxel there pays for both hemispheres'
// cones. Not the stored levels' quantization (half floats: 5e-4 at 1):
// that is data, and a floor at it made the soft tissue of a scan flat and
// doubled the foot's rebuild.
VO_SHARED float vo_flatNeighbourhood()
{
  return 1e-6f;
}

// Cosine of the cones' half angle: each covers 2 pi / count steradians.
VO_SHARED float vo_coneCosine(int count)
{
  return 1.0f - 1.0f / float(count);
}

// Distance along a cone at which its radius is three sigma, the width of
// a level's Gaussian: 3 sigma / tan of the half angle, the tangent kept in
// [0.25, 1] (one cone would be the whole hemisphere, with no distance at
// all). Measured with the fidelity report: closer samples (one sigma) see
// too little of the concavities rays find (median r 0.73 against 0.87).
VO_SHARED float vo_coneDistance(int count, float sigma)
{
  float c = vo_coneCosine(count);
  float tangent = clamp(sqrt(max(1.0f - c * c, 0.0f)) / max(c, 1e-6f), 0.25f, 1.0f);
  return 3.0f * sigma / tangent;
}

// The cosine of the ring cones' polar angle, from the normal: the angle
// that halves the area of the band outside the first cone.
VO_SHARED float vo_ringPolarCosine(int count)
{
  return 0.5f * vo_coneCosine(count);
}

// The azimuth of ring cone k (k from 1), evenly around the normal.
VO_SHARED float vo_ringConeAzimuth(int k, int count)
{
  return 6.2831853f * float(k - 1) / float(count - 1);
}

// The axis of the ring cone whose azimuth has the given cosine and sine, at
// vo_ringPolarCosine's polar angle from n (a CPU build finds the cosines
// once). The tangent frame is Duff et al.'s (2017), continuous except where
// n.z changes sign.
VO_SHARED vec3 vo_ringConeAxis(vec3 n, float azimuthCosine, float azimuthSine, int count)
{
  float s = n.z >= 0.0f ? 1.0f : -1.0f;
  float a = -1.0f / (s + n.z);
  float b = n.x * n.y * a;
  vec3 t1 = vec3(1.0f + s * n.x * n.x * a, s * b, -s * n.x);
  vec3 t2 = vec3(b, s + n.y * n.y * a, -n.y);
  float polarCosine = vo_ringPolarCosine(count);
  float polarSine = sqrt(1.0f - polarCosine * polarCosine);
  return normalize(polarCosine * n + polarSine * (azimuthCosine * t1 + azimuthSine * t2));
}

// The axis of cone k: n for k = 0; the ring's for the others.
VO_SHARED vec3 vo_coneAxis(vec3 n, int k, int count)
{
  if (k == 0)
  {
    return n;
  }
  float azimuth = vo_ringConeAzimuth(k, count);
  return vo_ringConeAxis(n, cos(azimuth), sin(azimuth), count);
}

// The share of cosine-weighted solid angle cone k stands for: sin^2 of the
// half angle for the central cone, the rest shared by the ring.
VO_SHARED float vo_coneWeight(int k, int count)
{
  float c = vo_coneCosine(count);
  return k == 0 ? 1.0f - c * c : c * c / float(count - 1);
}

// The share Phi(-h / s) of a neighbourhood that the tangent plane below a
// sample fills (vo_beyondFilledTangentPlane). It depends on the level and
// on the angle between cone and normal, not on the data: a CPU build finds
// it once per level.
VO_SHARED float vo_tangentPlaneShare(float height, float sigma)
{
  return vo_normalDistribution(-height / max(1.0801234f * sigma, 1e-30f));
}

// The fraction beyond a plane whose share is already found.
VO_SHARED float vo_beyondPlaneShare(float fraction, float plane, float fill)
{
  return clamp((fraction - fill * plane) / max(1.0f - plane, 1e-3f), 0.0f, 1.0f);
}

// A sample's fraction, less what the surface's own tangent plane would put
// there: the half-space under a plane height h below the sample fills
// Phi(-h / s) of a Gaussian neighbourhood of deviation s, with material of
// occluding fraction fill (1 for an isosurface's solid; the sample's own
// opacity for an opacity map). A level's lookup is its Gaussian (sigma, one
// level voxel) and the trilinear interpolation's tent, whose variance along
// an axis is f (1 - f) voxels^2, 1/6 on average: s = sigma sqrt(7/6).
// Rescaled to the rest of the neighbourhood, so that a flat surface is
// unoccluded and a full neighbourhood still occludes fully.
VO_SHARED float vo_beyondFilledTangentPlane(float fraction, float height, float sigma, float fill)
{
  return vo_beyondPlaneShare(fraction, vo_tangentPlaneShare(height, sigma), fill);
}

VO_SHARED float vo_beyondTangentPlane(float fraction, float height, float sigma)
{
  return vo_beyondFilledTangentPlane(fraction, height, sigma, 1.0f);
}

// The composition of the levels' fractions into occlusion, the shader's
// and the reference renderer's. Along a cone, front to back: what the
// nearer levels left unoccluded, occluded by the next one's fraction.
VO_SHARED float vo_accumulateCone(float cone, float fraction)
{
  return cone + (1.0f - cone) * fraction;
}

// The paper's levels along the normal: their maximum, or their sum, which
// vo_combinedOcclusion divides by the number of levels used.
VO_SHARED float vo_combineLevels(float combined, float fraction, bool maximum)
{
  return maximum ? max(combined, fraction) : combined + fraction;
}

VO_SHARED float vo_combinedOcclusion(float combined, int used, bool maximum)
{
  return maximum ? combined : combined / float(max(used, 1));
}
