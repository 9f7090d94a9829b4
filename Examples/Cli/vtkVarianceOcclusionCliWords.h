/**
 * @class   vtkVarianceOcclusionCliWords
 * @brief   The words the programs' options use, in one place.
 *
 * One table per option that takes a word: what the mapper's (and the
 * reference renderer's, which numbers them alike) combine, threshold,
 * bound, shadow and output modes are called on a command line, and the raw
 * voxel types. Every program parses and prints these words through the
 * tables, so that --combine or --threshold reads the same everywhere.
 *
 * @sa
 * vtkVarianceOcclusionCliWordTable vtkVarianceOcclusionVolumeMapper
 * vtkVarianceOcclusionReferenceRenderer
 */
#ifndef vtkVarianceOcclusionCliWords_h
#define vtkVarianceOcclusionCliWords_h

#include "vtkVarianceOcclusionCliWordTable.h"

class vtkVarianceOcclusionCliWords
{
public:
  /// --combine: max, average (CombineMaximum, CombineAverage).
  static const vtkVarianceOcclusionCliWordTable& Combine();

  /// --threshold: half-voxel, isovalue; "half" and "iso" are aliases. A
  /// number instead of a word is ThresholdFixedValue.
  static const vtkVarianceOcclusionCliWordTable& Threshold();

  /// --bound: chebyshev, hamburger (BoundChebyshev, BoundHamburger).
  static const vtkVarianceOcclusionCliWordTable& Bound();

  /// --shadows: none, hard, soft (ShadowNone, ShadowHard, ShadowSoft).
  static const vtkVarianceOcclusionCliWordTable& Shadows();

  /// --view: shaded, occlusion, shadow (the mapper's output modes).
  static const vtkVarianceOcclusionCliWordTable& View();

  /// --raw-type: uint8, int8, uint16, int16, uint32, int32, float, double
  /// (VTK's scalar types).
  static const vtkVarianceOcclusionCliWordTable& RawType();
};

#endif
