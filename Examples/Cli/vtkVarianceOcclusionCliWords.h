// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVarianceOcclusionCliWords
 * @brief   The words the programs' options use, in one place.
 *
 * One table per option that takes a word: what the occlusion parameters'
 * combine, threshold, estimator, sampling and shadow modes and the
 * mapper's output modes are called on a command line, and the raw voxel
 * types. The parameters' words are their names in
 * vtkVarianceOcclusionParameters (CombineModeToString and so on) in lower
 * case with hyphens, plus the programs' first spellings as aliases. Every
 * program parses and prints these words through the tables, so that
 * --combine or --threshold reads the same everywhere.
 *
 * @sa
 * vtkVarianceOcclusionCliWordTable vtkVarianceOcclusionParameters
 */
#ifndef vtkVarianceOcclusionCliWords_h
#define vtkVarianceOcclusionCliWords_h

#include "vtkVarianceOcclusionCliWordTable.h"

class vtkVarianceOcclusionCliWords
{
public:
  /// --combine: maximum, average; "max" is an alias.
  static const vtkVarianceOcclusionCliWordTable& Combine();

  /// --threshold: half-voxel-below, isovalue; "half-voxel", "half" and
  /// "iso" are aliases. A number instead of a word is ThresholdFixedValue.
  static const vtkVarianceOcclusionCliWordTable& Threshold();

  /// --estimator (also --bound): chebyshev, four-moment-upper,
  /// four-moment-lower, four-moment-midpoint, four-moment-blend;
  /// "hamburger" is an alias of four-moment-upper.
  static const vtkVarianceOcclusionCliWordTable& Estimator();

  /// --sampling: normal, cones.
  static const vtkVarianceOcclusionCliWordTable& Sampling();

  /// --shadows: none, hard, soft.
  static const vtkVarianceOcclusionCliWordTable& Shadows();

  /// --composite-model: scalar-moments, opacity-map.
  static const vtkVarianceOcclusionCliWordTable& CompositeModel();

  /// --blend: isosurface, composite (the mapper's blend modes the
  /// occlusion supports).
  static const vtkVarianceOcclusionCliWordTable& Blend();

  /// --view: shaded, occlusion, shadow (the mapper's output modes).
  static const vtkVarianceOcclusionCliWordTable& View();

  /// --raw-type: uint8, int8, uint16, int16, uint32, int32, float, double
  /// (VTK's scalar types).
  static const vtkVarianceOcclusionCliWordTable& RawType();
};

#endif
