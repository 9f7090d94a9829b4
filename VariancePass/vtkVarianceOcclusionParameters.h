// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVarianceOcclusionParameters
 * @brief   The ambient occlusion and shadow parameters, defined once.
 *
 * What vtkVarianceOcclusionVolumeMapper draws and what
 * vtkVarianceOcclusionReferenceRenderer computes on the CPU are set by the
 * same parameters; both hold one of these, as vtkVolume holds a
 * vtkVolumeProperty, and can share one, so that a reference is always
 * computed with the mapper's settings. The enums, the ranges the setters
 * clamp to and the names the programs and PrintSelf use are here and
 * nowhere else. A NaN is refused with an error and the value kept; every
 * setter calls Modified() when the value changes.
 *
 * At a surface point, or a composite sample, each of the first
 * NumberOfOcclusionLevels levels of the map gives an estimate
 * (OcclusionEstimator) of the fraction of its neighbourhood above a
 * threshold (OcclusionThresholdMode, or CompositeThresholdMode), sampled
 * along cones that tile the hemisphere (SamplingCones, beyond the paper)
 * or along the normal as in the paper (SamplingNormal,
 * OcclusionCombineMode). In the composite blend mode the map is that of the
 * scalars or of their opacities (CompositeOcclusionModel). Shadows are hard
 * or soft (ShadowMode). docs/parameters.md has each parameter's meaning,
 * range and default, and how the models were chosen.
 *
 * @sa vtkVarianceOcclusionVolumeMapper vtkVarianceOcclusionReferenceRenderer
 * vtkVarianceOcclusionMap
 */

#ifndef vtkVarianceOcclusionParameters_h
#define vtkVarianceOcclusionParameters_h

#include "vtkFiltersVarianceOcclusionModule.h" // For export macro
#include "vtkObject.h"
#include "vtkVarianceOcclusionABINamespace.h" // For VTK_ABI_NAMESPACE_BEGIN

VTK_ABI_NAMESPACE_BEGIN
class vtkPiecewiseFunction;

class VTKFILTERSVARIANCEOCCLUSION_EXPORT vtkVarianceOcclusionParameters : public vtkObject
{
public:
  static vtkVarianceOcclusionParameters* New();
  vtkTypeMacro(vtkVarianceOcclusionParameters, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum CombineModes
  {
    CombineMaximum = 0,
    CombineAverage = 1
  };

  enum ThresholdModes
  {
    ThresholdHalfVoxelBelow = 0,
    ThresholdIsovalue = 1,
    ThresholdFixedValue = 2
  };

  enum Estimators
  {
    EstimatorChebyshev = 0,
    EstimatorFourMomentUpper = 1,
    EstimatorFourMomentLower = 2,
    EstimatorFourMomentMidpoint = 3,
    EstimatorFourMomentBlend = 4
  };

  enum SamplingModes
  {
    SamplingNormal = 0,
    SamplingCones = 1
  };

  enum CompositeOcclusionModels
  {
    CompositeScalarMoments = 0,
    CompositeOpacityMap = 1
  };

  enum CompositeThresholdModes
  {
    CompositeThresholdOpacityLevel = 0,
    CompositeThresholdSampleValue = 1
  };

  enum ShadowModes
  {
    ShadowNone = 0,
    ShadowHard = 1,
    ShadowSoft = 2
  };

  /// The ranges the setters clamp to.
  static constexpr int MaximumNumberOfOcclusionLevels = 8;
  static constexpr int MaximumNumberOfOcclusionCones = 16;
  static constexpr int MaximumNumberOfRefinementSteps = 32;
  static constexpr double MaximumOcclusionOffsetScale = 16.0;
  static constexpr double MaximumShadowLightSize = 2.0;

  ///@{
  /**
   * Darken surfaces by ambient occlusion. Default is on.
   */
  void SetAmbientOcclusion(bool enabled);
  vtkGetMacro(AmbientOcclusion, bool);
  vtkBooleanMacro(AmbientOcclusion, bool);
  ///@}

  ///@{
  /**
   * How much of the ambient and diffuse light the occlusion removes, from 0
   * (none) to 1 (all of it where fully occluded). Default is 1.
   */
  void SetOcclusionStrength(double strength);
  vtkGetMacro(OcclusionStrength, double);
  ///@}

  ///@{
  /**
   * How many map levels the occlusion samples, from the finest, 1 to 8 (at
   * most the map's number of levels is used). Default is 4.
   */
  void SetNumberOfOcclusionLevels(int levels);
  vtkGetMacro(NumberOfOcclusionLevels, int);
  ///@}

  ///@{
  /**
   * SamplingNormal: distance of each level's sample from the surface along
   * the normal, in units of that level's sigma, 0 to 16. Default is 2.
   */
  void SetOcclusionOffsetScale(double scale);
  vtkGetMacro(OcclusionOffsetScale, double);
  ///@}

  ///@{
  /**
   * SamplingNormal: how the levels' occlusions combine, CombineMaximum (the
   * paper's) or CombineAverage. Default is CombineMaximum.
   */
  void SetOcclusionCombineMode(int mode);
  vtkGetMacro(OcclusionCombineMode, int);
  void SetOcclusionCombineModeToMaximum() { this->SetOcclusionCombineMode(CombineMaximum); }
  void SetOcclusionCombineModeToAverage() { this->SetOcclusionCombineMode(CombineAverage); }
  const char* GetOcclusionCombineModeAsString();
  ///@}

  ///@{
  /**
   * The value a voxel must exceed to occlude: ThresholdHalfVoxelBelow (the
   * paper's: the value half a voxel under the surface, along the normal),
   * ThresholdIsovalue or ThresholdFixedValue (OcclusionThresholdValue).
   * Default is ThresholdHalfVoxelBelow.
   */
  void SetOcclusionThresholdMode(int mode);
  vtkGetMacro(OcclusionThresholdMode, int);
  void SetOcclusionThresholdModeToHalfVoxelBelow()
  {
    this->SetOcclusionThresholdMode(ThresholdHalfVoxelBelow);
  }
  void SetOcclusionThresholdModeToIsovalue() { this->SetOcclusionThresholdMode(ThresholdIsovalue); }
  void SetOcclusionThresholdModeToFixedValue()
  {
    this->SetOcclusionThresholdMode(ThresholdFixedValue);
  }
  const char* GetOcclusionThresholdModeAsString();
  ///@}

  ///@{
  /**
   * The threshold of ThresholdFixedValue, in data units. Default is 0.
   */
  void SetOcclusionThresholdValue(double value);
  vtkGetMacro(OcclusionThresholdValue, double);
  ///@}

  ///@{
  /**
   * SamplingNormal: sample along the normal averaged with the view vector,
   * the paper's view-dependent occlusion. Default is off.
   */
  void SetViewDependentOcclusion(bool enabled);
  vtkGetMacro(ViewDependentOcclusion, bool);
  vtkBooleanMacro(ViewDependentOcclusion, bool);
  ///@}

  ///@{
  /**
   * How a level's moments estimate the fraction of its neighbourhood at or
   * above the threshold t:
   *  - EstimatorChebyshev: the paper's one-sided bound on E[x], E[x^2], an
   *    upper bound (it never under-occludes);
   *  - EstimatorFourMomentUpper: the sharp upper bound on E[x] .. E[x^4]
   *    (the Hamburger moment problem, as in moment shadow mapping), never
   *    looser than Chebyshev's;
   *  - EstimatorFourMomentLower: the sharp lower bound;
   *  - EstimatorFourMomentMidpoint: their midpoint;
   *  - EstimatorFourMomentBlend: lower + OcclusionEstimatorBlend (upper -
   *    lower).
   * The four-moment estimators are exact for two materials at any threshold
   * and, for three, only where t equals one of the values (there the upper
   * bound). They need a map of four moments (the mapper's own map switches
   * to four). Used by ambient occlusion and soft shadows. Default is
   * EstimatorFourMomentUpper, the best against ray tracing with cones in the
   * fidelity report (README); EstimatorFourMomentMidpoint is the closest to
   * the exact neighbourhood.
   */
  void SetOcclusionEstimator(int estimator);
  vtkGetMacro(OcclusionEstimator, int);
  void SetOcclusionEstimatorToChebyshev() { this->SetOcclusionEstimator(EstimatorChebyshev); }
  void SetOcclusionEstimatorToFourMomentUpper()
  {
    this->SetOcclusionEstimator(EstimatorFourMomentUpper);
  }
  void SetOcclusionEstimatorToFourMomentLower()
  {
    this->SetOcclusionEstimator(EstimatorFourMomentLower);
  }
  void SetOcclusionEstimatorToFourMomentMidpoint()
  {
    this->SetOcclusionEstimator(EstimatorFourMomentMidpoint);
  }
  void SetOcclusionEstimatorToFourMomentBlend()
  {
    this->SetOcclusionEstimator(EstimatorFourMomentBlend);
  }
  const char* GetOcclusionEstimatorAsString();
  /// Whether an estimator reads four moments.
  static bool EstimatorNeedsFourMoments(int estimator);
  /// The weight of the upper bound in an estimator, from 0 (the lower
  /// bound) to 1 (the upper bound); blend is EstimatorFourMomentBlend's.
  static double GetUpperBoundWeight(int estimator, double blend);
  /// This object's: GetUpperBoundWeight(OcclusionEstimator, OcclusionEstimatorBlend).
  double GetOcclusionUpperBoundWeight();
  ///@}

  ///@{
  /**
   * EstimatorFourMomentBlend's weight of the upper bound, from 0 (the lower
   * bound) to 1 (the upper bound). Default is 0.5.
   */
  void SetOcclusionEstimatorBlend(double blend);
  vtkGetMacro(OcclusionEstimatorBlend, double);
  ///@}

  ///@{
  /**
   * Where the levels are sampled: SamplingNormal (the paper's) or
   * SamplingCones (directional occlusion over the hemisphere). Default is
   * SamplingCones, which correlates better with ray-traced occlusion.
   */
  void SetOcclusionSampling(int sampling);
  vtkGetMacro(OcclusionSampling, int);
  void SetOcclusionSamplingToNormal() { this->SetOcclusionSampling(SamplingNormal); }
  void SetOcclusionSamplingToCones() { this->SetOcclusionSampling(SamplingCones); }
  const char* GetOcclusionSamplingAsString();
  ///@}

  ///@{
  /**
   * SamplingCones: the number of cones, 1 to 16: one around the normal and
   * the others in a ring, each covering an equal solid angle of the
   * hemisphere. Default is 6.
   */
  void SetNumberOfOcclusionCones(int cones);
  vtkGetMacro(NumberOfOcclusionCones, int);
  ///@}

  ///@{
  /**
   * The smallest variance Chebyshev's bound uses, in normalised map units
   * squared. Default is 1e-6.
   */
  void SetMinimumVariance(double variance);
  vtkGetMacro(MinimumVariance, double);
  ///@}

  ///@{
  /**
   * Bisection steps that refine each isosurface hit between the samples
   * around the crossing, 0 to 32; 0 keeps VTK's own hit. Default is 8.
   */
  void SetNumberOfRefinementSteps(int steps);
  vtkGetMacro(NumberOfRefinementSteps, int);
  ///@}

  ///@{
  /**
   * Shadows toward each light: ShadowNone, ShadowHard (a ray that any
   * isosurface crossing blocks) or ShadowSoft (one ray that evaluates the
   * estimator on the map at a level rising with the distance travelled, as
   * an area light's penumbra grows). Default is ShadowNone.
   */
  void SetShadowMode(int mode);
  vtkGetMacro(ShadowMode, int);
  void SetShadowModeToNone() { this->SetShadowMode(ShadowNone); }
  void SetShadowModeToHard() { this->SetShadowMode(ShadowHard); }
  void SetShadowModeToSoft() { this->SetShadowMode(ShadowSoft); }
  const char* GetShadowModeAsString();
  ///@}

  ///@{
  /**
   * How much light a full shadow removes, from 0 to 1. Default is 1.
   */
  void SetShadowStrength(double strength);
  vtkGetMacro(ShadowStrength, double);
  ///@}

  ///@{
  /**
   * Size of the light for soft shadows, 0 to 2: the ratio of the
   * penumbra's width to the distance from the occluder (2: a light as wide
   * as twice its distance, all penumbra). Default is 0.1.
   */
  void SetShadowLightSize(double size);
  vtkGetMacro(ShadowLightSize, double);
  ///@}

  ///@{
  /**
   * Step of the shadow rays, in world units; 0 picks half the smallest
   * spacing for hard shadows and the finest level's sigma for soft ones.
   * A soft ray's step widens to the penumbra's footprint (ShadowLightSize
   * times the distance travelled) where that is wider, as a cone tracer's
   * does. Default is 0.
   */
  void SetShadowStepLength(double length);
  vtkGetMacro(ShadowStepLength, double);
  ///@}

  ///@{
  /**
   * Longest shadow ray, in world units; 0 marches until the ray leaves the
   * volume or reaches a positional light. Default is 0.
   */
  void SetShadowMaximumDistance(double distance);
  vtkGetMacro(ShadowMaximumDistance, double);
  ///@}

  ///@{
  /**
   * Whether material that cropping or clipping planes remove still occludes
   * and casts shadows. Default is off.
   */
  void SetCutAwayMaterialOccludes(bool occludes);
  vtkGetMacro(CutAwayMaterialOccludes, bool);
  vtkBooleanMacro(CutAwayMaterialOccludes, bool);
  ///@}

  ///@{
  /**
   * Composite blend mode: where the occlusion comes from,
   * CompositeScalarMoments (the paper's: the map of the scalars, with the
   * threshold of CompositeThresholdMode; no rebuild when the transfer
   * function changes) or CompositeOpacityMap (a map of the scalar opacity
   * transfer function applied to the scalars, rebuilt when it changes).
   * Default is CompositeScalarMoments.
   */
  void SetCompositeOcclusionModel(int model);
  vtkGetMacro(CompositeOcclusionModel, int);
  void SetCompositeOcclusionModelToScalarMoments()
  {
    this->SetCompositeOcclusionModel(CompositeScalarMoments);
  }
  void SetCompositeOcclusionModelToOpacityMap()
  {
    this->SetCompositeOcclusionModel(CompositeOpacityMap);
  }
  const char* GetCompositeOcclusionModelAsString();
  ///@}

  ///@{
  /**
   * Composite blend mode with CompositeScalarMoments: the value above which
   * material occludes. CompositeThresholdOpacityLevel: the lowest scalar
   * whose scalar opacity exceeds CompositeOpacityLevel times the largest
   * opacity over the data's range (found on the CPU when the transfer
   * function changes; where none does, nothing occludes).
   * CompositeThresholdSampleValue: the sample's own value, so that only
   * denser material occludes it. Default is CompositeThresholdOpacityLevel.
   */
  void SetCompositeThresholdMode(int mode);
  vtkGetMacro(CompositeThresholdMode, int);
  void SetCompositeThresholdModeToOpacityLevel()
  {
    this->SetCompositeThresholdMode(CompositeThresholdOpacityLevel);
  }
  void SetCompositeThresholdModeToSampleValue()
  {
    this->SetCompositeThresholdMode(CompositeThresholdSampleValue);
  }
  const char* GetCompositeThresholdModeAsString();
  ///@}

  ///@{
  /**
   * The fraction, 0 to 1, of the transfer function's largest scalar
   * opacity over the data's range that CompositeThresholdOpacityLevel
   * looks for: at one half, the material that the transfer function shows
   * at least half as opaque as its densest occludes, and a sample does not
   * count its own translucent rim; from 1, nothing occludes (the fidelity
   * report's open-surface table, docs/dvr.md). Default is 0.5.
   */
  void SetCompositeOpacityLevel(double level);
  vtkGetMacro(CompositeOpacityLevel, double);
  ///@}

  ///@{
  /**
   * Composite blend mode: whether a sample inside a layer takes the
   * occlusion and shadows of the layer's first sample along its ray, where
   * the viewer meets the layer's surface, instead of its own. A layer is a
   * run of samples met without a gap that are all occluding material (at
   * or above the CompositeThresholdOpacityLevel threshold) or all
   * translucent material under it. A sample's own neighbourhood and shadow
   * rays start inside the material whose surface is seen, which darkens an
   * open surface as much as a crease (docs/dvr.md). A layer goes on
   * across the draws a ray is marched in (depth peels or the bricks of a
   * distributed volume, not both). Off, each sample estimates its own. A
   * transparent sample ends a layer; the classes take the opacity level's
   * threshold in either CompositeThresholdMode. It matters only with
   * occlusion or shadows on. Default is on.
   */
  void SetCompositeLayerEntryOcclusion(bool enabled);
  vtkGetMacro(CompositeLayerEntryOcclusion, bool);
  vtkBooleanMacro(CompositeLayerEntryOcclusion, bool);
  ///@}

  ///@{
  /**
   * Composite blend mode: whether a sample's shadow is scaled by its own
   * scalar opacity (the transfer function's value, 0 to 1, before VTK's
   * correction for the sample distance). Default is on.
   */
  void SetOpacityWeightedShadows(bool weighted);
  vtkGetMacro(OpacityWeightedShadows, bool);
  vtkBooleanMacro(OpacityWeightedShadows, bool);
  ///@}

  ///@{
  /**
   * The names of the enums' values, without their prefix ("Maximum",
   * "HalfVoxelBelow", "FourMomentMidpoint", "Cones", "Soft"), and the value
   * of a name (case-insensitive; -1 when no value has it). The programs'
   * option words are these names.
   */
  static const char* CombineModeToString(int mode);
  static const char* ThresholdModeToString(int mode);
  static const char* EstimatorToString(int estimator);
  static const char* SamplingModeToString(int sampling);
  static const char* ShadowModeToString(int mode);
  static const char* CompositeOcclusionModelToString(int model);
  static const char* CompositeThresholdModeToString(int mode);
  static int CombineModeFromString(const char* name);
  static int ThresholdModeFromString(const char* name);
  static int EstimatorFromString(const char* name);
  static int SamplingModeFromString(const char* name);
  static int ShadowModeFromString(const char* name);
  static int CompositeOcclusionModelFromString(const char* name);
  static int CompositeThresholdModeFromString(const char* name);
  ///@}

  /**
   * CompositeThresholdOpacityLevel's threshold: the lowest scalar in [low,
   * high] at which the opacity function exceeds level times its largest
   * value over [low, high], found on a table of 4096 samples and placed
   * between the two around it linearly; +inf where none does (nothing
   * occludes, as where the function is 0 throughout). The mapper and the reference renderer
   * both use it.
   */
  static double FindOpacityThreshold(
    vtkPiecewiseFunction* opacity, double low, double high, double level);

  /// Copies every parameter of another.
  void DeepCopy(vtkVarianceOcclusionParameters* other);

protected:
  vtkVarianceOcclusionParameters() = default;
  ~vtkVarianceOcclusionParameters() override = default;

  bool AmbientOcclusion = true;
  double OcclusionStrength = 1.0;
  int NumberOfOcclusionLevels = 4;
  double OcclusionOffsetScale = 2.0;
  int OcclusionCombineMode = CombineMaximum;
  int OcclusionThresholdMode = ThresholdHalfVoxelBelow;
  double OcclusionThresholdValue = 0.0;
  bool ViewDependentOcclusion = false;
  int OcclusionEstimator = EstimatorFourMomentUpper;
  double OcclusionEstimatorBlend = 0.5;
  int OcclusionSampling = SamplingCones;
  int NumberOfOcclusionCones = 6;
  double MinimumVariance = 1e-6;
  int NumberOfRefinementSteps = 8;
  int ShadowMode = ShadowNone;
  double ShadowStrength = 1.0;
  double ShadowLightSize = 0.1;
  double ShadowStepLength = 0.0;
  double ShadowMaximumDistance = 0.0;
  bool CutAwayMaterialOccludes = false;
  int CompositeOcclusionModel = CompositeScalarMoments;
  int CompositeThresholdMode = CompositeThresholdOpacityLevel;
  double CompositeOpacityLevel = 0.5;
  bool OpacityWeightedShadows = true;
  bool CompositeLayerEntryOcclusion = true;

private:
  vtkVarianceOcclusionParameters(const vtkVarianceOcclusionParameters&) = delete;
  void operator=(const vtkVarianceOcclusionParameters&) = delete;
};

VTK_ABI_NAMESPACE_END
#endif
