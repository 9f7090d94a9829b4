// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkVarianceOcclusionTestDropInScenes.h
 * @brief Test helper: the kinds of GPU ray-cast scenes VTK users build,
 * each made for any vtkGPUVolumeRayCastMapper, so that the stock mapper and
 * vtkVarianceOcclusionVolumeMapper render the same scene in one process.
 */
#ifndef vtkVarianceOcclusionTestDropInScenes_h
#define vtkVarianceOcclusionTestDropInScenes_h

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkFloatArray.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightKit.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMultiVolume.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRTAnalyticSource.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace vtkVarianceOcclusionDropIn
{
/// Makes a mapper of the kind under test, configured by the test.
using MapperFactory = std::function<vtkSmartPointer<vtkGPUVolumeRayCastMapper>()>;

/// A scene: how to fill a renderer with volumes whose mappers the factory
/// makes.
struct Scene
{
  std::string Name;
  bool Isosurface;
  std::function<void(vtkRenderer*, const MapperFactory&)> Build;
};

/// VTK's wavelet on 64^3 points, values about 37 to 277, as float.
inline vtkSmartPointer<vtkImageData> Wavelet()
{
  vtkNew<vtkRTAnalyticSource> source;
  source->SetWholeExtent(-31, 32, -31, 32, -31, 32);
  source->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(source->GetOutput());
  image->GetPointData()->GetScalars()->SetName("wavelet");
  return image;
}

/// Twelve periods of a cosine along z on 32 x 32 x 96 points, 0 to 255:
/// a ray down the z axis crosses 127.5 twenty-four times, each crossing
/// with a normal along z.
inline vtkSmartPointer<vtkImageData> Layers()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(32, 32, 96);
  vtkNew<vtkFloatArray> values;
  values->SetName("layers");
  values->SetNumberOfTuples(32 * 32 * 96);
  for (vtkIdType t = 0; t < values->GetNumberOfTuples(); ++t)
  {
    const double z = static_cast<double>(t / (32 * 32));
    values->SetValue(
      t, static_cast<float>(127.5 + 127.5 * std::cos(2.0 * vtkMath::Pi() * z / 8.0)));
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

/// The wavelet with a second component (its mirror, 314 - value) and a
/// non-active array "wavelet", the active scalars being "pair".
inline vtkSmartPointer<vtkImageData> WaveletPair()
{
  auto image = Wavelet();
  vtkDataArray* wavelet = image->GetPointData()->GetScalars();
  vtkNew<vtkFloatArray> pair;
  pair->SetName("pair");
  pair->SetNumberOfComponents(2);
  pair->SetNumberOfTuples(wavelet->GetNumberOfTuples());
  for (vtkIdType t = 0; t < wavelet->GetNumberOfTuples(); ++t)
  {
    const double value = wavelet->GetTuple1(t);
    pair->SetTuple2(t, value, 314.0 - value);
  }
  image->GetPointData()->AddArray(pair);
  image->GetPointData()->SetActiveScalars("pair");
  return image;
}

/// Four dependent components: RGB from the wavelet and its mirror, and A.
inline vtkSmartPointer<vtkImageData> WaveletRGBA()
{
  auto image = Wavelet();
  vtkDataArray* wavelet = image->GetPointData()->GetScalars();
  vtkNew<vtkFloatArray> rgba;
  rgba->SetName("rgba");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(wavelet->GetNumberOfTuples());
  for (vtkIdType t = 0; t < wavelet->GetNumberOfTuples(); ++t)
  {
    const double v = (wavelet->GetTuple1(t) - 37.0) / 240.0;
    rgba->SetTuple4(t, v, 1.0 - v, 0.5, v);
  }
  image->GetPointData()->SetScalars(rgba);
  return image;
}

inline vtkSmartPointer<vtkVolumeProperty> BaseProperty()
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetInterpolationTypeToLinear();
  property->ShadeOn();
  property->SetAmbient(0.3);
  property->SetDiffuse(0.7);
  property->SetSpecular(0.3);
  property->SetSpecularPower(20.0);
  return property;
}

/// Isosurfaces at the given values with the given opacities, colored along
/// a warm ramp.
inline vtkSmartPointer<vtkVolumeProperty> IsoProperty(
  const std::vector<double>& values, const std::vector<double>& opacities, int component = 0)
{
  auto property = BaseProperty();
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.2, 0.4, 0.9);
  color->AddRGBPoint(150.0, 0.9, 0.8, 0.6);
  color->AddRGBPoint(320.0, 0.9, 0.3, 0.2);
  vtkNew<vtkPiecewiseFunction> opacity;
  for (size_t i = 0; i < values.size(); ++i)
  {
    opacity->AddPoint(values[i] - 1.0, opacities[i]);
    opacity->AddPoint(values[i] + 1.0, opacities[i]);
    property->GetIsoSurfaceValues()->SetValue(static_cast<int>(i), values[i]);
  }
  property->SetColor(component, color);
  property->SetScalarOpacity(component, opacity);
  return property;
}

/// A tissue-like transfer function for the other blend modes.
inline vtkSmartPointer<vtkVolumeProperty> CompositeProperty()
{
  auto property = BaseProperty();
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(37.0, 0.1, 0.1, 0.3);
  color->AddRGBPoint(150.0, 0.9, 0.6, 0.4);
  color->AddRGBPoint(277.0, 1.0, 1.0, 0.9);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(37.0, 0.0);
  opacity->AddPoint(120.0, 0.0);
  opacity->AddPoint(200.0, 0.2);
  opacity->AddPoint(277.0, 0.6);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  return property;
}

inline vtkVolume* AddVolume(vtkRenderer* renderer, vtkGPUVolumeRayCastMapper* mapper,
  vtkImageData* image, vtkVolumeProperty* property)
{
  mapper->SetInputData(image);
  mapper->SetSampleDistance(0.5);
  mapper->AutoAdjustSampleDistancesOff();
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  renderer->AddVolume(volume);
  return volume;
}

inline void ThreeQuarterCamera(vtkRenderer* renderer)
{
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(35.0);
  renderer->GetActiveCamera()->Elevation(25.0);
  renderer->GetActiveCamera()->Zoom(1.3);
  renderer->ResetCameraClippingRange();
}

inline void Headlight(vtkRenderer* renderer)
{
  vtkNew<vtkLight> light;
  light->SetLightTypeToHeadlight();
  renderer->AddLight(light);
}

inline void SceneLight(
  vtkRenderer* renderer, const double position[3], double r = 1.0, double g = 1.0, double b = 1.0)
{
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPosition(position[0], position[1], position[2]);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  light->SetColor(r, g, b);
  renderer->AddLight(light);
}

/// Every scene of the suite.
inline std::vector<Scene> AllScenes()
{
  std::vector<Scene> scenes;
  auto blend = [](const char* name, int mode)
  {
    return Scene{ name, false,
      [mode](vtkRenderer* renderer, const MapperFactory& make)
      {
        auto mapper = make();
        auto image = Wavelet();
        AddVolume(renderer, mapper, image, CompositeProperty());
        mapper->SetBlendMode(mode);
        vtkNew<vtkLightKit> kit;
        kit->AddLightsToRenderer(renderer);
        ThreeQuarterCamera(renderer);
      } };
  };
  scenes.push_back(blend("composite, light kit", vtkVolumeMapper::COMPOSITE_BLEND));
  scenes.push_back(blend("maximum intensity", vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND));
  scenes.push_back(blend("minimum intensity", vtkVolumeMapper::MINIMUM_INTENSITY_BLEND));
  scenes.push_back(blend("average intensity", vtkVolumeMapper::AVERAGE_INTENSITY_BLEND));
  scenes.push_back(blend("additive", vtkVolumeMapper::ADDITIVE_BLEND));
  scenes.push_back({ "composite, 4 dependent components", false,
    [](vtkRenderer* renderer, const MapperFactory& make)
    {
      auto mapper = make();
      auto property = CompositeProperty();
      property->IndependentComponentsOff();
      vtkNew<vtkPiecewiseFunction> opacity;
      opacity->AddPoint(0.0, 0.0);
      opacity->AddPoint(1.0, 0.3);
      property->SetScalarOpacity(opacity);
      AddVolume(renderer, mapper, WaveletRGBA(), property);
      Headlight(renderer);
      ThreeQuarterCamera(renderer);
    } });
  scenes.push_back({ "composite, vtkMultiVolume", false,
    [](vtkRenderer* renderer, const MapperFactory& make)
    {
      auto mapper = make();
      // Two inputs on ports 0 and 2, as VTK's own multi-volume tests do.
      auto first = Wavelet();
      auto second = Wavelet();
      second->SetOrigin(20.0, 10.0, 0.0);
      mapper->SetInputDataObject(0, first);
      mapper->SetInputDataObject(2, second);
      mapper->SetSampleDistance(0.5);
      mapper->AutoAdjustSampleDistancesOff();
      vtkNew<vtkMultiVolume> multi;
      multi->SetMapper(mapper);
      for (int port : { 0, 2 })
      {
        vtkNew<vtkVolume> volume;
        volume->SetProperty(CompositeProperty());
        multi->SetVolume(volume, port);
      }
      renderer->AddVolume(multi);
      Headlight(renderer);
      ThreeQuarterCamera(renderer);
    } });

  auto iso = [](const char* name, std::function<void(vtkRenderer*, const MapperFactory&)> build) {
    return Scene{ name, true, build };
  };
  scenes.push_back(iso("isosurface, headlight",
    [](vtkRenderer* renderer, const MapperFactory& make)
    {
      auto mapper = make();
      AddVolume(renderer, mapper, Wavelet(), IsoProperty({ 150.0 }, { 1.0 }));
      mapper->SetBlendModeToIsoSurface();
      Headlight(renderer);
      ThreeQuarterCamera(renderer);
    }));
  scenes.push_back(iso("isosurface, translucent and opaque",
    [](vtkRenderer* renderer, const MapperFactory& make)
    {
      auto mapper = make();
      AddVolume(
        renderer, mapper, Wavelet(), IsoProperty({ 110.0, 150.0, 190.0 }, { 0.25, 0.5, 1.0 }));
      mapper->SetBlendModeToIsoSurface();
      Headlight(renderer);
      ThreeQuarterCamera(renderer);
    }));
  // More translucent crossings than a ray keeps (16): those past the last
  // share its shading, which here is theirs (one isovalue, one normal).
  scenes.push_back(iso("isosurface, twenty-four translucent layers",
    [](vtkRenderer* renderer, const MapperFactory& make)
    {
      auto mapper = make();
      AddVolume(renderer, mapper, Layers(), IsoProperty({ 127.5 }, { 0.1 }));
      mapper->SetBlendModeToIsoSurface();
      Headlight(renderer);
      renderer->ResetCamera();
      renderer->GetActiveCamera()->Azimuth(15.0);
      renderer->GetActiveCamera()->Elevation(10.0);
      renderer->ResetCameraClippingRange();
    }));
  scenes.push_back(iso("isosurface, light kit",
    [](vtkRenderer* renderer, const MapperFactory& make)
    {
      auto mapper = make();
      AddVolume(renderer, mapper, Wavelet(), IsoProperty({ 150.0 }, { 1.0 }));
      mapper->SetBlendModeToIsoSurface();
      vtkNew<vtkLightKit> kit;
      kit->AddLightsToRenderer(renderer);
      ThreeQuarterCamera(renderer);
    }));
  scenes.push_back(iso("isosurface, red spot light, one-sided",
    [](vtkRenderer* renderer, const MapperFactory& make)
    {
      auto mapper = make();
      AddVolume(renderer, mapper, Wavelet(), IsoProperty({ 150.0 }, { 1.0 }));
      mapper->SetBlendModeToIsoSurface();
      vtkNew<vtkLight> spot;
      spot->SetLightTypeToSceneLight();
      spot->PositionalOn();
      spot->SetPosition(60.0, 40.0, 80.0);
      spot->SetFocalPoint(0.0, 0.0, 0.0);
      spot->SetConeAngle(25.0);
      spot->SetExponent(3.0);
      spot->SetAttenuationValues(1.0, 0.002, 0.0);
      spot->SetColor(1.0, 0.2, 0.1);
      spot->SetAmbientColor(0.3, 0.1, 0.1);
      renderer->AddLight(spot);
      renderer->TwoSidedLightingOff();
      ThreeQuarterCamera(renderer);
    }));
  scenes.push_back(iso("isosurface, cropping",
    [](vtkRenderer* renderer, const MapperFactory& make)
    {
      auto mapper = make();
      AddVolume(renderer, mapper, Wavelet(), IsoProperty({ 150.0 }, { 1.0 }));
      mapper->SetBlendModeToIsoSurface();
      mapper->CroppingOn();
      mapper->SetCroppingRegionPlanes(-31.0, 5.0, -31.0, 32.0, -31.0, 10.0);
      mapper->SetCroppingRegionFlagsToSubVolume();
      Headlight(renderer);
      ThreeQuarterCamera(renderer);
    }));
  scenes.push_back(iso("isosurface, clipping planes",
    [](vtkRenderer* renderer, const MapperFactory& make)
    {
      auto mapper = make();
      AddVolume(renderer, mapper, Wavelet(), IsoProperty({ 150.0 }, { 1.0 }));
      mapper->SetBlendModeToIsoSurface();
      vtkNew<vtkPlane> plane;
      plane->SetOrigin(0.0, 0.0, 0.0);
      plane->SetNormal(0.6, -0.3, 0.74);
      mapper->AddClippingPlane(plane);
      Headlight(renderer);
      ThreeQuarterCamera(renderer);
    }));
  scenes.push_back(iso("isosurface, image sample distance 2",
    [](vtkRenderer* renderer, const MapperFactory& make)
    {
      auto mapper = make();
      AddVolume(renderer, mapper, Wavelet(), IsoProperty({ 150.0 }, { 1.0 }));
      mapper->SetBlendModeToIsoSurface();
      mapper->SetImageSampleDistance(2.0);
      Headlight(renderer);
      ThreeQuarterCamera(renderer);
    }));
  scenes.push_back(iso("isosurface, parallel camera",
    [](vtkRenderer* renderer, const MapperFactory& make)
    {
      auto mapper = make();
      AddVolume(renderer, mapper, Wavelet(), IsoProperty({ 150.0 }, { 1.0 }));
      mapper->SetBlendModeToIsoSurface();
      renderer->GetActiveCamera()->ParallelProjectionOn();
      const double key[3] = { 1.0, 2.0, 3.0 };
      SceneLight(renderer, key);
      ThreeQuarterCamera(renderer);
    }));
  scenes.push_back(iso("isosurface, direction matrix",
    [](vtkRenderer* renderer, const MapperFactory& make)
    {
      auto mapper = make();
      auto image = Wavelet();
      const double c = std::cos(0.5), s = std::sin(0.5);
      const double rotation[9] = { c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0 };
      image->SetDirectionMatrix(rotation);
      AddVolume(renderer, mapper, image, IsoProperty({ 150.0 }, { 1.0 }));
      mapper->SetBlendModeToIsoSurface();
      Headlight(renderer);
      ThreeQuarterCamera(renderer);
    }));
  scenes.push_back(iso("isosurface, independent components",
    [](vtkRenderer* renderer, const MapperFactory& make)
    {
      auto mapper = make();
      auto property = IsoProperty({ 150.0 }, { 1.0 }, 1);
      property->IndependentComponentsOn();
      property->SetComponentWeight(0, 0.2);
      property->SetComponentWeight(1, 0.8);
      property->SetScalarOpacity(0, IsoProperty({ 150.0 }, { 1.0 })->GetScalarOpacity(0));
      AddVolume(renderer, mapper, WaveletPair(), property);
      mapper->SetBlendModeToIsoSurface();
      Headlight(renderer);
      ThreeQuarterCamera(renderer);
    }));
  scenes.push_back(iso("isosurface, selected array",
    [](vtkRenderer* renderer, const MapperFactory& make)
    {
      auto mapper = make();
      // The active scalars are "pair"; the mapper is told to draw "wavelet".
      AddVolume(renderer, mapper, WaveletPair(), IsoProperty({ 170.0 }, { 1.0 }));
      mapper->SetBlendModeToIsoSurface();
      mapper->SetScalarModeToUsePointFieldData();
      mapper->SelectScalarArray("wavelet");
      Headlight(renderer);
      ThreeQuarterCamera(renderer);
    }));
  scenes.push_back(iso("isosurface, two volumes",
    [](vtkRenderer* renderer, const MapperFactory& make)
    {
      auto first = make();
      auto second = make();
      auto image = Wavelet();
      AddVolume(renderer, first, image, IsoProperty({ 150.0 }, { 1.0 }));
      vtkVolume* other = AddVolume(renderer, second, image, IsoProperty({ 190.0 }, { 1.0 }));
      other->SetPosition(70.0, 0.0, 0.0);
      first->SetBlendModeToIsoSurface();
      second->SetBlendModeToIsoSurface();
      const double key[3] = { -1.0, 2.0, 3.0 };
      SceneLight(renderer, key);
      ThreeQuarterCamera(renderer);
    }));
  scenes.push_back(iso("isosurface, 2 dependent components",
    [](vtkRenderer* renderer, const MapperFactory& make)
    {
      auto mapper = make();
      auto image = WaveletPair();
      auto property = IsoProperty({ 150.0 }, { 1.0 });
      property->IndependentComponentsOff();
      AddVolume(renderer, mapper, image, property);
      mapper->SetBlendModeToIsoSurface();
      Headlight(renderer);
      ThreeQuarterCamera(renderer);
    }));
  scenes.push_back(iso("isosurface, depth peeling with a translucent sphere",
    [](vtkRenderer* renderer, const MapperFactory& make)
    {
      auto mapper = make();
      AddVolume(renderer, mapper, Wavelet(), IsoProperty({ 150.0 }, { 1.0 }));
      mapper->SetBlendModeToIsoSurface();
      vtkNew<vtkSphereSource> sphere;
      sphere->SetCenter(10.0, -10.0, 20.0);
      sphere->SetRadius(14.0);
      sphere->SetThetaResolution(32);
      sphere->SetPhiResolution(32);
      vtkNew<vtkPolyDataMapper> sphereMapper;
      sphereMapper->SetInputConnection(sphere->GetOutputPort());
      vtkNew<vtkActor> actor;
      actor->SetMapper(sphereMapper);
      actor->GetProperty()->SetColor(0.3, 0.9, 0.4);
      actor->GetProperty()->SetOpacity(0.4);
      renderer->AddActor(actor);
      renderer->UseDepthPeelingOn();
      renderer->UseDepthPeelingForVolumesOn();
      renderer->SetMaximumNumberOfPeels(4);
      renderer->SetOcclusionRatio(0.0);
      Headlight(renderer);
      ThreeQuarterCamera(renderer);
    }));
  return scenes;
}
} // namespace vtkVarianceOcclusionDropIn

#endif
