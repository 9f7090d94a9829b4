// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVarianceOcclusionVolumeRepresentation
 * @brief   ParaView's image volume representation drawn with variance occlusion.
 *
 * The "Variance Occlusion Volume" representation of image data: ParaView's
 * vtkImageVolumeRepresentation with its volume mapper swapped for a
 * vtkVarianceOcclusionVolumeMapper, as ParaView's NVIDIA IndeX plugin swaps
 * in its own. Everything ParaView's representation does stays (the array
 * and component, the transfer functions, shading, isovalues, cropping, the
 * blend modes, the view's lights). It adds what vtkSmartVolumeMapper did for
 * the stock one (a component of a multi-component array, or its magnitude)
 * and the occlusion and shadow parameters, as SetVarianceOcclusion + the
 * parameter's name, so that none collides with ParaView's own properties.
 *
 * Under pvbatch or pvserver with several ranks each rank renders its piece,
 * with its ghost levels, and the occlusion and shadows are those of the
 * whole volume; a volume read on some ranks only is rendered per rank, with
 * a warning that names the filters that distribute it. docs/paraview.md
 * has the details.
 *
 * @sa vtkVarianceOcclusionVolumeMapper vtkVarianceOcclusionParameters
 * vtkImageVolumeRepresentation
 */

#ifndef vtkVarianceOcclusionVolumeRepresentation_h
#define vtkVarianceOcclusionVolumeRepresentation_h

#include "vtkImageVolumeRepresentation.h"
#include "vtkRemotingVarianceOcclusionModule.h" // For export macro
#include "vtkSmartPointer.h"                    // For the magnitude cache

#include <string> // For the magnitude cache

class vtkImageData;
class vtkVarianceOcclusionParameters;
class vtkVarianceOcclusionVolumeMapper;

class VTKREMOTINGVARIANCEOCCLUSION_EXPORT vtkVarianceOcclusionVolumeRepresentation
  : public vtkImageVolumeRepresentation
{
public:
  static vtkVarianceOcclusionVolumeRepresentation* New();
  vtkTypeMacro(vtkVarianceOcclusionVolumeRepresentation, vtkImageVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The mapper that draws the volume.
   */
  vtkVarianceOcclusionVolumeMapper* GetVarianceOcclusionMapper();

  ///@{
  /**
   * The mapper's parameters (vtkVarianceOcclusionParameters documents each,
   * with its range and default; the enums are its values). These setters do
   * not call Modified(): a parameter is a uniform of the next frame, and
   * rebuilds neither the data pipeline nor the mapper's map or shader.
   */
  void SetVarianceOcclusionAmbientOcclusion(bool value);
  void SetVarianceOcclusionOcclusionStrength(double value);
  void SetVarianceOcclusionNumberOfOcclusionLevels(int value);
  void SetVarianceOcclusionOcclusionSampling(int value);
  void SetVarianceOcclusionNumberOfOcclusionCones(int value);
  void SetVarianceOcclusionOcclusionEstimator(int value);
  void SetVarianceOcclusionOcclusionEstimatorBlend(double value);
  void SetVarianceOcclusionOcclusionOffsetScale(double value);
  void SetVarianceOcclusionOcclusionCombineMode(int value);
  void SetVarianceOcclusionOcclusionThresholdMode(int value);
  void SetVarianceOcclusionOcclusionThresholdValue(double value);
  void SetVarianceOcclusionViewDependentOcclusion(bool value);
  void SetVarianceOcclusionMinimumVariance(double value);
  void SetVarianceOcclusionNumberOfRefinementSteps(int value);
  void SetVarianceOcclusionShadowMode(int value);
  void SetVarianceOcclusionShadowStrength(double value);
  void SetVarianceOcclusionShadowLightSize(double value);
  void SetVarianceOcclusionShadowStepLength(double value);
  void SetVarianceOcclusionShadowMaximumDistance(double value);
  void SetVarianceOcclusionCutAwayMaterialOccludes(bool value);
  void SetVarianceOcclusionCompositeOcclusionModel(int value);
  void SetVarianceOcclusionCompositeThresholdMode(int value);
  void SetVarianceOcclusionCompositeOpacityLevel(double value);
  void SetVarianceOcclusionOpacityWeightedShadows(bool value);
  void SetVarianceOcclusionCompositeLayerEntryOcclusion(bool value);
  ///@}

  ///@{
  /**
   * The mapper's OutputMode (vtkVarianceOcclusionVolumeMapper::OutputModes:
   * shaded, occlusion only, shadow only), MapBuildMode (automatic, CPU,
   * GPU), PrecomputeCompositeOcclusion, PrecomputeCompositeShadows,
   * CompositeLightVolumeLevel and CompositeDimLightVolumeLevel.
   */
  void SetVarianceOcclusionOutputMode(int mode);
  void SetVarianceOcclusionMapBuildMode(int mode);
  void SetVarianceOcclusionPrecomputeCompositeOcclusion(bool precompute);
  void SetVarianceOcclusionPrecomputeCompositeShadows(bool precompute);
  void SetVarianceOcclusionCompositeLightVolumeLevel(int level);
  void SetVarianceOcclusionCompositeDimLightVolumeLevel(int level);
  ///@}

  ///@{
  /**
   * ParaView's volume lighting settings, forwarded to the ray caster
   * (vtkImageVolumeRepresentation forwards them only to its smart mappers).
   */
  void SetGlobalIlluminationReach(float value);
  void SetVolumetricScatteringBlending(float value);
  ///@}

protected:
  vtkVarianceOcclusionVolumeRepresentation();
  ~vtkVarianceOcclusionVolumeRepresentation() override;

  /**
   * ParaView's parameters, then what vtkSmartVolumeMapper did: the
   * component or the magnitude of a multi-component array.
   */
  void UpdateMapperParameters() override;

  /**
   * The superclass's request (which asks for no ghost levels), then
   * GetRequestedGhostLevels() of them where that is more.
   */
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  /**
   * The superclass's (which crops the ghost cells away and takes the
   * whole extent), then, with more than one rank and an input with ghost
   * cells, the uncropped input for the mapper and the cropped extent as
   * the piece extent. The superclass's bounds stay the owned piece's.
   */
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  /**
   * Ghost levels to ask the input for. With one rank 0, as ParaView's volume
   * representation. With more than one, the ghost width that keeps levels 0
   * and 1 of the mapper's map local on isotropic data
   * (vtkVarianceOcclusionMap::GetGhostWidthForLocalLevels(StartLevel, 2),
   * 20 for the default start level) plus GetLocalLevelAlignment() - 1, the
   * most that RequestData crops to align the brick (23 in all); the coarser
   * levels are global.
   */
  virtual int GetRequestedGhostLevels();

  /**
   * Called on every render after the mapper's parameters are set. With more
   * than one rank: the global controller, the whole extent and the piece
   * extent of the last RequestData; with one, no controller (serial).
   */
  virtual void ConfigureMapperForRanks(vtkVarianceOcclusionVolumeMapper* mapper);

  /// The map's StartLevel, and 2^(StartLevel + 1): the lattice (from the
  /// whole extent's first point) that a brick's first point is cropped to,
  /// so that its local levels 0 and 1 fall on the serial map's voxels.
  int GetMapStartLevel();
  int GetLocalLevelAlignment();

  /// Whether the global controller has more than one process.
  static bool IsDistributed();

  /// The owned point extent of this rank's input (without ghost layers),
  /// empty when RequestData kept no ghost layers.
  int PieceExtent[6] = { 0, -1, 0, -1, 0, -1 };

  /// Some rank held no data at the last RequestData (all-reduced): each
  /// rank then renders serially.
  bool SomeRankEmpty = false;

  vtkVarianceOcclusionParameters* GetParameters();

  /// The input with the magnitude of the selected array added, the name it
  /// was made for and the input's MTime then.
  vtkSmartPointer<vtkImageData> MagnitudeInput;
  std::string MagnitudeArrayName;
  vtkMTimeType MagnitudeSourceTime = 0;
  vtkImageData* MagnitudeSource = nullptr;

private:
  vtkVarianceOcclusionVolumeRepresentation(
    const vtkVarianceOcclusionVolumeRepresentation&) = delete;
  void operator=(const vtkVarianceOcclusionVolumeRepresentation&) = delete;
};

#endif
