#include "vtkVarianceOcclusionVolumeRepresentation.h"

#include "vtkAlgorithmOutput.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageMagnitude.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkScalarsToColors.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkVarianceOcclusionParameters.h"
#include "vtkVarianceOcclusionVolumeMapper.h"
#include "vtkVolumeProperty.h"

#include <algorithm>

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
