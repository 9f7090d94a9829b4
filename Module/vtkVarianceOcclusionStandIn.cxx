// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVarianceOcclusionStandIn.h"

#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkInformation.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkOpenGLRenderPass.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderer.h"
#include "vtkSetGet.h"
#include "vtkVersionMacros.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>

VTK_ABI_NAMESPACE_BEGIN
namespace
{
/// The lights VTK's ray caster takes: 9.1 copies every light on into C++ and
/// GLSL arrays of six (vtkVarianceOcclusionShaderDialect::GetFixedLightArraySize);
/// 9.2 and later size them by the number of lights (0: no cap).
#if VTK_VERSION_NUMBER < VTK_VERSION_CHECK(9, 2, 0)
constexpr int FixedLightArraySize = 6;
#else
constexpr int FixedLightArraySize = 0;
#endif

/// The functions of one component that VTK's ray caster reads. Their
/// getters create a default function where none is set, as VTK's own mapper
/// does for the components it reads; the gradient opacity is read as stored
/// (its getter would also turn gradient opacity on).
struct ComponentFunctions
{
  vtkObject* Color = nullptr;
  vtkPiecewiseFunction* Opacity = nullptr;
  vtkPiecewiseFunction* GradientOpacity = nullptr;

  ComponentFunctions(vtkVolumeProperty* property, int c)
  {
    this->Color = property->GetColorChannels(c) == 1
      ? static_cast<vtkObject*>(property->GetGrayTransferFunction(c))
      : static_cast<vtkObject*>(property->GetRGBTransferFunction(c));
    this->Opacity = property->GetScalarOpacity(c);
    if (property->HasGradientOpacity(c))
    {
      this->GradientOpacity = property->GetStoredGradientOpacity(c);
    }
  }
  bool operator==(const ComponentFunctions& other) const
  {
    return this->Color == other.Color && this->Opacity == other.Opacity &&
      this->GradientOpacity == other.GradientOpacity;
  }
};
} // namespace

//------------------------------------------------------------------------------
vtkVarianceOcclusionStandIn::vtkVarianceOcclusionStandIn() = default;
vtkVarianceOcclusionStandIn::~vtkVarianceOcclusionStandIn() = default;

//------------------------------------------------------------------------------
vtkVolume* vtkVarianceOcclusionStandIn::Update(
  vtkVolume* user, int components, vtkOpenGLRenderPass* pass, vtkRenderer* renderer)
{
  // The pass first, then whatever passes the user's volume carries
  // (vtkDualDepthPeelingPass), so that the last pass, whose draw buffers
  // VTK sizes its framebuffer by, stays theirs.
  vtkInformation* keys = this->Keys;
  keys->Clear();
  keys->Append(vtkOpenGLRenderPass::RenderPasses(), pass);
  vtkInformation* userKeys = user->GetPropertyKeys();
  if (userKeys && userKeys->Has(vtkOpenGLRenderPass::RenderPasses()))
  {
    for (int i = 0; i < userKeys->Length(vtkOpenGLRenderPass::RenderPasses()); ++i)
    {
      keys->Append(
        vtkOpenGLRenderPass::RenderPasses(), userKeys->Get(vtkOpenGLRenderPass::RenderPasses(), i));
    }
  }
  vtkVolume* standIn = this->Volume;
  standIn->SetProperty(this->UpdateProperty(user->GetProperty(), components));
  standIn->SetShaderProperty(user->GetShaderProperty());
  standIn->SetPropertyKeys(keys);
  if (standIn->GetUserMatrix() != user->GetMatrix())
  {
    standIn->SetUserMatrix(user->GetMatrix());
  }
  standIn->SetAllocatedRenderTime(user->GetAllocatedRenderTime(), renderer);
  return standIn;
}

//------------------------------------------------------------------------------
vtkVolumeProperty* vtkVarianceOcclusionStandIn::UpdateProperty(
  vtkVolumeProperty* user, int components)
{
  vtkVolumeProperty* stand = this->Property;
  vtkContourValues* placeholders = stand->GetIsoSurfaceValues();
  const int count = user->GetIsoSurfaceValues()->GetNumberOfContours();
  if (placeholders->GetNumberOfContours() != count)
  {
    placeholders->SetNumberOfContours(count);
    for (int i = 0; i < count; ++i)
    {
      placeholders->SetValue(i, i);
    }
  }
  // The components VTK reads: each, where they are independent; else the
  // first's functions apply to all.
  const int used =
    user->GetIndependentComponents() ? std::max(1, std::min(components, VTK_MAX_VRCOMP)) : 1;
  // vtkObject::GetMTime: the property's own settings, not its children's
  // (isovalues, transfer functions), which VTK reads on every frame.
  const vtkMTimeType userTime = user->vtkObject::GetMTime();
  bool sameFunctions = true;
  for (int c = 0; c < used && sameFunctions; ++c)
  {
    sameFunctions = user->GetColorChannels(c) == stand->GetColorChannels(c) &&
      ComponentFunctions(user, c) == ComponentFunctions(stand, c);
  }
  if (user == this->Source && userTime <= this->SourceTime && used == this->SourceComponents &&
    sameFunctions)
  {
    return stand;
  }
  stand->SetIndependentComponents(user->GetIndependentComponents());
  stand->SetInterpolationType(user->GetInterpolationType());
  stand->SetUseClippedVoxelIntensity(user->GetUseClippedVoxelIntensity());
  stand->SetClippedVoxelIntensity(user->GetClippedVoxelIntensity());
  stand->SetSliceFunction(user->GetSliceFunction());
  for (int c = 0; c < used; ++c)
  {
    const ComponentFunctions functions(user, c);
    if (auto* gray = vtkPiecewiseFunction::SafeDownCast(functions.Color))
    {
      stand->SetColor(c, gray);
    }
    else
    {
      stand->SetColor(c, vtkColorTransferFunction::SafeDownCast(functions.Color));
    }
    stand->SetScalarOpacity(c, functions.Opacity);
    stand->SetGradientOpacity(c, functions.GradientOpacity);
    stand->SetDisableGradientOpacity(c, user->GetDisableGradientOpacity(c));
    stand->SetScalarOpacityUnitDistance(c, user->GetScalarOpacityUnitDistance(c));
    stand->SetComponentWeight(c, user->GetComponentWeight(c));
    stand->SetShade(c, user->GetShade(c));
    stand->SetAmbient(c, user->GetAmbient(c));
    stand->SetDiffuse(c, user->GetDiffuse(c));
    stand->SetSpecular(c, user->GetSpecular(c));
    stand->SetSpecularPower(c, user->GetSpecularPower(c));
  }
  this->Source = user;
  this->SourceTime = userTime;
  this->SourceComponents = used;
  return stand;
}

//------------------------------------------------------------------------------
vtkVarianceOcclusionStandIn::LightLimit::LightLimit(
  vtkRenderer* renderer, vtkObject* reporter, bool& warned)
{
  if (FixedLightArraySize == 0)
  {
    return;
  }
  // Everything after the last light VTK may take goes out, switched-off
  // lights included, and comes back in the same order.
  vtkLightCollection* lights = renderer->GetLights();
  int on = 0, index = 0, keep = lights->GetNumberOfItems();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (light->GetSwitch() && ++on > FixedLightArraySize && keep == lights->GetNumberOfItems())
    {
      keep = index;
    }
    ++index;
  }
  for (int i = keep; i < lights->GetNumberOfItems(); ++i)
  {
    this->TakenOut.emplace_back(vtkLight::SafeDownCast(lights->GetItemAsObject(i)));
  }
  if (this->TakenOut.empty())
  {
    return;
  }
  this->Renderer = renderer;
  for (const auto& light : this->TakenOut)
  {
    lights->RemoveItem(light);
  }
  if (!warned)
  {
    vtkWarningWithObjectMacro(reporter,
      "The renderer has " << on << " lights on; VTK " << VTK_MAJOR_VERSION << "."
                          << VTK_MINOR_VERSION << "'s volume ray caster takes at most "
                          << FixedLightArraySize << ". The volume is lit by the first "
                          << FixedLightArraySize << " only.");
    warned = true;
  }
}

//------------------------------------------------------------------------------
vtkVarianceOcclusionStandIn::LightLimit::~LightLimit()
{
  for (const auto& light : this->TakenOut)
  {
    this->Renderer->GetLights()->AddItem(light);
  }
}
VTK_ABI_NAMESPACE_END
