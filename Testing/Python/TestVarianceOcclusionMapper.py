# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
"""The wrapped mapper from /usr/bin/python3, in an ordinary VTK pipeline.

A two-valued volume filled below a plane, seen from above by a parallel
camera: the occlusion-only output (grey = 1 - occlusion) at the centre pixel
must equal Chebyshev's bound evaluated here with numpy on the mapper's own
map at the hit moved along the normal, maximum over the levels. Also checks
that the map is built once while the isovalue changes, that occlusion on
darkens a shaded picture, that every parameter is reachable, and that
SetOcclusionMap(None) and the extent getters work.
"""
import math
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderWindow, vtkRenderer,
                                         vtkVolume, vtkVolumeProperty, vtkWindowToImageFilter)
from vtkmodules.vtkCommonCore import VTK_UNSIGNED_CHAR

import vtkvarianceocclusion as vo

n, layers = 48, 21
h = 2.0 / (n - 1)
image = vtkImageData()
image.SetDimensions(n, n, n)
image.SetSpacing(h, h, h)
image.SetOrigin(-1, -1, -1)
image.AllocateScalars(VTK_UNSIGNED_CHAR, 1)
values = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(n, n, n)
values[:] = 20
values[:layers] = 200
image.Modified()

mapper = vo.vtkVarianceOcclusionVolumeMapper()
mapper.SetBlendModeToIsoSurface()
mapper.SetInputData(image)
mapper.SetSampleDistance(0.25 * h)
mapper.AutoAdjustSampleDistancesOff()
mapper.SetOutputModeToOcclusionOnly()
# The numpy oracle reads the levels of the mapper's own map: build it on the CPU.
mapper.SetMapBuildModeToCPU()
# The numpy oracle is the paper's: Chebyshev's bound along the normal.
mapper.GetOcclusionParameters().SetOcclusionSamplingToNormal()
mapper.GetOcclusionParameters().SetOcclusionEstimatorToChebyshev()
mapper.GetOcclusionParameters().SetOcclusionOffsetScale(0.5)
mapper.GetOcclusionParameters().SetOcclusionThresholdModeToFixedValue()
mapper.GetOcclusionParameters().SetOcclusionThresholdValue(200.0)

prop = vtkVolumeProperty()
prop.ShadeOn()
prop.GetIsoSurfaceValues().SetValue(0, 110.0)
color = vtkColorTransferFunction()
color.AddRGBPoint(0, 0.9, 0.8, 0.6)
color.AddRGBPoint(255, 0.9, 0.8, 0.6)
prop.SetColor(color)
opacity = vtkPiecewiseFunction()
opacity.AddPoint(0, 1)
opacity.AddPoint(255, 1)
prop.SetScalarOpacity(opacity)
volume = vtkVolume()
volume.SetMapper(mapper)
volume.SetProperty(prop)

renderer = vtkRenderer()
renderer.AddVolume(volume)
window = vtkRenderWindow()
window.SetSize(64, 64)
window.SetMultiSamples(0)
window.AddRenderer(renderer)
camera = renderer.GetActiveCamera()
camera.ParallelProjectionOn()
camera.SetPosition(0, 0, 5)
camera.SetFocalPoint(0, 0, 0)
camera.SetViewUp(0, 1, 0)
camera.SetParallelScale(0.6)
renderer.ResetCameraClippingRange()


def pixels():
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    out = grab.GetOutput()
    w, hgt, _ = out.GetDimensions()
    return vtk_to_numpy(out.GetPointData().GetScalars()).reshape(hgt, w, -1)[:, :, :3].astype(float)


def trilinear(level, q):
    """Moments of a map level at world point q, clamped like the GPU texture."""
    dims = level.GetDimensions()
    data = vtk_to_numpy(level.GetPointData().GetArray("Moments")).reshape(dims[2], dims[1], dims[0], -1)
    idx = (np.array(q) - np.array(level.GetOrigin())) / np.array(level.GetSpacing())
    idx = np.clip(idx, 0, np.array(dims) - 1)
    lo = np.minimum(np.floor(idx).astype(int), np.array(dims) - 1)
    f = idx - lo
    total = np.zeros(2)
    for corner in range(8):
        off = np.array([corner & 1, (corner >> 1) & 1, (corner >> 2) & 1])
        v = np.minimum(lo + off, np.array(dims) - 1)
        w = np.prod(np.where(off == 1, f, 1 - f))
        total += w * data[v[2], v[1], v[0], :2]
    return total


failures = []
window.Render()
centre = pixels()[32, 32, 0] / 255.0
occ_map = mapper.GetOcclusionMap()
plane = -1 + (layers - 0.5) * h
renderer.SetDisplayPoint(32.5, 32.5, 0)
renderer.DisplayToWorld()
wx, wy, _, ww = renderer.GetWorldPoint()
occlusion = 0.0
for level in range(occ_map.GetNumberOfBuiltLevels()):
    q = (wx / ww, wy / ww, plane + 0.5 * occ_map.GetLevelSigma(level))
    m1, m2 = trilinear(occ_map.GetLevel(level), q)
    var = max(m2 - m1 * m1, 1e-6)
    t = 1.0
    occlusion = max(occlusion, 1.0 if t <= m1 else var / (var + (t - m1) ** 2))
print("centre grey %.4f, numpy bound %.4f, Gaussian CDF %.4f" % (
    centre, 1 - occlusion, 1 - 0.5 * math.erfc(0.5 / math.sqrt(2))))
if abs(centre - (1 - occlusion)) > 2.0 / 255:
    failures.append("occlusion-only pixel differs from the numpy bound")

for iso in (90.0, 100.0, 120.0):
    prop.GetIsoSurfaceValues().SetValue(0, iso)
    window.Render()
if mapper.GetNumberOfMapBuilds() != 1:
    failures.append("map rebuilt for an isovalue change: %d builds" % mapper.GetNumberOfMapBuilds())

# The same map built on the GPU: one more build, the same occlusion.
cpu_centre = pixels()[32, 32, 0] / 255.0
mapper.SetMapBuildModeToGPU()
window.Render()
if (mapper.GetMapBuildModeAsString() != "GPU" or not mapper.GetMapBuiltOnGPU()
        or mapper.GetNumberOfMapBuilds() != 2):
    failures.append("MapBuildModeToGPU: mode %s, on the GPU %s, %d builds" % (
        mapper.GetMapBuildModeAsString(), mapper.GetMapBuiltOnGPU(), mapper.GetNumberOfMapBuilds()))
gpu_centre = pixels()[32, 32, 0] / 255.0
print("centre grey, map built on the CPU %.4f, on the GPU %.4f" % (cpu_centre, gpu_centre))
if abs(gpu_centre - cpu_centre) > 1.0 / 255:
    failures.append("the GPU-built map changes the occlusion-only pixel")
mapper.SetMapBuildModeToCPU()

mapper.SetOutputModeToShaded()
mapper.GetOcclusionParameters().AmbientOcclusionOff()
window.Render()
phong = pixels()
mapper.GetOcclusionParameters().AmbientOcclusionOn()
window.Render()
shaded = pixels()
print("mean Phong %.1f, with occlusion %.1f" % (phong.mean(), shaded.mean()))
if not shaded.mean() < phong.mean() - 1.0 or (shaded > phong + 1).any():
    failures.append("occlusion does not only darken the shaded picture")

for setter, value in (("SetOcclusionStrength", 0.5), ("SetNumberOfOcclusionLevels", 3),
                      ("SetOcclusionCombineMode", 1), ("SetViewDependentOcclusion", True),
                      ("SetNumberOfRefinementSteps", 4), ("SetShadowMode", 2),
                      ("SetShadowLightSize", 0.2), ("SetShadowStrength", 0.8),
                      ("SetCutAwayMaterialOccludes", True)):
    getattr(mapper.GetOcclusionParameters(), setter)(value)
window.Render()
# Reduced-resolution rendering (ImageSampleDistance > 1, also what automatic
# sample distances do while interacting) needs a complete framebuffer.
mapper.SetOutputModeToOcclusionOnly()
reduced_before = pixels()
mapper.SetImageSampleDistance(2.0)
window.Render()
reduced = pixels()
print("image sample distance 2: mean grey %.1f (full resolution %.1f)" % (
    reduced.mean(), reduced_before.mean()))
if abs(reduced.mean() - reduced_before.mean()) > 8.0:
    failures.append("ImageSampleDistance 2 does not render the same picture")
mapper.SetImageSampleDistance(1.0)
text = str(mapper)
if mapper.GetOcclusionInjectionFailed():
    failures.append("the shader injection failed")
for name in ("OcclusionStrength: 0.5", "ShadowMode: Soft", "ViewDependentOcclusion: On",
             "CutAwayMaterialOccludes: On"):
    if name not in text:
        failures.append("PrintSelf lacks " + name)

# The parameters object, shared with the reference renderer, as Python sees
# it: the enums, their names both ways, the clamps.
Parameters = vo.vtkVarianceOcclusionParameters
reference = vo.vtkVarianceOcclusionReferenceRenderer()
reference.SetOcclusionParameters(mapper.GetOcclusionParameters())
mapper.GetOcclusionParameters().SetOcclusionEstimatorToFourMomentMidpoint()
mapper.GetOcclusionParameters().SetNumberOfOcclusionCones(99)
checks = (
    (reference.GetOcclusionParameters().GetOcclusionEstimator(), Parameters.EstimatorFourMomentMidpoint),
    (reference.GetOcclusionParameters().GetOcclusionEstimatorAsString(), "FourMomentMidpoint"),
    (Parameters.EstimatorFromString("fourmomentlower"), Parameters.EstimatorFourMomentLower),
    (Parameters.SamplingModeToString(Parameters.SamplingCones), "Cones"),
    (Parameters.ShadowModeFromString("bogus"), -1),
    (mapper.GetOcclusionParameters().GetNumberOfOcclusionCones(), 16),  # clamped to the most cones
)
for got, wanted in checks:
    if got != wanted:
        failures.append("parameters: got %r, wanted %r" % (got, wanted))

# A map given by SetOcclusionMap, and None to return to the mapper's own;
# the distributed extents read back.
own = mapper.GetOcclusionMap()
shared = vo.vtkVarianceOcclusionMap()
mapper.SetOcclusionMap(shared)
given = mapper.GetOcclusionMap()
mapper.SetOcclusionMap(None)
if given is not shared or mapper.GetOcclusionMap() is not own:
    failures.append("SetOcclusionMap(None) does not return to the mapper's own map")
mapper.SetWholeExtent([0, 95, 0, 47, 0, 47])
mapper.SetPieceExtent([0, 47, 0, 47, 0, 47])
if mapper.GetWholeExtent() != (0, 95, 0, 47, 0, 47) or \
        mapper.GetPieceExtent() != (0, 47, 0, 47, 0, 47):
    failures.append("extents read back %r, %r" % (mapper.GetWholeExtent(),
                                                  mapper.GetPieceExtent()))

print("\n".join(failures) if failures else "all checks passed")
sys.exit(1 if failures else 0)
