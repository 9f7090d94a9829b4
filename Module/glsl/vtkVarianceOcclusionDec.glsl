//VTK::VarianceOcclusion::Dec
// Declarations of the variance occlusion isosurface shading (Penner and
// Mitchell 2008), inserted after VTK's own declarations, so that VTK's
// computeOpacity, computeColor and computeLighting are in scope. Everything
// here is prefixed vo_. The VO_ constants are defined by
// vtkVarianceOcclusionFrameUniforms from its C++ constants.
uniform sampler3D vo_levels[VO_NUMBER_OF_LEVELS];
// Dataset coordinates to each level's texture coordinates.
uniform mat4 vo_levelMatrix[VO_NUMBER_OF_LEVELS];
uniform float vo_levelSigma[VO_NUMBER_OF_LEVELS];
// Index-axis gradients to dataset axes: the image's direction matrix.
uniform mat3 vo_indexToDataset;
uniform sampler2D vo_colorTable;
uniform vec2 vo_colorRange;
uniform vec2 vo_mapNormalization; // map value = (data - x) * y
uniform int vo_numberOfIsovalues;
uniform float vo_isovalues[VO_MAXIMUM_ISOVALUES]; // data units, ascending
uniform vec3 vo_cameraPosition;
uniform int vo_parallelProjection;
uniform vec3 vo_viewDirection;
uniform int vo_numberOfLights;
uniform vec3 vo_lightVector[VO_MAXIMUM_LIGHTS]; // position, or direction toward the light
uniform int vo_lightPositional[VO_MAXIMUM_LIGHTS];
uniform float vo_lightLuminance[VO_MAXIMUM_LIGHTS];
uniform vec3 vo_lightAttenuation[VO_MAXIMUM_LIGHTS];
uniform vec3 vo_lightAxis[VO_MAXIMUM_LIGHTS]; // spot axis, from the light
uniform float vo_lightConeCosine[VO_MAXIMUM_LIGHTS]; // -2: not a spot
uniform float vo_lightExponent[VO_MAXIMUM_LIGHTS];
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
uniform vec3 vo_inverseSpacing; // 1 / the input's spacing, along its index axes
uniform float vo_minimumVariance;
uniform float vo_momentBias;
uniform float vo_varianceNoise; // relative rounding noise of the stored E[x^2]
uniform int vo_boundMode;
uniform int vo_shadowMode;
uniform float vo_shadowStrength;
uniform float vo_lightSize;
uniform float vo_shadowStep; // dataset units
uniform float vo_shadowMaximumDistance;
uniform float vo_shadowStart;
uniform int vo_shadowMaximumSteps; // a cap computed on the CPU from the volume's extent
// What cropping and clipping planes cut away, in dataset coordinates.
uniform int vo_respectCuts;
uniform int vo_cropping;
uniform float vo_croppingPlanes[6];
uniform int vo_croppingFlags;
uniform int vo_numberOfClipPlanes;
uniform vec4 vo_clipPlanes[VO_MAXIMUM_CLIP_PLANES]; // kept where dot(xyz, p) + w >= 0

mat4 vo_textureToDataset;
int vo_interval;
vec3 vo_previousPosition;
bool vo_previousSampled;
bool vo_hitFound;
vec3 vo_hitPosition;
vec3 vo_hitPrevious;
bool vo_hitBracketed;
int vo_hitIsovalue;

// VTK's opacity and color functions take a component for independent
// components and none otherwise.
// VO_CROSSING_COMPONENT is the component VTK tests the isovalues on,
// VO_MAP_COMPONENT the one the map was built from.
#if VO_INDEPENDENT_COMPONENTS
#define VO_COMPUTE_OPACITY(s) computeOpacity(s, VO_CROSSING_COMPONENT)
#define VO_COMPUTE_COLOR(s, a) computeColor(s, a, VO_CROSSING_COMPONENT)
#define VO_LIGHTING_COMPONENT VO_CROSSING_COMPONENT
#else
#define VO_COMPUTE_OPACITY(s) computeOpacity(s)
#define VO_COMPUTE_COLOR(s, a) computeColor(s, a)
#define VO_LIGHTING_COMPONENT 0
#endif

// The sample as VTK's isosurface reads it: normalised over
// in_scalarsRange[0], as VTK normalises the isovalues.
float vo_crossingValue(vec3 texturePosition)
{
  vec4 s = texture(in_volume[0], texturePosition);
  return s[VO_CROSSING_COMPONENT] * in_volume_scale[0][VO_CROSSING_COMPONENT] +
    in_volume_bias[0][VO_CROSSING_COMPONENT];
}

// The map's component in data units.
float vo_scalar(vec3 texturePosition)
{
  vec4 s = texture(in_volume[0], texturePosition);
  float normalized =
    s[VO_MAP_COMPONENT] * in_volume_scale[0][VO_MAP_COMPONENT] + in_volume_bias[0][VO_MAP_COMPONENT];
  vec2 range = in_scalarsRange[VO_MAP_COMPONENT];
  return range.x + (range.y - range.x) * normalized;
}

vec3 vo_datasetPosition(vec3 texturePosition)
{
  return (vo_textureToDataset * vec4(texturePosition, 1.0)).xyz;
}

vec3 vo_texturePosition(vec3 datasetPosition)
{
  return (ip_inverseTextureDataAdjusted * vec4(datasetPosition, 1.0)).xyz;
}

bool vo_insideTexture(vec3 texturePosition)
{
  return all(greaterThanEqual(texturePosition, vec3(0.0))) &&
    all(lessThanEqual(texturePosition, vec3(1.0)));
}

// Bound i of the isovalue intervals, as VTK's l_normValues: -inf, the
// normalised isovalues, +inf. Computed from the uniforms: a local array
// indexed by a variable is slow on software GL.
float vo_isoBound(int i)
{
  return i <= 0 ? -1e20
                : (i > vo_numberOfIsovalues
                      ? 1e20
                      : (vo_isovalues[i - 1] - in_scalarsRange[0].x) /
                          (in_scalarsRange[0].y - in_scalarsRange[0].x));
}

// VTK's isovalue search (findIsoSurfaceIndex), on our bounds.
int vo_findInterval(float value)
{
  int index = vo_numberOfIsovalues >> 1;
  while (value > vo_isoBound(index))
  {
    ++index;
  }
  while (value < vo_isoBound(index))
  {
    --index;
  }
  return index;
}

void vo_initialize()
{
  vo_textureToDataset = inverse(ip_inverseTextureDataAdjusted);
  vo_interval = 0;
  vo_previousSampled = false;
  vo_hitFound = false;
}

//------------------------------------------------------------------------------
// Estimators of the occluding fraction from a level's moments.

// The estimators are in vtkVarianceOcclusionBounds.glsl, shared with the
// tests' C++ oracle.
float vo_bound(vec4 m, float t)
{
  return vo_boundMode == VO_BOUND_HAMBURGER
    ? vo_hamburgerBound(m, t, vo_momentBias)
    : vo_chebyshevBound(m.xy, t, vo_minimumVariance, vo_varianceNoise);
}

vec4 vo_levelMoments(sampler3D levelTexture, int level, vec3 p)
{
  return texture(levelTexture, (vo_levelMatrix[level] * vec4(p, 1.0)).xyz);
}

//------------------------------------------------------------------------------
// Ambient occlusion: the bound on each level, sampled at p moved along n by
// the level's offset. GLSL forbids indexing sampler arrays with a loop
// counter: the mapper writes one VO_LEVEL(i) line per level.
#define VO_LEVEL(i)                                                                                \
  if (i < vo_occlusionLevels)                                                                      \
  {                                                                                                \
    vec3 q = p + n * (vo_offsetScale * vo_levelSigma[i]);                                          \
    float o = vo_bound(vo_levelMoments(vo_levels[i], i, q), t);                                    \
    combined = vo_combineMode == VO_COMBINE_MAXIMUM ? max(combined, o) : combined + o;             \
    ++used;                                                                                        \
  }
float vo_occlusion(vec3 p, vec3 n, float t)
{
  float combined = 0.0;
  int used = 0;
  //VO::Levels
  return vo_combineMode == VO_COMBINE_MAXIMUM ? combined : combined / float(max(used, 1));
}

// The bound on the level pyramid at a continuous level: the two nearest
// levels, blended, so that the footprint grows smoothly.
#define VO_BLEND_LEVEL(i)                                                                          \
  if (i == lower || i == lower + 1)                                                                \
  {                                                                                                \
    float o = vo_bound(vo_levelMoments(vo_levels[i], i, q), t);                                    \
    result += (i == lower ? 1.0 - blend : blend) * o;                                              \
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

//------------------------------------------------------------------------------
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

//------------------------------------------------------------------------------
// Shadows. Both marches stop after vo_shadowMaximumSteps steps, a bound the
// mapper computes from the volume's extent and the step.

// Hard shadow: march from the origin (outside the surface) toward the light
// through the field VTK tests the isovalues on; any visible sample on the
// other side of the isovalue than the origin occludes.
float vo_hardShadow(vec3 origin, vec3 toLight, float distance, float iso)
{
  float side = vo_crossingValue(vo_texturePosition(origin)) - iso;
  float d = vo_shadowStep;
  for (int s = 0; s < vo_shadowMaximumSteps && d < distance; ++s, d += vo_shadowStep)
  {
    vec3 q = origin + toLight * d;
    vec3 t = vo_texturePosition(q);
    if (!vo_insideTexture(t))
    {
      break;
    }
    if ((vo_crossingValue(t) - iso) * side <= 0.0 && vo_visible(q))
    {
      return 1.0;
    }
  }
  return 0.0;
}

// Soft shadow (section 4.3): one ray toward the light, four steps at a time;
// at each step the bound on the map, at a level whose footprint grows with
// the distance travelled as an area light's penumbra does. The strongest
// occlusion wins; the ray stops where it leaves the volume or is fully
// occluded.
float vo_softShadow(vec3 p, vec3 toLight, float distance, float t)
{
  float strongest = 0.0;
  float sigma0 = vo_levelSigma[0];
  float d = vo_shadowStart;
  for (int s = 0; s < vo_shadowMaximumSteps && d < distance; s += 4, d += 4.0 * vo_shadowStep)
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

//------------------------------------------------------------------------------
// Shading of one crossing, in named steps.

// Step 1: the hit. Bisection between the samples around the crossing; with
// no steps, or when the sample before lay in skipped (cropped) space, the
// sample after the crossing, which is VTK's own rule.
vec3 vo_refineCrossing(vec3 before, vec3 after, bool bracketed, float iso)
{
  if (vo_refinementSteps == 0 || !bracketed)
  {
    return after;
  }
  vec3 low = before;
  vec3 high = after;
  float side = vo_crossingValue(before) - iso;
  for (int s = 0; s < vo_refinementSteps; ++s)
  {
    vec3 middle = 0.5 * (low + high);
    if ((vo_crossingValue(middle) - iso) * side > 0.0)
    {
      low = middle;
    }
    else
    {
      high = middle;
    }
  }
  return 0.5 * (low + high);
}

// Step 2: the outward normal of the map's field, in dataset coordinates
// (toward lower values, where the unoccluded space is).
vec3 vo_outwardNormal(vec3 hit, vec3 fallback)
{
  vec3 step = in_cellStep[0];
  vec3 gradient = vec3(
    vo_scalar(hit + vec3(step.x, 0.0, 0.0)) - vo_scalar(hit - vec3(step.x, 0.0, 0.0)),
    vo_scalar(hit + vec3(0.0, step.y, 0.0)) - vo_scalar(hit - vec3(0.0, step.y, 0.0)),
    vo_scalar(hit + vec3(0.0, 0.0, step.z)) - vo_scalar(hit - vec3(0.0, 0.0, step.z))) /
    (2.0 * abs(in_cellSpacing[0]));
  gradient = vo_indexToDataset * gradient;
  return length(gradient) > 1e-12 ? -normalize(gradient) : fallback;
}

// Half a voxel along dataset direction n: the distance along n that moves
// half a voxel in index space (half the spacing when it is isotropic; on a
// thin anisotropic volume, half its thin spacing along a normal across it).
float vo_halfVoxelAlong(vec3 n)
{
  return 0.5 / max(length((transpose(vo_indexToDataset) * n) * vo_inverseSpacing), 1e-30);
}

// Step 3: the threshold a neighbourhood value must exceed to occlude, in
// map units.
float vo_occlusionThreshold(vec3 p, vec3 n, float iso)
{
  if (vo_thresholdMode == VO_THRESHOLD_HALF_VOXEL_BELOW)
  {
    // The paper's threshold: the value half a voxel under the surface.
    return (vo_scalar(vo_texturePosition(p - n * vo_halfVoxelAlong(n))) - vo_mapNormalization.x) *
      vo_mapNormalization.y;
  }
  if (vo_thresholdMode == VO_THRESHOLD_ISOVALUE)
  {
    return (iso - vo_mapNormalization.x) * vo_mapNormalization.y;
  }
  return vo_thresholdValue;
}

// Step 4: how much a light's direct term counts at p, the weight of its
// visibility when several lights share VTK's lighting result: its
// luminance, cosine, attenuation and spot cone.
float vo_lightWeight(int light, vec3 p, vec3 facing, vec3 toLight)
{
  float weight = vo_lightLuminance[light] * max(dot(facing, toLight), 0.0);
  if (vo_lightPositional[light] == 1)
  {
    float distance = length(vo_lightVector[light] - p);
    vec3 a = vo_lightAttenuation[light];
    weight /= max(a.x + a.y * distance + a.z * distance * distance, 1e-30);
    float coneDot = dot(-toLight, vo_lightAxis[light]);
    if (vo_lightConeCosine[light] > -1.5)
    {
      weight *= coneDot >= vo_lightConeCosine[light] ? pow(coneDot, vo_lightExponent[light]) : 0.0;
    }
  }
  return weight;
}

// Step 5: the lights' visibility, 1 where unshadowed, weighted by what each
// light contributes.
float vo_visibility(vec3 p, vec3 n, vec3 facing, float iso, float threshold,
  out float meanVisibility)
{
  float weighted = 0.0;
  float weights = 0.0;
  meanVisibility = 0.0;
  for (int light = 0; light < vo_numberOfLights; ++light)
  {
    vec3 origin = p + n * (2.0 * vo_halfVoxelAlong(n));
    vec3 toLight = vo_lightPositional[light] == 1 ? vo_lightVector[light] - origin
                                                  : vo_lightVector[light];
    float reach = vo_lightPositional[light] == 1 ? length(toLight) : 1e30;
    reach = vo_shadowMaximumDistance > 0.0 ? min(reach, vo_shadowMaximumDistance) : reach;
    toLight = normalize(toLight);
    float shadow = 0.0;
    if (vo_shadowMode == VO_SHADOW_HARD)
    {
      shadow = vo_hardShadow(origin, toLight, reach, iso);
    }
    else if (vo_shadowMode == VO_SHADOW_SOFT)
    {
      shadow = vo_softShadow(origin, toLight, reach, threshold);
    }
    float visibility = 1.0 - vo_shadowStrength * shadow;
    float weight = vo_lightWeight(light, p, facing, toLight);
    weighted += weight * visibility;
    weights += weight;
    meanVisibility += visibility;
  }
  meanVisibility /= float(max(vo_numberOfLights, 1));
  return weights > 0.0 ? weighted / weights : meanVisibility;
}

// Step 6: VTK's own lighting of the hit, split into the ambient, diffuse and
// specular terms that occlusion and shadows attenuate. computeLighting is
// affine in the color: with the color zeroed only the light-colored ambient
// (VTK's model for more than a headlight) and the specular remain.
vec4 vo_attenuatedLighting(vec4 scalar, float opacity, float ambientLight, float visibility)
{
  vec4 lit = VO_COMPUTE_COLOR(scalar, opacity);
  if (vo_shade == 0)
  {
    return vec4(ambientLight * lit.rgb, lit.a);
  }
  vec3 withoutColor =
    clamp(computeLighting(vec4(vec3(0.0), opacity), VO_LIGHTING_COMPONENT, 0.0).rgb, 0.0, 1.0);
#if VO_LIGHT_AMBIENT_FROM_LIGHTS
  vec3 lightAmbient = vec3(0.0);
  for (int light = 0; light < in_numberOfLights; ++light)
  {
    lightAmbient += in_lightAmbientColor[light];
  }
  vec3 ambient = min(in_ambient[VO_LIGHTING_COMPONENT] * lightAmbient, withoutColor);
  vec3 diffuse = lit.rgb - withoutColor;
#else
  float u = (vo_isovalues[vo_hitIsovalue] - vo_colorRange.x) /
    max(vo_colorRange.y - vo_colorRange.x, 1e-30);
  vec3 color = texture(vo_colorTable, vec2(clamp(u, 0.0, 1.0), 0.5)).rgb;
  vec3 ambient = min(in_ambient[VO_LIGHTING_COMPONENT] * color, lit.rgb - withoutColor);
  vec3 diffuse = lit.rgb - withoutColor - ambient;
#endif
  vec3 specular = withoutColor - (VO_LIGHT_AMBIENT_FROM_LIGHTS == 1 ? ambient : vec3(0.0));
  vec3 result = ambientLight * ambient + visibility * (ambientLight * diffuse + specular);
  return vec4(clamp(result, 0.0, 1.0), lit.a);
}

// The shaded crossing of isovalue index iso between texture positions
// before and after, as VTK composites it (color not yet premultiplied).
vec4 vo_shadeCrossing(vec3 before, vec3 after, bool bracketed, int iso)
{
  float normalizedIso = vo_isoBound(iso + 1);
  vec4 scalar = vec4(normalizedIso);
  float opacity = VO_COMPUTE_OPACITY(scalar);
  vo_hitIsovalue = iso;

  vec3 hit = vo_refineCrossing(before, after, bracketed, normalizedIso);
  vec3 p = vo_datasetPosition(hit);
  vec3 toEye = vo_parallelProjection == 1 ? -vo_viewDirection : normalize(vo_cameraPosition - p);
  vec3 n = vo_outwardNormal(hit, toEye);
  vec3 facing = dot(n, toEye) < 0.0 ? -n : n;

  float threshold = 1.0;
  if (vo_ambientOcclusion == 1 || vo_shadowMode == VO_SHADOW_SOFT)
  {
    threshold = vo_occlusionThreshold(p, n, vo_isovalues[iso]);
  }
  float occlusion = 0.0;
  if (vo_ambientOcclusion == 1)
  {
    occlusion = vo_occlusion(p, vo_viewDependent == 1 ? normalize(n + toEye) : n, threshold);
  }
  float meanVisibility = 1.0;
  float visibility = 1.0;
  if (vo_shadowMode != VO_SHADOW_NONE && vo_shade == 1)
  {
    visibility = vo_visibility(p, n, facing, normalizedIso, threshold, meanVisibility);
  }

  // VTK's color and lighting functions read the global sample position.
  vec3 samplePosition = g_dataPos;
  g_dataPos = hit;
  vec4 color = vo_attenuatedLighting(scalar, opacity, 1.0 - vo_occlusionStrength * occlusion,
    visibility);
  g_dataPos = samplePosition;

  if (vo_outputMode == VO_OUTPUT_OCCLUSION_ONLY)
  {
    return vec4(vec3(1.0 - occlusion), color.a);
  }
  if (vo_outputMode == VO_OUTPUT_SHADOW_ONLY)
  {
    return vec4(vec3(meanVisibility), color.a);
  }
  return color;
}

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
void vo_crossing(int iso)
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
    vo_composite(vo_shadeCrossing(vo_previousPosition, g_dataPos, vo_previousSampled, iso));
    return;
  }
#endif
  vo_hitFound = true;
  vo_hitIsovalue = iso;
  vo_hitPosition = g_dataPos;
  vo_hitPrevious = vo_previousPosition;
  vo_hitBracketed = vo_previousSampled;
  g_exit = true;
}

// After the ray loop: shade the crossing that ended the ray, if any.
void vo_finish()
{
  if (vo_hitFound)
  {
    vo_composite(vo_shadeCrossing(vo_hitPrevious, vo_hitPosition, vo_hitBracketed, vo_hitIsovalue));
    vo_hitFound = false;
  }
}
