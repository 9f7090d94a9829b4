// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkVarianceOcclusionTestMapReference.h
 * @brief Test helper: a brute-force reference of the variance occlusion map.
 *
 * Written independently of the fast separable path: moments in double
 * precision and direct (non-separable) 3-D convolutions with clamped borders.
 * It shares only the 1-D kernel weights, which the tests check on their own
 * (sum, variance, the doubling of the footprint).
 */
#ifndef vtkVarianceOcclusionTestMapReference_h
#define vtkVarianceOcclusionTestMapReference_h

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionTestCompare.h"

#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace vtkVarianceOcclusionTest
{
struct Volume
{
  int Dims[3] = { 0, 0, 0 };
  int Channels = 0;
  std::vector<double> Data; // interleaved: (voxel * Channels + channel)

  double& At(int i, int j, int k, int c)
  {
    return this
      ->Data[((static_cast<size_t>(k) * this->Dims[1] + j) * this->Dims[0] + i) * this->Channels +
        c];
  }
};

inline int Clamp(int v, int n)
{
  return std::min(n - 1, std::max(0, v));
}

/// out(i) = sum_t kx ky kz * in(clamp(stride * i + t - r)), with 3-D loops.
inline Volume Convolve(Volume& in, const std::vector<double> kernels[3], int stride)
{
  Volume out;
  out.Channels = in.Channels;
  for (int a = 0; a < 3; ++a)
  {
    out.Dims[a] = stride == 1 ? in.Dims[a] : (in.Dims[a] - 1) / stride + 1;
  }
  out.Data.assign(static_cast<size_t>(out.Dims[0]) * out.Dims[1] * out.Dims[2] * out.Channels, 0.0);
  const int rx = static_cast<int>(kernels[0].size() / 2),
            ry = static_cast<int>(kernels[1].size() / 2),
            rz = static_cast<int>(kernels[2].size() / 2);
  for (int k = 0; k < out.Dims[2]; ++k)
    for (int j = 0; j < out.Dims[1]; ++j)
      for (int i = 0; i < out.Dims[0]; ++i)
        for (int c = 0; c < out.Channels; ++c)
        {
          double sum = 0.0;
          for (int tz = -rz; tz <= rz; ++tz)
            for (int ty = -ry; ty <= ry; ++ty)
              for (int tx = -rx; tx <= rx; ++tx)
              {
                const double w = kernels[0][tx + rx] * kernels[1][ty + ry] * kernels[2][tz + rz];
                sum += w *
                  in.At(Clamp(stride * i + tx, in.Dims[0]), Clamp(stride * j + ty, in.Dims[1]),
                    Clamp(stride * k + tz, in.Dims[2]), c);
              }
          out.At(i, j, k, c) = sum;
        }
  return out;
}

inline Volume Halve(Volume& in)
{
  const std::vector<double> prefilter[3] = { { 0.25, 0.5, 0.25 }, { 0.25, 0.5, 0.25 },
    { 0.25, 0.5, 0.25 } };
  return Convolve(in, prefilter, 2);
}

/// Blurred levels of an arbitrary double volume (for example an indicator),
/// with the kernels and halvings of `map`, which must have been updated (or
/// planned, PlanBuild) on an image of the same dimensions. Every channel is
/// blurred alike; nothing is normalised.
inline std::vector<Volume> BlurLikeMap(const Volume& input, vtkVarianceOcclusionMap* map)
{
  Volume volume = input;
  for (int s = 0; s < map->GetStartLevel(); ++s)
  {
    volume = Halve(volume);
  }
  std::vector<Volume> levels;
  for (int level = 0; level < map->GetNumberOfPlannedLevels(); ++level)
  {
    if (level > 0)
    {
      volume = Halve(levels.back());
    }
    std::vector<double> kernels[3];
    for (int a = 0; a < 3; ++a)
    {
      double weights[256];
      const int n = map->GetLevelKernel(level, a, weights, 256);
      kernels[a].assign(weights, weights + std::min(n, 256));
    }
    levels.push_back(Convolve(volume, kernels, 1));
  }
  return levels;
}

/// The reference levels of `map` (which must have been updated) for `image`.
inline std::vector<Volume> ReferenceLevels(vtkImageData* image, vtkVarianceOcclusionMap* map)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const int component = map->GetInputComponent();
  const int moments = map->GetNumberOfMoments();
  double low = VTK_DOUBLE_MAX, high = -VTK_DOUBLE_MAX;
  for (vtkIdType t = 0; t < scalars->GetNumberOfTuples(); ++t)
  {
    const double v = scalars->GetComponent(t, component);
    if (std::isfinite(v))
    {
      low = std::min(low, v);
      high = std::max(high, v);
    }
  }
  const double scale = high > low ? 1.0 / (high - low) : 1.0;
  Volume volume;
  image->GetDimensions(volume.Dims);
  volume.Channels = moments;
  volume.Data.resize(static_cast<size_t>(scalars->GetNumberOfTuples()) * moments);
  for (vtkIdType t = 0; t < scalars->GetNumberOfTuples(); ++t)
  {
    const double v = scalars->GetComponent(t, component);
    double x = std::isfinite(v) ? (v - low) * scale : (v > 0 ? 1.0 : 0.0);
    x = std::min(1.0, std::max(0.0, x));
    for (int c = 0; c < moments; ++c)
    {
      volume.Data[t * moments + c] = std::pow(x, c + 1);
    }
  }
  return BlurLikeMap(volume, map);
}

/// Moment c of voxel v of a built level, decoding float16 storage.
inline double LevelValue(vtkImageData* level, vtkIdType voxel, int c)
{
  vtkDataArray* moments = level->GetPointData()->GetArray("Moments");
  if (moments->GetDataType() == VTK_UNSIGNED_SHORT)
  {
    return glm::unpackHalf1x16(static_cast<glm::uint16>(moments->GetComponent(voxel, c)));
  }
  return moments->GetComponent(voxel, c);
}

/// The largest |map - reference| over all levels, voxels and moments.
inline double MaximumError(vtkImageData* image, vtkVarianceOcclusionMap* map)
{
  std::vector<Volume> reference = ReferenceLevels(image, map);
  double worst = map->GetNumberOfBuiltLevels() == 0 ? 1e30 : 0.0;
  for (int level = 0; level < map->GetNumberOfBuiltLevels(); ++level)
  {
    vtkImageData* built = map->GetLevel(level);
    int dims[3];
    built->GetDimensions(dims);
    Volume& ref = reference[level];
    if (dims[0] != ref.Dims[0] || dims[1] != ref.Dims[1] || dims[2] != ref.Dims[2])
    {
      return 1e30;
    }
    for (vtkIdType v = 0; v < built->GetNumberOfPoints(); ++v)
    {
      for (int c = 0; c < ref.Channels; ++c)
      {
        worst = vtkVarianceOcclusionTest::Worse(
          worst, std::abs(LevelValue(built, v, c) - ref.Data[v * ref.Channels + c]));
      }
    }
  }
  return worst;
}
/// Whether any stored moment of any built level is NaN or infinite.
inline bool HasNonFinite(vtkVarianceOcclusionMap* map)
{
  for (int level = 0; level < map->GetNumberOfBuiltLevels(); ++level)
  {
    vtkImageData* built = map->GetLevel(level);
    vtkDataArray* moments = built->GetPointData()->GetArray("Moments");
    for (vtkIdType v = 0; v < moments->GetNumberOfTuples(); ++v)
    {
      for (int c = 0; c < moments->GetNumberOfComponents(); ++c)
      {
        if (!std::isfinite(LevelValue(built, v, c)))
        {
          return true;
        }
      }
    }
  }
  return false;
}

} // namespace vtkVarianceOcclusionTest

#endif
