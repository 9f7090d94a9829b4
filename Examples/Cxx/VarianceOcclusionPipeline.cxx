// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
// The variance occlusion mapper in an ordinary VTK pipeline: a source (or a
// MetaImage reader), the mapper in place of vtkGPUVolumeRayCastMapper, an
// isosurface volume property, a renderer. The mapper builds its occlusion
// map from its input by itself.
//
// Usage: VarianceOcclusionPipeline [volume.mha isovalue] [-o image.png]
// Without -o it opens a window.

#include "vtkVarianceOcclusionSceneSource.h"
#include "vtkVarianceOcclusionVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkMetaImageReader.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <cstdlib>
#include <cstring>

int main(int argc, char* argv[])
{
  const char* output = (argc >= 3 && !std::strcmp(argv[argc - 2], "-o")) ? argv[argc - 1] : nullptr;
  const int inputs = output ? argc - 3 : argc - 1;

  vtkNew<vtkVarianceOcclusionSceneSource> scene;
  scene->SetResolution(96);
  vtkNew<vtkMetaImageReader> reader;
  vtkNew<vtkVarianceOcclusionVolumeMapper> mapper;
  mapper->SetBlendModeToIsoSurface();
  double isovalue = 110.0; // between the scene's outside (20) and inside (200)
  if (inputs == 2)
  {
    reader->SetFileName(argv[1]);
    mapper->SetInputConnection(reader->GetOutputPort());
    isovalue = std::atof(argv[2]);
  }
  else
  {
    mapper->SetInputConnection(scene->GetOutputPort());
  }
  mapper->GetOcclusionParameters()->SetOcclusionStrength(0.9);

  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(isovalue, 0.9, 0.8, 0.7);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(isovalue, 1.0);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  property->ShadeOn();
  property->SetAmbient(0.4);
  property->SetDiffuse(0.6);
  property->GetIsoSurfaceValues()->SetValue(0, isovalue);

  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->SetBackground(0.1, 0.1, 0.15);
  renderer->GetActiveCamera()->SetViewUp(0.0, 0.0, 1.0);
  renderer->GetActiveCamera()->SetPosition(1.0, -1.6, 1.1);
  renderer->ResetCamera();

  vtkNew<vtkRenderWindow> window;
  window->SetSize(300, 300);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  if (!output)
  {
    vtkNew<vtkRenderWindowInteractor> interactor;
    interactor->SetRenderWindow(window);
    window->Render();
    interactor->Start();
    return EXIT_SUCCESS;
  }
  window->SetOffScreenRendering(true);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grabber;
  grabber->SetInput(window);
  grabber->SetInputBufferTypeToRGB();
  grabber->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grabber->GetOutputPort());
  writer->SetFileName(output);
  writer->Write();
  return writer->GetErrorCode() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
