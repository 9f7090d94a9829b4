// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVarianceOcclusionCliWords.h"

#include "vtkType.h"
#include "vtkVarianceOcclusionParameters.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

namespace
{
using Parameters = vtkVarianceOcclusionParameters;
}

//------------------------------------------------------------------------------
const vtkVarianceOcclusionCliWordTable& vtkVarianceOcclusionCliWords::Combine()
{
  // "max": the programs' first spelling.
  static const vtkVarianceOcclusionCliWordTable table =
    vtkVarianceOcclusionCliWordTable::FromNames(Parameters::CombineModeToString,
      Parameters::CombineAverage + 1, { { "max", Parameters::CombineMaximum, true } });
  return table;
}

//------------------------------------------------------------------------------
const vtkVarianceOcclusionCliWordTable& vtkVarianceOcclusionCliWords::Threshold()
{
  // The fixed value is a number, not a word; "half-voxel", "half" and "iso"
  // are the programs' first spellings.
  static const vtkVarianceOcclusionCliWordTable table = vtkVarianceOcclusionCliWordTable::FromNames(
    Parameters::ThresholdModeToString, Parameters::ThresholdIsovalue + 1,
    { { "half-voxel", Parameters::ThresholdHalfVoxelBelow, true },
      { "half", Parameters::ThresholdHalfVoxelBelow, true },
      { "iso", Parameters::ThresholdIsovalue, true } });
  return table;
}

//------------------------------------------------------------------------------
const vtkVarianceOcclusionCliWordTable& vtkVarianceOcclusionCliWords::Estimator()
{
  // "hamburger": the first name of the four-moment upper bound.
  static const vtkVarianceOcclusionCliWordTable table = vtkVarianceOcclusionCliWordTable::FromNames(
    Parameters::EstimatorToString, Parameters::EstimatorFourMomentBlend + 1,
    { { "hamburger", Parameters::EstimatorFourMomentUpper, true } });
  return table;
}

//------------------------------------------------------------------------------
const vtkVarianceOcclusionCliWordTable& vtkVarianceOcclusionCliWords::Sampling()
{
  static const vtkVarianceOcclusionCliWordTable table = vtkVarianceOcclusionCliWordTable::FromNames(
    Parameters::SamplingModeToString, Parameters::SamplingCones + 1);
  return table;
}

//------------------------------------------------------------------------------
const vtkVarianceOcclusionCliWordTable& vtkVarianceOcclusionCliWords::Shadows()
{
  static const vtkVarianceOcclusionCliWordTable table = vtkVarianceOcclusionCliWordTable::FromNames(
    Parameters::ShadowModeToString, Parameters::ShadowSoft + 1);
  return table;
}

//------------------------------------------------------------------------------
const vtkVarianceOcclusionCliWordTable& vtkVarianceOcclusionCliWords::CompositeModel()
{
  static const vtkVarianceOcclusionCliWordTable table = vtkVarianceOcclusionCliWordTable::FromNames(
    Parameters::CompositeOcclusionModelToString, Parameters::CompositeOpacityMap + 1);
  return table;
}

//------------------------------------------------------------------------------
const vtkVarianceOcclusionCliWordTable& vtkVarianceOcclusionCliWords::Blend()
{
  using Mapper = vtkVarianceOcclusionVolumeMapper;
  static const vtkVarianceOcclusionCliWordTable table{ { "isosurface", Mapper::ISOSURFACE_BLEND },
    { "composite", Mapper::COMPOSITE_BLEND }, { "iso", Mapper::ISOSURFACE_BLEND, true },
    { "dvr", Mapper::COMPOSITE_BLEND, true } };
  return table;
}

//------------------------------------------------------------------------------
const vtkVarianceOcclusionCliWordTable& vtkVarianceOcclusionCliWords::View()
{
  using Mapper = vtkVarianceOcclusionVolumeMapper;
  static const vtkVarianceOcclusionCliWordTable table{ { "shaded", Mapper::OutputShaded },
    { "occlusion", Mapper::OutputOcclusionOnly }, { "shadow", Mapper::OutputShadowOnly } };
  return table;
}

//------------------------------------------------------------------------------
const vtkVarianceOcclusionCliWordTable& vtkVarianceOcclusionCliWords::RawType()
{
  static const vtkVarianceOcclusionCliWordTable table{ { "uint8", VTK_UNSIGNED_CHAR },
    { "int8", VTK_SIGNED_CHAR }, { "uint16", VTK_UNSIGNED_SHORT }, { "int16", VTK_SHORT },
    { "uint32", VTK_UNSIGNED_INT }, { "int32", VTK_INT }, { "float", VTK_FLOAT },
    { "double", VTK_DOUBLE } };
  return table;
}
