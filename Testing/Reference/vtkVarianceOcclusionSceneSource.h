// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVarianceOcclusionSceneSource
 * @brief   A synthetic volume rich in concavities, overhangs and contact.
 *
 * Produces an unsigned char volume over [-1, 1]^3 where ambient occlusion and
 * shadows show: a floor, a bowl with a ball resting in it, a torus lying on
 * the floor, an open box with a smaller box inside it, and a slab floating
 * over the floor. Inside is InsideValue, outside OutsideValue. With
 * SmoothEdges on (the default) the values ramp linearly across two voxels
 * of the signed distance, so that an isovalue halfway between the two
 * gives a smooth surface at the shapes' boundaries. With SmoothEdges off the
 * volume holds exactly two values: the bimodal case in which Chebyshev's
 * bound is exact.
 *
 * GetSignedDistance evaluates the same shapes analytically, in world units,
 * for tests that need ground truth.
 *
 * @sa vtkVarianceOcclusionMap
 */

#ifndef vtkVarianceOcclusionSceneSource_h
#define vtkVarianceOcclusionSceneSource_h

#include "vtkImageAlgorithm.h"
#include "vtkTestingVarianceOcclusionModule.h" // For export macro
#include "vtkVarianceOcclusionABINamespace.h"  // For VTK_ABI_NAMESPACE_BEGIN

VTK_ABI_NAMESPACE_BEGIN
class VTKTESTINGVARIANCEOCCLUSION_EXPORT vtkVarianceOcclusionSceneSource : public vtkImageAlgorithm
{
public:
  static vtkVarianceOcclusionSceneSource* New();
  vtkTypeMacro(vtkVarianceOcclusionSceneSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Number of samples along each axis. Default is 128.
   */
  vtkSetClampMacro(Resolution, int, 2, 2048);
  vtkGetMacro(Resolution, int);
  ///@}

  ///@{
  /**
   * Value inside the shapes. Default is 200.
   */
  vtkSetClampMacro(InsideValue, int, 0, 255);
  vtkGetMacro(InsideValue, int);
  ///@}

  ///@{
  /**
   * Value outside the shapes. Default is 20.
   */
  vtkSetClampMacro(OutsideValue, int, 0, 255);
  vtkGetMacro(OutsideValue, int);
  ///@}

  ///@{
  /**
   * Ramp the values across the boundary (on) or keep exactly two values
   * (off). Default is on.
   */
  vtkSetMacro(SmoothEdges, bool);
  vtkGetMacro(SmoothEdges, bool);
  vtkBooleanMacro(SmoothEdges, bool);
  ///@}

  /**
   * Signed distance, in world units, from a point to the union of the
   * shapes: negative inside.
   */
  static double GetSignedDistance(const double point[3]);

protected:
  vtkVarianceOcclusionSceneSource();
  ~vtkVarianceOcclusionSceneSource() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Resolution = 128;
  int InsideValue = 200;
  int OutsideValue = 20;
  bool SmoothEdges = true;

private:
  vtkVarianceOcclusionSceneSource(const vtkVarianceOcclusionSceneSource&) = delete;
  void operator=(const vtkVarianceOcclusionSceneSource&) = delete;
};

VTK_ABI_NAMESPACE_END
#endif
