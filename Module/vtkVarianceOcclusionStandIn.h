// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVarianceOcclusionStandIn
 * @brief   What the mapper hands VTK's ray caster instead of the user's volume.
 *
 * VTK's ray caster rebuilds its shader whenever the volume property's MTime
 * moves, isovalues included, and reads its render passes from the volume's
 * keys. The stand-in volume has a property of its own, with as many
 * placeholder isovalues as the user's (the values are the mapper's
 * uniforms) and a copy of the rest, and keys of its own that hold the
 * mapper's pass: the user's volume, property, transfer functions and keys
 * are read and never written. Only the functions of the components VTK
 * reads are copied, so that no default one is created on the user's
 * property for a component VTK would not create it for.
 *
 * LightLimit holds VTK 9.1's cap of six lights for one render: that VTK
 * copies every light on into arrays of six. It takes the lights past the
 * sixth out of the renderer's collection and puts them back, in their
 * order, without switching a light (which would touch its MTime). VTK 9.2
 * and later need neither, and it does nothing there.
 *
 * With vtkVarianceOcclusionShaderDialect this is the code that exists for
 * VTK's sake; neither is wrapped.
 *
 * @sa vtkVarianceOcclusionVolumeMapper vtkVarianceOcclusionShaderDialect
 */

#ifndef vtkVarianceOcclusionStandIn_h
#define vtkVarianceOcclusionStandIn_h

#include "vtkNew.h"                           // For the stand-in
#include "vtkSmartPointer.h"                  // For the stand-in
#include "vtkVarianceOcclusionABINamespace.h" // For VTK_ABI_NAMESPACE_BEGIN

#include <vector> // For the lights taken out

VTK_ABI_NAMESPACE_BEGIN
class vtkInformation;
class vtkLight;
class vtkObject;
class vtkOpenGLRenderPass;
class vtkRenderer;
class vtkVolume;
class vtkVolumeProperty;

class vtkVarianceOcclusionStandIn
{
public:
  vtkVarianceOcclusionStandIn();
  ~vtkVarianceOcclusionStandIn();
  vtkVarianceOcclusionStandIn(const vtkVarianceOcclusionStandIn&) = delete;
  void operator=(const vtkVarianceOcclusionStandIn&) = delete;

  /**
   * The stand-in of `user` for this frame: its matrix, shader property and
   * render time, its property's copy (the first `components` components'
   * functions where they are independent, else the first's), and keys
   * that hold `pass` and then the user's own passes.
   */
  vtkVolume* Update(
    vtkVolume* user, int components, vtkOpenGLRenderPass* pass, vtkRenderer* renderer);

  class LightLimit
  {
  public:
    /// `warned` is set after the one warning that lights were left out.
    LightLimit(vtkRenderer* renderer, vtkObject* reporter, bool& warned);
    ~LightLimit();
    LightLimit(const LightLimit&) = delete;
    void operator=(const LightLimit&) = delete;

  private:
    vtkRenderer* Renderer = nullptr;
    std::vector<vtkSmartPointer<vtkLight>> TakenOut;
  };

private:
  vtkVolumeProperty* UpdateProperty(vtkVolumeProperty* user, int components);

  vtkNew<vtkVolume> Volume;
  vtkNew<vtkInformation> Keys;
  vtkNew<vtkVolumeProperty> Property;
  vtkVolumeProperty* Source = nullptr;
  vtkMTimeType SourceTime = 0;
  int SourceComponents = 0;
};
VTK_ABI_NAMESPACE_END

#endif
// VTK-HeaderTest-Exclude: vtkVarianceOcclusionStandIn.h
