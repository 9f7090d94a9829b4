#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkVarianceOcclusionDec.h"
#include "vtkVarianceOcclusionImpl.h"
#include "vtkVarianceOcclusionMap.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderPass.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace
{
constexpr int MaximumLights = 6;
constexpr int MaximumIsovalues = 8;
constexpr int ColorTableSize = 1024;
}

/**
 * Injects the variance occlusion GLSL into the ray caster's fragment shader
 * and sets its uniforms on every frame, the first included: VTK calls a
 * render pass found in the volume's property keys at each shader build and
 * each draw (see vtkDualDepthPeelingPass).
 */
class vtkVarianceOcclusionPass : public vtkOpenGLRenderPass
{
public:
  static vtkVarianceOcclusionPass* New();
  vtkTypeMacro(vtkVarianceOcclusionPass, vtkOpenGLRenderPass);

  void Render(const vtkRenderState*) override {}

  bool PreReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
    vtkOpenGLVertexArrayObject* vao = nullptr) override;
  vtkMTimeType GetShaderStageMTime() override { return this->StructureTime.GetMTime(); }

  vtkVarianceOcclusionVolumeMapper* Mapper = nullptr;
  /// Changes that need a new shader: the number of level samplers.
  vtkTimeStamp StructureTime;
  int ShaderLevels = 0;
  int ShaderBuilds = 0;

protected:
  // VTK sizes the reduced-resolution target of ImageSampleDistance > 1 (and
  // of automatic sample distances) by the last render pass's draw buffers;
  // the default, 0, leaves that framebuffer without a color attachment.
  vtkVarianceOcclusionPass() { this->SetActiveDrawBuffers(1); }
  ~vtkVarianceOcclusionPass() override = default;
};
vtkStandardNewMacro(vtkVarianceOcclusionPass);

class vtkVarianceOcclusionVolumeMapper::vtkInternals
{
public:
  vtkSmartPointer<vtkVarianceOcclusionMap> Map;
  vtkSmartPointer<vtkVarianceOcclusionMap> OwnMap; // kept, so that its address stays its own
  bool WarnedMoments = false;
  int MomentsOnGPU = 2;
  bool HalfOnGPU = false;
  vtkSmartPointer<vtkVarianceOcclusionPass> Pass;
  std::vector<vtkSmartPointer<vtkTextureObject>> LevelTextures;
  int UploadedBuild = -1;
  vtkVarianceOcclusionMap* UploadedMap = nullptr;
  vtkSmartPointer<vtkTextureObject> ColorTable;
  vtkMTimeType ColorTableTime = 0;
  double ColorRange[2] = { 0.0, 1.0 };

  // Per-frame uniform values, gathered before the superclass draws.
  int Levels = 0;
  std::vector<float> LevelScale, LevelOffset, LevelSigma;
  float Isovalues[MaximumIsovalues] = { 0 };
  int NumberOfIsovalues = 0;
  float CameraPosition[3] = { 0, 0, 0 };
  float ViewDirection[3] = { 0, 0, -1 };
  int Parallel = 0;
  int NumberOfLights = 0;
  float LightVector[3 * MaximumLights] = { 0 };
  int LightPositional[MaximumLights] = { 0 };
  float LightDiffuse[3 * MaximumLights] = { 0 };
  float LightSpecular[3 * MaximumLights] = { 0 };
  float Material[4] = { 0.1f, 0.7f, 0.2f, 10.0f };
  int Shade = 1;
  float MapNormalization[2] = { 0, 1 };
  float HalfVoxel = 0.5f;
  float MinimumSpacing = 1.0f;

  // What the superclass sees of the user's property. VTK rebuilds the
  // shader whenever the property's MTime moves, isovalues included; this
  // stand-in holds one fixed isovalue (the isovalues are our uniforms) and
  // follows the user's property only when something else in it changes.
  vtkNew<vtkVolume> ProxyVolume;
  vtkSmartPointer<vtkVolumeProperty> RenderProperty;
  vtkVolumeProperty* RenderPropertySource = nullptr;
  vtkMTimeType RenderPropertyTime = 0;

  vtkVolumeProperty* UpdateRenderProperty(vtkVolumeProperty* user)
  {
    if (!this->RenderProperty)
    {
      this->RenderProperty = vtkSmartPointer<vtkVolumeProperty>::New();
      this->RenderProperty->GetIsoSurfaceValues()->SetValue(0, 0.0);
    }
    vtkVolumeProperty* stand = this->RenderProperty;
    // vtkObject::GetMTime: the property's own settings, not its children's.
    const vtkMTimeType userTime = user->vtkObject::GetMTime();
    // Compare without the getters that create default functions.
    const bool sameColor = user->GetColorChannels(0) == stand->GetColorChannels(0) &&
      (user->GetColorChannels(0) == 1
          ? user->GetGrayTransferFunction(0) == stand->GetGrayTransferFunction(0)
          : user->GetRGBTransferFunction(0) == stand->GetRGBTransferFunction(0));
    if (user != this->RenderPropertySource || userTime > this->RenderPropertyTime || !sameColor ||
      stand->GetScalarOpacity(0) != user->GetScalarOpacity(0))
    {
      stand->SetIndependentComponents(user->GetIndependentComponents());
      stand->SetInterpolationType(user->GetInterpolationType());
      for (int c = 0; c < VTK_MAX_VRCOMP; ++c)
      {
        if (user->GetColorChannels(c) == 1)
        {
          stand->SetColor(c, user->GetGrayTransferFunction(c));
        }
        else
        {
          stand->SetColor(c, user->GetRGBTransferFunction(c));
        }
        stand->SetScalarOpacity(c, user->GetScalarOpacity(c));
        stand->SetScalarOpacityUnitDistance(c, user->GetScalarOpacityUnitDistance(c));
        stand->SetShade(c, user->GetShade(c));
        stand->SetComponentWeight(c, user->GetComponentWeight(c));
      }
      this->RenderPropertySource = user;
      this->RenderPropertyTime = userTime;
    }
    return stand;
  }
};

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionPass::PreReplaceShaderValues(std::string&, std::string&,
  std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp*)
{
  if (mapper != this->Mapper)
  {
    return true;
  }
  std::ostringstream declarations;
  declarations << "//VTK::DepthPeeling::Dec\n#define VO_NUMBER_OF_LEVELS " << this->ShaderLevels
               << "\n"
               << vtkVarianceOcclusionDec;
  vtkShaderProgram::Substitute(
    fragmentShader, "//VTK::DepthPeeling::Dec", declarations.str(), false);
  std::ostringstream levels;
  for (int level = 0; level < this->ShaderLevels; ++level)
  {
    levels << "VO_LEVEL(" << level << ")\n  ";
  }
  vtkShaderProgram::Substitute(fragmentShader, "//VO::Levels", levels.str(), false);
  std::string blended = levels.str();
  vtkShaderProgram::Substitute(blended, "VO_LEVEL(", "VO_BLEND_LEVEL(", true);
  vtkShaderProgram::Substitute(fragmentShader, "//VO::BlendLevels", blended, false);
  vtkShaderProgram::Substitute(
    fragmentShader, "//VTK::Shading::Init", "//VTK::Shading::Init\n  vo_initialize();\n", false);
  // Replaces VTK's per-sample isosurface shading: the crossing is ours, and
  // so is the shading of it after the loop.
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::Shading::Impl", vtkVarianceOcclusionImpl, false);
  vtkShaderProgram::Substitute(
    fragmentShader, "//VTK::Shading::Exit", "//VTK::Shading::Exit\n  vo_finish();\n", false);
  ++this->ShaderBuilds;
  return true;
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionPass::SetShaderParameters(
  vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp*, vtkOpenGLVertexArrayObject*)
{
  if (mapper != this->Mapper || !this->Mapper)
  {
    return true;
  }
  vtkVarianceOcclusionVolumeMapper* self = this->Mapper;
  auto& in = *self->Internals;
  for (int level = 0; level < in.Levels; ++level)
  {
    const std::string index = "[" + std::to_string(level) + "]";
    program->SetUniformi(("vo_levels" + index).c_str(), in.LevelTextures[level]->GetTextureUnit());
    program->SetUniform3f(("vo_levelScale" + index).c_str(), &in.LevelScale[3 * level]);
    program->SetUniform3f(("vo_levelOffset" + index).c_str(), &in.LevelOffset[3 * level]);
    program->SetUniformf(("vo_levelSigma" + index).c_str(), in.LevelSigma[level]);
  }
  program->SetUniformi("vo_colorTable", in.ColorTable->GetTextureUnit());
  const float colorRange[2] = { static_cast<float>(in.ColorRange[0]),
    static_cast<float>(in.ColorRange[1]) };
  program->SetUniform2f("vo_colorRange", colorRange);
  program->SetUniform2f("vo_mapNormalization", in.MapNormalization);
  program->SetUniformi("vo_numberOfIsovalues", in.NumberOfIsovalues);
  program->SetUniform1fv("vo_isovalues", MaximumIsovalues, in.Isovalues);
  program->SetUniform3f("vo_cameraPosition", in.CameraPosition);
  program->SetUniform3f("vo_viewDirection", in.ViewDirection);
  program->SetUniformi("vo_parallelProjection", in.Parallel);
  program->SetUniformi("vo_numberOfLights", in.NumberOfLights);
  program->SetUniform3fv("vo_lightVector", MaximumLights, reinterpret_cast<float(*)[3]>(in.LightVector));
  program->SetUniform1iv("vo_lightPositional", MaximumLights, in.LightPositional);
  program->SetUniform3fv("vo_lightDiffuse", MaximumLights, reinterpret_cast<float(*)[3]>(in.LightDiffuse));
  program->SetUniform3fv(
    "vo_lightSpecular", MaximumLights, reinterpret_cast<float(*)[3]>(in.LightSpecular));
  program->SetUniform4f("vo_material", in.Material);
  program->SetUniformi("vo_shade", in.Shade);
  program->SetUniformi("vo_refinementSteps", self->NumberOfRefinementSteps);
  program->SetUniformi("vo_ambientOcclusion", self->AmbientOcclusion ? 1 : 0);
  program->SetUniformf("vo_occlusionStrength", static_cast<float>(self->OcclusionStrength));
  program->SetUniformi("vo_occlusionLevels", std::min(self->NumberOfOcclusionLevels, in.Levels));
  program->SetUniformf("vo_offsetScale", static_cast<float>(self->OcclusionOffsetScale));
  program->SetUniformi("vo_combineMode", self->OcclusionCombineMode);
  program->SetUniformi("vo_thresholdMode", self->OcclusionThresholdMode);
  program->SetUniformf("vo_thresholdValue",
    static_cast<float>(
      (self->OcclusionThresholdValue - in.MapNormalization[0]) * in.MapNormalization[1]));
  program->SetUniformi("vo_viewDependent", self->ViewDependentOcclusion ? 1 : 0);
  program->SetUniformi("vo_outputMode", self->OutputMode);
  program->SetUniformf("vo_halfVoxel", in.HalfVoxel);
  program->SetUniformf("vo_minimumVariance", 1e-6f);
  const bool hamburger =
    self->OcclusionBound == vtkVarianceOcclusionVolumeMapper::BoundHamburger && in.MomentsOnGPU == 4;
  program->SetUniformi("vo_boundMode", hamburger ? 1 : 0);
  // Half floats keep ~3 digits of x^3 and x^4: they need a larger bias.
  program->SetUniformf("vo_momentBias", in.HalfOnGPU ? 1e-3f : 2e-5f);
  program->SetUniformi("vo_shadowMode", self->ShadowMode);
  program->SetUniformf("vo_shadowStrength", static_cast<float>(self->ShadowStrength));
  program->SetUniformf("vo_lightSize", static_cast<float>(self->ShadowLightSize));
  const float sigma0 = in.Levels > 0 ? in.LevelSigma[0] : 1.0f;
  const float automaticStep = self->ShadowMode == vtkVarianceOcclusionVolumeMapper::ShadowSoft
    ? sigma0
    : in.MinimumSpacing * 0.5f;
  program->SetUniformf("vo_shadowStep",
    self->ShadowStepLength > 0.0 ? static_cast<float>(self->ShadowStepLength) : automaticStep);
  program->SetUniformf(
    "vo_shadowMaximumDistance", static_cast<float>(self->ShadowMaximumDistance));
  // Soft rays start clear of the receiving surface's own footprint.
  program->SetUniformf("vo_shadowStart", 2.0f * sigma0);
  return true;
}

vtkStandardNewMacro(vtkVarianceOcclusionVolumeMapper);

//------------------------------------------------------------------------------
vtkVarianceOcclusionVolumeMapper::vtkVarianceOcclusionVolumeMapper()
  : Internals(new vtkInternals)
{
  this->Internals->Map = vtkSmartPointer<vtkVarianceOcclusionMap>::New();
  this->Internals->OwnMap = this->Internals->Map;
  this->Internals->Pass = vtkSmartPointer<vtkVarianceOcclusionPass>::New();
  this->Internals->Pass->Mapper = this;
  this->SetBlendModeToIsoSurface();
}

//------------------------------------------------------------------------------
vtkVarianceOcclusionVolumeMapper::~vtkVarianceOcclusionVolumeMapper()
{
  this->Internals->Pass->Mapper = nullptr;
}

// Setters of values that a uniform carries: no Modified(), which would
// make VTK rebuild the shader (hundreds of ms on a software GL).
#define vtkVarianceOcclusionUniformSetter(name, type, low, high)                                   \
  void vtkVarianceOcclusionVolumeMapper::Set##name(type value)                                     \
  {                                                                                                \
    this->name = std::min<type>(high, std::max<type>(low, value));                                 \
  }
vtkVarianceOcclusionUniformSetter(AmbientOcclusion, bool, false, true);
vtkVarianceOcclusionUniformSetter(OcclusionStrength, double, 0.0, 1.0);
vtkVarianceOcclusionUniformSetter(NumberOfOcclusionLevels, int, 1, 8);
vtkVarianceOcclusionUniformSetter(OcclusionOffsetScale, double, 0.0, 16.0);
vtkVarianceOcclusionUniformSetter(OcclusionCombineMode, int, CombineMaximum, CombineAverage);
vtkVarianceOcclusionUniformSetter(
  OcclusionThresholdMode, int, ThresholdHalfVoxelBelow, ThresholdFixedValue);
vtkVarianceOcclusionUniformSetter(OcclusionThresholdValue, double, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX);
vtkVarianceOcclusionUniformSetter(ViewDependentOcclusion, bool, false, true);
vtkVarianceOcclusionUniformSetter(OcclusionBound, int, BoundChebyshev, BoundHamburger);
vtkVarianceOcclusionUniformSetter(OutputMode, int, OutputShaded, OutputShadowOnly);
vtkVarianceOcclusionUniformSetter(ShadowMode, int, ShadowNone, ShadowSoft);
vtkVarianceOcclusionUniformSetter(ShadowStrength, double, 0.0, 1.0);
vtkVarianceOcclusionUniformSetter(ShadowLightSize, double, 0.0, 100.0);
vtkVarianceOcclusionUniformSetter(ShadowStepLength, double, 0.0, VTK_DOUBLE_MAX);
vtkVarianceOcclusionUniformSetter(ShadowMaximumDistance, double, 0.0, VTK_DOUBLE_MAX);
vtkVarianceOcclusionUniformSetter(NumberOfRefinementSteps, int, 0, 32);
#undef vtkVarianceOcclusionUniformSetter

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeMapper::SetOcclusionMap(vtkVarianceOcclusionMap* map)
{
  if (map == this->Internals->Map || !map)
  {
    return;
  }
  this->Internals->Map = map;
  this->Internals->UploadedBuild = -1;
  this->Internals->WarnedMoments = false;
}

//------------------------------------------------------------------------------
vtkVarianceOcclusionMap* vtkVarianceOcclusionVolumeMapper::GetOcclusionMap()
{
  return this->Internals->Map;
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionVolumeMapper::GetNumberOfMapBuilds()
{
  return this->Internals->Map->GetNumberOfBuilds();
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionVolumeMapper::GetNumberOfShaderBuilds()
{
  return this->Internals->Pass->ShaderBuilds;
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
  if (this->Internals->ColorTable)
  {
    this->Internals->ColorTable->ReleaseGraphicsResources(window);
    this->Internals->ColorTable = nullptr;
  }
  this->Internals->ColorTableTime = 0;
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeMapper::GPURender(vtkRenderer* renderer, vtkVolume* volume)
{
  vtkInternals& in = *this->Internals;
  vtkInformation* keys = volume->GetPropertyKeys();
  if (this->GetBlendMode() != vtkVolumeMapper::ISOSURFACE_BLEND)
  {
    if (keys)
    {
      keys->Remove(vtkOpenGLRenderPass::RenderPasses(), in.Pass);
    }
    this->Superclass::GPURender(renderer, volume);
    return;
  }

  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  vtkDataArray* scalars = input ? input->GetPointData()->GetScalars() : nullptr;
  if (!input || !scalars)
  {
    vtkErrorMacro("No input image with point scalars to render.");
    return;
  }
  vtkOpenGLRenderWindow* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());

  // The map: rebuilt by its own pipeline only when the data changed.
  vtkVarianceOcclusionMap* map = in.Map;
  if (map->GetNumberOfInputConnections(0) == 0 || map->GetInputDataObject(0, 0) != input)
  {
    if (map->GetNumberOfInputConnections(0) == 0 || map->GetInputAlgorithm() == nullptr ||
      map->GetInputAlgorithm()->IsA("vtkTrivialProducer"))
    {
      map->SetInputData(input);
    }
  }
  if (this->OcclusionBound == BoundHamburger && map->GetNumberOfMoments() < 4)
  {
    if (map == in.OwnMap)
    {
      map->SetNumberOfMoments(4);
    }
    else if (!in.WarnedMoments)
    {
      vtkErrorMacro("BoundHamburger needs an occlusion map of four moments "
                    "(SetNumberOfMoments(4)); this map has "
                    << map->GetNumberOfMoments() << ". Using Chebyshev's bound.");
      in.WarnedMoments = true;
    }
  }
  map->Update();
  if (map->GetNumberOfBuiltLevels() == 0)
  {
    vtkErrorMacro("The variance occlusion map could not be built; see its error above.");
    return;
  }

  // Level textures: uploaded once per build.
  if (in.UploadedBuild != map->GetNumberOfBuilds() || in.UploadedMap != map ||
    static_cast<int>(in.LevelTextures.size()) != map->GetNumberOfBuiltLevels() ||
    (!in.LevelTextures.empty() && in.LevelTextures[0]->GetContext() != window))
  {
    const int maximumSize = vtkTextureObject::GetMaximumTextureSize3D(window);
    in.LevelTextures.resize(map->GetNumberOfBuiltLevels());
    for (int level = 0; level < map->GetNumberOfBuiltLevels(); ++level)
    {
      vtkImageData* image = map->GetLevel(level);
      int dims[3];
      image->GetDimensions(dims);
      if (maximumSize > 0 && std::max({ dims[0], dims[1], dims[2] }) > maximumSize)
      {
        vtkErrorMacro("Occlusion map level " << level << " is " << dims[0] << " x " << dims[1]
                                             << " x " << dims[2]
                                             << ", larger than this GL's 3-D texture limit of "
                                             << maximumSize << ".");
        in.LevelTextures.clear();
        return;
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
          std::copy_n(source + t * stored * size, components * size,
            packed.data() + t * components * size);
        }
        data = packed.data();
      }
      if (components == 4)
      {
        texture->SetInternalFormat(half ? GL_RGBA16F : GL_RGBA32F);
        texture->SetFormat(GL_RGBA);
      }
      else
      {
        texture->SetInternalFormat(half ? GL_RG16F : GL_RG32F);
        texture->SetFormat(GL_RG);
      }
      texture->SetDataType(half ? GL_HALF_FLOAT : GL_FLOAT);
      in.MomentsOnGPU = components;
      in.HalfOnGPU = half;
      texture->SetWrapS(vtkTextureObject::ClampToEdge);
      texture->SetWrapT(vtkTextureObject::ClampToEdge);
      texture->SetWrapR(vtkTextureObject::ClampToEdge);
      texture->SetMinificationFilter(vtkTextureObject::Linear);
      texture->SetMagnificationFilter(vtkTextureObject::Linear);
      if (!texture->Create3DFromRaw(dims[0], dims[1], dims[2], in.MomentsOnGPU,
            half ? VTK_UNSIGNED_SHORT : VTK_FLOAT, data))
      {
        vtkErrorMacro("Could not upload occlusion map level " << level << " to the GPU.");
        in.LevelTextures.clear();
        return;
      }
    }
    in.UploadedBuild = map->GetNumberOfBuilds();
    in.UploadedMap = map;
  }
  in.Levels = static_cast<int>(in.LevelTextures.size());
  if (in.Pass->ShaderLevels != in.Levels)
  {
    in.Pass->ShaderLevels = in.Levels;
    in.Pass->StructureTime.Modified();
  }
  in.LevelScale.resize(3 * in.Levels);
  in.LevelOffset.resize(3 * in.Levels);
  in.LevelSigma.resize(in.Levels);
  for (int level = 0; level < in.Levels; ++level)
  {
    vtkImageData* image = map->GetLevel(level);
    double origin[3], spacing[3];
    int dims[3];
    image->GetOrigin(origin);
    image->GetSpacing(spacing);
    image->GetDimensions(dims);
    for (int a = 0; a < 3; ++a)
    {
      // Voxel i's centre sits at texture coordinate (i + 0.5) / dims.
      in.LevelScale[3 * level + a] = static_cast<float>(1.0 / (spacing[a] * dims[a]));
      in.LevelOffset[3 * level + a] = static_cast<float>((0.5 - origin[a] / spacing[a]) / dims[a]);
    }
    in.LevelSigma[level] = static_cast<float>(map->GetLevelSigma(level));
  }
  in.MapNormalization[0] = static_cast<float>(map->GetScalarShift());
  in.MapNormalization[1] = static_cast<float>(map->GetScalarScale());
  double spacing[3];
  input->GetSpacing(spacing);
  in.HalfVoxel = static_cast<float>(0.5 * std::max({ spacing[0], spacing[1], spacing[2] }));
  in.MinimumSpacing = static_cast<float>(std::min({ spacing[0], spacing[1], spacing[2] }));

  // The color at the isovalue, from the property's transfer function.
  vtkVolumeProperty* property = volume->GetProperty();
  const double low = map->GetScalarShift(), high = low + 1.0 / map->GetScalarScale();
  vtkObject* transfer = property->GetColorChannels() == 1
    ? static_cast<vtkObject*>(property->GetGrayTransferFunction(0))
    : static_cast<vtkObject*>(property->GetRGBTransferFunction(0));
  if (!in.ColorTable || in.ColorTable->GetContext() != window ||
    transfer->GetMTime() > in.ColorTableTime || in.ColorRange[0] != low || in.ColorRange[1] != high)
  {
    std::vector<float> table(3 * ColorTableSize);
    if (property->GetColorChannels() == 1)
    {
      std::vector<float> gray(ColorTableSize);
      property->GetGrayTransferFunction(0)->GetTable(low, high, ColorTableSize, gray.data());
      for (int i = 0; i < ColorTableSize; ++i)
      {
        std::fill_n(&table[3 * i], 3, gray[i]);
      }
    }
    else
    {
      property->GetRGBTransferFunction(0)->GetTable(low, high, ColorTableSize, table.data());
    }
    if (!in.ColorTable)
    {
      in.ColorTable = vtkSmartPointer<vtkTextureObject>::New();
    }
    in.ColorTable->SetContext(window);
    in.ColorTable->SetWrapS(vtkTextureObject::ClampToEdge);
    in.ColorTable->SetWrapT(vtkTextureObject::ClampToEdge);
    in.ColorTable->SetMinificationFilter(vtkTextureObject::Linear);
    in.ColorTable->SetMagnificationFilter(vtkTextureObject::Linear);
    in.ColorTable->Create2DFromRaw(ColorTableSize, 1, 3, VTK_FLOAT, table.data());
    in.ColorTableTime = transfer->GetMTime();
    in.ColorRange[0] = low;
    in.ColorRange[1] = high;
  }

  // Isovalues, in data units; the first crossing wins.
  vtkContourValues* isovalues = property->GetIsoSurfaceValues();
  in.NumberOfIsovalues = std::min(MaximumIsovalues, isovalues->GetNumberOfContours());
  for (int i = 0; i < in.NumberOfIsovalues; ++i)
  {
    in.Isovalues[i] = static_cast<float>(isovalues->GetValue(i));
  }

  // Camera and lights, moved into the volume's dataset coordinates.
  vtkNew<vtkMatrix4x4> worldToDataset;
  vtkMatrix4x4::Invert(volume->GetMatrix(), worldToDataset);
  auto toDatasetPoint = [&](const double world[3], float out[3]) {
    double p[4] = { world[0], world[1], world[2], 1.0 };
    worldToDataset->MultiplyPoint(p, p);
    for (int a = 0; a < 3; ++a)
    {
      out[a] = static_cast<float>(p[a] / p[3]);
    }
  };
  auto toDatasetDirection = [&](const double world[3], float out[3]) {
    double d[4] = { world[0], world[1], world[2], 0.0 };
    worldToDataset->MultiplyPoint(d, d);
    const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int a = 0; a < 3; ++a)
    {
      out[a] = static_cast<float>(length > 0 ? d[a] / length : 0.0);
    }
  };
  vtkCamera* camera = renderer->GetActiveCamera();
  toDatasetPoint(camera->GetPosition(), in.CameraPosition);
  toDatasetDirection(camera->GetDirectionOfProjection(), in.ViewDirection);
  in.Parallel = camera->GetParallelProjection() ? 1 : 0;

  in.NumberOfLights = 0;
  vtkLightCollection* lights = renderer->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (!light->GetSwitch() || in.NumberOfLights >= MaximumLights)
    {
      continue;
    }
    const int l = in.NumberOfLights++;
    double position[3], focal[3];
    light->GetTransformedPosition(position);
    light->GetTransformedFocalPoint(focal);
    in.LightPositional[l] = light->GetPositional() ? 1 : 0;
    if (light->GetPositional())
    {
      toDatasetPoint(position, &in.LightVector[3 * l]);
    }
    else
    {
      const double toLight[3] = { position[0] - focal[0], position[1] - focal[1],
        position[2] - focal[2] };
      toDatasetDirection(toLight, &in.LightVector[3 * l]);
    }
    const double intensity = light->GetIntensity();
    for (int a = 0; a < 3; ++a)
    {
      in.LightDiffuse[3 * l + a] = static_cast<float>(light->GetDiffuseColor()[a] * intensity);
      in.LightSpecular[3 * l + a] = static_cast<float>(light->GetSpecularColor()[a] * intensity);
    }
  }
  in.Material[0] = static_cast<float>(property->GetAmbient(0));
  in.Material[1] = static_cast<float>(property->GetDiffuse(0));
  in.Material[2] = static_cast<float>(property->GetSpecular(0));
  in.Material[3] = static_cast<float>(property->GetSpecularPower(0));
  in.Shade = property->GetShade(0) ? 1 : 0;

  // Attach the pass to this volume, so that VTK calls it for this mapper.
  if (!keys)
  {
    vtkNew<vtkInformation> created;
    volume->SetPropertyKeys(created);
    keys = created;
  }
  bool attached = false;
  for (int i = 0; i < keys->Length(vtkOpenGLRenderPass::RenderPasses()); ++i)
  {
    attached = attached || keys->Get(vtkOpenGLRenderPass::RenderPasses(), i) == in.Pass;
  }
  if (!attached)
  {
    keys->Append(vtkOpenGLRenderPass::RenderPasses(), in.Pass);
  }

  for (auto& texture : in.LevelTextures)
  {
    texture->Activate();
  }
  in.ColorTable->Activate();
  // The superclass renders a stand-in volume: the user's matrix, keys and
  // render time, with the stand-in property, so that isovalue changes (our
  // uniforms) do not rebuild VTK's shader. Swapping the user's volume's
  // property instead would touch the user's property's MTime every frame.
  vtkVolume* proxy = in.ProxyVolume;
  proxy->SetProperty(in.UpdateRenderProperty(property));
  proxy->SetPropertyKeys(keys);
  if (proxy->GetUserMatrix() != volume->GetMatrix())
  {
    proxy->SetUserMatrix(volume->GetMatrix());
  }
  proxy->SetAllocatedRenderTime(volume->GetAllocatedRenderTime(), renderer);
  this->Superclass::GPURender(renderer, proxy);
  // Leave the user's keys as they were: another mapper given this volume
  // must not find the pass (VTK's mapper treats any pass as a cue to render
  // through a framebuffer).
  keys->Remove(vtkOpenGLRenderPass::RenderPasses(), in.Pass);
  in.ColorTable->Deactivate();
  for (auto& texture : in.LevelTextures)
  {
    texture->Deactivate();
  }
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* combine[] = { "Maximum", "Average" };
  const char* threshold[] = { "HalfVoxelBelow", "Isovalue", "FixedValue" };
  const char* output[] = { "Shaded", "OcclusionOnly", "ShadowOnly" };
  const char* shadow[] = { "None", "Hard", "Soft" };
  const char* bound[] = { "Chebyshev", "Hamburger" };
  os << indent << "AmbientOcclusion: " << (this->AmbientOcclusion ? "On" : "Off") << "\n";
  os << indent << "OcclusionStrength: " << this->OcclusionStrength << "\n";
  os << indent << "NumberOfOcclusionLevels: " << this->NumberOfOcclusionLevels << "\n";
  os << indent << "OcclusionOffsetScale: " << this->OcclusionOffsetScale << "\n";
  os << indent << "OcclusionCombineMode: " << combine[this->OcclusionCombineMode] << "\n";
  os << indent << "OcclusionThresholdMode: " << threshold[this->OcclusionThresholdMode] << "\n";
  os << indent << "OcclusionThresholdValue: " << this->OcclusionThresholdValue << "\n";
  os << indent << "ViewDependentOcclusion: " << (this->ViewDependentOcclusion ? "On" : "Off")
     << "\n";
  os << indent << "OcclusionBound: " << bound[this->OcclusionBound] << "\n";
  os << indent << "OutputMode: " << output[this->OutputMode] << "\n";
  os << indent << "NumberOfRefinementSteps: " << this->NumberOfRefinementSteps << "\n";
  os << indent << "ShadowMode: " << shadow[this->ShadowMode] << "\n";
  os << indent << "ShadowStrength: " << this->ShadowStrength << "\n";
  os << indent << "ShadowLightSize: " << this->ShadowLightSize << "\n";
  os << indent << "ShadowStepLength: " << this->ShadowStepLength << "\n";
  os << indent << "ShadowMaximumDistance: " << this->ShadowMaximumDistance << "\n";
  os << indent << "NumberOfMapBuilds: " << this->GetNumberOfMapBuilds() << "\n";
  os << indent << "NumberOfShaderBuilds: " << this->GetNumberOfShaderBuilds() << "\n";
  os << indent << "OcclusionMap: " << this->Internals->Map.Get() << "\n";
}
