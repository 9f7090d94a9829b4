// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// A render changes nothing the user owns. Three scenes, each rendered twice
// with occlusion and soft shadows: isosurfaces, composite (whose opacity map
// reads the transfer function), and composite with two independent
// components and a clipping plane (the cut rule's visible input). The input
// holds NaN and Inf voxels (which the mapper renders as finite values), the
// property sets the functions of the components used only, and the renderer
// has eight lights, one off, which caps VTK 9.1's six. After the renders the
// MTimes of the property, its transfer functions, each light, the lights'
// order and switches, the clipping plane, the image and its scalars, and
// the scalars' bytes, must all be as before. A correct run prints one line
// per scene ending in "unchanged: ok"; else what changed (the MTimes are
// numbered in the order Snapshot takes them: the property's two, each
// component's color and opacity, each light, the plane, image, scalars).

#include "vtkVarianceOcclusionParameters.h"
#include "vtkVarianceOcclusionTestDropInScenes.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace
{
/// What a render must leave as it is.
struct Snapshot
{
  std::vector<vtkMTimeType> Times;
  std::vector<vtkObject*> Lights;
  std::vector<int> Switches;
  std::vector<unsigned char> Bytes;

  Snapshot(vtkVolumeProperty* property, int components, vtkRenderer* renderer, vtkImageData* image,
    vtkPlane* plane)
  {
    this->Times.push_back(property->GetMTime());
    this->Times.push_back(property->vtkObject::GetMTime());
    for (int c = 0; c < components; ++c)
    {
      this->Times.push_back(property->GetRGBTransferFunction(c)->GetMTime());
      this->Times.push_back(property->GetScalarOpacity(c)->GetMTime());
    }
    vtkCollectionSimpleIterator it;
    renderer->GetLights()->InitTraversal(it);
    while (vtkLight* light = renderer->GetLights()->GetNextLight(it))
    {
      this->Lights.push_back(light);
      this->Switches.push_back(light->GetSwitch());
      this->Times.push_back(light->GetMTime());
    }
    this->Times.push_back(plane->GetMTime());
    vtkDataArray* scalars = image->GetPointData()->GetScalars();
    this->Times.push_back(image->GetMTime());
    this->Times.push_back(scalars->GetMTime());
    const auto* data = static_cast<const unsigned char*>(scalars->GetVoidPointer(0));
    this->Bytes.assign(
      data, data + scalars->GetNumberOfValues() * static_cast<size_t>(scalars->GetDataTypeSize()));
  }
  /// What differs from `other`, or empty.
  std::string Differences(const Snapshot& other) const
  {
    std::string what;
    for (size_t i = 0; i < this->Times.size() && i < other.Times.size(); ++i)
    {
      if (this->Times[i] != other.Times[i])
      {
        what += " MTime#" + std::to_string(i);
      }
    }
    what += this->Times.size() != other.Times.size() ? " the number of MTimes" : "";
    what += this->Lights != other.Lights ? " the lights or their order" : "";
    what += this->Switches != other.Switches ? " a light's switch" : "";
    what += this->Bytes != other.Bytes ? " the scalars" : "";
    return what;
  }
};

/// NaN, +Inf and -Inf voxels in every component of the active scalars.
void AddNonFiniteVoxels(vtkImageData* image)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const vtkIdType n = scalars->GetNumberOfTuples();
  for (int c = 0; c < scalars->GetNumberOfComponents(); ++c)
  {
    scalars->SetComponent(n / 3, c, std::numeric_limits<double>::quiet_NaN());
    scalars->SetComponent(n / 2, c, std::numeric_limits<double>::infinity());
    scalars->SetComponent(2 * n / 3, c, -std::numeric_limits<double>::infinity());
  }
}
} // namespace

int TestVarianceOcclusionMapperUserObjects(int, char*[])
{
  using namespace vtkVarianceOcclusionDropIn;
  bool ok = true;
  for (const std::string scene : { "isosurfaces", "composite", "two components, clipped" })
  {
    vtkNew<vtkRenderWindow> window;
    window->SetSize(120, 120);
    window->SetMultiSamples(0);
    vtkNew<vtkRenderer> renderer;
    window->AddRenderer(renderer);
    for (int l = 0; l < 8; ++l)
    {
      const double position[3] = { 200.0 * (l % 3 - 1), 150.0, 100.0 * (l % 2 ? 1 : -1) };
      SceneLight(renderer, position, 0.3, 0.3, 0.3);
    }
    vtkLight::SafeDownCast(renderer->GetLights()->GetItemAsObject(6))->SwitchOff();

    const bool pair = scene == "two components, clipped";
    auto image = pair ? WaveletPair() : Wavelet();
    AddNonFiniteVoxels(image);
    vtkSmartPointer<vtkVolumeProperty> property;
    if (scene == "isosurfaces")
    {
      property = IsoProperty({ 150.0, 200.0 }, { 0.5, 1.0 });
    }
    else
    {
      property = CompositeProperty();
    }
    const int components = pair ? 2 : 1;
    if (pair)
    {
      property->SetIndependentComponents(true);
      property->SetColor(1, property->GetRGBTransferFunction(0));
      property->SetScalarOpacity(1, property->GetScalarOpacity(0));
    }
    vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
    mapper->GetOcclusionParameters()->SetShadowModeToSoft();
    if (scene == "isosurfaces")
    {
      mapper->SetBlendModeToIsoSurface();
    }
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(image->GetCenter());
    plane->SetNormal(0.2, 1.0, 0.1);
    if (pair)
    {
      mapper->AddClippingPlane(plane);
    }
    AddVolume(renderer, mapper, image, property);
    ThreeQuarterCamera(renderer);

    const Snapshot before(property, components, renderer, image, plane);
    window->Render();
    window->Render();
    const Snapshot after(property, components, renderer, image, plane);
    const std::string changed = before.Differences(after);
    const bool unchanged = changed.empty() && !mapper->GetOcclusionInjectionFailed();
    std::printf("%s: property, functions, lights, plane and input %s: %s\n", scene.c_str(),
      unchanged ? "unchanged" : ("CHANGED:" + changed).c_str(), unchanged ? "ok" : "FAILED");
    ok = ok && unchanged;
  }
  return ok ? 0 : 1;
}
