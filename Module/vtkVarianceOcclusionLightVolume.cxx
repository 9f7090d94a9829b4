// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVarianceOcclusionLightVolume.h"

#include "vtkVarianceOcclusionFrameUniforms.h"
#include "vtkVarianceOcclusionOpenGL.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include "vtkVarianceOcclusionLightVolumeFS.h"

#include <algorithm>
#include <cstdint>
#include <string>

VTK_ABI_NAMESPACE_BEGIN
vtkStandardNewMacro(vtkVarianceOcclusionLightVolume);
using Frame = vtkVarianceOcclusionFrameUniforms;

//------------------------------------------------------------------------------
vtkVarianceOcclusionLightVolume::vtkVarianceOcclusionLightVolume() = default;
vtkVarianceOcclusionLightVolume::~vtkVarianceOcclusionLightVolume() = default;

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionLightVolume::Update(const Frame& u,
  const vtkVarianceOcclusionLatticePass::Sources& sources, const std::vector<Lattice>& lattices,
  const void* map, int build, vtkOpenGLRenderWindow* window)
{
  // What the march reads: the lights in dataset coordinates, the shadow and
  // estimator parameters, the threshold, the map and its placement, and
  // each lattice with its lights and mask.
  std::vector<double> s = { static_cast<double>(reinterpret_cast<std::uintptr_t>(map)),
    static_cast<double>(build), static_cast<double>(u.NumberOfLights), u.LightSize, u.ShadowStep,
    u.ShadowMaximumDistance, u.ShadowStart, static_cast<double>(u.ShadowMaximumSteps),
    static_cast<double>(u.CompositeThresholdMode), u.CompositeThreshold,
    static_cast<double>(u.Estimator), u.EstimatorBlend, u.MomentBias, u.MinimumVariance,
    u.VarianceNoise, u.MapNormalization[0], u.MapNormalization[1],
    static_cast<double>(u.OpacityMap), static_cast<double>(u.NumberOfLevels) };
  for (int l = 0; l < u.NumberOfLights; ++l)
  {
    s.insert(s.end(), u.LightVector[l], u.LightVector[l] + 3);
    s.push_back(u.LightPositional[l]);
  }
  for (int i = 0; i < u.NumberOfLevels; ++i)
  {
    s.push_back(u.LevelSigma[i]);
    s.insert(s.end(), u.LevelMatrix[i], u.LevelMatrix[i] + 16);
  }
  s.insert(s.end(), u.IndexToDataset, u.IndexToDataset + 9);
  s.insert(s.end(), sources.LatticeOrigin, sources.LatticeOrigin + 3);
  // The textures: each lattice's lights, four at a time.
  std::vector<LightTexture> textures;
  std::vector<int> placed(static_cast<size_t>(std::max(u.NumberOfLights, 0)), 0);
  bool valid = true;
  for (const Lattice& lattice : lattices)
  {
    const size_t voxels =
      static_cast<size_t>(lattice.Dimensions[0]) * lattice.Dimensions[1] * lattice.Dimensions[2];
    const bool masked = lattice.Visible && lattice.Visible->size() == voxels;
    s.push_back(lattice.Level);
    s.insert(s.end(), lattice.Dimensions, lattice.Dimensions + 3);
    s.insert(s.end(), lattice.Spacing, lattice.Spacing + 3);
    s.push_back(masked ? lattice.Version : -1);
    s.insert(s.end(), lattice.Lights.begin(), lattice.Lights.end());
    for (size_t first = 0; first < lattice.Lights.size(); first += 4)
    {
      LightTexture texture;
      texture.Level = lattice.Level;
      std::copy_n(lattice.Spacing, 3, texture.Spacing);
      for (size_t k = 0; k < 4 && first + k < lattice.Lights.size(); ++k)
      {
        const int light = lattice.Lights[first + k];
        texture.Lights[k] = light;
        valid = valid && light >= 0 && light < u.NumberOfLights && ++placed[light] == 1;
      }
      textures.push_back(texture);
    }
  }
  valid = valid && std::count(placed.begin(), placed.end(), 1) == u.NumberOfLights;
  if (!valid ||
    static_cast<int>(textures.size()) > vtkVarianceOcclusionFrameUniforms::MaximumLightVolumes)
  {
    vtkErrorMacro("The light volumes' lattices must hold each of the frame's "
      << u.NumberOfLights << " lights once, in at most "
      << vtkVarianceOcclusionFrameUniforms::MaximumLightVolumes << " textures (" << textures.size()
      << ").");
    return false;
  }
  bool current =
    s == this->BuiltSignature && this->Window == window && this->Textures.size() == textures.size();
  for (const auto& texture : this->Textures)
  {
    current = current && texture.Texture && texture.Texture->GetHandle() != 0;
  }
  if (current)
  {
    return true;
  }
  this->BuiltSignature.clear();

  // Each lattice's mask, kept while its version is.
  std::vector<LatticeMask> masks(lattices.size());
  for (size_t g = 0; g < lattices.size(); ++g)
  {
    const Lattice& lattice = lattices[g];
    const int* dims = lattice.Dimensions;
    const size_t voxels = static_cast<size_t>(dims[0]) * dims[1] * dims[2];
    if (!lattice.Visible || lattice.Visible->size() != voxels)
    {
      continue;
    }
    for (const LatticeMask& kept : this->Masks)
    {
      if (kept.Level == lattice.Level && kept.Version == lattice.Version && kept.Texture &&
        kept.Texture->GetHandle() != 0 && kept.Texture->GetContext() == window &&
        static_cast<int>(kept.Texture->GetWidth()) == dims[0] &&
        static_cast<int>(kept.Texture->GetHeight()) == dims[1] &&
        static_cast<int>(kept.Texture->GetDepth()) == dims[2])
      {
        masks[g] = kept;
      }
    }
    if (masks[g].Texture)
    {
      continue;
    }
    auto mask = vtkSmartPointer<vtkTextureObject>::New();
    mask->SetContext(window);
    mask->SetInternalFormat(GL_R8);
    mask->SetFormat(GL_RED);
    mask->SetDataType(GL_UNSIGNED_BYTE);
    mask->SetMinificationFilter(vtkTextureObject::Nearest);
    mask->SetMagnificationFilter(vtkTextureObject::Nearest);
    std::vector<unsigned char> bytes(voxels);
    std::transform(lattice.Visible->begin(), lattice.Visible->end(), bytes.begin(),
      [](unsigned char v) { return static_cast<unsigned char>(v ? 255 : 0); });
    if (!mask->Create3DFromRaw(dims[0], dims[1], dims[2], 1, VTK_UNSIGNED_CHAR, bytes.data()))
    {
      vtkErrorMacro("Could not upload the light volumes' mask.");
      return false;
    }
    masks[g] = LatticeMask{ mask, lattice.Level, lattice.Version };
  }
  this->Masks = masks;

  // The textures, reused where they fit.
  std::vector<LightTexture> previous = std::move(this->Textures);
  this->Textures.clear();
  size_t t = 0;
  for (size_t g = 0; g < lattices.size(); ++g)
  {
    const Lattice& lattice = lattices[g];
    const int* dims = lattice.Dimensions;
    vtkVarianceOcclusionLatticePass::Sources latticeSources = sources;
    std::copy_n(lattice.Spacing, 3, latticeSources.LatticeSpacing);
    vtkTextureObject* mask = masks[g].Texture;
    for (size_t first = 0; first < lattice.Lights.size(); first += 4, ++t)
    {
      LightTexture& texture = textures[t];
      if (t < previous.size())
      {
        texture.Texture = previous[t].Texture;
      }
      vtkTextureObject* object = texture.Texture;
      const bool fits = object && object->GetContext() == window && object->GetHandle() != 0 &&
        static_cast<int>(object->GetWidth()) == dims[0] &&
        static_cast<int>(object->GetHeight()) == dims[1] &&
        static_cast<int>(object->GetDepth()) == dims[2];
      if (!fits)
      {
        texture.Texture = vtkSmartPointer<vtkTextureObject>::New();
        object = texture.Texture;
        object->SetContext(window);
        vtkVarianceOcclusionLatticePass::SetVolumeTextureLayout(object, GL_RGBA16F, GL_RGBA);
        if (!object->Create3DFromRaw(dims[0], dims[1], dims[2], 4, VTK_FLOAT, nullptr))
        {
          vtkErrorMacro("Could not create a light volume's texture.");
          return false;
        }
      }
      std::string error;
      if (mask)
      {
        mask->Activate();
      }
      const int* lights = texture.Lights;
      const bool rendered = this->Pass.Render(
        window, vtkVarianceOcclusionLightVolumeFS, "", u, latticeSources, object,
        [lights, mask](vtkShaderProgram* program)
        {
          program->SetUniform1iv("vo_volumeLights", 4, lights);
          program->SetUniformi("vo_masked", mask ? 1 : 0);
          program->SetUniformi("vo_latticeMask", mask ? mask->GetTextureUnit() : 0);
        },
        error);
      if (mask)
      {
        mask->Deactivate();
      }
      if (!rendered)
      {
        vtkErrorMacro("A light volume's build failed: " << error << ".");
        return false;
      }
    }
  }
  this->Textures = std::move(textures);
  this->Window = window;
  std::copy_n(sources.LatticeOrigin, 3, this->LatticeOrigin);
  this->BuiltSignature = std::move(s);
  ++this->NumberOfBuilds;
  return true;
}

//------------------------------------------------------------------------------
int vtkVarianceOcclusionLightVolume::GetLightSlot(int light)
{
  for (size_t t = 0; t < this->Textures.size(); ++t)
  {
    for (int k = 0; k < 4; ++k)
    {
      if (this->Textures[t].Lights[k] == light && light >= 0)
      {
        return static_cast<int>(4 * t) + k;
      }
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkImageData> vtkVarianceOcclusionLightVolume::GetShadows(int light)
{
  const int slot = this->GetLightSlot(light);
  if (slot < 0 || !this->Window)
  {
    return nullptr;
  }
  const LightTexture& built = this->Textures[slot / 4];
  vtkTextureObject* texture = built.Texture;
  this->Window->MakeCurrent();
  const int dims[3] = { static_cast<int>(texture->GetWidth()),
    static_cast<int>(texture->GetHeight()), static_cast<int>(texture->GetDepth()) };
  const vtkIdType count = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
  std::vector<float> rgba(static_cast<size_t>(count) * 4);
  texture->Bind();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_FLOAT, rgba.data());
  texture->Deactivate();
  vtkNew<vtkFloatArray> values;
  values->SetName("Shadow");
  values->SetNumberOfTuples(count);
  for (vtkIdType v = 0; v < count; ++v)
  {
    values->SetValue(v, rgba[4 * v + slot % 4]);
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims);
  image->SetOrigin(this->LatticeOrigin);
  image->SetSpacing(built.Spacing);
  image->GetPointData()->SetScalars(values);
  return image;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionLightVolume::ReleaseGraphicsResources(vtkWindow* window)
{
  for (auto& texture : this->Textures)
  {
    texture.Texture->ReleaseGraphicsResources(window);
  }
  this->Textures.clear();
  this->BuiltSignature.clear();
  for (auto& mask : this->Masks)
  {
    if (mask.Texture)
    {
      mask.Texture->ReleaseGraphicsResources(window);
    }
  }
  this->Masks.clear();
  this->Pass.ReleaseGraphicsResources(window);
  this->Window = nullptr;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionLightVolume::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfTextures: " << this->Textures.size() << "\n";
  os << indent << "NumberOfBuilds: " << this->NumberOfBuilds << "\n";
}
VTK_ABI_NAMESPACE_END
