// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVarianceOcclusionVolumeRepresentation.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkImageMagnitude.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkScalarsToColors.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionParameters.h"
#include "vtkVarianceOcclusionVolumeMapper.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkVarianceOcclusionVolumeRepresentation);

//------------------------------------------------------------------------------
vtkVarianceOcclusionVolumeRepresentation::vtkVarianceOcclusionVolumeRepresentation()
{
  // The superclass made a vtkMultiBlockVolumeMapper; its RequestData hands
  // this mapper the image (the superclass warns for partitioned input, which
  // only a multiblock mapper draws) and UpdateMapperParameters the array,
  // scalar mode and cropping, through vtkVolumeMapper's API.
  this->VolumeMapper = vtkSmartPointer<vtkVarianceOcclusionVolumeMapper>::New();
}

//------------------------------------------------------------------------------
vtkVarianceOcclusionVolumeRepresentation::~vtkVarianceOcclusionVolumeRepresentation() = default;

//------------------------------------------------------------------------------
vtkVarianceOcclusionVolumeMapper*
vtkVarianceOcclusionVolumeRepresentation::GetVarianceOcclusionMapper()
{
  return vtkVarianceOcclusionVolumeMapper::SafeDownCast(this->VolumeMapper);
}

//------------------------------------------------------------------------------
vtkVarianceOcclusionParameters* vtkVarianceOcclusionVolumeRepresentation::GetParameters()
{
  return this->GetVarianceOcclusionMapper()->GetOcclusionParameters();
}

//------------------------------------------------------------------------------
// The parameters' own setters clamp, refuse NaN with an error and keep the
// shader; nothing here needs a pipeline update.
#define vtkVarianceOcclusionForward(name, type)                                                    \
  void vtkVarianceOcclusionVolumeRepresentation::SetVarianceOcclusion##name(type value)            \
  {                                                                                                \
    this->GetParameters()->Set##name(value);                                                       \
  }
vtkVarianceOcclusionForward(AmbientOcclusion, bool);
vtkVarianceOcclusionForward(OcclusionStrength, double);
vtkVarianceOcclusionForward(NumberOfOcclusionLevels, int);
vtkVarianceOcclusionForward(OcclusionSampling, int);
vtkVarianceOcclusionForward(NumberOfOcclusionCones, int);
vtkVarianceOcclusionForward(OcclusionEstimator, int);
vtkVarianceOcclusionForward(OcclusionEstimatorBlend, double);
vtkVarianceOcclusionForward(OcclusionOffsetScale, double);
vtkVarianceOcclusionForward(OcclusionCombineMode, int);
vtkVarianceOcclusionForward(OcclusionThresholdMode, int);
vtkVarianceOcclusionForward(OcclusionThresholdValue, double);
vtkVarianceOcclusionForward(ViewDependentOcclusion, bool);
vtkVarianceOcclusionForward(MinimumVariance, double);
vtkVarianceOcclusionForward(NumberOfRefinementSteps, int);
vtkVarianceOcclusionForward(ShadowMode, int);
vtkVarianceOcclusionForward(ShadowStrength, double);
vtkVarianceOcclusionForward(ShadowLightSize, double);
vtkVarianceOcclusionForward(ShadowStepLength, double);
vtkVarianceOcclusionForward(ShadowMaximumDistance, double);
vtkVarianceOcclusionForward(CutAwayMaterialOccludes, bool);
vtkVarianceOcclusionForward(CompositeOcclusionModel, int);
vtkVarianceOcclusionForward(CompositeThresholdMode, int);
vtkVarianceOcclusionForward(CompositeOpacityLevel, double);
vtkVarianceOcclusionForward(OpacityWeightedShadows, bool);
vtkVarianceOcclusionForward(CompositeLayerEntryOcclusion, bool);
#undef vtkVarianceOcclusionForward

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeRepresentation::SetVarianceOcclusionOutputMode(int mode)
{
  this->GetVarianceOcclusionMapper()->SetOutputMode(mode);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeRepresentation::SetVarianceOcclusionMapBuildMode(int mode)
{
  this->GetVarianceOcclusionMapper()->SetMapBuildMode(mode);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeRepresentation::SetVarianceOcclusionPrecomputeCompositeOcclusion(
  bool precompute)
{
  this->GetVarianceOcclusionMapper()->SetPrecomputeCompositeOcclusion(precompute);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeRepresentation::SetVarianceOcclusionPrecomputeCompositeShadows(
  bool precompute)
{
  this->GetVarianceOcclusionMapper()->SetPrecomputeCompositeShadows(precompute);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeRepresentation::SetVarianceOcclusionCompositeLightVolumeLevel(
  int level)
{
  this->GetVarianceOcclusionMapper()->SetCompositeLightVolumeLevel(level);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeRepresentation::SetVarianceOcclusionCompositeDimLightVolumeLevel(
  int level)
{
  this->GetVarianceOcclusionMapper()->SetCompositeDimLightVolumeLevel(level);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeRepresentation::SetGlobalIlluminationReach(float value)
{
  this->GetVarianceOcclusionMapper()->SetGlobalIlluminationReach(value);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeRepresentation::SetVolumetricScatteringBlending(float value)
{
  this->GetVarianceOcclusionMapper()->SetVolumetricScatteringBlending(value);
  this->Modified();
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionVolumeRepresentation::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestUpdateExtent(request, inputVector, outputVector))
  {
    return 0;
  }
  const int ghosts = this->GetRequestedGhostLevels();
  for (int port = 0; port < this->GetNumberOfInputPorts(); ++port)
  {
    for (int i = 0; i < inputVector[port]->GetNumberOfInformationObjects(); ++i)
    {
      vtkInformation* info = inputVector[port]->GetInformationObject(i);
      const int asked = info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS())
        ? info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS())
        : 0;
      if (ghosts > asked)
      {
        info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), ghosts);
      }
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionVolumeRepresentation::IsDistributed()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return controller && controller->GetNumberOfProcesses() > 1;
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionVolumeRepresentation::GetRequestedGhostLevels()
{
  if (!IsDistributed())
  {
    return 0;
  }
  // The width for levels 0 and 1, plus what RequestData may crop to align
  // the brick's start with the whole volume's lattice of those levels.
  return vtkVarianceOcclusionMap::GetGhostWidthForLocalLevels(this->GetMapStartLevel(), 2) +
    this->GetLocalLevelAlignment() - 1;
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionVolumeRepresentation::GetMapStartLevel()
{
  vtkVarianceOcclusionMap* map = this->GetVarianceOcclusionMapper()->GetOcclusionMap();
  return map ? map->GetStartLevel() : 1;
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionVolumeRepresentation::GetLocalLevelAlignment()
{
  // Level L halves the input StartLevel + L times from the brick's first
  // point: levels 0 and 1 fall on the serial map's voxels where that point
  // is a multiple of 2^(StartLevel + 1) from the whole extent's first one.
  return 1 << (this->GetMapStartLevel() + 1);
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionVolumeRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->PieceExtent[0] = this->PieceExtent[2] = this->PieceExtent[4] = 0;
  this->PieceExtent[1] = this->PieceExtent[3] = this->PieceExtent[5] = -1;
  if (!this->Superclass::RequestData(request, inputVector, outputVector))
  {
    return 0;
  }
  this->SomeRankEmpty = false;
  if (!IsDistributed())
  {
    return 1;
  }
  vtkImageData* input = inputVector[0]->GetNumberOfInformationObjects() == 1
    ? vtkImageData::GetData(inputVector[0], 0)
    : nullptr;
  vtkImageData* cropped = vtkImageData::SafeDownCast(this->Cache);
  // Every rank updates its representation together: find out whether every
  // rank holds a piece. The map's collective build needs all of them to
  // render, and a rank without data draws nothing (it would never join):
  // with a volume on some ranks only, each rank renders alone.
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  int mine = input && input->GetNumberOfPoints() > 0 ? 1 : 0, all = 0;
  controller->AllReduce(&mine, &all, 1, vtkCommunicator::MIN_OP);
  if (all == 0)
  {
    this->SomeRankEmpty = true;
    if (controller->GetLocalProcessId() == 0)
    {
      vtkWarningMacro("The volume is held by some ranks only (a reader such as ParaView's "
                      ".mha reader puts it all on rank 0): the occlusion is computed on each "
                      "rank alone. Distribute it first, e.g. with the ResampleToImage or "
                      "RedistributeDataSet filter, or save it as .vti/.pvti, which readers "
                      "split among the ranks.");
    }
    return 1;
  }
  if (!input || !cropped || !input->HasAnyGhostCells())
  {
    // No ghost layers: the superclass's cache is the piece (the map finds
    // it has no interior ghost width and makes every level global).
    return 1;
  }
  // The superclass cropped the ghost cells away (vtkGetNonGhostExtent):
  // that extent is the owned piece, and its bounds, which the view's
  // ordered compositing sorts the ranks by, stay the superclass's. The
  // mapper gets the ghost layers too: its rays sample only the piece.
  cropped->GetExtent(this->PieceExtent);
  vtkNew<vtkImageData> cache;
  cache->ShallowCopy(input);
  // The map's local levels are built from the brick's first point: crop
  // the ghost layers below the piece to the whole volume's lattice of those
  // levels (the request asked for the layers this costs). Without it a
  // brick that starts off that lattice reads local levels shifted by a
  // voxel or more against the serial map's (4/255 mean on the Wavelet).
  const int alignment = this->GetLocalLevelAlignment();
  int extent[6];
  cache->GetExtent(extent);
  bool crop = false;
  for (int axis = 0; axis < 3; ++axis)
  {
    const int whole = this->WholeExtent[2 * axis];
    const int offset = extent[2 * axis] - whole;
    if (extent[2 * axis] < this->PieceExtent[2 * axis] && offset % alignment != 0)
    {
      const int aligned = whole + (offset + alignment - 1) / alignment * alignment;
      extent[2 * axis] = std::min(aligned, this->PieceExtent[2 * axis]);
      crop = true;
    }
  }
  if (crop)
  {
    cache->Crop(extent);
  }
  // VTK's ray caster blanks the samples next to ghost cells (its in_blanking
  // texture), a seam where the bricks meet; the mapper's rays sample only
  // the piece, which SetPieceExtent tells it.
  cache->GetPointData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  cache->GetCellData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  this->VolumeMapper->SetInputData(cache);
  this->Cache = cache.GetPointer();
  return 1;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeRepresentation::ConfigureMapperForRanks(
  vtkVarianceOcclusionVolumeMapper* mapper)
{
  if (!IsDistributed() || this->SomeRankEmpty)
  {
    if (mapper->GetController())
    {
      mapper->SetController(nullptr);
    }
    return;
  }
  mapper->SetController(vtkMultiProcessController::GetGlobalController());
  mapper->SetWholeExtent(this->WholeExtent);
  mapper->SetPieceExtent(this->PieceExtent);
  // The bricks sample one lattice of steps: every rank must step alike.
  // VTK's automatic sample distance divides the finest spacing by a
  // reduction factor that each rank draws from its own frame times; fix
  // it at that spacing (the automatic value at full quality).
  if (vtkImageData* in = vtkImageData::SafeDownCast(mapper->GetInputDataObject(0, 0)))
  {
    const double* spacing = in->GetSpacing();
    const double step =
      std::min({ std::abs(spacing[0]), std::abs(spacing[1]), std::abs(spacing[2]) });
    mapper->SetAutoAdjustSampleDistances(0);
    if (step > 0.0 && mapper->GetSampleDistance() != static_cast<float>(step))
    {
      mapper->SetSampleDistance(static_cast<float>(step));
    }
  }
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeRepresentation::UpdateMapperParameters()
{
  this->Superclass::UpdateMapperParameters();
  vtkVarianceOcclusionVolumeMapper* mapper = this->GetVarianceOcclusionMapper();
  vtkImageData* input = vtkImageData::SafeDownCast(mapper->GetInputDataObject(0, 0));
  if (input == this->MagnitudeInput.GetPointer() && this->MagnitudeSource)
  {
    // Still connected to last frame's magnitude: look at what it was made of.
    input = this->MagnitudeSource;
  }
  vtkColorTransferFunction* ctf = this->Property->GetRGBTransferFunction(0);
  const char* name = mapper->GetArrayName();
  vtkDataArray* array =
    (input && name && mapper->GetScalarMode() != VTK_SCALAR_MODE_USE_CELL_FIELD_DATA)
    ? input->GetPointData()->GetArray(name)
    : nullptr;
  const int components = array ? array->GetNumberOfComponents() : 1;
  const bool independent = this->Property->GetIndependentComponents() != 0;
  if (array && components > 1 && independent && ctf)
  {
    if (ctf->GetVectorMode() == vtkScalarsToColors::MAGNITUDE)
    {
      // The ray caster has no magnitude mode: render an array of it, in a
      // shallow copy of the input, made again when the data or array change.
      const std::string magnitudeName = std::string(name) + "_Magnitude";
      if (!this->MagnitudeInput || this->MagnitudeSource != input ||
        this->MagnitudeSourceTime != input->GetMTime() || this->MagnitudeArrayName != magnitudeName)
      {
        vtkNew<vtkImageData> source;
        source->ShallowCopy(input);
        source->GetPointData()->SetActiveScalars(name);
        vtkNew<vtkImageMagnitude> magnitude;
        magnitude->SetInputData(source);
        magnitude->Update();
        vtkDataArray* values = magnitude->GetOutput()->GetPointData()->GetScalars();
        if (!values)
        {
          vtkErrorMacro("Cannot compute the magnitude of array " << name);
          return;
        }
        values->SetName(magnitudeName.c_str());
        this->MagnitudeInput = vtkSmartPointer<vtkImageData>::New();
        this->MagnitudeInput->ShallowCopy(input);
        this->MagnitudeInput->GetPointData()->AddArray(values);
        this->MagnitudeSource = input;
        this->MagnitudeSourceTime = input->GetMTime();
        this->MagnitudeArrayName = magnitudeName;
      }
      mapper->SetInputData(this->MagnitudeInput);
      mapper->SelectScalarArray(magnitudeName.c_str());
    }
    else
    {
      // vtkSmartVolumeMapper's rule: the first transfer functions on the
      // chosen component, the other components weighted 0 (the mapper's
      // crossing component is the first of largest weight).
      const int component = std::min(std::max(ctf->GetVectorComponent(), 0), components - 1);
      this->Property->SetColor(component, ctf);
      if (vtkPiecewiseFunction* opacity = this->Property->GetScalarOpacity(0))
      {
        this->Property->SetScalarOpacity(component, opacity);
      }
      for (int c = 0; c < components; ++c)
      {
        this->Property->SetComponentWeight(c, c == component ? 1.0 : 0.0);
      }
    }
  }
  this->ConfigureMapperForRanks(mapper);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mapper:\n";
  this->VolumeMapper->PrintSelf(os, indent.GetNextIndent());
}
