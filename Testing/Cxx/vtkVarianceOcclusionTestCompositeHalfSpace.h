// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkVarianceOcclusionTestCompositeHalfSpace.h
 * @brief Test helper: the composite blend mode's analytic half-space.
 *
 * n^3 voxels of spacing 2 / (n - 1) from -1, 255 in the z layers below
 * FilledLayers and 0 above, so that the surface lies half a voxel past the
 * last filled layer; and a shaded property whose scalar opacity is 0 up to
 * 100 and 1 from 160, which puts the composite threshold (the lowest value
 * above opacity 0.05) between the two values. The levels of its map then
 * hold Phi(-d / sigma) (vtkVarianceOcclusionTestHalfSpace.h), which the
 * precomputed-volume tests read as GL does (InterpolatedFraction).
 */
#ifndef vtkVarianceOcclusionTestCompositeHalfSpace_h
#define vtkVarianceOcclusionTestCompositeHalfSpace_h

#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cstddef>

namespace vtkVarianceOcclusionTest
{
struct CompositeHalfSpace
{
  vtkNew<vtkImageData> Image;
  vtkNew<vtkPiecewiseFunction> Opacity;
  vtkNew<vtkColorTransferFunction> Color;
  vtkNew<vtkVolumeProperty> Property;
  int FilledLayers;
  double Spacing;
  double PlaneZ;

  CompositeHalfSpace(int n, int filledLayers)
    : FilledLayers(filledLayers)
    , Spacing(2.0 / (n - 1))
    , PlaneZ(-1.0 + (filledLayers - 0.5) * 2.0 / (n - 1))
  {
    this->Image->SetDimensions(n, n, n);
    this->Image->SetSpacing(this->Spacing, this->Spacing, this->Spacing);
    this->Image->SetOrigin(-1.0, -1.0, -1.0);
    this->Image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    auto* values = static_cast<unsigned char*>(this->Image->GetScalarPointer());
    for (int k = 0; k < n; ++k)
    {
      std::fill_n(values + static_cast<size_t>(k) * n * n, n * n, k < filledLayers ? 255 : 0);
    }
    this->Opacity->AddPoint(0.0, 0.0);
    this->Opacity->AddPoint(100.0, 0.0);
    this->Opacity->AddPoint(160.0, 1.0);
    this->Opacity->AddPoint(255.0, 1.0);
    this->Color->AddRGBPoint(0.0, 0.9, 0.8, 0.7);
    this->Color->AddRGBPoint(255.0, 1.0, 1.0, 1.0);
    this->Property->SetScalarOpacity(this->Opacity);
    this->Property->SetColor(this->Color);
    this->Property->SetInterpolationTypeToLinear();
    this->Property->ShadeOn();
  }

  /// The height of the last filled layer: lattice voxels within a lattice
  /// spacing of it are read by drawn samples, the ones above are air.
  double LastFilledZ() const { return -1.0 + (this->FilledLayers - 1) * this->Spacing; }
};

/// The central column of a precomputed volume (the occlusion volume, a
/// light volume) over the half-space, whose plane is uniform in x and y:
/// its voxels' heights and indices. Empty without a volume.
struct LatticeColumn
{
  int Dims[3] = { 0, 0, 0 };
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Spacing[3] = { 1.0, 1.0, 1.0 };

  explicit LatticeColumn(vtkImageData* volume)
  {
    if (volume)
    {
      volume->GetDimensions(this->Dims);
      volume->GetOrigin(this->Origin);
      volume->GetSpacing(this->Spacing);
    }
  }

  int Size() const { return this->Dims[2]; }
  double Z(int k) const { return this->Origin[2] + k * this->Spacing[2]; }
  vtkIdType Voxel(int k) const
  {
    return (static_cast<vtkIdType>(k) * this->Dims[1] + this->Dims[1] / 2) * this->Dims[0] +
      this->Dims[0] / 2;
  }
  /// Whether a drawn sample may read voxel k: within a lattice spacing of
  /// the filled data (past that, only air), or, for a read moved out by
  /// @a reach, that much further.
  bool Read(int k, const CompositeHalfSpace& halfSpace, double reach = 0.0) const
  {
    return this->Z(k) - this->Spacing[2] - reach <= halfSpace.LastFilledZ();
  }
};
}

#endif
