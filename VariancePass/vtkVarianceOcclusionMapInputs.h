// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkVarianceOcclusionMapInputs.h
 * @brief  What the map is built from, for the mapper and the reference alike.
 *
 * The map's input is one component of the scalars, with non-finite values
 * made finite and, where cuts apply, the cut-away voxels set to the lowest
 * value; in the composite blend mode's opacity model it is the scalar
 * opacity of each voxel, cut-away space 0. vtkVarianceOcclusionVolumeMapper
 * and vtkVarianceOcclusionReferenceRenderer both make theirs here, each with
 * its own visibility test (the shader's float planes, the reference's
 * double ones), called with a voxel's index. Header-only, so that the test
 * inlines into the loops; not installed.
 */
#ifndef vtkVarianceOcclusionMapInputs_h
#define vtkVarianceOcclusionMapInputs_h

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPiecewiseFunction.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"
#include "vtkVarianceOcclusionABINamespace.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

VTK_ABI_NAMESPACE_BEGIN
namespace vtkVarianceOcclusionMapInputs
{
/// Calls visit(t, i, j, k) for every point of the image (t its tuple, i, j, k
/// its index from the extent's start), in parallel over the slices.
template <typename Visit>
void ForEachVoxel(vtkImageData* image, const Visit& visit)
{
  int dims[3];
  image->GetDimensions(dims);
  vtkSMPTools::For(0, dims[2],
    [&](vtkIdType kBegin, vtkIdType kEnd)
    {
      for (vtkIdType k = kBegin; k < kEnd; ++k)
      {
        for (int j = 0; j < dims[1]; ++j)
        {
          const vtkIdType row = (k * dims[1] + j) * static_cast<vtkIdType>(dims[0]);
          for (int i = 0; i < dims[0]; ++i)
          {
            visit(row + i, i, j, static_cast<int>(k));
          }
        }
      }
    });
}

namespace detail
{
template <typename T, typename Visible>
void CopyVisible(const T* source, int components, int component, T lowest, vtkImageData* image,
  const Visible& visible, T* target)
{
  ForEachVoxel(image,
    [&](vtkIdType t, int i, int j, int k)
    { target[t] = visible(i, j, k) ? source[t * components + component] : lowest; });
}

template <typename T, typename Visible>
void FillOpacity(const T* source, int components, int component, const std::vector<float>& table,
  double low, double high, bool cut, vtkImageData* image, const Visible& visible, float* target)
{
  const double last = static_cast<double>(table.size() - 1);
  const double scale = high > low ? last / (high - low) : 0.0;
  auto opacityOf = [&](double value)
  {
    float opacity = 0.0f;
    if (value == value)
    {
      const double x = std::min(last, std::max(0.0, (value - low) * scale));
      const size_t index = std::min(static_cast<size_t>(x), table.size() - 2);
      const float f = static_cast<float>(x - static_cast<double>(index));
      opacity = table[index] + f * (table[index + 1] - table[index]);
    }
    return opacity;
  };
  if constexpr (std::is_integral<T>::value && sizeof(T) <= 2)
  {
    // Every value the type holds, through the same interpolation: one
    // lookup a voxel instead of the arithmetic (what a drag of an opacity
    // point pays for on every step).
    const long long lowest = std::numeric_limits<T>::min();
    std::vector<float> byValue(static_cast<size_t>(std::numeric_limits<T>::max() - lowest + 1));
    for (size_t v = 0; v < byValue.size(); ++v)
    {
      byValue[v] = opacityOf(static_cast<double>(lowest + static_cast<long long>(v)));
    }
    ForEachVoxel(image,
      [&](vtkIdType t, int i, int j, int k)
      {
        const float opacity = byValue[static_cast<size_t>(
          static_cast<long long>(source[t * components + component]) - lowest)];
        target[t] = cut && !visible(i, j, k) ? 0.0f : opacity;
      });
  }
  else
  {
    ForEachVoxel(image,
      [&](vtkIdType t, int i, int j, int k)
      {
        const float opacity = opacityOf(static_cast<double>(source[t * components + component]));
        target[t] = cut && !visible(i, j, k) ? 0.0f : opacity;
      });
  }
}
} // namespace detail

/**
 * One component of `scalars` into `target` (its type, one component, as
 * many tuples), with what visible(i, j, k) rejects set to `lowest`.
 */
template <typename Visible>
void CopyVisibleComponent(vtkImageData* image, vtkDataArray* scalars, int component, double lowest,
  const Visible& visible, vtkDataArray* target)
{
  const int components = scalars->GetNumberOfComponents();
  if (scalars->HasStandardMemoryLayout() && target->GetDataType() == scalars->GetDataType())
  {
    switch (scalars->GetDataType())
    {
      vtkTemplateMacro(detail::CopyVisible(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)),
        components, component, static_cast<VTK_TT>(lowest), image, visible,
        static_cast<VTK_TT*>(target->GetVoidPointer(0)));
                       return );
    }
  }
  // Any other array, through the generic API (not thread-safe).
  int dims[3];
  image->GetDimensions(dims);
  for (vtkIdType t = 0; t < scalars->GetNumberOfTuples(); ++t)
  {
    const int i = static_cast<int>(t % dims[0]);
    const int j = static_cast<int>((t / dims[0]) % dims[1]);
    const int k = static_cast<int>(t / (static_cast<vtkIdType>(dims[0]) * dims[1]));
    target->SetComponent(t, 0, visible(i, j, k) ? scalars->GetComponent(t, component) : lowest);
  }
}

/// The opacity function over [low, high] at 4096 samples, clamped to [0, 1].
inline std::vector<float> OpacityTable(vtkPiecewiseFunction* opacity, double low, double high)
{
  constexpr int size = 4096;
  std::vector<double> samples(size);
  opacity->GetTable(low, high, size, samples.data());
  std::vector<float> table(samples.begin(), samples.end());
  for (float& value : table)
  {
    value = std::min(1.0f, std::max(0.0f, value));
  }
  return table;
}

/**
 * The scalar opacity of each voxel of one component, from `table` over
 * [low, high] interpolated linearly; NaN and, where `cut`, what visible(i,
 * j, k) rejects are 0. False (nothing written) for scalars without the
 * standard memory layout.
 */
template <typename Visible>
bool FillOpacity(vtkImageData* image, vtkDataArray* scalars, int component,
  const std::vector<float>& table, double low, double high, bool cut, const Visible& visible,
  float* target)
{
  if (!scalars->HasStandardMemoryLayout())
  {
    return false;
  }
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro(detail::FillOpacity(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)),
      scalars->GetNumberOfComponents(), component, table, low, high, cut, image, visible, target);
                     return true);
  }
  return false;
}

/**
 * A copy of `scalars` with NaN and -Inf as each component's lowest finite
 * value and +Inf as its highest (0 where a component has none), as the map
 * treats them; null where every value is finite or the type is integral.
 * `nonFinite` gets their number.
 */
inline vtkSmartPointer<vtkDataArray> NewFiniteCopy(vtkDataArray* scalars, vtkIdType& nonFinite)
{
  nonFinite = 0;
  if (scalars->GetDataType() != VTK_FLOAT && scalars->GetDataType() != VTK_DOUBLE)
  {
    return nullptr;
  }
  const int components = scalars->GetNumberOfComponents();
  const vtkIdType tuples = scalars->GetNumberOfTuples();
  std::vector<double> low(components, VTK_DOUBLE_MAX), high(components, -VTK_DOUBLE_MAX);
  for (vtkIdType t = 0; t < tuples; ++t)
  {
    for (int c = 0; c < components; ++c)
    {
      const double v = scalars->GetComponent(t, c);
      if (std::isfinite(v))
      {
        low[c] = std::min(low[c], v);
        high[c] = std::max(high[c], v);
      }
      else
      {
        ++nonFinite;
      }
    }
  }
  if (nonFinite == 0)
  {
    return nullptr;
  }
  vtkSmartPointer<vtkDataArray> finite;
  finite.TakeReference(scalars->NewInstance());
  finite->DeepCopy(scalars);
  finite->SetName(scalars->GetName());
  for (vtkIdType t = 0; t < tuples; ++t)
  {
    for (int c = 0; c < components; ++c)
    {
      const double v = finite->GetComponent(t, c);
      if (!std::isfinite(v))
      {
        const bool anyFinite = low[c] <= high[c];
        finite->SetComponent(t, c, !anyFinite ? 0.0 : (v > 0.0 ? high[c] : low[c]));
      }
    }
  }
  return finite;
}
} // namespace vtkVarianceOcclusionMapInputs
VTK_ABI_NAMESPACE_END

#endif
// VTK-HeaderTest-Exclude: vtkVarianceOcclusionMapInputs.h
