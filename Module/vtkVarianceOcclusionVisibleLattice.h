// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVarianceOcclusionVisibleLattice
 * @brief   The voxels of level 0's lattice that a drawn composite sample may read.
 *
 * A composite sample reads the precomputed volumes (occlusion, light
 * volumes) at the eight lattice voxels around it, so a voxel is read by
 * samples within one lattice spacing of it along each axis. Where the
 * scalar opacity is zero for every value there, no such sample is drawn
 * and the voxel need not be computed: in a scan, most of the air. The mask
 * holds 1 for the others: the range of the rendered values around each
 * voxel (kept until the scalars or the lattice change) against the opacity
 * function's maximum over it (exact for a piecewise-linear function, with
 * a margin of 1/256 of the scalar range for VTK's own table of it).
 *
 * @sa vtkVarianceOcclusionAmbientVolume vtkVarianceOcclusionLightVolume
 */

#ifndef vtkVarianceOcclusionVisibleLattice_h
#define vtkVarianceOcclusionVisibleLattice_h

#include "vtkType.h"                          // For vtkMTimeType
#include "vtkVarianceOcclusionABINamespace.h" // For VTK_ABI_NAMESPACE_BEGIN

#include <vector> // For the mask

VTK_ABI_NAMESPACE_BEGIN
class vtkDataArray;
class vtkImageData;
class vtkPiecewiseFunction;

class vtkVarianceOcclusionVisibleLattice
{
public:
  /**
   * The mask for the lattice (dimensions, origin and spacing in the
   * field's unrotated frame) over the field's point scalars (component
   * @a component) and the opacity function over the scalar @a range.
   */
  const std::vector<unsigned char>& Update(vtkImageData* field, vtkDataArray* scalars,
    int component, const int dimensions[3], const double origin[3], const double spacing[3],
    vtkPiecewiseFunction* opacity, const double range[2]);

  /// The mask of the last Update, and how many times its content changed.
  const std::vector<unsigned char>& GetMask() const { return this->Mask; }
  int GetNumberOfChanges() const { return this->Changes; }

  /**
   * The mask, for a lattice with the same origin and @a factor times the
   * spacing (@a coarseDimensions voxels), of the voxels that a read near
   * a voxel of @a mask (within @a margin of its spacings: 1 for a sample
   * there, more for a read moved out from it) may take: those of the
   * coarse cells around it.
   */
  static std::vector<unsigned char> Coarsen(const std::vector<unsigned char>& mask,
    const int dimensions[3], const int coarseDimensions[3], int factor, double margin = 1.0);

private:
  std::vector<float> Low, High;
  std::vector<double> RangeSignature;
  std::vector<double> OpacitySignature;
  std::vector<unsigned char> Mask;
  int Changes = 0;
};

VTK_ABI_NAMESPACE_END
#endif
// VTK-HeaderTest-Exclude: vtkVarianceOcclusionVisibleLattice.h
