//VTK::VarianceOcclusion::Dec
// Declarations of the variance occlusion isosurface shading (Penner and
// Mitchell 2008). Inserted after VTK's own declarations; everything here is
// prefixed vo_. VO_NUMBER_OF_LEVELS is defined by the mapper.
uniform sampler3D vo_levels[VO_NUMBER_OF_LEVELS];
// Dataset coordinates to each level's texture coordinates: p * scale + offset.
uniform vec3 vo_levelScale[VO_NUMBER_OF_LEVELS];
uniform vec3 vo_levelOffset[VO_NUMBER_OF_LEVELS];
uniform float vo_levelSigma[VO_NUMBER_OF_LEVELS];
uniform sampler2D vo_colorTable;
uniform vec2 vo_colorRange;
uniform vec2 vo_mapNormalization; // map value = (data - x) * y
uniform int vo_numberOfIsovalues;
uniform float vo_isovalues[8]; // data units
uniform vec3 vo_cameraPosition;
uniform int vo_parallelProjection;
uniform vec3 vo_viewDirection;
uniform int vo_numberOfLights;
uniform vec3 vo_lightVector[6]; // position, or direction toward the light
uniform int vo_lightPositional[6];
uniform vec3 vo_lightDiffuse[6];
uniform vec3 vo_lightSpecular[6];
uniform vec4 vo_material; // ambient, diffuse, specular, specular power
uniform int vo_shade;
uniform int vo_refinementSteps;
uniform int vo_ambientOcclusion;
uniform float vo_occlusionStrength;
uniform int vo_occlusionLevels;
uniform float vo_offsetScale;
uniform int vo_combineMode;
uniform int vo_thresholdMode;
uniform float vo_thresholdValue;
uniform int vo_viewDependent;
uniform int vo_outputMode;
uniform float vo_halfVoxel;
uniform float vo_minimumVariance;
uniform float vo_momentBias;
uniform int vo_boundMode; // 0 Chebyshev (two moments), 1 Hamburger (four)
uniform int vo_shadowMode; // 0 none, 1 hard, 2 soft
uniform float vo_shadowStrength;
uniform float vo_lightSize;
uniform float vo_shadowStep; // dataset units
uniform float vo_shadowMaximumDistance;
uniform float vo_shadowStart;

mat4 vo_textureToDataset;
float vo_previousValue;
vec3 vo_previousPosition;
bool vo_hasPrevious;
bool vo_hitFound;
vec3 vo_hitPosition;
float vo_hitIsovalue;

void vo_initialize()
{
  vo_textureToDataset = inverse(ip_inverseTextureDataAdjusted);
  vo_hasPrevious = false;
  vo_hitFound = false;
}

// The scalar in data units: VTK stores it normalised over in_scalarsRange.
float vo_scalar(vec3 texturePosition)
{
  float normalized =
    texture(in_volume[0], texturePosition).r * in_volume_scale[0].r + in_volume_bias[0].r;
  return in_scalarsRange[0].x + (in_scalarsRange[0].y - in_scalarsRange[0].x) * normalized;
}

vec3 vo_datasetPosition(vec3 texturePosition)
{
  return (vo_textureToDataset * vec4(texturePosition, 1.0)).xyz;
}

vec3 vo_texturePosition(vec3 datasetPosition)
{
  return (ip_inverseTextureDataAdjusted * vec4(datasetPosition, 1.0)).xyz;
}

// Chebyshev's one-sided bound (eq. 12): the largest fraction of the
// distribution with moments m that can lie above t.
float vo_chebyshev(vec2 m, float t)
{
  float variance = max(m.y - m.x * m.x, vo_minimumVariance);
  float d = t - m.x;
  return t <= m.x ? 1.0 : variance / (variance + d * d);
}

// The sharp upper bound of P(x >= t) given E[x], E[x^2], E[x^3], E[x^4]
// (the Hamburger moment problem, as in moment shadow mapping): the
// distribution of three atoms, one at t, that has these moments puts the
// most mass at or above t of all distributions that do. It is exact for
// two or three materials, where Chebyshev's bound is exact only at t = d2.
float vo_hamburger(vec4 m, float t)
{
  // Mirror (y = 1 - x) so that occluders lie at or below z0, and bias toward
  // the moments of the uniform distribution to keep the Hankel matrix
  // invertible when the distribution has fewer than three atoms.
  vec4 b = vec4(1.0 - m.x, 1.0 - 2.0 * m.x + m.y, 1.0 - 3.0 * m.x + 3.0 * m.y - m.z,
    1.0 - 4.0 * m.x + 6.0 * m.y - 4.0 * m.z + m.w);
  b = mix(b, vec4(1.0 / 2.0, 1.0 / 3.0, 1.0 / 4.0, 1.0 / 5.0), vo_momentBias);
  float z0 = 1.0 - t;
  // Solve H c = (1, z0, z0^2), H = [1 b1 b2; b1 b2 b3; b2 b3 b4], by L D L^T.
  float d2 = b.y - b.x * b.x;
  float l32 = (b.z - b.x * b.y) / d2;
  float d3 = b.w - b.y * b.y - l32 * l32 * d2;
  float y2 = z0 - b.x;
  float y3 = z0 * z0 - b.y - l32 * y2;
  float c2 = y3 / d3;
  float c1 = y2 / d2 - l32 * c2;
  float c0 = 1.0 - b.x * c1 - b.y * c2;
  // The other two atoms: the roots of c0 + c1 z + c2 z^2.
  float centre = -0.5 * c1 / c2;
  float root = sqrt(max(centre * centre - c0 / c2, 0.0));
  float z1 = centre - root;
  float z2 = centre + root;
  // Their weights, from the first three moments (a Vandermonde system).
  float w0 = (b.y - b.x * (z1 + z2) + z1 * z2) / ((z0 - z1) * (z0 - z2));
  float w1 = (b.y - b.x * (z0 + z2) + z0 * z2) / ((z1 - z0) * (z1 - z2));
  float w2 = 1.0 - w0 - w1;
  float bound = w0 + (z1 < z0 ? w1 : 0.0) + (z2 < z0 ? w2 : 0.0);
  return clamp(bound, 0.0, 1.0);
}

float vo_bound(vec4 m, float t)
{
  return vo_boundMode == 1 ? vo_hamburger(m, t) : vo_chebyshev(m.xy, t);
}

// The bound on one level, sampled at p moved along n by the level's offset.
float vo_levelOcclusion(sampler3D levelTexture, int level, vec3 p, vec3 n, float t)
{
  vec3 q = p + n * (vo_offsetScale * vo_levelSigma[level]);
  return vo_bound(texture(levelTexture, q * vo_levelScale[level] + vo_levelOffset[level]), t);
}

// Occlusion at dataset point p, normal n, threshold t (map units). GLSL
// forbids indexing sampler arrays with a loop counter: the mapper writes one
// VO_LEVEL(i) line per level.
#define VO_LEVEL(i)                                                            \
  if (i < vo_occlusionLevels)                                                  \
  {                                                                            \
    float o = vo_levelOcclusion(vo_levels[i], i, p, n, t);                     \
    combined = vo_combineMode == 0 ? max(combined, o) : combined + o;          \
    ++used;                                                                    \
  }
float vo_occlusion(vec3 p, vec3 n, float t)
{
  float combined = 0.0;
  int used = 0;
  //VO::Levels
  return vo_combineMode == 0 ? combined : combined / float(max(used, 1));
}

// The bound on the level pyramid at a continuous level: the two nearest
// levels, blended, so that the footprint grows smoothly.
#define VO_BLEND_LEVEL(i)                                                      \
  if (i == lower || i == lower + 1)                                            \
  {                                                                            \
    float o = vo_bound(                                                        \
      texture(vo_levels[i], q * vo_levelScale[i] + vo_levelOffset[i]), t);     \
    result += (i == lower ? 1.0 - blend : blend) * o;                          \
  }
float vo_pyramidOcclusion(vec3 q, float level, float t)
{
  level = clamp(level, 0.0, float(VO_NUMBER_OF_LEVELS - 1));
  int lower = min(int(floor(level)), VO_NUMBER_OF_LEVELS - 1);
  float blend = level - float(lower);
  float result = 0.0;
  //VO::BlendLevels
  return result;
}

bool vo_insideTexture(vec3 texturePosition)
{
  return all(greaterThanEqual(texturePosition, vec3(0.0))) &&
    all(lessThanEqual(texturePosition, vec3(1.0)));
}

// Hard shadow: march from the origin (a voxel outside the surface) toward
// the light through the scalar field; any sample on the other side of the
// isovalue than the origin occludes.
float vo_hardShadow(vec3 origin, vec3 toLight, float distance, float iso)
{
  float side = vo_scalar(vo_texturePosition(origin)) - iso;
  for (float d = vo_shadowStep; d < distance; d += vo_shadowStep)
  {
    vec3 t = vo_texturePosition(origin + toLight * d);
    if (!vo_insideTexture(t))
    {
      break;
    }
    if ((vo_scalar(t) - iso) * side <= 0.0)
    {
      return 1.0;
    }
  }
  return 0.0;
}

// Soft shadow (section 4.3): one ray toward the light, four steps at a time;
// at each step Chebyshev's bound on the map, at a level whose footprint
// grows with the distance travelled as an area light's penumbra does. The
// strongest occlusion wins; the ray stops where it leaves the volume or is
// fully occluded.
float vo_softShadow(vec3 p, vec3 toLight, float distance, float t)
{
  float strongest = 0.0;
  float sigma0 = vo_levelSigma[0];
  for (float d = vo_shadowStart; d < distance; d += 4.0 * vo_shadowStep)
  {
    vec4 o = vec4(0.0);
    for (int k = 0; k < 4; ++k)
    {
      float dk = d + float(k) * vo_shadowStep;
      vec3 q = p + toLight * dk;
      if (dk < distance && vo_insideTexture(vo_texturePosition(q)))
      {
        // The penumbra of a light of size s at distance d is ~ s d wide.
        float level = log2(max(vo_lightSize * dk / sigma0, 1.0));
        o[k] = vo_pyramidOcclusion(q, level, t);
      }
    }
    strongest = max(strongest, max(max(o.x, o.y), max(o.z, o.w)));
    if (strongest >= 0.999 || !vo_insideTexture(vo_texturePosition(p + toLight * d)))
    {
      break;
    }
  }
  return strongest;
}

// Shades the isosurface crossed between texture positions a (value va) and b.
vec4 vo_shadeCrossing(vec3 a, float va, vec3 b, float iso)
{
  vec3 low = a;
  vec3 high = b;
  float side = va - iso;
  for (int s = 0; s < vo_refinementSteps; ++s)
  {
    vec3 middle = 0.5 * (low + high);
    if ((vo_scalar(middle) - iso) * side > 0.0)
    {
      low = middle;
    }
    else
    {
      high = middle;
    }
  }
  vec3 hit = 0.5 * (low + high);

  vec3 step = in_cellStep[0];
  vec3 gradient = vec3(
    vo_scalar(hit + vec3(step.x, 0.0, 0.0)) - vo_scalar(hit - vec3(step.x, 0.0, 0.0)),
    vo_scalar(hit + vec3(0.0, step.y, 0.0)) - vo_scalar(hit - vec3(0.0, step.y, 0.0)),
    vo_scalar(hit + vec3(0.0, 0.0, step.z)) - vo_scalar(hit - vec3(0.0, 0.0, step.z))) /
    (2.0 * in_cellSpacing[0]);
  vec3 p = vo_datasetPosition(hit);
  vec3 toEye = vo_parallelProjection == 1 ? -vo_viewDirection : normalize(vo_cameraPosition - p);
  // Outward: toward lower values, where the unoccluded space is.
  vec3 n = length(gradient) > 1e-12 ? -normalize(gradient) : toEye;

  float occlusion = 0.0;
  float threshold = 1.0;
  if (vo_ambientOcclusion == 1 || vo_shadowMode == 2)
  {
    if (vo_thresholdMode == 0)
    {
      // The paper's threshold: the value half a voxel under the surface.
      threshold = vo_scalar(vo_texturePosition(p - n * vo_halfVoxel));
      threshold = (threshold - vo_mapNormalization.x) * vo_mapNormalization.y;
    }
    else if (vo_thresholdMode == 1)
    {
      threshold = (iso - vo_mapNormalization.x) * vo_mapNormalization.y;
    }
    else
    {
      threshold = vo_thresholdValue;
    }
  }
  if (vo_ambientOcclusion == 1)
  {
    vec3 direction = vo_viewDependent == 1 ? normalize(n + toEye) : n;
    occlusion = vo_occlusion(p, direction, threshold);
  }

  // Each light's visibility scales its own diffuse and specular terms.
  float visibility[6];
  float meanVisibility = 0.0;
  for (int light = 0; light < vo_numberOfLights; ++light)
  {
    vec3 origin = p + n * (2.0 * vo_halfVoxel);
    vec3 toLight = vo_lightPositional[light] == 1 ? vo_lightVector[light] - origin
                                                  : vo_lightVector[light];
    float reach = vo_lightPositional[light] == 1 ? length(toLight) : 1e30;
    reach = vo_shadowMaximumDistance > 0.0 ? min(reach, vo_shadowMaximumDistance) : reach;
    toLight = normalize(toLight);
    float shadow = 0.0;
    if (vo_shadowMode == 1)
    {
      shadow = vo_hardShadow(origin, toLight, reach, iso);
    }
    else if (vo_shadowMode == 2)
    {
      shadow = vo_softShadow(origin, toLight, reach, threshold);
    }
    visibility[light] = 1.0 - vo_shadowStrength * shadow;
    meanVisibility += visibility[light];
  }
  meanVisibility /= float(max(vo_numberOfLights, 1));
  if (vo_outputMode == 2)
  {
    return vec4(vec3(meanVisibility), 1.0);
  }

  if (vo_outputMode == 1)
  {
    return vec4(vec3(1.0 - occlusion), 1.0);
  }
  float u = (iso - vo_colorRange.x) / max(vo_colorRange.y - vo_colorRange.x, 1e-30);
  vec3 color = texture(vo_colorTable, vec2(clamp(u, 0.0, 1.0), 0.5)).rgb;
  float ambientLight = 1.0 - vo_occlusionStrength * occlusion;
  if (vo_shade == 0)
  {
    return vec4(color * ambientLight, 1.0);
  }
  // Two-sided lighting: light the side that faces the viewer.
  vec3 facing = dot(n, toEye) < 0.0 ? -n : n;
  vec3 result = vo_material.x * ambientLight * color;
  for (int light = 0; light < vo_numberOfLights; ++light)
  {
    vec3 toLight = vo_lightPositional[light] == 1 ? normalize(vo_lightVector[light] - p)
                                                  : vo_lightVector[light];
    float nDotL = dot(facing, toLight);
    if (nDotL > 0.0)
    {
      result +=
        visibility[light] * vo_material.y * ambientLight * nDotL * color * vo_lightDiffuse[light];
      float nDotH = max(dot(facing, normalize(toLight + toEye)), 0.0);
      result +=
        visibility[light] * vo_material.z * pow(nDotH, vo_material.w) * vo_lightSpecular[light];
    }
  }
  return vec4(clamp(result, 0.0, 1.0), 1.0);
}

// After the ray loop: shade the crossing the loop found, if any.
void vo_finish()
{
  if (vo_hitFound)
  {
    g_fragColor =
      vo_shadeCrossing(vo_previousPosition, vo_previousValue, vo_hitPosition, vo_hitIsovalue);
  }
}
