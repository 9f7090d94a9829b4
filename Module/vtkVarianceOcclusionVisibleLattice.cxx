// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVarianceOcclusionVisibleLattice.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkImageData.h"
#include "vtkPiecewiseFunction.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

VTK_ABI_NAMESPACE_BEGIN
namespace
{
/// Where VTK's ray caster may draw: the lattice voxels whose neighbourhood
/// (the eight lattice cells around them, which a sample reading them lies
/// in) holds a value of nonzero scalar opacity. The others are never read by
/// a sample that is drawn, and are not computed.
struct Visibility
{
  std::vector<double> X, Y; // the opacity function's nodes
  bool Clamping = true;
  double Margin = 0.0; // VTK reads the function through a table: a texel's spread

  void Copy(vtkPiecewiseFunction* function, double low, double high)
  {
    const int n = function->GetSize();
    this->X.resize(n);
    this->Y.resize(n);
    for (int i = 0; i < n; ++i)
    {
      double node[4];
      function->GetNodeValue(i, node);
      this->X[i] = node[0];
      this->Y[i] = node[1];
    }
    this->Clamping = function->GetClamping() != 0;
    this->Margin = (high - low) / 256.0;
  }

  /// Whether the function exceeds 0 anywhere in [low, high]: between nodes
  /// it is monotonic (midpoint and sharpness included), so its maximum
  /// lies at a node or an end.
  bool Opaque(double low, double high) const
  {
    const size_t n = this->X.size();
    if (n == 0)
    {
      return false;
    }
    low -= this->Margin;
    high += this->Margin;
    const auto at = [&](double v)
    {
      if (v <= this->X.front())
      {
        return this->Clamping || v == this->X.front() ? this->Y.front() : 0.0;
      }
      if (v >= this->X.back())
      {
        return this->Clamping || v == this->X.back() ? this->Y.back() : 0.0;
      }
      const size_t i = std::upper_bound(this->X.begin(), this->X.end(), v) - this->X.begin();
      // Nonzero somewhere between the two nodes when either is.
      return std::max(this->Y[i - 1], this->Y[i]);
    };
    if (at(low) > 0.0 || at(high) > 0.0)
    {
      return true;
    }
    for (size_t i = 0; i < n; ++i)
    {
      if (this->X[i] >= low && this->X[i] <= high && this->Y[i] > 0.0)
      {
        return true;
      }
    }
    return false;
  }
};

/// The range of the values within one lattice spacing of each voxel.
struct RangeWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, vtkImageData* field, int component, const int lattice[3],
    const double latticeOrigin[3], const double latticeSpacing[3], std::vector<float>& low,
    std::vector<float>& high)
  {
    const auto values = vtk::DataArrayValueRange(array);
    const int components = array->GetNumberOfComponents();
    int dims[3];
    double origin[3], spacing[3];
    field->GetDimensions(dims);
    field->GetOrigin(origin);
    field->GetSpacing(spacing);
    const int nx = lattice[0], ny = lattice[1], nz = lattice[2];
    low.resize(static_cast<size_t>(nx) * ny * nz);
    high.resize(low.size());
    vtkSMPTools::For(0, static_cast<vtkIdType>(ny) * nz,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType row = begin; row < end; ++row)
        {
          const int j = static_cast<int>(row % ny);
          const int k = static_cast<int>(row / ny);
          for (int i = 0; i < nx; ++i)
          {
            const int voxel[3] = { i, j, k };
            int from[3], to[3];
            for (int a = 0; a < 3; ++a)
            {
              const double x = latticeOrigin[a] + voxel[a] * latticeSpacing[a];
              const double c = (x - origin[a]) / spacing[a];
              const double reach = std::abs(latticeSpacing[a] / spacing[a]);
              from[a] = std::max(0, static_cast<int>(std::floor(c - reach)));
              to[a] = std::min(dims[a] - 1, static_cast<int>(std::ceil(c + reach)));
            }
            double lo = std::numeric_limits<double>::infinity();
            double hi = -lo;
            for (int z = from[2]; z <= to[2]; ++z)
            {
              for (int y = from[1]; y <= to[1]; ++y)
              {
                for (int x = from[0]; x <= to[0]; ++x)
                {
                  const vtkIdType t = (static_cast<vtkIdType>(z) * dims[1] + y) * dims[0] + x;
                  const double v = static_cast<double>(values[t * components + component]);
                  lo = std::min(lo, v);
                  hi = std::max(hi, v);
                }
              }
            }
            const size_t t = (static_cast<size_t>(k) * ny + j) * nx + i;
            low[t] = static_cast<float>(lo);
            high[t] = static_cast<float>(hi);
          }
        }
      });
  }
};
}

//------------------------------------------------------------------------------
const std::vector<unsigned char>& vtkVarianceOcclusionVisibleLattice::Update(vtkImageData* field,
  vtkDataArray* scalars, int component, const int dimensions[3], const double origin[3],
  const double spacing[3], vtkPiecewiseFunction* opacity, const double range[2])
{
  const size_t count = static_cast<size_t>(dimensions[0]) * dimensions[1] * dimensions[2];
  const std::vector<double> signature = { static_cast<double>(
                                            reinterpret_cast<std::uintptr_t>(field)),
    static_cast<double>(reinterpret_cast<std::uintptr_t>(scalars)),
    static_cast<double>(scalars->GetMTime()), static_cast<double>(component),
    static_cast<double>(dimensions[0]), static_cast<double>(dimensions[1]),
    static_cast<double>(dimensions[2]), origin[0], origin[1], origin[2], spacing[0], spacing[1],
    spacing[2] };
  if (signature != this->RangeSignature || this->Low.size() != count)
  {
    RangeWorker worker;
    if (!vtkArrayDispatch::Dispatch::Execute(
          scalars, worker, field, component, dimensions, origin, spacing, this->Low, this->High))
    {
      worker(scalars, field, component, dimensions, origin, spacing, this->Low, this->High);
    }
    this->RangeSignature = signature;
    this->OpacitySignature.clear();
  }
  const std::vector<double> opacitySignature = { static_cast<double>(
                                                   reinterpret_cast<std::uintptr_t>(opacity)),
    static_cast<double>(opacity->GetMTime()), range[0], range[1],
    static_cast<double>(this->RangeSignature.size()), signature[2] };
  if (opacitySignature == this->OpacitySignature && this->Mask.size() == count)
  {
    return this->Mask;
  }
  this->OpacitySignature = opacitySignature;
  Visibility visibility;
  visibility.Copy(opacity, range[0], range[1]);
  std::vector<unsigned char> mask(count);
  vtkSMPTools::For(0, static_cast<vtkIdType>(count),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType t = begin; t < end; ++t)
      {
        mask[t] = visibility.Opaque(this->Low[t], this->High[t]) ? 1 : 0;
      }
    });
  if (mask != this->Mask)
  {
    this->Mask = std::move(mask);
    ++this->Changes;
  }
  return this->Mask;
}
//------------------------------------------------------------------------------
std::vector<unsigned char> vtkVarianceOcclusionVisibleLattice::Coarsen(
  const std::vector<unsigned char>& mask, const int dimensions[3], const int coarseDimensions[3],
  int factor, double margin)
{
  const size_t coarseVoxels =
    static_cast<size_t>(coarseDimensions[0]) * coarseDimensions[1] * coarseDimensions[2];
  std::vector<unsigned char> coarse(coarseVoxels, 0);
  // A read within margin fine spacings of fine voxel f lies in the coarse
  // cells over [f - margin, f + margin] / factor, and takes their corners.
  const auto range = [factor, margin](int f, int n, int& low, int& high)
  {
    low = std::max(0, static_cast<int>(std::floor((f - margin) / factor)));
    high = std::min(n - 1, static_cast<int>(std::ceil((f + margin) / factor)));
  };
  for (int k = 0; k < dimensions[2]; ++k)
  {
    for (int j = 0; j < dimensions[1]; ++j)
    {
      for (int i = 0; i < dimensions[0]; ++i)
      {
        const size_t fine = (static_cast<size_t>(k) * dimensions[1] + j) * dimensions[0] + i;
        if (fine >= mask.size() || !mask[fine])
        {
          continue;
        }
        int low[3], high[3];
        range(i, coarseDimensions[0], low[0], high[0]);
        range(j, coarseDimensions[1], low[1], high[1]);
        range(k, coarseDimensions[2], low[2], high[2]);
        for (int c = low[2]; c <= high[2]; ++c)
        {
          for (int b = low[1]; b <= high[1]; ++b)
          {
            for (int a = low[0]; a <= high[0]; ++a)
            {
              coarse[(static_cast<size_t>(c) * coarseDimensions[1] + b) * coarseDimensions[0] + a] =
                1;
            }
          }
        }
      }
    }
  }
  return coarse;
}
VTK_ABI_NAMESPACE_END
