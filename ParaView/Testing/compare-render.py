# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
"""/usr/bin/python3 (the system VTK): the numeric oracle of the plugin's pictures.

1. Occlusion: renders headsq with the main build's
   vtkVarianceOcclusionVolumeMapper, same data, isovalue, camera, size and
   occlusion-only output as the pvpython run, and compares the two grey
   images over the pixels either covers. The shader is the same source
   compiled into two VTKs (or one, where ParaView shares the system's); what may differ is VTK's ray setup (9.1 against
   9.2) and rounding, so the tolerance is that of the repository's own
   mapper-against-stock checks: mean |difference| <= 1/255 (measured 0.006) and at most 1% of
   the pixels off by more than 32/255; and the surfaces must cover the same
   pixels (at most 0.5% differ). An occlusion image that is flat (no
   occlusion at all, standard deviation < 0.02) fails too.
2. Occlusion and soft shadows only darken: no pixel of occlusion-shadows.png
   is brighter than phong.png by more than 2/255, and the mean drops by at
   least 2/255.
3. The baseline (Data/TestVarianceOcclusionParaViewRender.png, the
   occlusion plus soft shadows picture, or an alternate _1, _2, ... for a
   ParaView whose own lighting draws differently; the closest is judged):
   mean |difference| <= 3/255, at most 2% of pixels off by more than 32/255.
   The Phong picture without refinement must be what ParaView's stock
   "Volume" representation draws: mean brightness within 1/255, mean
   |difference| <= 3/255 (its mapper samples the rays at its own distance;
   a change of VTK's lighting, as from ParaView 5.11 to 6.1, moves the
   mean by 15/255). That is what shows a picture changed with ParaView's
   VTK, not with the plugin. A correct picture shows the
   blue skin of the head from the front and above (the face on the left,
   the right ear on the right), the open top of the scan dark inside (the
   rim occludes it), darker under the nose, around the mouth and chin and
   in the ear's folds, black background.
4. Composite renders something (more than 1% non-black pixels). Slice
   draws the plane through the head (more than 5% non-black) as the stock
   representation does: mean |difference| <= 1/255 (both are VTK's own
   slice shader; before the plane was exposed it failed to compile).
5. Occlusion attenuates VTK 9.2's own lighting terms before its clamp:
   terms-occluded.png (material ka, kd, ks: camera.json's terms, occlusion
   on) must be clamp(ka A ambient + kd A diffuse + ks specular), from VTK's terms each
   alone (term-*.png, occlusion off) and A from term-occlusion.png, on the
   skin's pixels. Every input is rounded to 8 bits, so a product is off by
   up to 2/255: mean error <= 0.75/255 and at most 1% of pixels off by more
   than 3/255 (measured 0.40/255 and none; with the attenuation after the
   clamp, as a split of the lit color does it, 2.87/255 and 32%); at least
   5% of the skin must saturate (43%), or the clamp is not tested.
Any NaN in the statistics fails.
"""
import json
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkIOImage import vtkMetaImageReader, vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderWindow, vtkRenderer,
                                         vtkVolume, vtkVolumeProperty, vtkWindowToImageFilter)

import vtkvarianceocclusion as vo

out, data, baseline = sys.argv[1], sys.argv[2], sys.argv[3]
camera = json.load(open(os.path.join(out, "camera.json")))
failures = []


def read_png(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    a = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)
    return a[:, :, :3].astype(np.float64) / 255.0


def check(name, value, ok, text):
    print("%-44s %s" % (name, text % value))
    if not np.isfinite(value) or not ok:
        failures.append(name)


# 1. The system VTK's side.
reader = vtkMetaImageReader()
reader.SetFileName(os.path.join(data, "headsq.mha"))
mapper = vo.vtkVarianceOcclusionVolumeMapper()
mapper.SetInputConnection(reader.GetOutputPort())
mapper.SetBlendModeToIsoSurface()
mapper.SetOutputModeToOcclusionOnly()
lo, hi = camera["range"]
color = vtkColorTransferFunction()
color.AddRGBPoint(lo, 1, 1, 1)
color.AddRGBPoint(hi, 1, 1, 1)
opacity = vtkPiecewiseFunction()
opacity.AddPoint(lo, 1.0)
opacity.AddPoint(hi, 1.0)
prop = vtkVolumeProperty()
prop.SetColor(color)
prop.SetScalarOpacity(opacity)
prop.ShadeOn()
prop.SetInterpolationTypeToLinear()
prop.GetIsoSurfaceValues().SetValue(0, camera["isovalue"])
volume = vtkVolume()
volume.SetMapper(mapper)
volume.SetProperty(prop)
renderer = vtkRenderer()
renderer.SetBackground(0, 0, 0)
renderer.AddVolume(volume)
window = vtkRenderWindow()
window.SetOffScreenRendering(1)
window.SetSize(*camera["size"])
window.AddRenderer(renderer)
cam = renderer.GetActiveCamera()
cam.SetFocalPoint(camera["focal"])
cam.SetPosition(camera["position"])
cam.SetViewUp(camera["up"])
cam.SetViewAngle(camera["angle"])
renderer.ResetCameraClippingRange()
window.Render()
grab = vtkWindowToImageFilter()
grab.SetInput(window)
grab.Update()
writer = vtkPNGWriter()
writer.SetFileName(os.path.join(out, "occlusion-vtk91.png"))
writer.SetInputConnection(grab.GetOutputPort())
writer.Write()
vtk_side = read_png(os.path.join(out, "occlusion-vtk91.png"))[:, :, 0]
pv_side = read_png(os.path.join(out, "occlusion.png"))[:, :, 0]
check("occlusion image sizes", float(vtk_side.shape == pv_side.shape), vtk_side.shape == pv_side.shape,
      "%g (1 = equal)")
if vtk_side.shape == pv_side.shape:
    vtk_mask, pv_mask = vtk_side > 1.5 / 255, pv_side > 1.5 / 255
    covered = vtk_mask | pv_mask
    check("surface pixels (system VTK side)", vtk_mask.mean(), vtk_mask.mean() > 0.2, "%.4f of the image")
    check("surface coverage differs", (vtk_mask ^ pv_mask).mean(), (vtk_mask ^ pv_mask).mean() <= 0.005,
          "%.5f of the image (<= 0.005)")
    diff = np.abs(vtk_side - pv_side)[covered]
    check("occlusion mean |ParaView - system VTK|", diff.mean() * 255, diff.mean() * 255 <= 1.0,
          "%.3f/255 (<= 1)")
    check("occlusion pixels off by > 32/255", (diff > 32 / 255).mean(), (diff > 32 / 255).mean() <= 0.01,
          "%.5f (<= 0.01)")
    check("occlusion spread (std of grey)", pv_side[pv_mask].std(), pv_side[pv_mask].std() >= 0.02,
          "%.4f (>= 0.02)")
    check("occlusion mean grey (1 - occlusion)", pv_side[pv_mask].mean(), 0.2 < pv_side[pv_mask].mean() < 0.98,
          "%.4f (in 0.2..0.98)")

# 2. Only darkens.
phong = read_png(os.path.join(out, "phong.png"))
shadowed = read_png(os.path.join(out, "occlusion-shadows.png"))
brighter = (shadowed - phong).max()
check("occlusion+shadows brighter than Phong by", brighter * 255, brighter * 255 <= 2.0, "%.2f/255 at most (<= 2)")
drop = (phong - shadowed).mean()
check("mean darkening by occlusion+shadows", drop * 255, drop * 255 >= 2.0, "%.2f/255 (>= 2)")

# 3. The baseline, and ParaView's own lighting. The unrefined Phong picture
# must be the stock "Volume" representation's (the repository's drop-in
# tolerance). A ParaView whose own lighting draws another picture has a
# baseline of its own: TestVarianceOcclusionParaViewRender_N.png, as VTK's
# test driver takes alternates; the closest one is judged.
stock = read_png(os.path.join(out, "stock-phong.png"))
unrefined = read_png(os.path.join(out, "phong-unrefined.png"))
if stock.shape != unrefined.shape:
    check("stock Phong size", 0.0, False, "%g: differs")
else:
    # ParaView's own representation samples its rays where it will (its
    # mapper's sample distance), so edges and crossings move by a step:
    # the brightness must agree, and the pixels nearly so.
    diff = np.abs(stock - unrefined).max(axis=2)
    signed = float((unrefined - stock).mean())
    check("unrefined Phong against stock: mean brightness", signed * 255, abs(signed) * 255 <= 1.0,
          "%+.3f/255 (within 1)")
    check("unrefined Phong against stock: mean |difference|", diff.mean() * 255,
          diff.mean() * 255 <= 3.0, "%.3f/255 (<= 3)")
candidates = [baseline]
stem, extension = os.path.splitext(baseline)
while os.path.exists("%s_%d%s" % (stem, len(candidates), extension)):
    candidates.append("%s_%d%s" % (stem, len(candidates), extension))
best = None
for candidate in candidates:
    base = read_png(candidate)
    if base.shape == shadowed.shape:
        diff = np.abs(base - shadowed).max(axis=2)
        mean = float(diff.mean())
        if best is None or not mean >= best[0]:
            best = (mean, diff, os.path.basename(candidate))
if best is None:
    check("baseline size", 0.0, False, "%g: differs")
else:
    mean, diff, name = best
    print("%-44s %s of %d" % ("closest baseline", name, len(candidates)))
    check("baseline mean |difference|", mean * 255, mean * 255 <= 3.0, "%.3f/255 (<= 3)")
    check("baseline pixels off by > 32/255", (diff > 32 / 255).mean(), (diff > 32 / 255).mean() <= 0.02,
          "%.5f (<= 0.02)")

# 4. The other blend modes.
image = read_png(os.path.join(out, "composite.png"))
lit = (image.max(axis=2) > 4 / 255).mean()
check("composite blend mode: non-black pixels", lit, lit > 0.01, "%.4f (> 0.01)")
image = read_png(os.path.join(out, "slice.png"))
lit = (image.max(axis=2) > 4 / 255).mean()
check("slice blend mode: non-black pixels", lit, lit > 0.05, "%.4f (> 0.05)")
stock = read_png(os.path.join(out, "stock-slice.png"))
mean = np.abs(image - stock).mean() * 255 if image.shape == stock.shape else float("nan")
check("slice blend mode: mean |difference| from stock", mean, mean <= 1.0, "%.3f/255 (<= 1)")

# 5. The lighting terms.
TERMS = camera["terms"]
terms = [read_png(os.path.join(out, "term-%s.png" % t)) for t in ("ambient", "diffuse", "specular")]
occluded = read_png(os.path.join(out, "terms-occluded.png"))
grey = read_png(os.path.join(out, "term-occlusion.png"))[:, :, :1]
skin = grey[:, :, 0] > 0
unclamped = TERMS[0] * grey * terms[0] + TERMS[1] * grey * terms[1] + TERMS[2] * terms[2]
error = np.abs(occluded - np.clip(unclamped, 0.0, 1.0)) * 255
worst = error.max(axis=2)[skin]
check("lighting terms: mean error", error[skin].mean(), error[skin].mean() <= 0.75, "%.3f/255 (<= 0.75)")
check("lighting terms: pixels off by > 3/255", (worst > 3).mean(), (worst > 3).mean() <= 0.01,
      "%.5f (<= 0.01)")
saturated = ((TERMS[0] * terms[0] + TERMS[1] * terms[1] + TERMS[2] * terms[2]).max(axis=2) > 1.02)[skin].mean()
check("lighting terms: skin saturated", saturated, saturated >= 0.05, "%.4f (>= 0.05)")

if failures:
    print("FAILED: " + ", ".join(failures))
    sys.exit(1)
print("paraview render ok")
