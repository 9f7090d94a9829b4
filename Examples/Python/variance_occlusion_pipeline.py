#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
"""The variance occlusion mapper in an ordinary VTK pipeline, from Python.

The same scene as Examples/Cxx/VarianceOcclusionPipeline.cxx: a source (or a
MetaImage reader), the mapper in place of vtkGPUVolumeRayCastMapper, an
isosurface volume property, a renderer.

Usage: variance_occlusion_pipeline.py [volume.mha isovalue] [-o image.png]
Without -o it opens a window. The package is built into
build/lib/python3.11/dist-packages (python3 finds the installed one in
/usr/local/lib/python3.11/dist-packages on its own).
"""

import sys

from vtkmodules.vtkIOImage import vtkMetaImageReader, vtkPNGWriter
from vtkmodules.vtkRenderingCore import (
    vtkColorTransferFunction,
    vtkRenderWindow,
    vtkRenderWindowInteractor,
    vtkRenderer,
    vtkVolume,
    vtkVolumeProperty,
    vtkWindowToImageFilter,
)
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
import vtkmodules.vtkInteractionStyle  # noqa: F401 (the default interactor style)

from vtkvarianceocclusion import (
    vtkVarianceOcclusionSceneSource,
    vtkVarianceOcclusionVolumeMapper,
)


def main(argv):
    output = argv[-1] if len(argv) >= 3 and argv[-2] == "-o" else None
    inputs = argv[1:-2] if output else argv[1:]

    mapper = vtkVarianceOcclusionVolumeMapper()
    mapper.SetBlendModeToIsoSurface()
    isovalue = 110.0  # between the scene's outside (20) and inside (200)
    if len(inputs) == 2:
        reader = vtkMetaImageReader()
        reader.SetFileName(inputs[0])
        mapper.SetInputConnection(reader.GetOutputPort())
        isovalue = float(inputs[1])
    else:
        scene = vtkVarianceOcclusionSceneSource()
        scene.SetResolution(96)
        mapper.SetInputConnection(scene.GetOutputPort())
    mapper.GetOcclusionParameters().SetOcclusionStrength(0.9)

    color = vtkColorTransferFunction()
    color.AddRGBPoint(isovalue, 0.9, 0.8, 0.7)
    opacity = vtkPiecewiseFunction()
    opacity.AddPoint(isovalue, 1.0)
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOn()
    prop.SetAmbient(0.4)
    prop.SetDiffuse(0.6)
    prop.GetIsoSurfaceValues().SetValue(0, isovalue)

    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    renderer.SetBackground(0.1, 0.1, 0.15)
    renderer.GetActiveCamera().SetViewUp(0.0, 0.0, 1.0)
    renderer.GetActiveCamera().SetPosition(1.0, -1.6, 1.1)
    renderer.ResetCamera()

    window = vtkRenderWindow()
    window.SetSize(300, 300)
    window.SetMultiSamples(0)
    window.AddRenderer(renderer)
    if output is None:
        interactor = vtkRenderWindowInteractor()
        interactor.SetRenderWindow(window)
        window.Render()
        interactor.Start()
        return 0
    window.SetOffScreenRendering(True)
    window.Render()
    grabber = vtkWindowToImageFilter()
    grabber.SetInput(window)
    grabber.SetInputBufferTypeToRGB()
    grabber.ReadFrontBufferOff()
    writer = vtkPNGWriter()
    writer.SetInputConnection(grabber.GetOutputPort())
    writer.SetFileName(output)
    writer.Write()
    return 0 if writer.GetErrorCode() == 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
