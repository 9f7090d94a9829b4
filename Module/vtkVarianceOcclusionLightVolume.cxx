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
  const vtkVarianceOcclusionLatticePass::Sources& sources, const int lattice[3], const void* map,
  int build, const std::vector<unsigned char>* visible, int version, vtkOpenGLRenderWindow* window)
{
  const size_t voxels = static_cast<size_t>(lattice[0]) * lattice[1] * lattice[2];
  const bool masked = visible && visible->size() == voxels;
  // What the march reads: the lights in dataset coordinates, the shadow and
  // estimator parameters, the threshold, the map and its placement.
  std::vector<double> s = { static_cast<double>(reinterpret_cast<std::uintptr_t>(map)),
    static_cast<double>(build), static_cast<double>(lattice[0]), static_cast<double>(lattice[1]),
    static_cast<double>(lattice[2]), static_cast<double>(u.NumberOfLights), u.LightSize,
    u.ShadowStep, u.ShadowMaximumDistance, u.ShadowStart, static_cast<double>(u.ShadowMaximumSteps),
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
  s.insert(s.end(), sources.LatticeSpacing, sources.LatticeSpacing + 3);
  s.push_back(masked ? version : -1);
  const int textures = (u.NumberOfLights + 3) / 4;
  bool current = s == this->BuiltSignature && this->Window == window &&
    static_cast<int>(this->Textures.size()) == textures;
  for (const auto& texture : this->Textures)
  {
    current = current && texture->GetHandle() != 0;
  }
  if (current)
  {
    return true;
  }
  this->BuiltSignature.clear();
  const int maskVersion = masked ? version : -1;
  if (masked &&
    (!this->Mask || this->MaskVersion != maskVersion || this->Mask->GetHandle() == 0 ||
      this->Mask->GetContext() != window))
  {
    this->Mask = vtkSmartPointer<vtkTextureObject>::New();
    this->Mask->SetContext(window);
    this->Mask->SetInternalFormat(GL_R8);
    this->Mask->SetFormat(GL_RED);
    this->Mask->SetDataType(GL_UNSIGNED_BYTE);
    this->Mask->SetMinificationFilter(vtkTextureObject::Nearest);
    this->Mask->SetMagnificationFilter(vtkTextureObject::Nearest);
    std::vector<unsigned char> bytes(visible->size());
    std::transform(visible->begin(), visible->end(), bytes.begin(),
      [](unsigned char v) { return static_cast<unsigned char>(v ? 255 : 0); });
    if (!this->Mask->Create3DFromRaw(
          lattice[0], lattice[1], lattice[2], 1, VTK_UNSIGNED_CHAR, bytes.data()))
    {
      vtkErrorMacro("Could not upload the light volumes' mask.");
      this->Mask = nullptr;
      return false;
    }
  }
  this->MaskVersion = maskVersion;
  vtkTextureObject* mask = masked ? this->Mask.Get() : nullptr;
  this->Textures.resize(textures);
  for (int i = 0; i < textures; ++i)
  {
    auto& texture = this->Textures[i];
    const bool fits = texture && texture->GetContext() == window && texture->GetHandle() != 0 &&
      static_cast<int>(texture->GetWidth()) == lattice[0] &&
      static_cast<int>(texture->GetHeight()) == lattice[1] &&
      static_cast<int>(texture->GetDepth()) == lattice[2];
    if (!fits)
    {
      texture = vtkSmartPointer<vtkTextureObject>::New();
      texture->SetContext(window);
      vtkVarianceOcclusionLatticePass::SetVolumeTextureLayout(texture, GL_RGBA16F, GL_RGBA);
      if (!texture->Create3DFromRaw(lattice[0], lattice[1], lattice[2], 4, VTK_FLOAT, nullptr))
      {
        vtkErrorMacro("Could not create a light volume's texture.");
        this->Textures.clear();
        return false;
      }
    }
    std::string error;
    const int first = 4 * i;
    if (mask)
    {
      mask->Activate();
    }
    const bool rendered = this->Pass.Render(
      window, vtkVarianceOcclusionLightVolumeFS, "", u, sources, texture,
      [first, mask](vtkShaderProgram* program)
      {
        program->SetUniformi("vo_firstLight", first);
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
      this->Textures.clear();
      return false;
    }
  }
  this->Window = window;
  std::copy_n(sources.LatticeOrigin, 3, this->LatticeOrigin);
  std::copy_n(sources.LatticeSpacing, 3, this->LatticeSpacing);
  this->BuiltSignature = std::move(s);
  ++this->NumberOfBuilds;
  return true;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkImageData> vtkVarianceOcclusionLightVolume::GetShadows(int light)
{
  const int index = light / 4;
  if (light < 0 || index >= static_cast<int>(this->Textures.size()) || !this->Window)
  {
    return nullptr;
  }
  vtkTextureObject* texture = this->Textures[index];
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
  for (vtkIdType t = 0; t < count; ++t)
  {
    values->SetValue(t, rgba[4 * t + light % 4]);
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims);
  image->SetOrigin(this->LatticeOrigin);
  image->SetSpacing(this->LatticeSpacing);
  image->GetPointData()->SetScalars(values);
  return image;
}

//------------------------------------------------------------------------------
void vtkVarianceOcclusionLightVolume::ReleaseGraphicsResources(vtkWindow* window)
{
  for (auto& texture : this->Textures)
  {
    texture->ReleaseGraphicsResources(window);
  }
  this->Textures.clear();
  this->BuiltSignature.clear();
  if (this->Mask)
  {
    this->Mask->ReleaseGraphicsResources(window);
    this->Mask = nullptr;
  }
  this->MaskVersion = -2;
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
