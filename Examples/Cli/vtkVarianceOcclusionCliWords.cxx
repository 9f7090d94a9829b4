#include "vtkVarianceOcclusionCliWords.h"

#include "vtkType.h"
#include "vtkVarianceOcclusionReferenceRenderer.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

namespace
{
using Mapper = vtkVarianceOcclusionVolumeMapper;
using Reference = vtkVarianceOcclusionReferenceRenderer;
// The fidelity report gives the reference renderer the mapper's values.
static_assert(int(Mapper::CombineMaximum) == int(Reference::CombineMaximum) &&
    int(Mapper::CombineAverage) == int(Reference::CombineAverage),
  "the combine modes are numbered alike");
static_assert(int(Mapper::ThresholdHalfVoxelBelow) == int(Reference::ThresholdHalfVoxelBelow) &&
    int(Mapper::ThresholdIsovalue) == int(Reference::ThresholdIsovalue) &&
    int(Mapper::ThresholdFixedValue) == int(Reference::ThresholdFixedValue),
  "the threshold modes are numbered alike");
}

//------------------------------------------------------------------------------
const vtkVarianceOcclusionCliWordTable& vtkVarianceOcclusionCliWords::Combine()
{
  static const vtkVarianceOcclusionCliWordTable table{ { "max", Mapper::CombineMaximum },
    { "average", Mapper::CombineAverage } };
  return table;
}

//------------------------------------------------------------------------------
const vtkVarianceOcclusionCliWordTable& vtkVarianceOcclusionCliWords::Threshold()
{
  // "half" and "iso": the fidelity report's first spellings.
  static const vtkVarianceOcclusionCliWordTable table{
    { "half-voxel", Mapper::ThresholdHalfVoxelBelow }, { "isovalue", Mapper::ThresholdIsovalue },
    { "half", Mapper::ThresholdHalfVoxelBelow, true }, { "iso", Mapper::ThresholdIsovalue, true }
  };
  return table;
}

//------------------------------------------------------------------------------
const vtkVarianceOcclusionCliWordTable& vtkVarianceOcclusionCliWords::Bound()
{
  static const vtkVarianceOcclusionCliWordTable table{ { "chebyshev", Mapper::BoundChebyshev },
    { "hamburger", Mapper::BoundHamburger } };
  return table;
}

//------------------------------------------------------------------------------
const vtkVarianceOcclusionCliWordTable& vtkVarianceOcclusionCliWords::Shadows()
{
  static const vtkVarianceOcclusionCliWordTable table{ { "none", Mapper::ShadowNone },
    { "hard", Mapper::ShadowHard }, { "soft", Mapper::ShadowSoft } };
  return table;
}

//------------------------------------------------------------------------------
const vtkVarianceOcclusionCliWordTable& vtkVarianceOcclusionCliWords::View()
{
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
