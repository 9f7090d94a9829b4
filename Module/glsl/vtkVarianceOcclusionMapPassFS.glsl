// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
//VTK::System::Dec

// One pass of vtkVarianceOcclusionGPUMapBuilder, rendered into one z-slice
// (uniform slice) of a 3-D texture: either the halving prefilter of all
// three axes at once ([1 2 1]/4 of every second sample, edges clamped, the
// same nesting as the CPU loops: z innermost, then y, then x), or the
// separable blur along one axis with edges repeated. The source is an
// earlier pass (moments, interleaved in RGBA) or the scalars, which are
// normalised and raised to their moments as they are read.

//VTK::Output::Dec

// vtkOpenGLQuadHelper's vertex shader feeds texCoord and fails when the
// fragment shader lets it be optimised out; the texel comes from gl_FragCoord.
in vec2 texCoord;

uniform sampler3D source;
uniform int sourceIsScalars;
uniform float scalarShift;
uniform float scalarScale;
uniform int slice;
uniform int halving;
uniform int axis;
uniform int taps;
uniform float weights[VO_MAXIMUM_TAPS];
uniform int roundToHalf;

// v rounded to the nearest float16 value, ties to even, as the CPU map's
// glm::packHalf1x16: GL leaves the rounding of its own conversion to the
// implementation, and a conversion that truncates biases every moment by
// half an ulp, which the variance (m2 - m1^2) turns into visible occlusion.
// The result is exact in float16, so GL's conversion keeps it unchanged.
float nearestHalf(float v)
{
  float a = abs(v);
  if (a == 0.0)
  {
    return v;
  }
  int e = int(floor(log2(a)));
  // log2 may be off by an ulp next to powers of two: settle e exactly.
  if (exp2(float(e)) > a)
  {
    e -= 1;
  }
  else if (exp2(float(e + 1)) <= a)
  {
    e += 1;
  }
  // Subnormal halves keep the spacing of the smallest normal's exponent.
  float ulp = exp2(float(max(e, -14) - 10));
  return sign(v) * roundEven(a / ulp) * ulp;
}

vec4 fetchMoments(ivec3 p)
{
  if (sourceIsScalars != 0)
  {
    // Same float operations as the CPU's normaliser.
    float x = (texelFetch(source, p, 0).r - scalarShift) * scalarScale;
    float x2 = x * x;
    return vec4(x, x2, x2 * x, x2 * x2);
  }
  return texelFetch(source, p, 0);
}

void main()
{
  if (any(lessThan(texCoord, vec2(0.0))))
  {
    discard; // never: the quad's coordinates are in [0, 1]
  }
  ivec3 o = ivec3(ivec2(gl_FragCoord.xy), slice);
  ivec3 last = textureSize(source, 0) - ivec3(1);
  const float halvingWeights[3] = float[3](0.25, 0.5, 0.25);
  vec4 sum = vec4(0.0);
  if (halving != 0)
  {
    for (int tx = 0; tx < 3; ++tx)
    {
      vec4 ySum = vec4(0.0);
      for (int ty = 0; ty < 3; ++ty)
      {
        vec4 zSum = vec4(0.0);
        for (int tz = 0; tz < 3; ++tz)
        {
          ivec3 p = clamp(2 * o + ivec3(tx, ty, tz) - ivec3(1), ivec3(0), last);
          zSum += halvingWeights[tz] * fetchMoments(p);
        }
        ySum += halvingWeights[ty] * zSum;
      }
      sum += halvingWeights[tx] * ySum;
    }
  }
  else
  {
    int radius = taps / 2;
    for (int t = 0; t < taps; ++t)
    {
      ivec3 p = o;
      p[axis] = clamp(o[axis] + t - radius, 0, last[axis]);
      sum += weights[t] * fetchMoments(p);
    }
  }
  // Attachment 1, bound for half-float levels only, keeps the float values
  // that the next level halves.
  gl_FragData[0] = roundToHalf != 0
    ? vec4(nearestHalf(sum.x), nearestHalf(sum.y), nearestHalf(sum.z), nearestHalf(sum.w))
    : sum;
  gl_FragData[1] = sum;
}
