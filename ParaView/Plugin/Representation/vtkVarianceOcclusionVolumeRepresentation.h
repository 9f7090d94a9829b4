/**
 * @class   vtkVarianceOcclusionVolumeRepresentation
 * @brief   ParaView's image volume representation drawn with variance occlusion.
 *
 * The "Variance Occlusion Volume" representation of image data: ParaView's
 * vtkImageVolumeRepresentation with its volume mapper (a
 * vtkMultiBlockVolumeMapper of vtkSmartVolumeMapper) swapped for a
 * vtkVarianceOcclusionVolumeMapper, as ParaView's NVIDIA IndeX plugin swaps
 * in its own. Everything ParaView's representation does stays: the array
 * and component chosen in the toolbar (SelectScalarArray, the scalar mode),
 * the color and opacity transfer functions of the color map editor and the
 * shading parameters (through the vtkVolumeProperty), the isovalues,
 * cropping, the blend modes (the occlusion and shadows apply in the
 * isosurface and composite modes, slice renders as VTK's ray caster), the
 * lights of the view (the renderer's). What this class adds is done where
 * vtkSmartVolumeMapper did it for the stock representation: a component of
 * a multi-component array (the transfer functions moved to that component,
 * the others weighted 0, as vtkSmartVolumeMapper does) or its magnitude
 * (computed into an array of a shallow copy, rebuilt when the data or the
 * array change); and the occlusion and shadow parameters, forwarded to the
 * mapper under names that say they are this representation's
 * (SetVarianceOcclusion + the mapper's parameter name), so they collide with
 * no property of ParaView's (which has its own OcclusionStrength).
 *
 * Distributed rendering: each rank renders its piece, as ParaView's volume
 * representation does. Subclasses (or a later version of this class) raise
 * the ghost levels in RequestUpdateExtent through GetRequestedGhostLevels()
 * and configure the mapper for several ranks in
 * ConfigureMapperForRanks(), called by UpdateMapperParameters() on every
 * render.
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
  ///@}

  ///@{
  /**
   * The mapper's OutputMode (vtkVarianceOcclusionVolumeMapper::OutputModes:
   * shaded, occlusion only, shadow only) and MapBuildMode (automatic, CPU,
   * GPU).
   */
  void SetVarianceOcclusionOutputMode(int mode);
  void SetVarianceOcclusionMapBuildMode(int mode);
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
   * Ghost levels to ask the input for. Default is 0, as ParaView's volume
   * representation (whose RequestData crops them away).
   */
  virtual int GetRequestedGhostLevels() { return 0; }

  /**
   * Called on every render after the mapper's parameters are set: where a
   * distributed version hands the mapper its controller. Does nothing here.
   */
  virtual void ConfigureMapperForRanks(vtkVarianceOcclusionVolumeMapper* vtkNotUsed(mapper)) {}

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
