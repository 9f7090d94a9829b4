// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
//VTK::VarianceOcclusion::Distributed
// One brick of a distributed volume (vtkVarianceOcclusionVolumeMapper's
// Controller): the texture holds the brick's owned points and its ghost
// layers; the rays sample only the owned box, on the lattice of steps that
// starts where the ray enters the whole volume, so that the bricks together
// take exactly the samples of one volume. Where a ray enters the owned box
// through an interior face, the sample one step back (in the ghost layers)
// is its previous sample: the crossing between the bricks is found (no
// crack). Levels from vo_firstGlobalLevel on cover the whole volume; a finer
// level is exact only inside its valid box (the owned box widened by what
// its kernel leaves of the ghost width), and is replaced by the first
// global level outside it. Serial rendering: vo_distributed is 0 and none of
// this runs.
uniform int vo_distributed;
uniform vec3 vo_ownedCorners[2]; // dataset coordinates of the owned extent's corners
uniform vec3 vo_wholeCorners[2];
uniform vec3 vo_wholeTextureCorners[2]; // the whole volume's texture: half a voxel wider
uniform int vo_firstGlobalLevel;
uniform vec3 vo_levelValidCorners[2 * VO_NUMBER_OF_LEVELS];

// The boxes in the brick's texture coordinates: the whole volume's points
// (where its rays start and end) and its texture (where serial sampling
// stops, vo_insideTexture of the whole volume's texture).
vec3 vo_wholeBox[2];
vec3 vo_wholeTextureBox[2];
vec3 vo_levelValidBox[2 * VO_NUMBER_OF_LEVELS];
// The serial ray's first sample, where a brick's ray starts on the whole
// volume's lattice of steps (before the brick's first sample where the ray
// enters the owned box through an interior face).
vec3 vo_serialRayStart = vec3(0.0);

float vo_pyramidOcclusion(vec3 q, float level, float t);

void vo_textureBox(vec3 a, vec3 b, out vec3 low, out vec3 high)
{
  vec3 ta = vo_texturePosition(a);
  vec3 tb = vo_texturePosition(b);
  low = min(ta, tb);
  high = max(ta, tb);
}

bool vo_insideBox(vec3 t, vec3 low, vec3 high)
{
  return all(greaterThanEqual(t, low)) && all(lessThanEqual(t, high));
}

// Where sampling may happen: the whole volume for a brick, else the texture.
bool vo_insideVolume(vec3 datasetPosition)
{
  vec3 t = vo_texturePosition(datasetPosition);
  return vo_distributed != 0 ? vo_insideBox(t, vo_wholeTextureBox[0], vo_wholeTextureBox[1])
                             : vo_insideTexture(t);
}

// The level to read at q: a local level outside its valid box (and the one
// above it, which blending reads) gives way to the first global level.
float vo_validLevel(vec3 q, float level)
{
  if (vo_distributed == 0 || level >= float(vo_firstGlobalLevel))
  {
    return level;
  }
  vec3 t = vo_texturePosition(q);
  int lower = int(floor(max(level, 0.0)));
  for (int i = lower; i <= lower + 1 && i < vo_firstGlobalLevel && i < VO_NUMBER_OF_LEVELS; ++i)
  {
    if (!vo_insideBox(t, vo_levelValidBox[2 * i], vo_levelValidBox[2 * i + 1]))
    {
      return float(vo_firstGlobalLevel);
    }
  }
  return level;
}

// The point whose direction from the eye VTK's lighting takes as the view
// direction (vtkVarianceOcclusionPass substitutes this for VTK's
// -g_dataPos): the mirror of the sample through the texture's origin. A
// brick mirrors through the whole volume's origin, as the serial texture
// does.
vec3 vo_lightingDataPosition()
{
  if (vo_distributed == 0)
  {
    return -g_dataPos;
  }
  return vo_texturePosition(2.0 * vo_wholeCorners[0] - vo_datasetPosition(g_dataPos));
}

// The ray parameters [enter, exit] of o + s d in a box (texture space).
vec2 vo_slab(vec3 o, vec3 d, vec3 low, vec3 high)
{
  vec3 inverse = 1.0 / mix(d, vec3(1e-20), lessThan(abs(d), vec3(1e-20)));
  vec3 a = (low - o) * inverse;
  vec3 b = (high - o) * inverse;
  vec3 near = min(a, b);
  vec3 far = max(a, b);
  return vec2(max(max(near.x, near.y), near.z), min(min(far.x, far.y), far.z));
}

// Hard shadows past the brick and its ghost layers (the stated rule): the
// march goes on through the first global level, one of its sigmas a step,
// and the point is shadowed where that level's estimate of the fraction
// above the isovalue reaches one half.
float vo_hardShadowBeyondBrick(vec3 q, vec3 toLight, float distance, float iso)
{
  if (vo_firstGlobalLevel >= VO_NUMBER_OF_LEVELS)
  {
    return 0.0;
  }
  float data = in_scalarsRange[0].x + iso * (in_scalarsRange[0].y - in_scalarsRange[0].x);
  float t = (data - vo_mapNormalization.x) * vo_mapNormalization.y;
  float sigma = vo_levelSigma[0];
  for (int i = 0; i < VO_NUMBER_OF_LEVELS; ++i)
  {
    sigma = i == vo_firstGlobalLevel ? vo_levelSigma[i] : sigma;
  }
  for (float d = 0.0; d < distance; d += sigma)
  {
    vec3 p = q + toLight * d;
    if (!vo_insideVolume(p))
    {
      break;
    }
    if (vo_pyramidOcclusion(p, float(vo_firstGlobalLevel), t) >= 0.5)
    {
      return 1.0;
    }
  }
  return 0.0;
}

// Moves the ray's start onto the whole volume's lattice inside the owned
// box, and ends it at the owned box's far side.
void vo_distributedRayStart()
{
  if (vo_distributed == 0)
  {
    return;
  }
  vo_textureBox(vo_wholeCorners[0], vo_wholeCorners[1], vo_wholeBox[0], vo_wholeBox[1]);
  vo_textureBox(vo_wholeTextureCorners[0], vo_wholeTextureCorners[1], vo_wholeTextureBox[0],
    vo_wholeTextureBox[1]);
  for (int i = 0; i < VO_NUMBER_OF_LEVELS; ++i)
  {
    vo_textureBox(vo_levelValidCorners[2 * i], vo_levelValidCorners[2 * i + 1],
      vo_levelValidBox[2 * i], vo_levelValidBox[2 * i + 1]);
  }
  vec3 ownedLow, ownedHigh;
  vo_textureBox(vo_ownedCorners[0], vo_ownedCorners[1], ownedLow, ownedHigh);
  vec3 o = g_dataPos;
  vec2 whole = vo_slab(o, g_dirStep, vo_wholeBox[0], vo_wholeBox[1]);
  vec2 owned = vo_slab(o, g_dirStep, ownedLow, ownedHigh);
  const float tie = 1e-3; // a sample on an interior face belongs to the far brick
  // VTK's first sample lies past the entry into its box by an offset (one
  // step without jittering, the pixel's jitter with it): the serial ray's
  // samples are whole.x + offset + j. A ray that starts inside the box (the
  // camera in the volume: the near plane) has the same origin in every
  // brick and keeps it.
  float offset = -vo_slab(o, g_dirStep, in_texMin[0], in_texMax[0]).x;
  float first = offset <= 1.0 + tie ? whole.x + offset : 0.0;
  float k = max(0.0, ceil(owned.x - first - tie));
  float start = first + k;
  float span = owned.y - start - tie;
  if (owned.x > owned.y || span < 0.0)
  {
    g_exit = true;
    return;
  }
  vo_serialRayStart = o + first * g_dirStep;
  g_dataPos = o + start * g_dirStep;
  g_terminatePointMax = min(g_terminatePointMax - start, span - 1.0);
  if (k > 0.0)
  {
    // The previous sample lies in the ghost layers.
    vec3 previous = g_dataPos - g_dirStep;
    vo_interval = vo_findInterval(vo_crossingValue(previous));
    vo_previousPosition = previous;
    vo_previousSampled = true;
  }
}
