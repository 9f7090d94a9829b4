// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkVarianceOcclusionAmbientVolume.h"
#include "vtkVarianceOcclusionCutRule.h"
#include "vtkVarianceOcclusionFrameUniforms.h"
#include "vtkVarianceOcclusionGPUMapBuilder.h"
#include "vtkVarianceOcclusionLightVolume.h"
#include "vtkVarianceOcclusionMap.h"
#include "vtkVarianceOcclusionMapInputs.h"
#include "vtkVarianceOcclusionPass.h"
#include "vtkVarianceOcclusionShaderFunctions.h"
#include "vtkVarianceOcclusionStandIn.h"
#include "vtkVarianceOcclusionVisibleLattice.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderPass.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkVarianceOcclusionOpenGL.h"
#include "vtkVersionMacros.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

VTK_ABI_NAMESPACE_BEGIN
namespace
{
/// Whether the window's OpenGL is a software rasteriser.
bool IsSoftwareRenderer(vtkOpenGLRenderWindow* window)
{
  if (!window)
  {
    return false;
  }
  window->MakeCurrent();
  return vtkVarianceOcclusionOpenGL::IsSoftwareRenderer();
}
}

namespace
{
using Frame = vtkVarianceOcclusionFrameUniforms;

/// The property's gradient opacity function, or null: unlike the getters,
/// creates no default one (which would turn gradient opacity on in VTK).
vtkPiecewiseFunction* StoredGradientOpacity(vtkVolumeProperty* property, int component)
{
  return property->HasGradientOpacity(component) ? property->GetStoredGradientOpacity(component)
                                                 : nullptr;
}
constexpr int ColorTableSize = 1024;

}

class vtkVarianceOcclusionVolumeMapper::vtkInternals
{
public:
  vtkSmartPointer<vtkVarianceOcclusionMap> Map;
  vtkSmartPointer<vtkVarianceOcclusionMap> OwnMap; // kept, so that its address stays its own
  // The composite blend mode's opacity map, its input (the scalar opacity
  // of each voxel), what that was made from, and the map the levels of
  // this frame come from (Map or OpacityMap).
  vtkNew<vtkVarianceOcclusionMap> OpacityMap;
  vtkNew<vtkImageData> OpacityImage;
  vtkDataArray* OpacitySource = nullptr;
  vtkMTimeType OpacitySourceTime = 0;
  vtkPiecewiseFunction* OpacityFunction = nullptr;
  vtkMTimeType OpacityFunctionTime = 0;
  int OpacityComponent = -1;
  std::vector<double> OpacitySignature; // of the cuts it was made with
  vtkVarianceOcclusionMap* ActiveMap = nullptr;
  double ScalarRange[2] = { 0.0, 1.0 }; // of the map's component, finite
  vtkSmartPointer<vtkVarianceOcclusionPass> Pass;
  std::vector<vtkSmartPointer<vtkTextureObject>> LevelTextures;
  int UploadedBuild = -1;
  // What the level textures hold: four moments or two, half floats or not.
  bool FourMomentsUploaded = false;
  bool HalfFloatsUploaded = false;
  vtkVarianceOcclusionMap* UploadedMap = nullptr;
  // The GPU build of the own map: its builder, whether the level textures
  // are its own, and what its levels were built from (the map's input, the
  // larger of its and the map's MTimes, the window) and placed at.
  vtkSmartPointer<vtkVarianceOcclusionGPUMapBuilder> GPUBuilder;
  bool MapOnGPU = false;
  vtkDataObject* GPUBuildInput = nullptr;
  vtkMTimeType GPUBuildTime = 0;
  vtkOpenGLRenderWindow* GPUBuildWindow = nullptr;
  double GPULevelOrigin[3] = { 0.0, 0.0, 0.0 };
  bool GPUBroken = false; // a GPU build failed: the CPU until the mode changes
  // The input and time of the last plan that did not fit the GPU: not tried
  // again (each try plans, which marks the map modified) until they change.
  vtkDataObject* GPUUnfitInput = nullptr;
  vtkMTimeType GPUUnfitTime = 0;
  bool WarnedGPULimits = false;
  bool WarnedGPUIneligible = false;
  vtkSmartPointer<vtkTextureObject> ColorTable;
  vtkMTimeType ColorTableTime = 0;
  double ColorTableRange[2] = { 0.0, 1.0 };
  int ColorTableComponent = -1;
  vtkObject* ColorTableTransfer = nullptr;
  vtkPiecewiseFunction* ColorTableOpacity = nullptr;
  std::vector<float> OpacityTable; // the color table's alpha
  // The composite blend mode's precomputed occlusion, and whether this
  // frame reads it.
  vtkNew<vtkVarianceOcclusionAmbientVolume> AmbientVolume;
  bool AmbientVolumeInUse = false;
  // Its soft shadows, per light, and how many textures of them this frame
  // reads (0: marched per sample).
  vtkNew<vtkVarianceOcclusionLightVolume> LightVolume;
  int LightVolumeTextures = 0;
  // The level whose lattice each texture is on, and per level above 0 its
  // mask of the voxels a drawn sample's read may take, made from the level
  // 0 mask's change count Version on a lattice of Dimensions.
  std::vector<int> LightVolumeLevels;
  struct CoarseMask
  {
    std::vector<unsigned char> Visible;
    int Version = -1;
    double Margin = 0.0; // in level 0 spacings
    int Dimensions[3] = { 0, 0, 0 };
    int Revision = 0; // counts the masks made, the light volumes' version of it
  };
  CoarseMask CoarseVisible[vtkVarianceOcclusionVolumeMapper::MaximumLightVolumeLevel + 1];
  // The lattice voxels a drawn sample may read: the occlusion volume
  // computes only those, the light volumes skip the others.
  vtkVarianceOcclusionVisibleLattice VisibleLattice;
  vtkSmartPointer<vtkImageData> LastShadows;
  Frame Uniforms;
  vtkWeakPointer<vtkOpenGLRenderWindow> LastWindow;

  std::string MapArraySelection; // empty: the active scalars
  // The map's input when cuts apply: the map's component, with what is cut
  // away set to its lowest value; and what it was made from.
  vtkNew<vtkImageData> VisibleInput;
  std::vector<double> VisibleSignature;
  vtkDataArray* VisibleSource = nullptr;
  vtkMTimeType VisibleSourceTime = 0;
  int VisibleComponent = -1;
  bool WarnedExternalMap = false;
  // The rendered scalars with non-finite values replaced, and the array and
  // time they were made from (or found finite at).
  vtkSmartPointer<vtkDataArray> FiniteScalars;
  vtkDataArray* CheckedScalars = nullptr;
  vtkMTimeType CheckedTime = 0;
  bool WarnedMoments = false;
  bool WarnedLights = false;
  bool WarnedGhostArrays = false;
  bool WarnedIsovalues = false;
  bool WarnedStock = false;
  bool WarnedNoIsovalue = false;
  bool WarnedNoSlicePlane = false;
  bool WarnedShadowStep = false;
  bool WarnedNonFiniteIsovalue = false;

  // What the superclass renders instead of the user's volume.
  vtkVarianceOcclusionStandIn StandIn;
  bool WarnedLightCap = false;
};

//------------------------------------------------------------------------------
vtkStandardNewMacro(vtkVarianceOcclusionVolumeMapper);

//------------------------------------------------------------------------------
vtkVarianceOcclusionVolumeMapper::vtkVarianceOcclusionVolumeMapper()
  : Parameters(vtkSmartPointer<vtkVarianceOcclusionParameters>::New())
  , Internals(new vtkInternals)
{
  this->Internals->Map = vtkSmartPointer<vtkVarianceOcclusionMap>::New();
  this->Internals->OwnMap = this->Internals->Map;
  this->Internals->ActiveMap = this->Internals->Map;
  // Opacities lie in [0, 1]; zero, outside the volume too, occludes nothing.
  this->Internals->OpacityMap->SetNormalizationRange(0.0, 1.0);
  this->Internals->OpacityMap->SetNumberOfMoments(2);
  this->Internals->Pass = vtkSmartPointer<vtkVarianceOcclusionPass>::New();
  this->Internals->Pass->Mapper = this;
  this->Internals->Pass->Uniforms = &this->Internals->Uniforms;
}

//------------------------------------------------------------------------------
vtkVarianceOcclusionVolumeMapper::~vtkVarianceOcclusionVolumeMapper()
{
  this->Internals->Pass->Mapper = nullptr;
  this->Internals->Pass->Uniforms = nullptr;
}
//------------------------------------------------------------------------------
// Setting the output mode needs no Modified(), which would make VTK rebuild
// the shader (hundreds of ms on a software GL): a uniform carries it.
void vtkVarianceOcclusionVolumeMapper::SetOutputMode(int mode)
{
  this->OutputMode = std::min<int>(OutputShadowOnly, std::max<int>(OutputShaded, mode));
}

//------------------------------------------------------------------------------
// No Modified(): the shader structure follows it (vtkVarianceOcclusionPass).
void vtkVarianceOcclusionVolumeMapper::SetCompositeIsosurfaces(bool enabled)
{
  this->CompositeIsosurfaces = enabled;
}

//------------------------------------------------------------------------------
// No Modified(): the shader structure follows it.
void vtkVarianceOcclusionVolumeMapper::SetPrecomputeCompositeOcclusion(bool precompute)
{
  this->PrecomputeCompositeOcclusion = precompute;
}

//------------------------------------------------------------------------------
// No Modified(): the shader structure follows it.
void vtkVarianceOcclusionVolumeMapper::SetPrecomputeCompositeShadows(bool precompute)
{
  this->PrecomputeCompositeShadows = precompute;
}

//------------------------------------------------------------------------------
// No Modified(): the light volumes and the shader structure follow it.
void vtkVarianceOcclusionVolumeMapper::SetCompositeLightVolumeLevel(int level)
{
  this->CompositeLightVolumeLevel = std::max(0, std::min(level, 1));
}

void vtkVarianceOcclusionVolumeMapper::SetCompositeDimLightVolumeLevel(int level)
{
  this->CompositeDimLightVolumeLevel = std::max(0, std::min(level, MaximumLightVolumeLevel));
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionVolumeMapper::GetCompositeShadowsPrecomputed()
{
  return this->Internals->LightVolumeTextures > 0;
}

//------------------------------------------------------------------------------
vtkImageData* vtkVarianceOcclusionVolumeMapper::GetCompositeShadowVolume(int light)
{
  this->Internals->LastShadows = this->Internals->LightVolume->GetShadows(light);
  return this->Internals->LastShadows;
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionVolumeMapper::GetNumberOfCompositeShadowBuilds()
{
  return this->Internals->LightVolume->GetNumberOfBuilds();
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionVolumeMapper::GetCompositeOcclusionPrecomputed()
{
  return this->Internals->AmbientVolumeInUse;
}

//------------------------------------------------------------------------------
vtkImageData* vtkVarianceOcclusionVolumeMapper::GetCompositeOcclusionVolume()
{
  return this->Internals->AmbientVolume->GetVolume();
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionVolumeMapper::GetNumberOfCompositeOcclusionBuilds()
{
  return this->Internals->AmbientVolume->GetNumberOfBuilds();
}

//------------------------------------------------------------------------------
// No Modified() either: the mode decides where the map is built, which the
// shader does not depend on.
void vtkVarianceOcclusionVolumeMapper::SetMapBuildMode(int mode)
{
  const int clamped = std::min<int>(MapBuildGPU, std::max<int>(MapBuildAutomatic, mode));
  if (clamped != this->MapBuildMode)
  {
    this->MapBuildMode = clamped;
    this->Internals->GPUBroken = false;
    this->Internals->WarnedGPULimits = false;
    this->Internals->WarnedGPUIneligible = false;
    this->Internals->GPUUnfitInput = nullptr;
  }
}

//------------------------------------------------------------------------------
const char* vtkVarianceOcclusionVolumeMapper::GetMapBuildModeAsString()
{
  const char* names[] = { "Automatic", "CPU", "GPU" };
  return names[this->MapBuildMode];
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionVolumeMapper::GetMapBuiltOnGPU()
{
  return this->Internals->MapOnGPU;
}

//------------------------------------------------------------------------------
const char* vtkVarianceOcclusionVolumeMapper::GetOutputModeAsString()
{
  const char* names[] = { "Shaded", "OcclusionOnly", "ShadowOnly" };
  return names[this->OutputMode];
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeMapper::SetOcclusionParameters(
  vtkVarianceOcclusionParameters* parameters)
{
  if (parameters)
  {
    this->Parameters = parameters;
  }
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeMapper::SetOcclusionMap(vtkVarianceOcclusionMap* map)
{
  map = map ? map : this->Internals->OwnMap.GetPointer(); // nullptr: the mapper's own
  if (map == this->Internals->Map)
  {
    return;
  }
  this->Internals->Map = map;
  this->Internals->ActiveMap = map;
  this->Internals->UploadedBuild = -1;
  this->Internals->WarnedMoments = false;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeMapper::SetController(vtkMultiProcessController* controller)
{
  this->Internals->OwnMap->SetController(controller);
}

//------------------------------------------------------------------------------
vtkMultiProcessController* vtkVarianceOcclusionVolumeMapper::GetController()
{
  return this->Internals->OwnMap->GetController();
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeMapper::SetWholeExtent(int extent[6])
{
  this->Internals->OwnMap->SetWholeExtent(extent);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeMapper::SetPieceExtent(int extent[6])
{
  this->Internals->OwnMap->SetPieceExtent(extent);
}

//------------------------------------------------------------------------------
int* vtkVarianceOcclusionVolumeMapper::GetWholeExtent()
{
  return this->Internals->OwnMap->GetWholeExtent();
}

//------------------------------------------------------------------------------
int* vtkVarianceOcclusionVolumeMapper::GetPieceExtent()
{
  return this->Internals->OwnMap->GetPieceExtent();
}

//------------------------------------------------------------------------------
vtkVarianceOcclusionMap* vtkVarianceOcclusionVolumeMapper::GetOcclusionMap()
{
  return this->Internals->Map;
}

//------------------------------------------------------------------------------
vtkVarianceOcclusionMap* vtkVarianceOcclusionVolumeMapper::GetOpacityMap()
{
  return this->Internals->OpacityMap;
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionVolumeMapper::GetNumberOfOpacityMapBuilds()
{
  return this->Internals->OpacityMap->GetNumberOfBuilds();
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionVolumeMapper::GetNumberOfMapBuilds()
{
  const vtkInternals& in = *this->Internals;
  return in.Map->GetNumberOfBuilds() + (in.GPUBuilder ? in.GPUBuilder->GetNumberOfBuilds() : 0);
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionVolumeMapper::GetNumberOfShaderBuilds()
{
  return this->Internals->Pass->GetNumberOfShaderBuilds();
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionVolumeMapper::GetOcclusionInjectionFailed()
{
  return this->Internals->Pass->GetInjectionFailed();
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionVolumeMapper::GetLightingTermsScaled()
{
  return this->Internals->Pass->GetLightingTermsScaled();
}

//------------------------------------------------------------------------------
std::string vtkVarianceOcclusionVolumeMapper::GetShaderDialect()
{
  return this->Internals->Pass->GetShaderDialect().GetName();
}

//------------------------------------------------------------------------------
std::string vtkVarianceOcclusionVolumeMapper::GetShaderDialectProblems()
{
  std::string problems;
  for (const std::string& problem : this->Internals->Pass->GetShaderDialect().GetProblems())
  {
    problems += problem + "\n";
  }
  return problems;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  for (auto& texture : this->Internals->LevelTextures)
  {
    texture->ReleaseGraphicsResources(window);
  }
  this->Internals->LevelTextures.clear();
  this->Internals->UploadedBuild = -1;
  if (this->Internals->GPUBuilder)
  {
    this->Internals->GPUBuilder->ReleaseGraphicsResources(window);
  }
  this->Internals->MapOnGPU = false;
  this->Internals->GPUBuildWindow = nullptr;
  if (this->Internals->ColorTable)
  {
    this->Internals->ColorTable->ReleaseGraphicsResources(window);
    this->Internals->ColorTable = nullptr;
  }
  this->Internals->ColorTableTime = 0;
  this->Internals->AmbientVolume->ReleaseGraphicsResources(window);
  this->Internals->LightVolume->ReleaseGraphicsResources(window);
  this->Internals->LightVolumeTextures = 0;
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
vtkDataArray* vtkVarianceOcclusionVolumeMapper::GetRenderedScalars(int& cellFlag)
{
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  cellFlag = 0;
  return input ? vtkAbstractMapper::GetScalars(input, this->ScalarMode, this->ArrayAccessMode,
                   this->ArrayId, this->ArrayName, cellFlag)
               : nullptr;
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionVolumeMapper::CanInjectOcclusion(vtkVolume* volume)
{
  const bool composite = this->GetBlendMode() == vtkVolumeMapper::COMPOSITE_BLEND;
  if (this->GetBlendMode() != vtkVolumeMapper::ISOSURFACE_BLEND && !composite)
  {
    return false;
  }
  const bool isosurfaces = composite && this->CompositeIsosurfaces &&
    volume->GetProperty()->GetIsoSurfaceValues()->GetNumberOfContours() > 0;
  if (composite && !isosurfaces && !this->Parameters->GetAmbientOcclusion() &&
    this->Parameters->GetShadowMode() == vtkVarianceOcclusionParameters::ShadowNone &&
    this->OutputMode == OutputShaded)
  {
    return false; // nothing to add: VTK's own composite
  }
  if (!composite && volume->GetProperty()->GetIsoSurfaceValues()->GetNumberOfContours() == 0)
  {
    // VTK draws nothing, silently.
    if (!this->Internals->WarnedNoIsovalue)
    {
      vtkErrorMacro("Isosurface blend mode, but the volume property has no isovalue: nothing "
                    "to draw. Set one with GetIsoSurfaceValues()->SetValue(0, value).");
      this->Internals->WarnedNoIsovalue = true;
    }
    return false;
  }
  this->Internals->WarnedNoIsovalue = false;
  const char* reason = nullptr;
  int cellFlag = 0;
  vtkDataArray* scalars = this->GetRenderedScalars(cellFlag);
  vtkVolumeProperty* property = volume->GetProperty();
  if (this->Internals->Pass->GetInjectionFailed())
  {
    reason = "the shader injection failed (see the error above)";
  }
  else if (volume->IsA("vtkMultiVolume") || this->GetInputCount() > 1)
  {
    reason = "it renders several inputs (vtkMultiVolume)";
  }
  else if (!vtkImageData::SafeDownCast(this->GetInput()))
  {
    reason = "its input is not a vtkImageData";
  }
  else if (!scalars)
  {
    reason = "the input has no scalars to render";
  }
  else if (cellFlag)
  {
    reason = "the scalars are cell data, and the map is built from point data";
  }
  else if (property->GetTransferFunctionMode() != vtkVolumeProperty::TF_1D || this->GetMaskInput())
  {
    reason = "it uses a 2-D transfer function or a mask";
  }
  if (!reason)
  {
    return true;
  }
  if (!this->Internals->WarnedStock)
  {
    vtkWarningMacro(<< (composite ? "Composite" : "Isosurface")
                    << " blend mode rendered without variance occlusion, as VTK renders it: "
                    << reason << ".");
    this->Internals->WarnedStock = true;
  }
  return false;
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionVolumeMapper::GetCrossingComponent(
  vtkVolumeProperty* property, int components)
{
  // VTK's rule: with independent components, the first of largest weight.
  int crossing = 0;
  if (components > 1 && property->GetIndependentComponents())
  {
    for (int c = 1; c < components && c < VTK_MAX_VRCOMP; ++c)
    {
      if (property->GetComponentWeight(c) > property->GetComponentWeight(crossing))
      {
        crossing = c;
      }
    }
  }
  return crossing;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeMapper::UpdateCuts(vtkVolume* volume)
{
  // Cropping planes are in dataset coordinates already; clipping planes are
  // in world coordinates: n.(M p - o) = (A^T n).p + n.(t - o) for the
  // volume's matrix M = [A t].
  Frame& u = this->Internals->Uniforms;
  u.RespectCuts = this->Parameters->GetCutAwayMaterialOccludes() ? 0 : 1;
  u.Cropping = this->Cropping ? 1 : 0;
  for (int i = 0; i < 6; ++i)
  {
    u.CroppingPlanes[i] = static_cast<float>(this->CroppingRegionPlanes[i]);
  }
  u.CroppingFlags = this->CroppingRegionFlags;
  u.NumberOfClipPlanes = 0;
  vtkMatrix4x4* matrix = volume->GetMatrix();
  if (this->ClippingPlanes)
  {
    vtkCollectionSimpleIterator it;
    this->ClippingPlanes->InitTraversal(it);
    while (vtkPlane* plane = this->ClippingPlanes->GetNextPlane(it))
    {
      if (u.NumberOfClipPlanes >= Frame::MaximumClipPlanes)
      {
        break;
      }
      const double* n = plane->GetNormal();
      const double* o = plane->GetOrigin();
      float* out = u.ClipPlanes[u.NumberOfClipPlanes++];
      double w = 0.0;
      for (int a = 0; a < 3; ++a)
      {
        out[a] = static_cast<float>(matrix->GetElement(0, a) * n[0] +
          matrix->GetElement(1, a) * n[1] + matrix->GetElement(2, a) * n[2]);
        w += n[a] * (matrix->GetElement(a, 3) - o[a]);
      }
      out[3] = static_cast<float>(w);
    }
  }
}

namespace
{
/// The mapper's visibility rule of vo_visible, on the CPU.
bool VisibleAt(const vtkVarianceOcclusionFrameUniforms& u, const double p[3])
{
  return !vtkVarianceOcclusionIsClipped(u.ClipPlanes, u.NumberOfClipPlanes, p) &&
    !(u.Cropping && vtkVarianceOcclusionIsCropped(u.CroppingPlanes, u.CroppingFlags, p));
}

/// What the cuts are, for the caches of what was made from them.
std::vector<double> CutSignature(const vtkVarianceOcclusionFrameUniforms& u)
{
  const bool cut = u.RespectCuts && (u.Cropping || u.NumberOfClipPlanes > 0);
  std::vector<double> signature(u.CroppingPlanes, u.CroppingPlanes + 6);
  signature.push_back(cut ? 1.0 : 0.0);
  signature.push_back(u.Cropping);
  signature.push_back(u.CroppingFlags);
  for (int i = 0; i < u.NumberOfClipPlanes; ++i)
  {
    signature.insert(signature.end(), u.ClipPlanes[i], u.ClipPlanes[i] + 4);
  }
  return signature;
}

/// Whether the voxel (i, j, k) from the image's extent start is visible.
struct VoxelVisible
{
  vtkImageData* Image;
  const vtkVarianceOcclusionFrameUniforms& Uniforms;
  int Start[3];
  VoxelVisible(vtkImageData* image, const vtkVarianceOcclusionFrameUniforms& u)
    : Image(image)
    , Uniforms(u)
  {
    int extent[6];
    image->GetExtent(extent);
    this->Start[0] = extent[0];
    this->Start[1] = extent[2];
    this->Start[2] = extent[4];
  }
  bool operator()(int i, int j, int k) const
  {
    double p[3];
    this->Image->TransformIndexToPhysicalPoint(
      this->Start[0] + i, this->Start[1] + j, this->Start[2] + k, p);
    return VisibleAt(this->Uniforms, p);
  }
};
}

//------------------------------------------------------------------------------
vtkImageData* vtkVarianceOcclusionVolumeMapper::GetVisibleInput(
  vtkImageData* input, vtkDataArray* scalars, int component)
{
  vtkInternals& in = *this->Internals;
  const Frame& u = in.Uniforms;
  const std::vector<double> signature = CutSignature(u);
  if (signature == in.VisibleSignature && scalars == in.VisibleSource &&
    scalars->GetMTime() <= in.VisibleSourceTime && input->GetMTime() <= in.VisibleSourceTime &&
    component == in.VisibleComponent)
  {
    return in.VisibleInput;
  }
  vtkImageData* visible = in.VisibleInput;
  visible->CopyStructure(input);
  vtkSmartPointer<vtkDataArray> copy;
  copy.TakeReference(scalars->NewInstance());
  copy->SetName("VisibleScalars");
  copy->SetNumberOfComponents(1);
  copy->SetNumberOfTuples(scalars->GetNumberOfTuples());
  double range[2];
  scalars->GetRange(range, component);
  vtkVarianceOcclusionMapInputs::CopyVisibleComponent(
    input, scalars, component, range[0], VoxelVisible(input, u), copy);
  visible->GetPointData()->SetScalars(copy);
  in.VisibleSignature = signature;
  in.VisibleSource = scalars;
  in.VisibleSourceTime = std::max(scalars->GetMTime(), input->GetMTime());
  in.VisibleComponent = component;
  return visible;
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionVolumeMapper::UpdateOpacityMap(
  vtkVolume* volume, vtkImageData* input, vtkDataArray* scalars, int component)
{
  vtkInternals& in = *this->Internals;
  const Frame& u = in.Uniforms;
  const bool cut = u.RespectCuts && (u.Cropping || u.NumberOfClipPlanes > 0);
  vtkPiecewiseFunction* opacity = volume->GetProperty()->GetScalarOpacity(component);
  const std::vector<double> signature = CutSignature(u);
  const vtkMTimeType sourceTime = std::max(scalars->GetMTime(), input->GetMTime());
  vtkVarianceOcclusionMap* own = in.Map;
  vtkVarianceOcclusionMap* map = in.OpacityMap;
  map->SetStartLevel(own->GetStartLevel());
  map->SetNumberOfLevels(own->GetNumberOfLevels());
  map->SetStorageType(own->GetStorageType());
  map->SetMaximumMemorySize(own->GetMaximumMemorySize());
  if (in.OpacitySource != scalars || in.OpacitySourceTime < sourceTime ||
    in.OpacityFunction != opacity || in.OpacityFunctionTime < opacity->GetMTime() ||
    in.OpacityComponent != component || signature != in.OpacitySignature ||
    map->GetNumberOfBuiltLevels() == 0)
  {
    const std::vector<float> table =
      vtkVarianceOcclusionMapInputs::OpacityTable(opacity, in.ScalarRange[0], in.ScalarRange[1]);
    vtkImageData* image = in.OpacityImage;
    // The last build's array when it fits: a new one of a 256^3 volume's
    // size page-faults its 64 MiB on every rebuild.
    vtkSmartPointer<vtkFloatArray> opacities =
      vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
    if (!opacities || opacities->GetNumberOfTuples() != input->GetNumberOfPoints() ||
      opacities->GetReferenceCount() > 2)
    {
      opacities = vtkSmartPointer<vtkFloatArray>::New();
      opacities->SetName("Opacity");
      opacities->SetNumberOfTuples(input->GetNumberOfPoints());
    }
    image->CopyStructure(input);
    const bool filled = scalars->GetNumberOfTuples() == input->GetNumberOfPoints() &&
      vtkVarianceOcclusionMapInputs::FillOpacity(input, scalars, component, table,
        in.ScalarRange[0], in.ScalarRange[1], cut, VoxelVisible(input, u),
        opacities->GetPointer(0));
    if (!filled)
    {
      vtkErrorMacro(
        "The scalars of type " << scalars->GetDataTypeAsString() << " cannot make an opacity map.");
      return false;
    }
    opacities->Modified();
    image->GetPointData()->SetScalars(opacities);
    map->SetInputData(image);
    map->Modified();
    in.OpacitySource = scalars;
    in.OpacitySourceTime = sourceTime;
    in.OpacityFunction = opacity;
    in.OpacityFunctionTime = opacity->GetMTime();
    in.OpacityComponent = component;
    in.OpacitySignature = signature;
  }
  map->Update();
  if (map->GetNumberOfBuiltLevels() == 0)
  {
    vtkErrorMacro("The opacity map could not be built; see its error above.");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionVolumeMapper::UpdateOcclusionMap(vtkVolume* volume)
{
  vtkInternals& in = *this->Internals;
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  vtkVarianceOcclusionMap* map = in.Map;
  int cellFlag = 0;
  vtkDataArray* scalars = this->GetRenderedScalars(cellFlag);
  const bool ownInput = map->GetNumberOfInputConnections(0) == 0 ||
    map->GetInputAlgorithm() == nullptr || map->GetInputAlgorithm()->IsA("vtkTrivialProducer");
  const Frame& u = in.Uniforms;
  const bool cut = u.RespectCuts && (u.Cropping || u.NumberOfClipPlanes > 0);
  if (cut && !ownInput && !in.WarnedExternalMap)
  {
    vtkWarningMacro("Cut-away material still occludes: the occlusion map given by "
                    "SetOcclusionMap is fed by its own pipeline.");
    in.WarnedExternalMap = true;
  }
  // The component the map reads, of the array VTK renders.
  const int component = map == in.OwnMap
    ? this->GetCrossingComponent(volume->GetProperty(), scalars->GetNumberOfComponents())
    : map->GetInputComponent();
  in.Uniforms.MapComponent = component;
  scalars->GetFiniteRange(in.ScalarRange, component);
  if (!(in.ScalarRange[0] <= in.ScalarRange[1]))
  {
    in.ScalarRange[0] = 0.0;
    in.ScalarRange[1] = 1.0;
  }
  if (this->UsesOpacityMap())
  {
    if (in.MapOnGPU)
    {
      in.LevelTextures.clear();
      in.MapOnGPU = false;
    }
    in.ActiveMap = in.OpacityMap;
    return this->UpdateOpacityMap(volume, input, scalars, component);
  }
  in.ActiveMap = map;
  if (ownInput && cut)
  {
    // The visible part, one component: the map reads its only array.
    vtkImageData* visible = this->GetVisibleInput(input, scalars, component);
    if (map->GetInputDataObject(0, 0) != visible)
    {
      map->SetInputData(visible);
    }
    if (!in.MapArraySelection.empty() || map->GetInputComponent() != 0)
    {
      map->SetInputArrayToProcess(
        0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
      in.MapArraySelection.clear();
      map->SetInputComponent(0);
    }
  }
  else
  {
    if (ownInput && map->GetInputDataObject(0, 0) != input)
    {
      map->SetInputData(input);
    }
    if (map == in.OwnMap)
    {
      // The mapper's own map reads the array and component VTK renders.
      // SetInputArrayToProcess marks the map modified even when nothing
      // changes: only call it on a change of selection.
      const bool active = scalars == input->GetPointData()->GetScalars();
      if (!active && !scalars->GetName())
      {
        vtkErrorMacro("The selected point array has no name; the occlusion map can only select "
                      "arrays by name. Name it, or make it the active scalars.");
        return false;
      }
      const std::string selection = active ? std::string() : std::string("@") + scalars->GetName();
      if (selection != in.MapArraySelection)
      {
        if (active)
        {
          map->SetInputArrayToProcess(
            0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
        }
        else
        {
          map->SetInputArrayToProcess(
            0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, scalars->GetName());
        }
        in.MapArraySelection = selection;
      }
      map->SetInputComponent(component);
    }
  }
  if (vtkVarianceOcclusionParameters::EstimatorNeedsFourMoments(
        this->Parameters->GetOcclusionEstimator()) &&
    map->GetNumberOfMoments() < 4)
  {
    if (map == in.OwnMap)
    {
      map->SetNumberOfMoments(4);
    }
    else if (!in.WarnedMoments)
    {
      vtkErrorMacro("The estimator " << this->Parameters->GetOcclusionEstimatorAsString()
                                     << " needs an occlusion map of four moments "
                                        "(SetNumberOfMoments(4)); this map has "
                                     << map->GetNumberOfMoments() << ". Using Chebyshev's bound.");
      in.WarnedMoments = true;
    }
  }
  // The GPU only builds the mapper's own map from the input it was given
  // here: a map set by SetOcclusionMap, or fed by its own pipeline, has
  // users who read its levels, which a GPU build leaves empty.
  // Automatic leaves a software GL (llvmpipe and its kind) to the CPU
  // builder: there the "GPU" is the same cores, and its passes took about 60
  // times as long as the CPU build in the map benchmark.
  const bool distributed = map->GetController() && map->GetController()->GetNumberOfProcesses() > 1;
  // Soft shadows march past the brick and its ghost layers, where a local
  // level can only be replaced by the first global one (a blurrier
  // estimate): with every level global they match the serial picture. A
  // FirstGlobalLevel the user set (0 or more) wins over this.
  map->SetAutomaticFirstGlobalLevel(
    distributed && this->Parameters->GetShadowMode() == vtkVarianceOcclusionParameters::ShadowSoft
      ? 0
      : -1);
  const bool gpuAllowed = !distributed && this->MapBuildMode != MapBuildCPU && !in.GPUBroken &&
    (this->MapBuildMode == MapBuildGPU || !IsSoftwareRenderer(in.LastWindow));
  if (gpuAllowed && map == in.OwnMap && ownInput)
  {
    const int built = this->BuildMapOnGPU(map);
    if (built != 0)
    {
      return built > 0;
    }
  }
  else if (this->MapBuildMode == MapBuildGPU && !in.GPUBroken && !in.WarnedGPUIneligible)
  {
    vtkWarningMacro("MapBuildGPU: the occlusion map "
      << (map == in.OwnMap ? "is fed by its own pipeline" : "was given by SetOcclusionMap")
      << "; it is built on the CPU, so that its levels stay readable.");
    in.WarnedGPUIneligible = true;
  }
  if (in.MapOnGPU)
  {
    // The level textures are the builder's: make our own for the upload.
    in.LevelTextures.clear();
    in.MapOnGPU = false;
  }
  map->Update();
  if (map->GetNumberOfBuiltLevels() == 0)
  {
    vtkErrorMacro("The variance occlusion map could not be built; see its error above.");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionVolumeMapper::BuildMapOnGPU(vtkVarianceOcclusionMap* map)
{
  vtkInternals& in = *this->Internals;
  vtkOpenGLRenderWindow* window = in.LastWindow;
  vtkImageData* input = vtkImageData::SafeDownCast(map->GetInputDataObject(0, 0));
  if (!window || !input)
  {
    return 0;
  }
  if (!in.GPUBuilder)
  {
    in.GPUBuilder = vtkSmartPointer<vtkVarianceOcclusionGPUMapBuilder>::New();
  }
  vtkVarianceOcclusionGPUMapBuilder* builder = in.GPUBuilder;
  // What a CPU build would run again for: a change of the input's data or
  // structure (its MTime covers its arrays) or of the map's properties. The
  // builder's levels stay valid while the CPU path is taken (it uploads
  // into textures of its own), so switching back builds nothing.
  const vtkMTimeType stamp = std::max(map->GetMTime(), input->GetMTime());
  const bool current = builder->GetNumberOfLevels() > 0 && in.GPUBuildInput == input &&
    in.GPUBuildTime >= stamp && in.GPUBuildWindow == window;
  if (!current && in.GPUUnfitInput == input && in.GPUUnfitTime >= stamp)
  {
    return 0; // still does not fit: the CPU map is current
  }
  if (!current)
  {
    if (in.MapOnGPU)
    {
      // Hand the builder's textures back before it rebuilds them: a CPU
      // fallback must upload into textures of its own.
      in.LevelTextures.clear();
      in.MapOnGPU = false;
    }
    if (!builder->Build(window, map, input))
    {
      switch (builder->GetFailure())
      {
        case vtkVarianceOcclusionGPUMapBuilder::PlanFailure:
          vtkErrorMacro("The variance occlusion map could not be built; see its error above.");
          return -1;
        case vtkVarianceOcclusionGPUMapBuilder::LimitFailure:
          in.GPUUnfitInput = input;
          in.GPUUnfitTime = std::max(map->GetMTime(), input->GetMTime());
          // Automatic mode falls back silently: that is its rule.
          if (this->MapBuildMode == MapBuildGPU && !in.WarnedGPULimits)
          {
            vtkWarningMacro("MapBuildGPU: the occlusion map does not fit this GPU ("
              << builder->GetFailureReason() << "); it is built on the CPU.");
            in.WarnedGPULimits = true;
          }
          return 0;
        default:
          vtkWarningMacro("Building the occlusion map on the GPU failed ("
            << builder->GetFailureReason()
            << "); it is built on the CPU from now on, until the MapBuildMode changes.");
          in.GPUBroken = true;
          return 0;
      }
    }
    in.GPUBuildInput = input;
    // After the build: PlanBuild marks the map modified (its CPU levels
    // are gone).
    in.GPUBuildTime = std::max(map->GetMTime(), input->GetMTime());
    in.GPUBuildWindow = window;
    // Where the CPU map places its levels: at the input's first voxel.
    int extent[6];
    input->GetExtent(extent);
    const double first[3] = { static_cast<double>(extent[0]), static_cast<double>(extent[2]),
      static_cast<double>(extent[4]) };
    input->TransformContinuousIndexToPhysicalPoint(first, in.GPULevelOrigin);
  }
  const int levels = std::min(builder->GetNumberOfLevels(), Frame::MaximumLevels);
  in.LevelTextures.resize(levels);
  for (int level = 0; level < levels; ++level)
  {
    in.LevelTextures[level] = builder->GetLevelTexture(level);
  }
  in.FourMomentsUploaded = builder->GetFourMoments();
  in.HalfFloatsUploaded = builder->GetHalfFloats();
  // Nothing of the CPU map is on the GPU any more.
  in.UploadedBuild = -1;
  in.UploadedMap = nullptr;
  in.MapOnGPU = true;
  return 1;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeMapper::WarnOfGhostArraysInBrick(vtkImageData* input)
{
  // VTK's ray caster blanks the samples next to ghost cells or points (its
  // in_blanking texture), which loses the crossings within a cell of a
  // brick's faces: a seam where the bricks meet. Dropping them from the
  // superclass's copy of the input made VTK 9.1's ray caster draw nothing
  // (measured), so the caller drops them (ParaView's representation does).
  vtkMultiProcessController* controller = this->GetController();
  if (this->Internals->WarnedGhostArrays || !input || !controller ||
    controller->GetNumberOfProcesses() < 2)
  {
    return;
  }
  if (input->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()) ||
    input->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName()))
  {
    this->Internals->WarnedGhostArrays = true;
    vtkWarningMacro("The brick has ghost arrays (" << vtkDataSetAttributes::GhostArrayName()
                                                   << "): VTK's ray caster then skips the "
                                                      "samples next to ghost cells, a seam where "
                                                      "the bricks meet. Remove them from the "
                                                      "mapper's input: SetPieceExtent tells the "
                                                      "mapper which part is the brick's own.");
  }
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeMapper::ReplaceNonFiniteScalars()
{
  // VTK interpolates NaN into every sample near a NaN voxel, where no
  // crossing is then found (holes and speckles), and normalises by an
  // infinite range. The superclass's own copy of the input (the transformed
  // input, remade only when the input changes) gets the scalars with NaN
  // and -Inf as the lowest finite value and +Inf as the highest, as the map
  // treats them.
  vtkInternals& in = *this->Internals;
  vtkImageData* clone = vtkImageData::SafeDownCast(this->GetTransformedInput(0));
  int cellFlag = 0;
  vtkDataArray* scalars = clone ? vtkAbstractMapper::GetScalars(clone, this->ScalarMode,
                                    this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag)
                                : nullptr;
  if (!scalars || scalars == in.FiniteScalars ||
    (scalars == in.CheckedScalars && scalars->GetMTime() <= in.CheckedTime))
  {
    return;
  }
  in.CheckedScalars = scalars;
  in.CheckedTime = scalars->GetMTime();
  vtkIdType nonFinite = 0;
  vtkSmartPointer<vtkDataArray> finite =
    vtkVarianceOcclusionMapInputs::NewFiniteCopy(scalars, nonFinite);
  if (!finite)
  {
    return;
  }
  vtkPointData* pointData = clone->GetPointData();
  if (scalars == pointData->GetScalars())
  {
    pointData->SetScalars(finite);
  }
  else
  {
    pointData->AddArray(finite);
  }
  in.FiniteScalars = finite;
  vtkWarningMacro(<< nonFinite
                  << " non-finite value(s) in the rendered scalars: rendered with NaN "
                     "and -Inf as the lowest finite value, +Inf as the highest.");
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionVolumeMapper::UploadLevels(vtkOpenGLRenderWindow* window)
{
  vtkInternals& in = *this->Internals;
  if (in.MapOnGPU)
  {
    return true; // the levels were built where they are read
  }
  vtkVarianceOcclusionMap* map = in.ActiveMap;
  const int levels = std::min(map->GetNumberOfBuiltLevels(), Frame::MaximumLevels);
  bool current = in.UploadedBuild == map->GetNumberOfBuilds() && in.UploadedMap == map &&
    static_cast<int>(in.LevelTextures.size()) == levels;
  for (const auto& texture : in.LevelTextures)
  {
    current = current && texture->GetContext() == window && texture->GetHandle() != 0;
  }
  if (current)
  {
    return true;
  }
  const int maximumSize = vtkTextureObject::GetMaximumTextureSize3D(window);
  in.LevelTextures.resize(levels);
  for (int level = 0; level < levels; ++level)
  {
    vtkImageData* image = map->GetLevel(level);
    int dims[3];
    image->GetDimensions(dims);
    if (maximumSize > 0 && std::max({ dims[0], dims[1], dims[2] }) > maximumSize)
    {
      vtkErrorMacro("Occlusion map level "
        << level << " is " << dims[0] << " x " << dims[1] << " x " << dims[2]
        << ", larger than this GL's 3-D texture limit of " << maximumSize << ".");
      in.LevelTextures.clear();
      return false;
    }
    vtkDataArray* moments = image->GetPointData()->GetArray("Moments");
    auto& texture = in.LevelTextures[level];
    if (!texture)
    {
      texture = vtkSmartPointer<vtkTextureObject>::New();
    }
    texture->SetContext(window);
    const bool half = moments->GetDataType() == VTK_UNSIGNED_SHORT;
    // Two moments as RG, four as RGBA: the shader reads .rg or all four.
    const int components = moments->GetNumberOfComponents() >= 4 ? 4 : 2;
    std::vector<char> packed;
    void* data = moments->GetVoidPointer(0);
    if (components != moments->GetNumberOfComponents())
    {
      const int stored = moments->GetNumberOfComponents();
      const int size = moments->GetDataTypeSize();
      const vtkIdType n = moments->GetNumberOfTuples();
      packed.resize(static_cast<size_t>(n) * components * size);
      const char* source = static_cast<const char*>(data);
      for (vtkIdType t = 0; t < n; ++t)
      {
        std::copy_n(
          source + t * stored * size, components * size, packed.data() + t * components * size);
      }
      data = packed.data();
    }
    vtkVarianceOcclusionGPUMapBuilder::SetLevelTextureLayout(texture, components, half);
    in.FourMomentsUploaded = components == 4;
    in.HalfFloatsUploaded = half;
    if (!texture->Create3DFromRaw(
          dims[0], dims[1], dims[2], components, half ? VTK_UNSIGNED_SHORT : VTK_FLOAT, data))
    {
      vtkErrorMacro("Could not upload occlusion map level " << level << " to the GPU.");
      in.LevelTextures.clear();
      return false;
    }
  }
  in.UploadedBuild = map->GetNumberOfBuilds();
  in.UploadedMap = map;
  return true;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeMapper::UpdateLevelGeometry(vtkImageData* input)
{
  vtkInternals& in = *this->Internals;
  Frame& u = in.Uniforms;
  vtkVarianceOcclusionMap* map = in.ActiveMap;
  u.NumberOfLevels = static_cast<int>(in.LevelTextures.size());
  // Dataset (physical) coordinates to the input's unrotated frame: the
  // levels lie along the index axes, placed by origin and spacing.
  double inputOrigin[3];
  input->GetOrigin(inputOrigin);
  vtkMatrix3x3* direction = input->GetDirectionMatrix();
  for (int level = 0; level < u.NumberOfLevels; ++level)
  {
    double origin[3], spacing[3];
    int dims[3];
    if (in.MapOnGPU)
    {
      std::copy_n(in.GPULevelOrigin, 3, origin);
      map->GetLevelSpacing(level, spacing);
      map->GetLevelDimensions(level, dims);
    }
    else
    {
      vtkImageData* image = map->GetLevel(level);
      image->GetOrigin(origin);
      image->GetSpacing(spacing);
      image->GetDimensions(dims);
    }
    // texture = ((R^T (p - o_in) + o_in - o_level) / s + 0.5) / dims
    float* m = u.LevelMatrix[level];
    for (int row = 0; row < 3; ++row)
    {
      const double scale = 1.0 / (spacing[row] * dims[row]);
      double translation = inputOrigin[row] - origin[row];
      for (int column = 0; column < 3; ++column)
      {
        const double r = direction->GetElement(column, row); // R^T
        m[4 * column + row] = static_cast<float>(r * scale);
        translation -= r * inputOrigin[column];
      }
      m[12 + row] = static_cast<float>(translation * scale + 0.5 / dims[row]);
    }
    m[3] = m[7] = m[11] = 0.0f;
    m[15] = 1.0f;
    u.LevelSigma[level] = static_cast<float>(map->GetLevelSigma(level));
    u.LevelTextureUnit[level] = 0;
  }
  for (int row = 0; row < 3; ++row)
  {
    for (int column = 0; column < 3; ++column)
    {
      u.IndexToDataset[3 * column + row] = static_cast<float>(direction->GetElement(row, column));
    }
  }
  u.MapNormalization[0] = static_cast<float>(map->GetScalarShift());
  u.MapNormalization[1] = static_cast<float>(map->GetScalarScale());
  double spacing[3];
  input->GetSpacing(spacing);
  for (int a = 0; a < 3; ++a)
  {
    u.InverseSpacing[a] = static_cast<float>(1.0 / spacing[a]);
  }
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeMapper::UpdateColorTable(
  vtkOpenGLRenderWindow* window, vtkVolumeProperty* property)
{
  // The color at an isovalue or a composite sample, for the ambient term
  // VTK takes from it under a lone headlight, and the scalar opacity before
  // VTK's correction for the sample distance, which the composite mode
  // weights shadows by.
  vtkInternals& in = *this->Internals;
  const int component = in.Uniforms.CrossingComponent;
  const double low = in.ScalarRange[0], high = in.ScalarRange[1];
  vtkObject* transfer = property->GetColorChannels(component) == 1
    ? static_cast<vtkObject*>(property->GetGrayTransferFunction(component))
    : static_cast<vtkObject*>(property->GetRGBTransferFunction(component));
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(component);
  const vtkMTimeType functionsTime = std::max(transfer->GetMTime(), opacity->GetMTime());
  if (!in.ColorTable || in.ColorTable->GetContext() != window || in.ColorTable->GetHandle() == 0 ||
    functionsTime > in.ColorTableTime || in.ColorTableRange[0] != low ||
    in.ColorTableRange[1] != high || in.ColorTableComponent != component ||
    in.ColorTableTransfer != transfer || in.ColorTableOpacity != opacity)
  {
    std::vector<float> rgb(3 * ColorTableSize);
    if (property->GetColorChannels(component) == 1)
    {
      std::vector<float> gray(ColorTableSize);
      property->GetGrayTransferFunction(component)->GetTable(
        low, high, ColorTableSize, gray.data());
      for (int i = 0; i < ColorTableSize; ++i)
      {
        std::fill_n(&rgb[3 * i], 3, gray[i]);
      }
    }
    else
    {
      property->GetRGBTransferFunction(component)->GetTable(low, high, ColorTableSize, rgb.data());
    }
    std::vector<float> alpha(ColorTableSize);
    opacity->GetTable(low, high, ColorTableSize, alpha.data());
    std::vector<float> table(4 * ColorTableSize);
    for (int i = 0; i < ColorTableSize; ++i)
    {
      std::copy_n(&rgb[3 * i], 3, &table[4 * i]);
      table[4 * i + 3] = std::min(1.0f, std::max(0.0f, alpha[i]));
      alpha[i] = table[4 * i + 3];
    }
    in.OpacityTable = std::move(alpha);
    if (!in.ColorTable)
    {
      in.ColorTable = vtkSmartPointer<vtkTextureObject>::New();
    }
    in.ColorTable->SetContext(window);
    in.ColorTable->SetWrapS(vtkTextureObject::ClampToEdge);
    in.ColorTable->SetWrapT(vtkTextureObject::ClampToEdge);
    in.ColorTable->SetMinificationFilter(vtkTextureObject::Linear);
    in.ColorTable->SetMagnificationFilter(vtkTextureObject::Linear);
    in.ColorTable->Create2DFromRaw(ColorTableSize, 1, 4, VTK_FLOAT, table.data());
    in.ColorTableTime = functionsTime;
    in.ColorTableRange[0] = low;
    in.ColorTableRange[1] = high;
    in.ColorTableComponent = component;
    in.ColorTableTransfer = transfer;
    in.ColorTableOpacity = opacity;
  }
  in.Uniforms.ColorRange[0] = static_cast<float>(low);
  in.Uniforms.ColorRange[1] = static_cast<float>(high);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeMapper::FillFrameUniforms(
  vtkRenderer* renderer, vtkVolume* volume, vtkImageData* input)
{
  vtkInternals& in = *this->Internals;
  Frame& u = in.Uniforms;
  vtkVolumeProperty* property = volume->GetProperty();

  // Isovalues, in data units and ascending, as VTK sorts them.
  vtkContourValues* isovalues = property->GetIsoSurfaceValues();
  const int count = isovalues->GetNumberOfContours();
  if (count > Frame::MaximumIsovalues && !in.WarnedIsovalues)
  {
    vtkWarningMacro("The property has " << count << " isovalues; the mapper draws the "
                                        << Frame::MaximumIsovalues << " lowest.");
    in.WarnedIsovalues = true;
  }
  std::vector<double> sorted;
  for (int i = 0; i < count; ++i)
  {
    const double value = isovalues->GetValue(i);
    if (std::isfinite(value))
    {
      sorted.push_back(value);
    }
    else if (!in.WarnedNonFiniteIsovalue)
    {
      vtkErrorMacro("Isovalue " << i << " is " << value << "; it is not drawn.");
      in.WarnedNonFiniteIsovalue = true;
    }
  }
  std::sort(sorted.begin(), sorted.end());
  u.NumberOfIsovalues = std::min(Frame::MaximumIsovalues, static_cast<int>(sorted.size()));
  for (int i = 0; i < u.NumberOfIsovalues; ++i)
  {
    u.Isovalues[i] = static_cast<float>(sorted[i]);
  }
  u.RefinementSteps = this->Parameters->GetNumberOfRefinementSteps();
  u.Shade = property->GetShade(u.CrossingComponent) ? 1 : 0;

  // Camera and lights, in the volume's dataset coordinates.
  vtkNew<vtkMatrix4x4> worldToDataset;
  vtkMatrix4x4::Invert(volume->GetMatrix(), worldToDataset);
  auto toDatasetPoint = [&](const double world[3], float out[3])
  {
    double p[4] = { world[0], world[1], world[2], 1.0 };
    worldToDataset->MultiplyPoint(p, p);
    for (int a = 0; a < 3; ++a)
    {
      out[a] = static_cast<float>(p[a] / p[3]);
    }
  };
  auto toDatasetDirection = [&](const double world[3], float out[3])
  {
    double d[4] = { world[0], world[1], world[2], 0.0 };
    worldToDataset->MultiplyPoint(d, d);
    const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int a = 0; a < 3; ++a)
    {
      out[a] = static_cast<float>(length > 0 ? d[a] / length : 0.0);
    }
  };
  vtkCamera* camera = renderer->GetActiveCamera();
  toDatasetPoint(camera->GetPosition(), u.CameraPosition);
  toDatasetDirection(camera->GetDirectionOfProjection(), u.ViewDirection);
  u.ParallelProjection = camera->GetParallelProjection() ? 1 : 0;

  u.NumberOfLights = 0;
  vtkLightCollection* lights = renderer->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (!light->GetSwitch())
    {
      continue;
    }
    if (u.NumberOfLights >= Frame::MaximumLights)
    {
      if (!in.WarnedLights)
      {
        vtkWarningMacro("More than " << Frame::MaximumLights
                                     << " lights are on: the shadows of the first "
                                     << Frame::MaximumLights << " weigh the others too.");
        in.WarnedLights = true;
      }
      continue;
    }
    const int l = u.NumberOfLights++;
    double position[3], focal[3];
    light->GetTransformedPosition(position);
    light->GetTransformedFocalPoint(focal);
    const double fromLight[3] = { focal[0] - position[0], focal[1] - position[1],
      focal[2] - position[2] };
    const double toLight[3] = { -fromLight[0], -fromLight[1], -fromLight[2] };
    u.LightPositional[l] = light->GetPositional() ? 1 : 0;
    if (light->GetPositional())
    {
      toDatasetPoint(position, u.LightVector[l]);
    }
    else
    {
      toDatasetDirection(toLight, u.LightVector[l]);
    }
    toDatasetDirection(fromLight, u.LightAxis[l]);
    const double* color = light->GetDiffuseColor();
    u.LightLuminance[l] = static_cast<float>(
      light->GetIntensity() * (0.2126 * color[0] + 0.7152 * color[1] + 0.0722 * color[2]));
    for (int a = 0; a < 3; ++a)
    {
      u.LightAttenuation[l][a] = static_cast<float>(light->GetAttenuationValues()[a]);
    }
    // VTK treats a cone angle of 90 degrees or less as a spot light.
    u.LightConeCosine[l] = light->GetConeAngle() <= 90.0
      ? static_cast<float>(std::cos(vtkMath::RadiansFromDegrees(light->GetConeAngle())))
      : -2.0f;
    u.LightExponent[l] = static_cast<float>(light->GetExponent());
  }

  // Occlusion and shadow parameters.
  u.AmbientOcclusion = this->Parameters->GetAmbientOcclusion() ? 1 : 0;
  u.OcclusionStrength = static_cast<float>(this->Parameters->GetOcclusionStrength());
  u.OcclusionLevels = std::min(this->Parameters->GetNumberOfOcclusionLevels(), u.NumberOfLevels);
  u.OffsetScale = static_cast<float>(this->Parameters->GetOcclusionOffsetScale());
  u.CombineMode = this->Parameters->GetOcclusionCombineMode();
  u.ThresholdMode = this->Parameters->GetOcclusionThresholdMode();
  u.ThresholdValue =
    static_cast<float>((this->Parameters->GetOcclusionThresholdValue() - u.MapNormalization[0]) *
      u.MapNormalization[1]);
  u.ViewDependent = this->Parameters->GetViewDependentOcclusion() ? 1 : 0;
  u.OutputMode = this->OutputMode;
  // Without four moments uploaded (a shared map of two), Chebyshev's bound.
  using Parameters = vtkVarianceOcclusionParameters;
  vtkVarianceOcclusionParameters* p = this->Parameters;
  const int estimator =
    in.FourMomentsUploaded ? p->GetOcclusionEstimator() : Parameters::EstimatorChebyshev;
  u.Estimator = estimator;
  u.EstimatorBlend =
    static_cast<float>(Parameters::GetUpperBoundWeight(estimator, p->GetOcclusionEstimatorBlend()));
  u.Sampling = p->GetOcclusionSampling();
  u.NumberOfCones = p->GetNumberOfOcclusionCones();
  u.MomentBias = in.HalfFloatsUploaded ? VO_MOMENT_BIAS_FLOAT16 : VO_MOMENT_BIAS_FLOAT32;
  u.VarianceNoise = in.HalfFloatsUploaded ? VO_VARIANCE_NOISE_FLOAT16 : VO_VARIANCE_NOISE_FLOAT32;
  u.MinimumVariance = static_cast<float>(p->GetMinimumVariance());
  u.ShadowMode = this->Parameters->GetShadowMode();
  u.ShadowStrength = static_cast<float>(this->Parameters->GetShadowStrength());
  u.LightSize = static_cast<float>(this->Parameters->GetShadowLightSize());
  double spacing[3];
  input->GetSpacing(spacing);
  const double sigma0 = u.NumberOfLevels > 0 ? u.LevelSigma[0] : 1.0;
  const double automaticStep =
    this->Parameters->GetShadowMode() == vtkVarianceOcclusionParameters::ShadowSoft
    ? sigma0
    : 0.5 * std::min({ spacing[0], spacing[1], spacing[2] });
  double step = this->Parameters->GetShadowStepLength() > 0.0
    ? this->Parameters->GetShadowStepLength()
    : automaticStep;
  // Steps finer than a sixteenth of a voxel see nothing new in trilinear
  // data, and one that float rounds away would never advance the march.
  const double finest = std::min({ spacing[0], spacing[1], spacing[2] }) / 16.0;
  if (step < finest)
  {
    if (!in.WarnedShadowStep)
    {
      vtkWarningMacro("ShadowStepLength " << step << " is below a sixteenth of the finest "
                                          << "spacing; the shadow rays step by " << finest << ".");
      in.WarnedShadowStep = true;
    }
    step = finest;
  }
  u.ShadowStep = static_cast<float>(step);
  u.ShadowMaximumDistance = static_cast<float>(this->Parameters->GetShadowMaximumDistance());
  // Soft rays start clear of the receiving surface's own footprint.
  u.ShadowStart = static_cast<float>(2.0 * sigma0);
  // No march is longer than the volume's diagonal: the loops are bounded by
  // it, at most 16 steps per voxel along the diagonal. A brick of a
  // distributed volume marches through the whole volume: its diagonal.
  double length = input->GetLength();
  int whole[6];
  in.Map->GetBuiltWholeExtent(whole);
  if (whole[0] <= whole[1] && whole[2] <= whole[3] && whole[4] <= whole[5])
  {
    length = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      const double side = (whole[2 * a + 1] - whole[2 * a]) * spacing[a];
      length += side * side;
    }
    length = std::sqrt(length);
  }
  u.ShadowMaximumSteps = static_cast<int>(std::min(1e7, std::ceil(length / step) + 8.0));

  // The composite blend mode.
  u.OpacityMap = this->UsesOpacityMap() ? 1 : 0;
  u.CompositeThresholdMode = p->GetCompositeThresholdMode();
  // The level is a fraction of the largest opacity over the range: a
  // brick's own range would set its threshold apart from its neighbours',
  // and a distributed map of the scalars is normalised over the whole's.
  double range[2] = { in.ScalarRange[0], in.ScalarRange[1] };
  if (u.Distributed && !u.OpacityMap && in.Map->GetScalarScale() > 0.0)
  {
    range[0] = in.Map->GetScalarShift();
    range[1] = range[0] + 1.0 / in.Map->GetScalarScale();
  }
  const double threshold = vtkVarianceOcclusionParameters::FindOpacityThreshold(
    property->GetScalarOpacity(u.MapComponent), range[0], range[1], p->GetCompositeOpacityLevel());
  u.CompositeThreshold = std::isfinite(threshold) ? static_cast<float>(threshold) : 1e30f;
  u.OpacityWeightedShadows = p->GetOpacityWeightedShadows() ? 1 : 0;
  u.OpacityUnitDistance =
    static_cast<float>(std::max(property->GetScalarOpacityUnitDistance(u.MapComponent), 1e-30));
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionVolumeMapper::GetLatticeGeometry(
  int dims[3], double origin[3], double spacing[3])
{
  vtkInternals& in = *this->Internals;
  vtkVarianceOcclusionMap* map = in.ActiveMap;
  if (!map)
  {
    return false;
  }
  if (in.MapOnGPU)
  {
    // The GPU build's levels start where the CPU map's would.
    std::copy_n(in.GPULevelOrigin, 3, origin);
    return map->GetLevelDimensions(0, dims) && map->GetLevelSpacing(0, spacing);
  }
  vtkImageData* level = map->GetLevel(0);
  if (!level)
  {
    return false;
  }
  level->GetDimensions(dims);
  level->GetOrigin(origin);
  level->GetSpacing(spacing);
  return true;
}

//------------------------------------------------------------------------------
vtkDataArray* vtkVarianceOcclusionVolumeMapper::GetRenderedField(
  vtkImageData* input, vtkImageData*& field)
{
  // What VTK renders: the superclass's copy of the input, with its
  // non-finite scalars replaced.
  field = vtkImageData::SafeDownCast(this->GetTransformedInput(0));
  field = field ? field : input;
  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(
    field, this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
  return cellFlag ? nullptr : scalars;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeMapper::UpdateCompositeOcclusionVolume(
  vtkOpenGLRenderWindow* window, vtkVolume* volume, vtkImageData* input)
{
  vtkInternals& in = *this->Internals;
  const Frame& u = in.Uniforms;
  // The volume is built for a sample's normal alone: view-dependent
  // occlusion bends it toward the eye, and a brick's levels past the first
  // global one are not its own. It is built where the map was.
  const bool occlusion =
    this->Parameters->GetAmbientOcclusion() || this->OutputMode == OutputOcclusionOnly;
  const bool wanted = this->PrecomputeCompositeOcclusion &&
    this->GetBlendMode() == vtkVolumeMapper::COMPOSITE_BLEND && occlusion && !u.ViewDependent &&
    !u.Distributed && u.OcclusionLevels > 0;
  in.AmbientVolumeInUse = false;
  if (!wanted)
  {
    return;
  }
  // The normals come from what VTK renders.
  vtkImageData* field = nullptr;
  vtkDataArray* scalars = this->GetRenderedField(input, field);
  if (!scalars)
  {
    return;
  }
  vtkVarianceOcclusionAmbientVolume::Inputs inputs;
  inputs.Frame = &u;
  inputs.Map = in.ActiveMap;
  inputs.Field = field;
  inputs.Scalars = scalars;
  inputs.Component = u.MapComponent;
  inputs.OpacityTable = &in.OpacityTable;
  if (in.MapOnGPU)
  {
    inputs.ScalarsTexture = in.GPUBuilder->GetScalarsTexture();
    if (!inputs.ScalarsTexture)
    {
      return;
    }
    inputs.ScalarsTexelShift = in.GPUBuilder->GetScalarsTexelShift();
    inputs.ScalarsTexelScale = in.GPUBuilder->GetScalarsTexelScale();
    inputs.GPUBuild = in.GPUBuilder->GetNumberOfBuilds();
    inputs.Field = input;
    for (const auto& texture : in.LevelTextures)
    {
      inputs.LevelTextures.push_back(texture);
    }
    inputs.ColorTable = in.ColorTable;
    if (!this->GetLatticeGeometry(
          inputs.LatticeDimensions, inputs.LatticeOrigin, inputs.LatticeSpacing))
    {
      return;
    }
  }
  inputs.Visible = this->UpdateVisibleLattice(volume, field, scalars);
  in.AmbientVolumeInUse = in.AmbientVolume->Update(inputs, window);
}

//------------------------------------------------------------------------------
const std::vector<unsigned char>* vtkVarianceOcclusionVolumeMapper::UpdateVisibleLattice(
  vtkVolume* volume, vtkImageData* field, vtkDataArray* scalars)
{
  vtkInternals& in = *this->Internals;
  const Frame& u = in.Uniforms;
  vtkVolumeProperty* property = volume->GetProperty();
  // Only where the crossing component is the map's, of one scalar, is the
  // opacity function that of the rendered field.
  int dims[3];
  double origin[3], spacing[3];
  if (!scalars || u.CrossingComponent != u.MapComponent ||
    (scalars->GetNumberOfComponents() > 1 && property->GetIndependentComponents() == 0) ||
    !this->GetLatticeGeometry(dims, origin, spacing))
  {
    return nullptr;
  }
  return &in.VisibleLattice.Update(field, scalars, u.MapComponent, dims, origin, spacing,
    property->GetScalarOpacity(u.MapComponent), in.ScalarRange);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeMapper::UpdateCompositeShadowVolume(
  vtkOpenGLRenderWindow* window, vtkVolume* volume, vtkImageData* input)
{
  vtkInternals& in = *this->Internals;
  Frame& u = in.Uniforms;
  in.LightVolumeTextures = 0;
  in.LightVolumeLevels.clear();
  // Without the scalars on the GPU (a CPU map) the march has no sample
  // value to take as its threshold; a brick's march leaves the brick.
  const bool wanted = this->PrecomputeCompositeShadows &&
    this->GetBlendMode() == vtkVolumeMapper::COMPOSITE_BLEND &&
    this->Parameters->GetShadowMode() == vtkVarianceOcclusionParameters::ShadowSoft && u.Shade &&
    u.NumberOfLights > 0 && !u.Distributed && u.NumberOfLevels > 0 &&
    (in.MapOnGPU ||
      u.CompositeThresholdMode != vtkVarianceOcclusionParameters::CompositeThresholdSampleValue);
  if (!wanted || !in.ColorTable)
  {
    return;
  }
  vtkVarianceOcclusionLatticePass::Sources sources;
  for (const auto& texture : in.LevelTextures)
  {
    sources.LevelTextures.push_back(texture);
  }
  sources.ColorTable = in.ColorTable;
  input->GetDimensions(sources.FieldDimensions);
  input->GetOrigin(sources.FieldOrigin);
  input->GetSpacing(sources.FieldSpacing);
  int lattice0[3];
  if (!this->GetLatticeGeometry(lattice0, sources.LatticeOrigin, sources.LatticeSpacing))
  {
    return;
  }
  int build = in.ActiveMap->GetNumberOfBuilds();
  if (in.MapOnGPU)
  {
    sources.Scalars = in.GPUBuilder->GetScalarsTexture();
    sources.ScalarsTexelShift = in.GPUBuilder->GetScalarsTexelShift();
    sources.ScalarsTexelScale = in.GPUBuilder->GetScalarsTexelScale();
    build = -1 - in.GPUBuilder->GetNumberOfBuilds();
  }
  vtkImageData* field = nullptr;
  vtkDataArray* scalars = this->GetRenderedField(input, field);
  const std::vector<unsigned char>* visible = this->UpdateVisibleLattice(volume, field, scalars);
  const int changes = visible ? in.VisibleLattice.GetNumberOfChanges() : -1;

  // Each light's lattice: a dim light's shadow weighs little in the lit
  // color, so it may take a coarser lattice, whose rebuild marches fewer
  // voxels (docs/dvr.md).
  float brightest = 0.0f;
  for (int l = 0; l < u.NumberOfLights; ++l)
  {
    brightest = std::max(brightest, u.LightLuminance[l]);
  }
  const int brightLevel = std::min(this->CompositeLightVolumeLevel, u.NumberOfLevels - 1);
  int dimLevel = std::min(this->CompositeDimLightVolumeLevel, u.NumberOfLevels - 1);
  std::vector<bool> dim(static_cast<size_t>(u.NumberOfLights));
  for (int l = 0; l < u.NumberOfLights; ++l)
  {
    dim[l] = u.LightLuminance[l] < 0.5f * brightest;
  }
  const int dimLights = static_cast<int>(std::count(dim.begin(), dim.end(), true));
  if ((dimLights + 3) / 4 + (u.NumberOfLights - dimLights + 3) / 4 > Frame::MaximumLightVolumes)
  {
    dimLevel = brightLevel; // two lattices would take more textures than the shader has
  }
  std::vector<vtkVarianceOcclusionLightVolume::Lattice> lattices;
  for (int l = 0; l < u.NumberOfLights; ++l)
  {
    const int level = dim[l] ? dimLevel : brightLevel;
    auto found = std::find_if(lattices.begin(), lattices.end(),
      [level](const vtkVarianceOcclusionLightVolume::Lattice& lattice)
      { return lattice.Level == level; });
    if (found == lattices.end())
    {
      // The level's lattice shares level 0's origin, with the level's
      // spacing and dimensions.
      vtkVarianceOcclusionLightVolume::Lattice lattice;
      lattice.Level = level;
      std::copy_n(lattice0, 3, lattice.Dimensions);
      std::copy_n(sources.LatticeSpacing, 3, lattice.Spacing);
      if (level > 0 &&
        !(in.ActiveMap->GetLevelDimensions(level, lattice.Dimensions) &&
          in.ActiveMap->GetLevelSpacing(level, lattice.Spacing)))
      {
        return;
      }
      lattice.Visible = visible;
      lattice.Version = changes;
      if (visible && level > 0)
      {
        // A sample reads the level's lattice moved out by sigma_l - sigma_0
        // (vo_lightVolumePosition): that many level 0 spacings more.
        const double finest = std::min(
          { sources.LatticeSpacing[0], sources.LatticeSpacing[1], sources.LatticeSpacing[2] });
        const double margin = 1.0 +
          std::ceil(std::max(0.0, static_cast<double>(u.LevelSigma[level] - u.LevelSigma[0])) /
            std::max(finest, 1e-30));
        vtkInternals::CoarseMask& coarse = in.CoarseVisible[level];
        if (coarse.Version != changes || coarse.Margin != margin ||
          !std::equal(lattice.Dimensions, lattice.Dimensions + 3, coarse.Dimensions))
        {
          coarse.Visible = vtkVarianceOcclusionVisibleLattice::Coarsen(
            *visible, lattice0, lattice.Dimensions, 1 << level, margin);
          coarse.Version = changes;
          coarse.Margin = margin;
          std::copy_n(lattice.Dimensions, 3, coarse.Dimensions);
          ++coarse.Revision;
        }
        lattice.Visible = &coarse.Visible;
        lattice.Version = coarse.Revision;
      }
      lattices.push_back(lattice);
      found = lattices.end() - 1;
    }
    found->Lights.push_back(l);
  }
  // In the order of their levels, so that which light comes first does not
  // change the shader.
  std::sort(lattices.begin(), lattices.end(),
    [](const vtkVarianceOcclusionLightVolume::Lattice& a,
      const vtkVarianceOcclusionLightVolume::Lattice& b) { return a.Level < b.Level; });
  if (in.LightVolume->Update(u, sources, lattices, in.ActiveMap, build, window))
  {
    in.LightVolumeTextures = in.LightVolume->GetNumberOfTextures();
    for (int i = 0; i < in.LightVolumeTextures; ++i)
    {
      in.LightVolumeLevels.push_back(in.LightVolume->GetTextureLevel(i));
    }
    for (int l = 0; l < u.NumberOfLights; ++l)
    {
      u.LightVolumeSlot[l] = in.LightVolume->GetLightSlot(l);
    }
  }
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionVolumeMapper::UsesOpacityMap()
{
  return this->GetBlendMode() == vtkVolumeMapper::COMPOSITE_BLEND &&
    this->Parameters->GetCompositeOcclusionModel() ==
    vtkVarianceOcclusionParameters::CompositeOpacityMap;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeMapper::UpdateShaderStructure(
  vtkVolumeProperty* property, int components)
{
  // What the shader is compiled for; a change rebuilds it.
  const Frame& u = this->Internals->Uniforms;
  vtkVarianceOcclusionPass::Structure structure;
  structure.Levels = u.NumberOfLevels;
  structure.IndependentComponents = components > 1 && property->GetIndependentComponents();
  structure.GradientOpacity =
    property->HasGradientOpacity(0) || property->HasGradientOpacity(u.CrossingComponent);
  structure.CrossingComponent = u.CrossingComponent;
  structure.MapComponent = u.MapComponent;
  structure.TranslucentCrossings =
    structure.GradientOpacity || this->HasTranslucentIsovalue(property, u.CrossingComponent);
  structure.CrossingEffects = this->Parameters->GetAmbientOcclusion() ||
    this->Parameters->GetShadowMode() != vtkVarianceOcclusionParameters::ShadowNone;
  structure.Composite = this->GetBlendMode() == vtkVolumeMapper::COMPOSITE_BLEND;
  structure.ColorFromScalars = components >= 3 && !property->GetIndependentComponents();
  if (structure.Composite)
  {
    structure.CompositeOcclusion =
      this->Parameters->GetAmbientOcclusion() || this->OutputMode == OutputOcclusionOnly;
    structure.CompositeSampling = this->Parameters->GetOcclusionSampling();
    structure.CompositeShadowMode = this->Parameters->GetShadowMode();
    structure.CompositeIsosurfaces = this->CompositeIsosurfaces && u.NumberOfIsovalues > 0;
    structure.CompositeOcclusionVolume =
      structure.CompositeOcclusion && this->Internals->AmbientVolumeInUse;
    structure.CompositeShadowVolumes = this->Internals->LightVolumeTextures;
    structure.CompositeLightVolumeLevels = this->Internals->LightVolumeLevels;
    structure.CompositeLayerEntry = this->Parameters->GetCompositeLayerEntryOcclusion() &&
      (structure.CompositeOcclusion ||
        structure.CompositeShadowMode != vtkVarianceOcclusionParameters::ShadowNone);
  }
  this->Internals->Pass->SetShaderStructure(structure);
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionVolumeMapper::HasTranslucentIsovalue(
  vtkVolumeProperty* property, int component)
{
  // The shader defers a crossing whose opacity saturates the ray (above
  // VTK's g_opacityThreshold, 1 - 1/255). VTK corrects opacities for the
  // sample distance, which leaves only 1 unchanged: anything below counts.
  const Frame& u = this->Internals->Uniforms;
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(component);
  for (int i = 0; i < u.NumberOfIsovalues; ++i)
  {
    const double value = opacity->GetValue(u.Isovalues[i]);
    if (value > 0.0 && !(value >= 1.0))
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeMapper::RenderThroughStandIn(
  vtkRenderer* renderer, vtkVolume* volume)
{
  vtkInternals& in = *this->Internals;
  Frame& u = in.Uniforms;
  for (int level = 0; level < u.NumberOfLevels; ++level)
  {
    in.LevelTextures[level]->Activate();
    u.LevelTextureUnit[level] = in.LevelTextures[level]->GetTextureUnit();
  }
  in.ColorTable->Activate();
  u.ColorTableUnit = in.ColorTable->GetTextureUnit();
  vtkTextureObject* ambientVolume =
    in.AmbientVolumeInUse ? in.AmbientVolume->GetTexture() : nullptr;
  if (ambientVolume)
  {
    ambientVolume->Activate();
    u.AmbientVolumeUnit = ambientVolume->GetTextureUnit();
  }
  for (int i = 0; i < in.LightVolumeTextures; ++i)
  {
    in.LightVolume->GetTexture(i)->Activate();
    u.LightVolumeUnit[i] = in.LightVolume->GetTexture(i)->GetTextureUnit();
  }

  int cellFlag = 0;
  const int components = this->GetRenderedScalars(cellFlag)->GetNumberOfComponents();
  vtkVolume* standIn = in.StandIn.Update(volume, components, in.Pass, renderer);
  this->Superclass::GPURender(renderer, standIn);

  if (ambientVolume)
  {
    ambientVolume->Deactivate();
  }
  for (int i = 0; i < in.LightVolumeTextures; ++i)
  {
    in.LightVolume->GetTexture(i)->Deactivate();
  }
  in.ColorTable->Deactivate();
  for (auto& texture : in.LevelTextures)
  {
    texture->Deactivate();
  }
}

//------------------------------------------------------------------------------
namespace
{
/// The brick's boxes for the shader (vtkVarianceOcclusionDistributed.glsl),
/// from the extents the map's last distributed build resolved.
void FillDistributedUniforms(vtkVarianceOcclusionMap* map, vtkImageData* input, Frame& u)
{
  int whole[6], piece[6], extent[6];
  map->GetBuiltWholeExtent(whole);
  map->GetBuiltPieceExtent(piece);
  input->GetExtent(extent);
  u.Distributed = whole[0] <= whole[1] && piece[0] <= piece[1] ? 1 : 0;
  u.FirstGlobalLevel = u.Distributed ? map->GetBuiltFirstGlobalLevel() : Frame::MaximumLevels;
  for (int a = 0; a < 3; ++a)
  {
    // VTK's texture-to-dataset matrix spans the points' bounds, n - 1
    // spacings for n points; in_textureToEye applies its scale after the
    // rotation to eye space (its factors come in reverse order), so the
    // correction multiplies on the left, per eye axis.
    u.LightingAxes[5 * a] = u.Distributed ? float(whole[2 * a + 1] - whole[2 * a]) /
        float(std::max(1, extent[2 * a + 1] - extent[2 * a]))
                                          : 1.0f;
  }
  if (!u.Distributed)
  {
    return;
  }
  auto corner = [input](const int e[6], int side, float out[3])
  {
    double index[3] = { double(e[side]), double(e[2 + side]), double(e[4 + side]) };
    double p[3];
    input->TransformContinuousIndexToPhysicalPoint(index, p);
    std::copy_n(p, 3, out);
  };
  corner(piece, 0, u.OwnedCorners[0]);
  corner(piece, 1, u.OwnedCorners[1]);
  corner(whole, 0, u.WholeCorners[0]);
  corner(whole, 1, u.WholeCorners[1]);
  for (int side = 0; side < 2; ++side)
  {
    const double out = side == 0 ? -0.5 : 0.5;
    double index[3] = { whole[side] + out, whole[2 + side] + out, whole[4 + side] + out };
    double p[3];
    input->TransformContinuousIndexToPhysicalPoint(index, p);
    std::copy_n(p, 3, u.WholeTextureCorners[side]);
  }
  double spacing[3];
  input->GetSpacing(spacing);
  const double finest = std::min({ spacing[0], spacing[1], spacing[2] });
  for (int level = 0; level < u.NumberOfLevels; ++level)
  {
    // A local level is exact where its kernel (3 sigma) stays in the data.
    int valid[6];
    const int margin = level < u.FirstGlobalLevel
      ? std::max(0,
          map->GetBuiltGhostWidth() -
            static_cast<int>(std::ceil(3.0 * map->GetLevelSigma(level) / finest)))
      : VTK_INT_MAX / 2;
    const int* bound = level < u.FirstGlobalLevel ? extent : whole;
    for (int a = 0; a < 3; ++a)
    {
      valid[2 * a] = std::max(bound[2 * a], piece[2 * a] - margin);
      valid[2 * a + 1] = std::min(bound[2 * a + 1], piece[2 * a + 1] + margin);
    }
    corner(valid, 0, u.LevelValidCorners[2 * level]);
    corner(valid, 1, u.LevelValidCorners[2 * level + 1]);
  }
}
} // namespace

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeMapper::GPURender(vtkRenderer* renderer, vtkVolume* volume)
{
  vtkInternals& in = *this->Internals;
  vtkOpenGLRenderWindow* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  // On a change of window the superclass releases this mapper's resources,
  // ours included, from inside its render; release them before ours are
  // made for the new window instead.
  if (in.LastWindow && in.LastWindow != window)
  {
    this->ReleaseGraphicsResources(in.LastWindow);
  }
  in.LastWindow = window;
  vtkVarianceOcclusionStandIn::LightLimit lightLimit(renderer, this, in.WarnedLightCap);
  if (!this->CanInjectOcclusion(volume))
  {
    // VTK's slice shader reads a plane that it declares only where the
    // property has one: without it the shader fails to compile.
    const bool slice = this->GetBlendMode() == vtkVolumeMapper::SLICE_BLEND;
    if (slice && !vtkPlane::SafeDownCast(volume->GetProperty()->GetSliceFunction()))
    {
      if (!in.WarnedNoSlicePlane)
      {
        vtkErrorMacro("Slice blend mode, but the volume property has no vtkPlane slice "
                      "function: nothing to draw. Set one with SetSliceFunction().");
        in.WarnedNoSlicePlane = true;
      }
      return;
    }
    in.WarnedNoSlicePlane = false;
    this->Superclass::GPURender(renderer, volume);
    return;
  }
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  window->MakeCurrent();

  this->UpdateCuts(volume);
  if (!this->UpdateOcclusionMap(volume) || !this->UploadLevels(window))
  {
    return;
  }
  this->ReplaceNonFiniteScalars();
  this->WarnOfGhostArraysInBrick(input);
  this->UpdateLevelGeometry(input);
  FillDistributedUniforms(in.Map, input, in.Uniforms);
  vtkVolumeProperty* property = volume->GetProperty();
  int cellFlag = 0;
  const int components = this->GetRenderedScalars(cellFlag)->GetNumberOfComponents();
  in.Uniforms.CrossingComponent = this->GetCrossingComponent(property, components);
  this->UpdateColorTable(window, property);
  this->FillFrameUniforms(renderer, volume, input);
  this->UpdateCompositeOcclusionVolume(window, volume, input);
  this->UpdateCompositeShadowVolume(window, volume, input);
  this->UpdateShaderStructure(property, components);
  this->RenderThroughStandIn(renderer, volume);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OcclusionParameters:\n";
  this->Parameters->PrintSelf(os, indent.GetNextIndent());
  os << indent << "OutputMode: " << this->GetOutputModeAsString() << "\n";
  os << indent << "MapBuildMode: " << this->GetMapBuildModeAsString() << "\n";
  os << indent << "CompositeIsosurfaces: " << (this->CompositeIsosurfaces ? "On" : "Off") << "\n";
  os << indent
     << "PrecomputeCompositeOcclusion: " << (this->PrecomputeCompositeOcclusion ? "On" : "Off")
     << "\n";
  os << indent
     << "CompositeOcclusionPrecomputed: " << (this->Internals->AmbientVolumeInUse ? "yes" : "no")
     << "\n";
  os << indent
     << "NumberOfCompositeOcclusionBuilds: " << this->GetNumberOfCompositeOcclusionBuilds() << "\n";
  os << indent
     << "PrecomputeCompositeShadows: " << (this->PrecomputeCompositeShadows ? "On" : "Off") << "\n";
  os << indent << "CompositeLightVolumeLevel: " << this->CompositeLightVolumeLevel << "\n";
  os << indent << "CompositeDimLightVolumeLevel: " << this->CompositeDimLightVolumeLevel << "\n";
  os << indent
     << "CompositeShadowsPrecomputed: " << (this->Internals->LightVolumeTextures > 0 ? "yes" : "no")
     << "\n";
  os << indent << "NumberOfCompositeShadowBuilds: " << this->GetNumberOfCompositeShadowBuilds()
     << "\n";
  os << indent << "MapBuiltOnGPU: " << (this->Internals->MapOnGPU ? "On" : "Off") << "\n";
  os << indent << "NumberOfMapBuilds: " << this->GetNumberOfMapBuilds() << "\n";
  os << indent << "NumberOfShaderBuilds: " << this->GetNumberOfShaderBuilds() << "\n";
  os << indent << "ShaderDialect: " << this->GetShaderDialect() << "\n";
  os << indent << "OcclusionMap: " << this->Internals->Map.Get() << "\n";
  os << indent << "Controller: " << this->GetController() << "\n";
}
VTK_ABI_NAMESPACE_END
