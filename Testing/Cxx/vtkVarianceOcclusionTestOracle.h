// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkVarianceOcclusionTestOracle.h
 * @brief CPU versions of the mapper's GLSL, written with glm to read like
 * it, for pixel-by-pixel oracles: trilinear sampling of the scalar field and
 * of the map levels (clamped like the GPU's textures), Chebyshev's bound,
 * hard and soft shadow marches.
 */
#ifndef vtkVarianceOcclusionTestOracle_h
#define vtkVarianceOcclusionTestOracle_h

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkVarianceOcclusionMap.h"

#include <glm/glm.hpp>

#include <cmath>

// The shader's estimators and cone geometry, compiled as C++.
#include "vtkVarianceOcclusionShaderFunctions.h"

namespace vtkVarianceOcclusionTest
{
/// Trilinear interpolation of components [0, count) of a point array of an
/// image at world point q (voxel centres at texture coordinates
/// (i + 0.5) / n on the GPU): clamped to the image bounds like the volume's
/// texture, or, with border, reading 0 past them like the map's levels.
inline glm::dvec4 Trilinear4(
  vtkImageData* image, vtkDataArray* array, const glm::dvec3& q, int count, bool border = false)
{
  double origin[3], spacing[3];
  int dims[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  image->GetDimensions(dims);
  const glm::dvec3 last(dims[0] - 1, dims[1] - 1, dims[2] - 1);
  glm::dvec3 index = (q - glm::dvec3(origin[0], origin[1], origin[2])) /
    glm::dvec3(spacing[0], spacing[1], spacing[2]);
  index = border ? glm::clamp(index, glm::dvec3(-2.0), last + 2.0)
                 : glm::clamp(index, glm::dvec3(0.0), last);
  const glm::ivec3 low = glm::ivec3(glm::floor(index));
  const glm::dvec3 f = index - glm::dvec3(low);
  glm::dvec4 sum(0.0);
  for (int corner = 0; corner < 8; ++corner)
  {
    const glm::ivec3 offset(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
    const glm::ivec3 unclamped = low + offset;
    if (border &&
      (glm::any(glm::lessThan(unclamped, glm::ivec3(0))) ||
        glm::any(glm::greaterThan(unclamped, glm::ivec3(last)))))
    {
      continue;
    }
    const glm::ivec3 v = glm::min(unclamped, glm::ivec3(last));
    const glm::dvec3 w = glm::mix(glm::dvec3(1.0) - f, f, glm::dvec3(offset));
    const vtkIdType id = (static_cast<vtkIdType>(v.z) * dims[1] + v.y) * dims[0] + v.x;
    const double weight = w.x * w.y * w.z;
    for (int c = 0; c < count; ++c)
    {
      sum[c] += weight * array->GetComponent(id, c);
    }
  }
  return sum;
}

inline glm::dvec2 Trilinear(
  vtkImageData* image, vtkDataArray* array, const glm::dvec3& q, int count, bool border = false)
{
  return glm::dvec2(Trilinear4(image, array, q, count, border));
}

/// vo_scalar: the field in data units.
inline double Scalar(vtkImageData* volume, const glm::dvec3& q)
{
  return Trilinear(volume, volume->GetPointData()->GetScalars(), q, 1).x;
}

/// The moments of a map level at q.
inline glm::vec2 SampleLevel(vtkImageData* level, const glm::dvec3& q)
{
  return glm::vec2(Trilinear(level, level->GetPointData()->GetArray("Moments"), q, 2, true));
}

/// All four moments of a map level of four moments at q.
inline glm::vec4 SampleLevel4(vtkImageData* level, const glm::dvec3& q)
{
  return glm::vec4(Trilinear4(level, level->GetPointData()->GetArray("Moments"), q, 4, true));
}

/// vo_hamburgerBound, the shipped GLSL compiled as C++.
inline float Hamburger(glm::vec4 m, float t, float bias = 2e-5f)
{
  return vtkVarianceOcclusionGLSL::vo_hamburgerBound(m, t, bias);
}

/// vo_chebyshevBound with the mapper's float32 floor and noise.
inline float Chebyshev(glm::vec2 m, float t, float noise = 3.0f * 5.9604645e-8f)
{
  return vtkVarianceOcclusionGLSL::vo_chebyshevBound(m, t, 1e-6f, noise);
}

inline bool InsideBounds(vtkImageData* volume, const glm::dvec3& q)
{
  double bounds[6];
  volume->GetBounds(bounds);
  // The GPU's texture box reaches half a voxel past the outer samples.
  double spacing[3];
  volume->GetSpacing(spacing);
  for (int a = 0; a < 3; ++a)
  {
    if (q[a] < bounds[2 * a] - 0.5 * spacing[a] || q[a] > bounds[2 * a + 1] + 0.5 * spacing[a])
    {
      return false;
    }
  }
  return true;
}

/// vo_hardShadow: 1 when the ray from origin toward the light crosses the
/// isovalue before leaving the volume.
inline double HardShadow(vtkImageData* volume, const glm::dvec3& origin, const glm::dvec3& toLight,
  double step, double iso)
{
  const double side = Scalar(volume, origin) - iso;
  for (double d = step; d < 1e30; d += step)
  {
    const glm::dvec3 q = origin + toLight * d;
    if (!InsideBounds(volume, q))
    {
      return 0.0;
    }
    if ((Scalar(volume, q) - iso) * side <= 0.0)
    {
      return 1.0;
    }
  }
  return 0.0;
}

/// vo_pyramidOcclusion: the bound on the two nearest levels' blended
/// moments at a continuous level.
inline float PyramidOcclusion(
  vtkVarianceOcclusionMap* map, const glm::dvec3& q, float level, float t)
{
  const int levels = map->GetNumberOfBuiltLevels();
  level = glm::clamp(level, 0.0f, float(levels - 1));
  const int lower = glm::min(int(std::floor(level)), levels - 1);
  const float blend = level - float(lower);
  glm::vec2 moments = (1.0f - blend) * SampleLevel(map->GetLevel(lower), q);
  if (lower + 1 < levels)
  {
    moments += blend * SampleLevel(map->GetLevel(lower + 1), q);
  }
  return Chebyshev(moments, t);
}

/// vo_softShadow, four steps at a time like the GLSL, each step the larger
/// of the shadow step and the penumbra's footprint, lightSize d, the
/// footprint at most the coarsest level's sigma.
inline float SoftShadow(vtkImageData* volume, vtkVarianceOcclusionMap* map,
  const glm::dvec3& origin, const glm::dvec3& toLight, float step, float lightSize, float t)
{
  const float sigma0 = static_cast<float>(map->GetLevelSigma(0));
  const float widest = static_cast<float>(map->GetLevelSigma(map->GetNumberOfBuiltLevels() - 1));
  float strongest = 0.0f;
  float d = 2.0f * sigma0;
  while (true)
  {
    float dk = d;
    for (int k = 0; k < 4; ++k)
    {
      const glm::dvec3 q = origin + toLight * double(dk);
      if (InsideBounds(volume, q))
      {
        const float level = std::log2(glm::max(lightSize * dk / sigma0, 1.0f));
        strongest = glm::max(strongest, PyramidOcclusion(map, q, level, t));
      }
      dk += glm::max(step, glm::min(lightSize * dk, widest));
    }
    if (strongest >= 0.999f || !InsideBounds(volume, origin + toLight * double(d)))
    {
      break;
    }
    d = dk;
  }
  return strongest;
}
} // namespace vtkVarianceOcclusionTest

#endif
