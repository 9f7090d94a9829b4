# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
"""What the plugin's pvpython tests share: the paths, the plugin, the scene.

Import this before anything of ParaView's. pvpython prepends
//lib/python3/dist-packages (a landmark search from /lib/x86_64-linux-gnu),
where the system VTK's vtkmodules live; importing those into a ParaView
with a VTK of its own (5.11, 5.13) crashes it. So that entry goes, and
python3-paraview's modules ($VO_PYTHON3_PARAVIEW: its extracted copy, or /
where it is installed and shares the system VTK) come first. The test
driver (run-pvpython-test.sh) sets the environment.
"""
import json
import math
import os
import sys

_modules = os.path.join(os.environ["VO_PYTHON3_PARAVIEW"], "usr/lib/python3/dist-packages")
sys.path[:] = [_modules] + [p for p in sys.path
                            if os.path.normpath(p) != "/lib/python3/dist-packages" and p != _modules]

import paraview.simple as pvs  # noqa: E402

PLUGIN = os.environ["VO_PLUGIN"]
DATA = os.environ["VO_DATA"]
OUT = os.environ["VO_OUT"]
SIZE = [300, 300]
HEADSQ_SKIN = 500.0
REPRESENTATION = os.environ.get("VO_REPRESENTATION", "Variance Occlusion Volume")

# Every property the plugin adds, with a value other than its default (the
# state test writes these, the render test reads them as names).
NON_DEFAULTS = {
    "VarianceOcclusionAmbientOcclusion": 0,
    "VarianceOcclusionOcclusionStrength": 0.75,
    "VarianceOcclusionNumberOfOcclusionLevels": 3,
    "VarianceOcclusionOcclusionSampling": 0,
    "VarianceOcclusionNumberOfOcclusionCones": 9,
    "VarianceOcclusionOcclusionEstimator": 4,
    "VarianceOcclusionOcclusionEstimatorBlend": 0.25,
    "VarianceOcclusionOcclusionOffsetScale": 3.5,
    "VarianceOcclusionOcclusionCombineMode": 1,
    "VarianceOcclusionOcclusionThresholdMode": 2,
    "VarianceOcclusionOcclusionThresholdValue": 420.0,
    "VarianceOcclusionViewDependentOcclusion": 1,
    "VarianceOcclusionMinimumVariance": 2.5e-5,
    "VarianceOcclusionNumberOfRefinementSteps": 5,
    "VarianceOcclusionShadowMode": 2,
    "VarianceOcclusionShadowStrength": 0.6,
    "VarianceOcclusionShadowLightSize": 0.3,
    "VarianceOcclusionShadowStepLength": 1.25,
    "VarianceOcclusionShadowMaximumDistance": 80.0,
    "VarianceOcclusionCutAwayMaterialOccludes": 1,
    "VarianceOcclusionCompositeOcclusionModel": 1,
    "VarianceOcclusionCompositeThresholdMode": 1,
    "VarianceOcclusionCompositeOpacityLevel": 0.2,
    "VarianceOcclusionOpacityWeightedShadows": 0,
    "VarianceOcclusionCompositeLayerEntryOcclusion": 0,
    "VarianceOcclusionOutputMode": 1,
    "VarianceOcclusionMapBuildMode": 1,
    "VarianceOcclusionPrecomputeCompositeOcclusion": 0,
    "VarianceOcclusionPrecomputeCompositeShadows": 0,
    "VarianceOcclusionCompositeLightVolumeLevel": 0,
    "VarianceOcclusionCompositeDimLightVolumeLevel": 1,
}


# The material of the lighting-terms oracle (ambient, diffuse, specular):
# terms that add up past 1 on the lit skin.
TERMS = (0.6, 1.6, 1.0)


def load_plugin():
    pvs.LoadPlugin(PLUGIN, remote=False, ns=globals())


def headsq_scene():
    """headsq as a Variance Occlusion Volume at the skin, opaque, shaded,
    black background, no orientation axes, a fixed camera; returns
    (reader, view, display, camera) with camera a dict the VTK side reads."""
    reader = pvs.OpenDataFile(os.path.join(DATA, "headsq.mha"))
    view = pvs.CreateView("RenderView")
    view.ViewSize = SIZE
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    display = pvs.Show(reader, view)
    display.SetRepresentationType(REPRESENTATION)
    pvs.ColorBy(display, ("POINTS", "MetaImage"))
    lo, hi = reader.PointData["MetaImage"].GetRange()
    # Opaque everywhere: the isosurface saturates the ray, as on the VTK side.
    opacity = pvs.GetOpacityTransferFunction("MetaImage")
    opacity.Points = [lo, 1.0, 0.5, 0.0, hi, 1.0, 0.5, 0.0]
    display.Shade = 1
    display.BlendMode = "Isosurface"
    display.IsosurfaceValues = [HEADSQ_SKIN]
    b = reader.GetDataInformation().GetBounds()
    center = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
    radius = 0.5 * math.sqrt((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2)
    # Three-quarter view of the face (headsq's y points to the face).
    d = 2.6 * radius
    camera = {
        "focal": center,
        "position": [center[0] + 0.55 * d, center[1] + 0.75 * d, center[2] - 0.37 * d],
        "up": [0.0, 0.0, -1.0],
        "angle": 30.0,
        "size": SIZE,
        "isovalue": HEADSQ_SKIN,
        "range": [lo, hi],
    }
    # paraview.simple resets the camera on a view's first render: render once
    # before placing it.
    pvs.Render(view)
    view.CameraFocalPoint = camera["focal"]
    view.CameraPosition = camera["position"]
    view.CameraViewUp = camera["up"]
    view.CameraViewAngle = camera["angle"]
    view.CameraParallelProjection = 0
    return reader, view, display, camera


def save(view, name):
    path = os.path.join(OUT, name)
    pvs.Render(view)
    pvs.SaveScreenshot(path, view, ImageResolution=SIZE, TransparentBackground=0)
    return path


def write_json(name, value):
    with open(os.path.join(OUT, name), "w") as f:
        json.dump(value, f, indent=1)


def xml_defaults():
    """The plugin XML's default_values of each property, as numbers."""
    import xml.etree.ElementTree as ET
    here = os.path.dirname(os.path.abspath(__file__))
    tree = ET.parse(os.path.join(here, "..", "Plugin", "Representation",
                                 "VarianceOcclusionRepresentation.xml"))
    return {e.get("name"): float(e.get("default_values")) for e in tree.iter()
            if e.tag.endswith("VectorProperty") and e.get("name", "").startswith("VarianceOcclusion")}
