//VTK::VarianceOcclusion::Cuts
// Cut-away space: what the clipping planes and the cropping regions remove
// neither occludes nor shadows (unless the user keeps it occluding). The
// regions follow VTK's cropping: [min, max) is the middle one, region
// x + 3 y + 9 z, visible where its bit of the flags is set.
int vo_croppingRegion(float p, float low, float high)
{
  return p < low ? 0 : (p < high ? 1 : 2);
}

bool vo_visible(vec3 p)
{
  if (vo_respectCuts == 0)
  {
    return true;
  }
  for (int i = 0; i < vo_numberOfClipPlanes; ++i)
  {
    if (dot(vo_clipPlanes[i].xyz, p) + vo_clipPlanes[i].w < 0.0)
    {
      return false;
    }
  }
  if (vo_cropping == 1)
  {
    int region = vo_croppingRegion(p.x, vo_croppingPlanes[0], vo_croppingPlanes[1]) +
      3 * vo_croppingRegion(p.y, vo_croppingPlanes[2], vo_croppingPlanes[3]) +
      9 * vo_croppingRegion(p.z, vo_croppingPlanes[4], vo_croppingPlanes[5]);
    return ((vo_croppingFlags >> region) & 1) != 0;
  }
  return true;
}

