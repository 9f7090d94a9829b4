// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVarianceOcclusionReferenceRenderer
 * @brief   Ground-truth CPU renderer of the mapper's occlusion and shadows, for tests.
 *
 * Takes the same volume, camera, image size and vtkVarianceOcclusionParameters
 * as vtkVarianceOcclusionVolumeMapper (share the mapper's with
 * SetOcclusionParameters), finds the same refined isosurface hits, or
 * composites the same samples in the composite blend mode, and writes per
 * pixel of a W x H x 1 vtkImageData (pixel (i, j) is point i + W j, the
 * bottom row first, as vtkWindowToImageFilter's output) float arrays:
 *
 * - "HitMask", "HitPosition", "Normal": where and what the ray hit;
 * - "MapOcclusion": what the mapper's shader computes from the map, by the
 *   shader's own estimators and composition (VariancePass/glsl, in C++);
 * - "RayTracedOcclusion": cosine-weighted rays over the hemisphere;
 * - "NeighbourhoodOcclusion": exactly the quantity the map approximates,
 *   by brute force over the voxels;
 * - "ShadowVisibility": hard-shadow visibility of the light;
 * - in the composite blend mode, the composited alpha, occlusion-only and
 *   shadow-only greys (map and ray-traced) and colors; the shadow-only grey
 *   is the transmittance toward the light through the opacity field, along
 *   one ray (hard shadows) or averaged over the light's area, a cone of
 *   angular diameter ShadowLightSize (soft shadows, NumberOfRays rays);
 * - in the composite blend mode, at the pixel's visible surface (its first
 *   sample where the composited alpha reaches 0.5, moved out along the
 *   outward normal past its material and one voxel more), the
 *   ray-traced ambient visibility ("CompositeSurfaceVisibility") and the
 *   transmittance toward the light ("CompositeSurfaceShadowVisibility"):
 *   one bundle of rays per pixel, always computed; 0 where the alpha
 *   stays under 0.5.
 *
 * Occlusion is in [0, 1], 1 fully occluded; every array is 0 (never NaN)
 * where HitMask is 0. The rays, field, normals, thresholds and each truth
 * are specified in docs/reference.md. Only an identity direction matrix is
 * supported. The work runs in parallel with vtkSMPTools, with progress
 * events and AbortExecute; the ray-traced, neighbourhood and shadow arrays
 * can be switched off to save time (they are then 0).
 *
 * @sa vtkVarianceOcclusionMap vtkVarianceOcclusionVolumeMapper
 * vtkVarianceOcclusionSceneSource
 */

#ifndef vtkVarianceOcclusionReferenceRenderer_h
#define vtkVarianceOcclusionReferenceRenderer_h

#include "vtkImageAlgorithm.h"
#include "vtkSmartPointer.h"                   // For the internal map
#include "vtkTestingVarianceOcclusionModule.h" // For export macro
#include "vtkVarianceOcclusionABINamespace.h"  // For VTK_ABI_NAMESPACE_BEGIN
#include "vtkVarianceOcclusionParameters.h"    // For GetOcclusionParameters

VTK_ABI_NAMESPACE_BEGIN
class vtkCamera;
class vtkPlaneCollection;
class vtkVarianceOcclusionMap;
class vtkPiecewiseFunction;
class vtkVolumeProperty;

class VTKTESTINGVARIANCEOCCLUSION_EXPORT vtkVarianceOcclusionReferenceRenderer
  : public vtkImageAlgorithm
{
public:
  static vtkVarianceOcclusionReferenceRenderer* New();
  vtkTypeMacro(vtkVarianceOcclusionReferenceRenderer, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum OcclusionModels
  {
    AllOrNothing = 0,
    LinearFalloff = 1
  };

  enum BlendModes
  {
    IsosurfaceBlend = 0,
    CompositeBlend = 1
  };

  ///@{
  /**
   * What the view rays render: the isosurface of Isovalue
   * (IsosurfaceBlend) or the composite of the volume with VolumeProperty
   * (CompositeBlend, direct volume rendering; see the class documentation).
   * Default is IsosurfaceBlend.
   */
  vtkSetClampMacro(BlendMode, int, IsosurfaceBlend, CompositeBlend);
  vtkGetMacro(BlendMode, int);
  void SetBlendModeToIsosurface() { this->SetBlendMode(IsosurfaceBlend); }
  void SetBlendModeToComposite() { this->SetBlendMode(CompositeBlend); }
  const char* GetBlendModeAsString();
  ///@}

  ///@{
  /**
   * The transfer functions of the composite blend mode: the scalar opacity,
   * color, shading (Shade, Ambient, Diffuse, Specular, SpecularPower) and
   * ScalarOpacityUnitDistance of component 0. Required for CompositeBlend,
   * unused otherwise. Default is nullptr.
   */
  void SetVolumeProperty(vtkVolumeProperty* property);
  vtkGetObjectMacro(VolumeProperty, vtkVolumeProperty);
  ///@}

  ///@{
  /**
   * The composite blend mode's opacity map (CompositeOpacityMap): a
   * vtkVarianceOcclusionMap of the scalar opacity of each voxel, normalised
   * over [0, 1], e.g. vtkVarianceOcclusionVolumeMapper::GetOpacityMap().
   * When none is given, one is built from the input and VolumeProperty as
   * the mapper builds its own (a 4096-entry table of the opacity function
   * over the scalars' finite range, two moments, NumberOfOcclusionLevels
   * levels), and kept until they change. Default is nullptr.
   */
  void SetOpacityMap(vtkVarianceOcclusionMap* map);
  vtkGetObjectMacro(OpacityMap, vtkVarianceOcclusionMap);
  ///@}

  ///@{
  /**
   * The isovalue of the surface, in data units. Default is 0.
   */
  vtkSetMacro(Isovalue, double);
  vtkGetMacro(Isovalue, double);
  ///@}

  ///@{
  /**
   * Width and height of the output image in pixels. Default is 128 x 128.
   */
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
  ///@}

  ///@{
  /**
   * The camera whose view is rendered. Required. Default is nullptr.
   */
  void SetCamera(vtkCamera* camera);
  vtkGetObjectMacro(Camera, vtkCamera);
  ///@}

  ///@{
  /**
   * Step of the ray marching, in world units, for the view rays and the
   * occlusion and shadow rays. 0 means half the smallest spacing of the input.
   * Default is 0.
   */
  vtkSetClampMacro(SampleDistance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SampleDistance, double);
  ///@}

  ///@{
  /**
   * Number of cosine-weighted rays per pixel for RayTracedOcclusion.
   * Default is 256.
   */
  vtkSetClampMacro(NumberOfRays, int, 1, 1 << 20);
  vtkGetMacro(NumberOfRays, int);
  ///@}

  ///@{
  /**
   * Length of the occlusion rays, in world units. 0 means automatic:
   * (OcclusionOffsetScale + 2) * sigma of the last map level used.
   * Default is 0.
   */
  vtkSetClampMacro(MaximumDistance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumDistance, double);
  ///@}

  ///@{
  /**
   * How an occluded ray counts: AllOrNothing (1) or LinearFalloff
   * (1 - distance / MaximumDistance). Default is AllOrNothing.
   */
  vtkSetClampMacro(OcclusionModel, int, AllOrNothing, LinearFalloff);
  vtkGetMacro(OcclusionModel, int);
  void SetOcclusionModelToAllOrNothing() { this->SetOcclusionModel(AllOrNothing); }
  void SetOcclusionModelToLinearFalloff() { this->SetOcclusionModel(LinearFalloff); }
  ///@}

  ///@{
  /**
   * Direction toward a directional light, in world coordinates (normalised
   * when used). Default is (0, 0, 1).
   */
  vtkSetVector3Macro(LightDirection, double);
  vtkGetVector3Macro(LightDirection, double);
  ///@}

  ///@{
  /**
   * Position of a positional light, in world coordinates, used when
   * PositionalLight is on. Default is (0, 0, 0).
   */
  vtkSetVector3Macro(LightPosition, double);
  vtkGetVector3Macro(LightPosition, double);
  ///@}

  ///@{
  /**
   * Whether the light is positional (LightPosition) or directional
   * (LightDirection). Default is off.
   */
  vtkSetMacro(PositionalLight, bool);
  vtkGetMacro(PositionalLight, bool);
  vtkBooleanMacro(PositionalLight, bool);
  ///@}

  ///@{
  /**
   * The variance occlusion map to evaluate, built from the same input. When
   * none is given, one with NumberOfOcclusionLevels levels and otherwise
   * default settings is built from the input (and kept until the input
   * changes). Default is nullptr.
   */
  void SetOcclusionMap(vtkVarianceOcclusionMap* map);
  vtkGetObjectMacro(OcclusionMap, vtkVarianceOcclusionMap);
  ///@}

  /**
   * The map that the last execution used: OcclusionMap or the internal one.
   */
  vtkVarianceOcclusionMap* GetEffectiveOcclusionMap();

  ///@{
  /**
   * The occlusion parameters, shared with vtkVarianceOcclusionVolumeMapper:
   * set the mapper's own (GetOcclusionParameters()) here to compute the
   * reference of what it draws. The reference reads the levels, offsets,
   * combination, threshold, estimator, sampling and cones, the minimum
   * variance, the refinement steps and CutAwayMaterialOccludes. Default is
   * a vtkVarianceOcclusionParameters of its own.
   */
  void SetOcclusionParameters(vtkVarianceOcclusionParameters* parameters);
  vtkVarianceOcclusionParameters* GetOcclusionParameters() { return this->Parameters; }
  ///@}

  ///@{
  /**
   * Seed of the occlusion rays' generator; the same seed gives the same
   * image. Default is 0.
   */
  vtkSetMacro(RandomSeed, unsigned int);
  vtkGetMacro(RandomSeed, unsigned int);
  ///@}

  ///@{
  /**
   * Compute RayTracedOcclusion, NeighbourhoodOcclusion and ShadowVisibility
   * (each off leaves its array 0). Default is on for all three.
   */
  vtkSetMacro(ComputeRayTracedOcclusion, bool);
  vtkGetMacro(ComputeRayTracedOcclusion, bool);
  vtkBooleanMacro(ComputeRayTracedOcclusion, bool);
  vtkSetMacro(ComputeNeighbourhoodOcclusion, bool);
  vtkGetMacro(ComputeNeighbourhoodOcclusion, bool);
  vtkBooleanMacro(ComputeNeighbourhoodOcclusion, bool);
  vtkSetMacro(ComputeShadowVisibility, bool);
  vtkGetMacro(ComputeShadowVisibility, bool);
  vtkBooleanMacro(ComputeShadowVisibility, bool);
  ///@}

  ///@{
  /**
   * The sample distance, maximum occlusion distance and number of map levels
   * that the last execution used (after the automatic choices).
   */
  double GetLastSampleDistance() { return this->LastSampleDistance; }
  double GetLastMaximumDistance() { return this->LastMaximumDistance; }
  int GetLastNumberOfOcclusionLevels() { return this->LastNumberOfOcclusionLevels; }
  ///@}

  ///@{
  /**
   * What a mapper's clipping planes and cropping regions cut away, in the
   * input's coordinates, with vtkVolumeMapper's meaning. The view rays skip
   * it as VTK's do (clipping planes move the ray's start; cropped samples
   * leave the crossing search as it was). Unless CutAwayMaterialOccludes,
   * it neither occludes nor shadows: the internal map, the neighbourhood
   * sums, the occlusion rays and the shadow rays see it at the lowest value,
   * as vtkVarianceOcclusionVolumeMapper does. Defaults: no planes, cropping
   * off (planes 0 1 0 1 0 1, the subvolume flags), CutAwayMaterialOccludes
   * off.
   */
  void SetClippingPlanes(vtkPlaneCollection* planes);
  vtkGetObjectMacro(ClippingPlanes, vtkPlaneCollection);
  vtkSetMacro(Cropping, bool);
  vtkGetMacro(Cropping, bool);
  vtkBooleanMacro(Cropping, bool);
  vtkSetVector6Macro(CroppingRegionPlanes, double);
  vtkGetVector6Macro(CroppingRegionPlanes, double);
  vtkSetClampMacro(CroppingRegionFlags, int, 0x0, 0x7ffffff);
  vtkGetMacro(CroppingRegionFlags, int);
  ///@}

  /**
   * Includes the camera's, the map's, the parameters' and the clipping
   * planes' modification times.
   */
  vtkMTimeType GetMTime() override;

  /**
   * The opacity function's value at s as the reference reads it: the
   * vtkPiecewiseFunction's own piecewise curve (midpoints and sharpness
   * included, clamping as set), clamped to [0, 1]. For tests.
   */
  static double EvaluateOpacity(vtkPiecewiseFunction* function, double s);

protected:
  vtkVarianceOcclusionReferenceRenderer();
  ~vtkVarianceOcclusionReferenceRenderer() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Isovalue = 0.0;
  int ImageSize[2] = { 128, 128 };
  vtkCamera* Camera = nullptr;
  double SampleDistance = 0.0;
  int NumberOfRays = 256;
  double MaximumDistance = 0.0;
  int OcclusionModel = AllOrNothing;
  double LightDirection[3] = { 0.0, 0.0, 1.0 };
  double LightPosition[3] = { 0.0, 0.0, 0.0 };
  bool PositionalLight = false;
  vtkVarianceOcclusionMap* OcclusionMap = nullptr;
  vtkSmartPointer<vtkVarianceOcclusionParameters> Parameters;
  unsigned int RandomSeed = 0;
  bool ComputeRayTracedOcclusion = true;
  bool ComputeNeighbourhoodOcclusion = true;
  bool ComputeShadowVisibility = true;
  vtkPlaneCollection* ClippingPlanes = nullptr;
  bool Cropping = false;
  double CroppingRegionPlanes[6] = { 0.0, 1.0, 0.0, 1.0, 0.0, 1.0 };
  int CroppingRegionFlags = 0x2000; // VTK_CROP_SUBVOLUME

  int BlendMode = IsosurfaceBlend;
  vtkVolumeProperty* VolumeProperty = nullptr;
  vtkVarianceOcclusionMap* OpacityMap = nullptr;

  double LastSampleDistance = 0.0;
  double LastMaximumDistance = 0.0;
  int LastNumberOfOcclusionLevels = 0;

private:
  vtkVarianceOcclusionReferenceRenderer(const vtkVarianceOcclusionReferenceRenderer&) = delete;
  void operator=(const vtkVarianceOcclusionReferenceRenderer&) = delete;

  vtkSmartPointer<vtkVarianceOcclusionMap> InternalMap;
  vtkSmartPointer<vtkVarianceOcclusionMap> LastMap;
  vtkSmartPointer<vtkVarianceOcclusionMap> InternalOpacityMap;
  vtkMTimeType InternalOpacityMapTime = 0;
};

VTK_ABI_NAMESPACE_END
#endif
