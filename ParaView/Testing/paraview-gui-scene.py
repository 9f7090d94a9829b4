# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
"""Run by the paraview GUI (--script) for paraview-gui-check.py: headsq's
skin as an opaque isosurface in VO_REPRESENTATION, the plugin loaded where
VO_PLUGIN is set; writes VO_DONE once the view has rendered."""
import os

from paraview.simple import (ColorBy, GetActiveView, GetOpacityTransferFunction, LoadPlugin,
                             OpenDataFile, Render, Show)

if os.environ.get("VO_PLUGIN"):
    LoadPlugin(os.environ["VO_PLUGIN"], remote=False, ns=globals())
reader = OpenDataFile(os.path.join(os.environ["VO_DATA"], "headsq.mha"))
display = Show(reader)
display.SetRepresentationType(os.environ["VO_REPRESENTATION"])
ColorBy(display, ("POINTS", "MetaImage"))
low, high = reader.PointData["MetaImage"].GetRange()
GetOpacityTransferFunction("MetaImage").Points = [low, 1.0, 0.5, 0.0, high, 1.0, 0.5, 0.0]
display.Shade = 1
display.BlendMode = "Isosurface"
display.IsosurfaceValues = [500.0]
view = GetActiveView()
view.CameraPosition = [100.0, 400.0, -60.0]
view.CameraFocalPoint = [100.0, 100.0, 70.0]
view.CameraViewUp = [0.0, 0.0, -1.0]
view.ResetCamera()
Render()
with open(os.environ["VO_DONE"], "w") as done:
    done.write("rendered\n")
