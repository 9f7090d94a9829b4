// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVarianceOcclusionParameters.h"

#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <limits>
#include <vector>

VTK_ABI_NAMESPACE_BEGIN
vtkStandardNewMacro(vtkVarianceOcclusionParameters);

namespace
{
// The names of each enum, in the order of its values.
const char* const CombineModeNames[] = { "Maximum", "Average" };
const char* const ThresholdModeNames[] = { "HalfVoxelBelow", "Isovalue", "FixedValue" };
const char* const EstimatorNames[] = { "Chebyshev", "FourMomentUpper", "FourMomentLower",
  "FourMomentMidpoint", "FourMomentBlend" };
const char* const SamplingModeNames[] = { "Normal", "Cones" };
const char* const ShadowModeNames[] = { "None", "Hard", "Soft" };
const char* const CompositeOcclusionModelNames[] = { "ScalarMoments", "OpacityMap" };
const char* const CompositeThresholdModeNames[] = { "OpacityLevel", "SampleValue" };

template <int Count>
const char* NameOf(const char* const (&names)[Count], int value)
{
  return value >= 0 && value < Count ? names[value] : "Unknown";
}

template <int Count>
int ValueOf(const char* const (&names)[Count], const char* name)
{
  for (int value = 0; name && value < Count; ++value)
  {
    if (vtksys::SystemTools::Strucmp(names[value], name) == 0)
    {
      return value;
    }
  }
  return -1;
}
}

// Clamped setters that refuse NaN, which no clamp can place. They call
// Modified(): the mapper reads these values every frame into uniforms and
// does not rebuild its shader for them.
#define vtkVarianceOcclusionClampedSetter(name, type, low, high)                                   \
  void vtkVarianceOcclusionParameters::Set##name(type value)                                       \
  {                                                                                                \
    if (value != value)                                                                            \
    {                                                                                              \
      vtkErrorMacro("Set" #name ": NaN is not a value; it stays " << this->name << ".");           \
      return;                                                                                      \
    }                                                                                              \
    const type clamped = std::min<type>(high, std::max<type>(low, value));                         \
    if (clamped != this->name)                                                                     \
    {                                                                                              \
      this->name = clamped;                                                                        \
      this->Modified();                                                                            \
    }                                                                                              \
  }
vtkVarianceOcclusionClampedSetter(AmbientOcclusion, bool, false, true);
vtkVarianceOcclusionClampedSetter(OcclusionStrength, double, 0.0, 1.0);
vtkVarianceOcclusionClampedSetter(NumberOfOcclusionLevels, int, 1, MaximumNumberOfOcclusionLevels);
vtkVarianceOcclusionClampedSetter(OcclusionOffsetScale, double, 0.0, MaximumOcclusionOffsetScale);
vtkVarianceOcclusionClampedSetter(OcclusionCombineMode, int, CombineMaximum, CombineAverage);
vtkVarianceOcclusionClampedSetter(
  OcclusionThresholdMode, int, ThresholdHalfVoxelBelow, ThresholdFixedValue);
vtkVarianceOcclusionClampedSetter(OcclusionThresholdValue, double, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX);
vtkVarianceOcclusionClampedSetter(ViewDependentOcclusion, bool, false, true);
vtkVarianceOcclusionClampedSetter(
  OcclusionEstimator, int, EstimatorChebyshev, EstimatorFourMomentBlend);
vtkVarianceOcclusionClampedSetter(OcclusionEstimatorBlend, double, 0.0, 1.0);
vtkVarianceOcclusionClampedSetter(OcclusionSampling, int, SamplingNormal, SamplingCones);
vtkVarianceOcclusionClampedSetter(NumberOfOcclusionCones, int, 1, MaximumNumberOfOcclusionCones);
vtkVarianceOcclusionClampedSetter(MinimumVariance, double, 0.0, VTK_DOUBLE_MAX);
vtkVarianceOcclusionClampedSetter(NumberOfRefinementSteps, int, 0, MaximumNumberOfRefinementSteps);
vtkVarianceOcclusionClampedSetter(ShadowMode, int, ShadowNone, ShadowSoft);
vtkVarianceOcclusionClampedSetter(ShadowStrength, double, 0.0, 1.0);
vtkVarianceOcclusionClampedSetter(ShadowLightSize, double, 0.0, MaximumShadowLightSize);
vtkVarianceOcclusionClampedSetter(ShadowStepLength, double, 0.0, VTK_DOUBLE_MAX);
vtkVarianceOcclusionClampedSetter(ShadowMaximumDistance, double, 0.0, VTK_DOUBLE_MAX);
vtkVarianceOcclusionClampedSetter(CutAwayMaterialOccludes, bool, false, true);
vtkVarianceOcclusionClampedSetter(
  CompositeOcclusionModel, int, CompositeScalarMoments, CompositeOpacityMap);
vtkVarianceOcclusionClampedSetter(
  CompositeThresholdMode, int, CompositeThresholdOpacityLevel, CompositeThresholdSampleValue);
vtkVarianceOcclusionClampedSetter(CompositeOpacityLevel, double, 0.0, 1.0);
vtkVarianceOcclusionClampedSetter(OpacityWeightedShadows, bool, false, true);
vtkVarianceOcclusionClampedSetter(CompositeLayerEntryOcclusion, bool, false, true);
#undef vtkVarianceOcclusionClampedSetter

//------------------------------------------------------------------------------
const char* vtkVarianceOcclusionParameters::CombineModeToString(int mode)
{
  return NameOf(CombineModeNames, mode);
}
const char* vtkVarianceOcclusionParameters::ThresholdModeToString(int mode)
{
  return NameOf(ThresholdModeNames, mode);
}
const char* vtkVarianceOcclusionParameters::EstimatorToString(int estimator)
{
  return NameOf(EstimatorNames, estimator);
}
const char* vtkVarianceOcclusionParameters::SamplingModeToString(int sampling)
{
  return NameOf(SamplingModeNames, sampling);
}
const char* vtkVarianceOcclusionParameters::ShadowModeToString(int mode)
{
  return NameOf(ShadowModeNames, mode);
}
const char* vtkVarianceOcclusionParameters::CompositeOcclusionModelToString(int model)
{
  return NameOf(CompositeOcclusionModelNames, model);
}
const char* vtkVarianceOcclusionParameters::CompositeThresholdModeToString(int mode)
{
  return NameOf(CompositeThresholdModeNames, mode);
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionParameters::CombineModeFromString(const char* name)
{
  return ValueOf(CombineModeNames, name);
}
int vtkVarianceOcclusionParameters::ThresholdModeFromString(const char* name)
{
  return ValueOf(ThresholdModeNames, name);
}
int vtkVarianceOcclusionParameters::EstimatorFromString(const char* name)
{
  return ValueOf(EstimatorNames, name);
}
int vtkVarianceOcclusionParameters::SamplingModeFromString(const char* name)
{
  return ValueOf(SamplingModeNames, name);
}
int vtkVarianceOcclusionParameters::ShadowModeFromString(const char* name)
{
  return ValueOf(ShadowModeNames, name);
}
int vtkVarianceOcclusionParameters::CompositeOcclusionModelFromString(const char* name)
{
  return ValueOf(CompositeOcclusionModelNames, name);
}
int vtkVarianceOcclusionParameters::CompositeThresholdModeFromString(const char* name)
{
  return ValueOf(CompositeThresholdModeNames, name);
}

//------------------------------------------------------------------------------
const char* vtkVarianceOcclusionParameters::GetOcclusionCombineModeAsString()
{
  return CombineModeToString(this->OcclusionCombineMode);
}
const char* vtkVarianceOcclusionParameters::GetOcclusionThresholdModeAsString()
{
  return ThresholdModeToString(this->OcclusionThresholdMode);
}
const char* vtkVarianceOcclusionParameters::GetOcclusionEstimatorAsString()
{
  return EstimatorToString(this->OcclusionEstimator);
}
const char* vtkVarianceOcclusionParameters::GetOcclusionSamplingAsString()
{
  return SamplingModeToString(this->OcclusionSampling);
}
const char* vtkVarianceOcclusionParameters::GetShadowModeAsString()
{
  return ShadowModeToString(this->ShadowMode);
}
const char* vtkVarianceOcclusionParameters::GetCompositeOcclusionModelAsString()
{
  return CompositeOcclusionModelToString(this->CompositeOcclusionModel);
}
const char* vtkVarianceOcclusionParameters::GetCompositeThresholdModeAsString()
{
  return CompositeThresholdModeToString(this->CompositeThresholdMode);
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionParameters::EstimatorNeedsFourMoments(int estimator)
{
  return estimator != EstimatorChebyshev;
}

//------------------------------------------------------------------------------
double vtkVarianceOcclusionParameters::GetUpperBoundWeight(int estimator, double blend)
{
  switch (estimator)
  {
    case EstimatorFourMomentLower:
      return 0.0;
    case EstimatorFourMomentMidpoint:
      return 0.5;
    case EstimatorFourMomentBlend:
      return std::min(1.0, std::max(0.0, blend));
    default:
      return 1.0;
  }
}

//------------------------------------------------------------------------------
double vtkVarianceOcclusionParameters::GetOcclusionUpperBoundWeight()
{
  return GetUpperBoundWeight(this->OcclusionEstimator, this->OcclusionEstimatorBlend);
}

//------------------------------------------------------------------------------
double vtkVarianceOcclusionParameters::FindOpacityThreshold(
  vtkPiecewiseFunction* opacity, double low, double high, double level)
{
  constexpr int size = 4096;
  const double none = std::numeric_limits<double>::infinity();
  if (!opacity || !(low <= high))
  {
    return none;
  }
  if (low == high)
  {
    const double value = opacity->GetValue(low);
    return value > 0.0 && value > level * value ? low : none;
  }
  std::vector<double> table(size);
  opacity->GetTable(low, high, size, table.data());
  // A fraction of what the function shows at most, so that the same level
  // suits a translucent transfer function and an opaque one.
  const double largest = *std::max_element(table.begin(), table.end());
  if (!(largest > 0.0))
  {
    return none;
  }
  level *= largest;
  if (table[0] > level)
  {
    return low;
  }
  const double step = (high - low) / (size - 1);
  for (int i = 1; i < size; ++i)
  {
    if (table[i] > level)
    {
      const double t = (level - table[i - 1]) / (table[i] - table[i - 1]);
      return low + step * (i - 1 + std::min(1.0, std::max(0.0, t)));
    }
  }
  return none;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionParameters::DeepCopy(vtkVarianceOcclusionParameters* other)
{
  if (!other || other == this)
  {
    return;
  }
  this->SetAmbientOcclusion(other->AmbientOcclusion);
  this->SetOcclusionStrength(other->OcclusionStrength);
  this->SetNumberOfOcclusionLevels(other->NumberOfOcclusionLevels);
  this->SetOcclusionOffsetScale(other->OcclusionOffsetScale);
  this->SetOcclusionCombineMode(other->OcclusionCombineMode);
  this->SetOcclusionThresholdMode(other->OcclusionThresholdMode);
  this->SetOcclusionThresholdValue(other->OcclusionThresholdValue);
  this->SetViewDependentOcclusion(other->ViewDependentOcclusion);
  this->SetOcclusionEstimator(other->OcclusionEstimator);
  this->SetOcclusionEstimatorBlend(other->OcclusionEstimatorBlend);
  this->SetOcclusionSampling(other->OcclusionSampling);
  this->SetNumberOfOcclusionCones(other->NumberOfOcclusionCones);
  this->SetMinimumVariance(other->MinimumVariance);
  this->SetNumberOfRefinementSteps(other->NumberOfRefinementSteps);
  this->SetShadowMode(other->ShadowMode);
  this->SetShadowStrength(other->ShadowStrength);
  this->SetShadowLightSize(other->ShadowLightSize);
  this->SetShadowStepLength(other->ShadowStepLength);
  this->SetShadowMaximumDistance(other->ShadowMaximumDistance);
  this->SetCutAwayMaterialOccludes(other->CutAwayMaterialOccludes);
  this->SetCompositeOcclusionModel(other->CompositeOcclusionModel);
  this->SetCompositeThresholdMode(other->CompositeThresholdMode);
  this->SetCompositeOpacityLevel(other->CompositeOpacityLevel);
  this->SetOpacityWeightedShadows(other->OpacityWeightedShadows);
  this->SetCompositeLayerEntryOcclusion(other->CompositeLayerEntryOcclusion);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionParameters::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto onOff = [](bool value) { return value ? "On" : "Off"; };
  os << indent << "AmbientOcclusion: " << onOff(this->AmbientOcclusion) << "\n";
  os << indent << "OcclusionStrength: " << this->OcclusionStrength << "\n";
  os << indent << "NumberOfOcclusionLevels: " << this->NumberOfOcclusionLevels << "\n";
  os << indent << "OcclusionOffsetScale: " << this->OcclusionOffsetScale << "\n";
  os << indent << "OcclusionCombineMode: " << this->GetOcclusionCombineModeAsString() << "\n";
  os << indent << "OcclusionThresholdMode: " << this->GetOcclusionThresholdModeAsString() << "\n";
  os << indent << "OcclusionThresholdValue: " << this->OcclusionThresholdValue << "\n";
  os << indent << "ViewDependentOcclusion: " << onOff(this->ViewDependentOcclusion) << "\n";
  os << indent << "OcclusionEstimator: " << this->GetOcclusionEstimatorAsString() << "\n";
  os << indent << "OcclusionEstimatorBlend: " << this->OcclusionEstimatorBlend << "\n";
  os << indent << "OcclusionSampling: " << this->GetOcclusionSamplingAsString() << "\n";
  os << indent << "NumberOfOcclusionCones: " << this->NumberOfOcclusionCones << "\n";
  os << indent << "MinimumVariance: " << this->MinimumVariance << "\n";
  os << indent << "NumberOfRefinementSteps: " << this->NumberOfRefinementSteps << "\n";
  os << indent << "ShadowMode: " << this->GetShadowModeAsString() << "\n";
  os << indent << "ShadowStrength: " << this->ShadowStrength << "\n";
  os << indent << "ShadowLightSize: " << this->ShadowLightSize << "\n";
  os << indent << "ShadowStepLength: " << this->ShadowStepLength << "\n";
  os << indent << "ShadowMaximumDistance: " << this->ShadowMaximumDistance << "\n";
  os << indent << "CutAwayMaterialOccludes: " << onOff(this->CutAwayMaterialOccludes) << "\n";
  os << indent << "CompositeOcclusionModel: " << this->GetCompositeOcclusionModelAsString() << "\n";
  os << indent << "CompositeThresholdMode: " << this->GetCompositeThresholdModeAsString() << "\n";
  os << indent << "CompositeOpacityLevel: " << this->CompositeOpacityLevel << "\n";
  os << indent << "OpacityWeightedShadows: " << onOff(this->OpacityWeightedShadows) << "\n";
  os << indent << "CompositeLayerEntryOcclusion: " << onOff(this->CompositeLayerEntryOcclusion)
     << "\n";
}
VTK_ABI_NAMESPACE_END
