// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
//VTK::VarianceOcclusion::Cuts
// Cut-away space: what the clipping planes and the cropping regions remove
// neither occludes nor shadows (unless the user keeps it occluding). The
// regions follow VTK's cropping: [min, max) is the middle one, region
// x + 3 y + 9 z, visible where its bit of the flags is set.
int vo_croppingRegion(float p, float low, float high)
{
  return p < low ? 0 : (p < high ? 1 : 2);
}

// Whether the cuts remove p, as VTK's view ray sees them.
bool vo_cutAway(vec3 p)
{
  for (int i = 0; i < vo_numberOfClipPlanes; ++i)
  {
    if (dot(vo_clipPlanes[i].xyz, p) + vo_clipPlanes[i].w < 0.0)
    {
      return true;
    }
  }
  if (vo_cropping == 1)
  {
    int region = vo_croppingRegion(p.x, vo_croppingPlanes[0], vo_croppingPlanes[1]) +
      3 * vo_croppingRegion(p.y, vo_croppingPlanes[2], vo_croppingPlanes[3]) +
      9 * vo_croppingRegion(p.z, vo_croppingPlanes[4], vo_croppingPlanes[5]);
    return ((vo_croppingFlags >> region) & 1) == 0;
  }
  return false;
}

// Whether p's material occludes and casts shadows.
bool vo_visible(vec3 p)
{
  return vo_respectCuts == 0 || !vo_cutAway(p);
}

// How far p lies from the cuts' boundary, at most (every cropping plane
// counts as one): the widest footprint about p that holds no cut-away
// space. Large where nothing is cut.
float vo_cutDistance(vec3 p)
{
  float distance = 1e30;
  if (vo_respectCuts == 0)
  {
    return distance;
  }
  for (int i = 0; i < vo_numberOfClipPlanes; ++i)
  {
    distance = min(distance, abs(dot(vo_clipPlanes[i].xyz, p) + vo_clipPlanes[i].w) /
        max(length(vo_clipPlanes[i].xyz), 1e-30));
  }
  if (vo_cropping == 1)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      distance = min(distance, min(abs(p[axis] - vo_croppingPlanes[2 * axis]),
                                 abs(p[axis] - vo_croppingPlanes[2 * axis + 1])));
    }
  }
  return distance;
}

// Whether the map may be read at q with a footprint of sigma. Seen from
// inside, the estimate is mirrored and the cut-away space (the map's lowest
// value) would occlude: a footprint (about two sigmas) that reaches it is
// not read.
bool vo_readable(vec3 q, float sigma)
{
  return !vo_seenFromInside || (vo_visible(q) && vo_cutDistance(q) >= 2.0 * sigma);
}
