# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
"""pvpython: the plugin renders headsq through ParaView (the oracle is on
the VTK side, compare-render.py, run next by the same ctest test).

Loads the plugin, shows headsq.mha as "Variance Occlusion Volume" at the
skin (500), opaque, from a fixed camera at 300x300, and writes:
  occlusion.png          OutputMode "Occlusion Only" (grey = 1 - occlusion)
  phong.png              shaded, occlusion and shadows off
  phong-unrefined.png    the same without refinement, as VTK finds crossings
  stock-phong.png        ParaView's own "Volume" representation, same view
  occlusion-shadows.png  shaded, the default occlusion plus soft shadows
  composite.png, slice.png  the other blend modes ParaView offers
  stock-slice.png        the stock representation's slice at the same plane
  camera.json            the camera and isovalue, for the VTK side.
  term-*.png, terms-occluded.png  VTK's lighting terms alone, the
                         occlusion-only output, and the terms together with
                         occlusion (material vop.TERMS, in camera.json), FXAA off.
"""
import variance_occlusion_paraview as vop

pvs = vop.pvs
vop.load_plugin()
reader, view, display, camera = vop.headsq_scene()
camera["terms"] = list(vop.TERMS)
vop.write_json("camera.json", camera)

display.VarianceOcclusionOutputMode = "Occlusion Only"
vop.save(view, "occlusion.png")

display.VarianceOcclusionOutputMode = "Shaded"
display.VarianceOcclusionAmbientOcclusion = 0
display.VarianceOcclusionShadowMode = "None"
vop.save(view, "phong.png")

# The same Phong picture, unrefined as VTK's own crossings are, and
# ParaView's stock "Volume" representation, which must draw it too: where a
# ParaView draws another picture than the baseline's, this says whether
# ParaView's and VTK's own lighting changed, or only the plugin's.
refinement = display.VarianceOcclusionNumberOfRefinementSteps
display.VarianceOcclusionNumberOfRefinementSteps = 0
vop.save(view, "phong-unrefined.png")
display.VarianceOcclusionNumberOfRefinementSteps = refinement
display.SetRepresentationType("Volume")
vop.save(view, "stock-phong.png")
display.SetRepresentationType(vop.REPRESENTATION)

display.VarianceOcclusionAmbientOcclusion = 1
display.VarianceOcclusionShadowMode = "Soft"
vop.save(view, "occlusion-shadows.png")

# VTK 9.2's lighting terms, each alone with occlusion and shadows off, the
# occlusion-only output, then all three with occlusion (compare-render.py
# predicts the last from the others). FXAA off: it blends edge pixels.
material = (display.Ambient, display.Diffuse, display.Specular)
fxaa = view.UseFXAA
view.UseFXAA = 0
display.VarianceOcclusionAmbientOcclusion = 0
display.VarianceOcclusionShadowMode = "None"
for name, terms in (("term-ambient", (1.0, 0.0, 0.0)), ("term-diffuse", (0.0, 1.0, 0.0)),
                    ("term-specular", (0.0, 0.0, 1.0))):
    display.Ambient, display.Diffuse, display.Specular = terms
    vop.save(view, name + ".png")
display.VarianceOcclusionAmbientOcclusion = 1
display.Ambient, display.Diffuse, display.Specular = vop.TERMS
display.VarianceOcclusionOutputMode = "Occlusion Only"
vop.save(view, "term-occlusion.png")
display.VarianceOcclusionOutputMode = "Shaded"
vop.save(view, "terms-occluded.png")
display.Ambient, display.Diffuse, display.Specular = material
view.UseFXAA = fxaa

# Composite: the mapper's direct volume rendering occlusion and shadows.
display.BlendMode = "Composite"
opacity = pvs.GetOpacityTransferFunction("MetaImage")
lo, hi = camera["range"]
opacity.Points = [lo, 0.0, 0.5, 0.0, camera["isovalue"], 0.0, 0.5, 0.0, hi, 0.4, 0.5, 0.0]
vop.save(view, "composite.png")
# Slice: the representation's own plane (VarianceOcclusionSliceFunction;
# ParaView shares no proxy property between representations), then the
# stock representation's at the same place, which must draw the same.
# The plane faces the camera and is opaque: VTK's slice is premultiplied.
opacity.Points = [lo, 1.0, 0.5, 0.0, hi, 1.0, 0.5, 0.0]
toward = [p - f for p, f in zip(camera["position"], camera["focal"])]
for plane in (display.VarianceOcclusionSliceFunction, display.SliceFunction):
    plane.Origin = camera["focal"]
    plane.Normal = toward
display.BlendMode = "Slice"
vop.save(view, "slice.png")
display.SetRepresentationType("Volume")
vop.save(view, "stock-slice.png")
display.SetRepresentationType(vop.REPRESENTATION)
print("pvpython render done")
