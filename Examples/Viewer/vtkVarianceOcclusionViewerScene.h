// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVarianceOcclusionViewerScene
 * @brief   The viewer's scene: the mapper, its map, the light, the camera and the window.
 *
 * BuildMap builds the occlusion map with progress, so that the first frame
 * only renders; SetUp sets the mapper, the property, the light, the camera
 * and the window as the options say; Render draws the first frame and the
 * timed ones and prints the times. One observer keeps the first error of
 * the map, the mapper and the window.
 *
 * @sa
 * vtkVarianceOcclusionViewerOptions.h vtkVarianceOcclusionViewerWindow.h
 */
#ifndef vtkVarianceOcclusionViewerScene_h
#define vtkVarianceOcclusionViewerScene_h

#include "vtkVarianceOcclusionCliErrorObserver.h" // For the members
#include "vtkVarianceOcclusionVolumeMapper.h"     // For the members

#include "vtkNew.h"
#include "vtkRenderWindow.h" // For the members
#include "vtkRenderer.h"     // For the members
#include "vtkSmartPointer.h"
#include "vtkVolume.h"         // For the members
#include "vtkVolumeProperty.h" // For the members

#include <string>

class vtkImageData;
struct vtkVarianceOcclusionViewerOptions;
struct vtkVarianceOcclusionViewerVolume;

class vtkVarianceOcclusionViewerScene
{
public:
  vtkVarianceOcclusionViewerScene();
  ~vtkVarianceOcclusionViewerScene();

  /// Builds the map of the image. Returns false with the reason in failure.
  bool BuildMap(vtkImageData* image, std::string& failure);

  /// The mapper, the property, the light, the camera and the window. With
  /// --blend composite, the transfer function of --colormap or --preset.
  /// Returns false with the reason in failure (a bad color map file).
  bool SetUp(const vtkVarianceOcclusionViewerOptions& options,
    const vtkVarianceOcclusionViewerVolume& volume, double isovalue, std::string& failure);

  /// The first frame, then options.Frames timed ones; prints the times
  /// beside loadSeconds. Returns false with the reason in failure.
  bool Render(
    const vtkVarianceOcclusionViewerOptions& options, double loadSeconds, std::string& failure);

  vtkVarianceOcclusionVolumeMapper* GetMapper() const { return this->Mapper; }
  vtkVolumeProperty* GetProperty() const { return this->Property; }
  vtkRenderer* GetRenderer() const { return this->Renderer; }
  vtkRenderWindow* GetWindow() const { return this->Window; }
  const double* GetRange() const { return this->Range; }
  double GetIsovalue() const { return this->Isovalue; }
  double GetSampleDistance() const { return this->SampleDistance; }
  /// The median of the timed frames, or the first frame's time.
  double GetFrameSeconds() const { return this->FrameSeconds; }

  vtkVarianceOcclusionViewerScene(const vtkVarianceOcclusionViewerScene&) = delete;
  vtkVarianceOcclusionViewerScene& operator=(const vtkVarianceOcclusionViewerScene&) = delete;

private:
  vtkNew<vtkVarianceOcclusionVolumeMapper> Mapper;
  vtkSmartPointer<vtkVolumeProperty> Property;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkVarianceOcclusionCliErrorObserver> Errors;
  double Range[2] = { 0.0, 1.0 };
  double Isovalue = 0.0;
  double MapSeconds = 0.0;
  double SampleDistance = 1.0;
  double FrameSeconds = 0.0;
};

/// The window's back buffer as a PNG; prints where it went. False when it
/// cannot be written.
bool vtkVarianceOcclusionWriteViewerImage(vtkRenderWindow* window, const std::string& fileName);

#endif
