// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVarianceOcclusionReferenceRenderer
 * @brief   Ground-truth CPU renderer of isosurface occlusion, for testing the mapper.
 *
 * Takes the same volume, isovalue, camera and image size as
 * vtkVarianceOcclusionVolumeMapper, finds the same refined isosurface hits in
 * the same trilinear field, and gives per pixel of a W x H x 1 vtkImageData
 * (pixel (i, j) is point i + W j; j = 0 is the bottom row, as in
 * vtkWindowToImageFilter's output) these float point arrays:
 *
 * - "HitMask": 1 where the pixel's ray meets the isosurface, else 0. Every
 *   other array is 0 where it is 0 (never NaN).
 * - "HitPosition" (3), "Normal" (3): the refined hit p and the normal n.
 * - "MapOcclusion": the paper's eq. 12 on the variance occlusion map, exactly
 *   what the mapper's shader computes (written with GLM to read like GLSL).
 * - "RayTracedOcclusion": NumberOfRays cosine-weighted rays over the
 *   hemisphere of n (section 3.1, eq. 3).
 * - "NeighbourhoodOcclusion": the quantity that the map approximates (section
 *   3.2, eq. 6), computed exactly by brute force from the voxels.
 * - "ShadowVisibility": 1 where the light is visible from p, else 0.
 *
 * Occlusion is in [0, 1], 1 meaning fully occluded. The mapper's shading
 * multiplies ambient and diffuse (not specular) by 1 - strength * occlusion.
 *
 * @par The contract (what the mapper must match)
 * - Field: f(p) is the trilinear interpolation of the input's scalar
 *   component 0 (data units, held as float like a 3-D texture) at world point
 *   p, from point samples at the voxel positions, clamped to the image bounds
 *   (clamp to edge). Only an identity direction matrix is supported; any
 *   other is an error. Non-finite voxels are read as the map reads them:
 *   NaN and -Inf as the lowest finite value, +Inf as the highest.
 * - Rays: pixel (i, j) of a W x H image has its ray through NDC
 *   x = 2(i+0.5)/W - 1, y = 2(j+0.5)/H - 1, from NDC z = -1 to z = +1
 *   un-projected with the inverse of
 *   camera->GetCompositeProjectionTransformMatrix(W/(double)H, -1, 1). The ray
 *   is clipped to the volume bounds and marched from its entry point e with
 *   step SampleDistance: samples e + k * SampleDistance * d, k = 0, 1, ...
 *   while inside the bounds. The hit sample is the first one on the other
 *   side of the isovalue (inside: f >= Isovalue) than the entry sample: the
 *   first crossing in either direction, as in VTK's ray caster and the
 *   mapper, so a ray that enters the volume inside the surface is shaded
 *   where it first leaves it. NumberOfRefinementSteps bisections of
 *   [previous sample, hit sample] (keeping the half whose ends lie on
 *   different sides) refine it and the hit p is the midpoint of the final
 *   bracket.
 * - Normal: n = -normalize(grad f(p)), the gradient by central differences of
 *   f with offsets +-spacing[a] along each axis a. Where |grad f| <= 1e-12
 *   (data units per world unit, as in the mapper's shader), n = -d.
 * - Map occlusion (eq. 12): voxel = largest spacing. The threshold is
 *   t_data = f(p - 0.5 * voxel * n) (OcclusionThresholdMode
 *   ThresholdHalfVoxelBelow), the Isovalue (ThresholdIsovalue) or
 *   OcclusionThresholdValue (ThresholdFixedValue); the map's
 *   normalisation gives t = (t_data - shift) * scale. With
 *   ViewDependentOcclusion, n' = normalize(n + v) where v is the unit vector
 *   from p toward the camera position (for a parallel projection: toward the
 *   camera along the direction of projection); otherwise n' = n. For each
 *   level l < NumberOfOcclusionLevels (capped by the levels the map has):
 *   q = p + n' * OcclusionOffsetScale * sigma_l with sigma_l =
 *   map->GetLevelSigma(l); (M1, M2) = trilinear interpolation of level l's
 *   "Moments" at q (that level's own origin and spacing, clamped to its
 *   bounds); mu = M1; var = max(M2 - M1 * M1, MinimumVariance);
 *   occ_l = (t <= mu) ? 1 : var / (var + (t - mu)^2). The levels combine by
 *   their maximum (OcclusionCombineMode CombineMaximum) or their average
 *   (CombineAverage).
 *
 * @par Neighbourhood occlusion
 * Each level of the map is a linear filter of the normalised voxel values:
 * halvings, separable Gaussian blurs with clamped borders, then the trilinear
 * lookup at q. Together they give, for every voxel v, a weight w_l(q, v) >= 0
 * that sums to 1, and M1 = sum_v w_l(q, v) x_v. The exact neighbourhood
 * occlusion of level l is the same filter applied to the indicator of the
 * occluding voxels: sum_v w_l(q, v) [value_v >= t_data], at the same points q
 * and thresholds as the map, combined over the levels in the same way. This
 * is what Chebyshev's bound estimates (it bounds P(x >= t)); on a two-valued
 * volume queried at the upper value it is exact, so MapOcclusion and
 * NeighbourhoodOcclusion then agree to rounding. The weights are computed
 * from the map's own kernels (vtkVarianceOcclusionMap::GetLevelKernel) as
 * separable 1-D operators per axis, and the sum runs over the voxels by brute
 * force, per pixel, because t_data differs per pixel. It is accelerated, not
 * approximated: blocks of 4^3 voxels that lie entirely on one side of t
 * contribute the product of their 1-D weight sums.
 * Comparing MapOcclusion with this isolates the error of the statistical
 * bound; comparing this with RayTracedOcclusion isolates the error of the
 * neighbourhood model itself.
 *
 * @par Ray-traced occlusion
 * NumberOfRays directions, cosine-weighted over the hemisphere around n
 * (independent random samples from a per-pixel generator seeded by
 * RandomSeed and the pixel index: deterministic, independent of threads), so
 * the plain mean of the rays' occlusion estimates eq. 2's cosine-weighted
 * integral with a standard error of at most 0.5 / sqrt(NumberOfRays). Each
 * ray starts at p + 0.01 * (smallest spacing) * n (lifted off the surface so
 * that float rounding of the field cannot make a grazing ray re-enter a flat
 * surface) and is marched with step SampleDistance up to MaximumDistance
 * from there. It is occluded where it enters the isosurface: at the
 * first sample with f >= Isovalue that follows a sample with f < Isovalue
 * (samples still inside at the start are the surface's own skin and are
 * skipped). The entry is refined by NumberOfRefinementSteps bisections to a
 * distance s. AllOrNothing counts an occluded ray as 1, LinearFalloff as
 * 1 - s / MaximumDistance (section 3.1's partial occlusion). Space outside the
 * volume's bounds is empty: a ray that leaves them is not occluded. The
 * default MaximumDistance (0: automatic) matches the footprint of the largest
 * map level used: (OcclusionOffsetScale + 2) * sigma_L, L the last level used,
 * i.e. the offset of the level's sample point plus two standard deviations
 * of its Gaussian.
 *
 * @par Shadow visibility
 * A hard shadow ray from p toward the light: along LightDirection (a
 * directional light; the direction toward the light, for a vtkLight
 * Position - FocalPoint) up to the volume's bounds, or toward LightPosition
 * (PositionalLight on) up to the light. It starts and is marched like an
 * occlusion ray; visibility is 0 if it enters the isosurface and 1
 * otherwise. A surface facing away from the light (n . L <= 0) shadows
 * itself: visibility 0.
 *
 * @par Composite blend mode (direct volume rendering)
 * With SetBlendModeToComposite() and a vtkVolumeProperty (SetVolumeProperty:
 * its scalar opacity, color, shading and ScalarOpacityUnitDistance of
 * component 0) each view ray (the same rays, clipped to the bounds and the
 * clipping planes) is marched front to back from its entry e through the
 * trilinear field f: samples e + k * SampleDistance * d, k = 0, 1, ...
 * inside the bounds (cropped samples skipped). At a sample p of value s:
 * a = the opacity function at s (exact, not tabulated; clamped to [0, 1]),
 * VTK's corrected opacity alpha_c = 1 - (1 - a)^(SampleDistance /
 * unit distance), composited front to back, C += (1 - alpha) alpha_c c and
 * alpha += (1 - alpha) alpha_c, stopping once alpha > 1 - 1/255 as VTK does.
 * Samples of a = 0 add nothing and are not shaded. Per sample:
 * - n = -normalize(grad f(p)) as above, toward the eye where
 *   |grad f| <= 1e-12; a_t, the opacity the mapper's shader reads for the
 *   sample (its 1024-entry table over the scalars' finite range, read with
 *   linear filtering).
 * - The map's occlusion o, the shader's vo_occlusion with the shared GLSL
 *   functions: the threshold T = vtkVarianceOcclusionParameters::
 *   FindOpacityThreshold(opacity, finite range, CompositeOpacityLevel)
 *   (CompositeThresholdOpacityLevel; +inf: o = 0) or T = s
 *   (CompositeThresholdSampleValue), t = (T - shift) * scale of the map.
 *   CompositeScalarMoments estimates each level with the estimator on
 *   OcclusionMap; CompositeOpacityMap takes vo_opacityMapFraction(M1) of
 *   OpacityMap (by default one built from the input as the mapper builds
 *   its GetOpacityMap()), and the cones' tangent plane is filled with a_t
 *   (vo_beyondFilledTangentPlane; fill 1 for the scalar model).
 * - The ray-traced occlusion o_rt (ComputeRayTracedOcclusion): NumberOfRays
 *   cosine-weighted directions around n, stratified in cos^2 of the polar
 *   angle, seeded per pixel and sample (deterministic). Each ray is cut into
 *   K = max(1, round(R / SampleDistance)) segments of length R / K (R =
 *   MaximumDistance, automatic as above) and sampled at their midpoints
 *   from p, through the opacity field a(f(x)) with the same correction per
 *   segment length (tabulated, 16384 entries over the scalars' finite
 *   range, linear between them: exact except within one entry of a node of
 *   the opacity function); space outside the bounds is empty. A ray's occlusion
 *   is its accumulated opacity (AllOrNothing) or the same sum with each
 *   segment's contribution weighted by 1 - distance / R (LinearFalloff); a
 *   ray stops once its transmittance is below 1e-4. o_rt is their mean.
 * - The shadow visibility V (ComputeShadowVisibility): the transmittance
 *   tau toward the light through the opacity field from p + n * (one voxel
 *   along n), as the shader's shadow origin, stepped by SampleDistance to
 *   the bounds (or to the positional light); V = 1 - ShadowStrength * w *
 *   (1 - tau), w = a_t with OpacityWeightedShadows, else 1.
 * - Lighting, VTK's split: with the color c of the color function at s,
 *   ambient = Ambient c, diffuse = Diffuse c |n . l|, specular = Specular
 *   max(n . h, 0)^SpecularPower for a headlight (l = h = toward the eye),
 *   and rgb = A ambient + A diffuse + specular, A = 1 - OcclusionStrength o
 *   (no shadows in it); without shading rgb = A c.
 * The output then holds, composited as above ("occlusion only" as the
 * mapper's OutputOcclusionOnly: grey 1 - o per sample, composited over a
 * black background):
 * - "HitMask": 1 where the composited alpha is above 0.
 * - "CompositeAlpha": the composited alpha.
 * - "CompositeMapOcclusionOnly": sum of (1 - alpha) alpha_c (1 - o).
 * - "CompositeRayTracedOcclusionOnly": the same with o_rt.
 * - "CompositeShadowOnly": the same with V (the shadow-only grey).
 * - "CompositeColor" (3): the shaded color with the map's occlusion, and
 *   "CompositeColorUnoccluded" (3): the same with A = 1.
 *
 * The work runs in parallel with vtkSMPTools, row block by row block, firing
 * ProgressEvent in between (AbortExecute stops it). RayTracedOcclusion,
 * NeighbourhoodOcclusion and ShadowVisibility can be switched off to save
 * time; their arrays are then 0.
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
