# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
"""pvbatch (np ranks): the plugin on a distributed volume, four pictures.

Run by run-pvpython-test.sh Distributed under
  mpirun --allow-run-as-root --oversubscribe -np N pvbatch --disable-xdisplay-test
      TestVarianceOcclusionParaViewDistributed.py render NAME
(np 1 and np 2), which writes $VO_OUT/NAME-MODE.png for each mode and
NAME.json (the number of ranks), and then
  /usr/bin/python3 TestVarianceOcclusionParaViewDistributed.py compare A B
(the system VTK and numpy: no ParaView module is imported there), which
compares A-MODE.png with B-MODE.png.

The scene: ParaView's Wavelet source, 96^3 points, which pvbatch splits
among the ranks (two z slabs at np 2, with the ghost layers the
representation asks for), as "Variance Occlusion Volume" at an isovalue of
130, opaque, shaded, black background, a fixed camera at 300x300. Modes:
- occlusion: ambient occlusion, occlusion-only output (grey = 1 - occlusion);
- soft: soft shadows toward ParaView's light kit, no occlusion, shaded;
- both: occlusion and soft shadows, shaded;
- hard: hard shadows, shaded, toward one directional scene light along +x
  (the light kit off): the shadow rays stay in their receiver's z slab and
  its ghost layers, where the stated rule (exact within the brick and its
  ghost layers, the first global level at 1/2 past them) predicts the serial
  picture.
A correct picture shows the wavelet's blobby isosurface, darker in its
folds (occlusion) or with shadows cast across it; np=2 against np=1: no
seam where the slabs meet, no shadow that stops there. Goals (issue 11),
per mode: mean |difference| <= 0.5/255 over the RGB channels and at most
0.1% of the pixels off by more than 10/255; the surface covers at least 5%
of the picture; the pictures are not flat; NaN fails.

ParaView's FXAA is switched off: it is on by default in this ParaView, and
at np >= 2 it smooths the composited volume while at np 1 it leaves the
volume alone, for ParaView's own volume representation too (silhouette
pixels: median 72/255 at np 2 against 182 at np 1 with FXAA, 176 and 177
without), so that it would measure ParaView's compositing, not the bricks.
"""
import json
import math
import os
import sys

OUT = os.environ.get("VO_OUT", ".")
SIZE = [300, 300]
ISOVALUE = 130.0
HALF = 48  # whole extent -48..47: 96 points along each axis
MODES = ("occlusion", "soft", "both", "hard")


def import_paraview():
    """paraview.simple, from python3-paraview (extracted, or installed):
    pvbatch prepends //lib/python3/dist-packages, the system VTK's modules,
    which crash a ParaView with a VTK of its own."""
    modules = os.path.join(os.environ["VO_PYTHON3_PARAVIEW"], "usr/lib/python3/dist-packages")
    sys.path[:] = [modules] + [p for p in sys.path if p != modules and
                               os.path.normpath(p) != "/lib/python3/dist-packages"]
    import paraview.simple
    return paraview.simple


def render(name, server=None):
    pvs = import_paraview()
    from paraview import servermanager
    from paraview.modules.vtkRemotingCore import vtkProcessModule

    if server:
        # A pvpython client of `mpirun -np N pvserver`: the plugin on both
        # sides (the client needs its proxies), the pictures rendered on the
        # server's ranks and composited there (remote rendering forced).
        host, port = server
        pvs.Connect(host, int(port))
        pvs.LoadPlugin(os.environ["VO_PLUGIN"], remote=False, ns=globals())
        pvs.LoadPlugin(os.environ["VO_PLUGIN"], remote=True, ns=globals())
        ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
    else:
        # Loaded where the representation is made: on every rank.
        pvs.LoadPlugin(os.environ["VO_PLUGIN"], remote=True, ns=globals())
        ranks = vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    source = pvs.Wavelet()
    source.WholeExtent = [-HALF, HALF - 1, -HALF, HALF - 1, -HALF, HALF - 1]
    view = pvs.CreateView("RenderView")
    if server:
        view.RemoteRenderThreshold = 0.0
    view.ViewSize = SIZE
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    display = pvs.Show(source, view)
    display.SetRepresentationType("Variance Occlusion Volume")
    pvs.ColorBy(display, ("POINTS", "RTData"))
    lo, hi = source.PointData["RTData"].GetRange()
    opacity = pvs.GetOpacityTransferFunction("RTData")
    opacity.Points = [lo, 1.0, 0.5, 0.0, hi, 1.0, 0.5, 0.0]
    display.Shade = 1
    display.BlendMode = "Isosurface"
    display.IsosurfaceValues = [ISOVALUE]
    view.UseFXAA = 0
    pvs.Render(view)  # the first render resets the camera: set it after
    d = 2.4 * HALF * math.sqrt(3.0)
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraPosition = [0.6 * d, 0.5 * d, 0.62 * d]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30.0
    view.CameraParallelProjection = 0
    for mode in MODES:
        occlusion, shadows, output = {
            "occlusion": (1, "None", "Occlusion Only"),
            "soft": (0, "Soft", "Shaded"),
            "both": (1, "Soft", "Shaded"),
            "hard": (0, "Hard", "Shaded")}[mode]
        display.VarianceOcclusionAmbientOcclusion = occlusion
        display.VarianceOcclusionShadowMode = shadows
        display.VarianceOcclusionOutputMode = output
        if mode == "hard":
            view.UseLight = 0
            light = pvs.AddLight(view=view)
            light.Coords = "Scene"
            light.Type = "Directional"
            light.Position = [1000.0, 0.0, 0.0]
            light.FocalPoint = [0.0, 0.0, 0.0]
        pvs.Render(view)
        pvs.SaveScreenshot(os.path.join(OUT, "%s-%s.png" % (name, mode)), view,
                           ImageResolution=SIZE, TransparentBackground=0)
    # The representation class is not wrapped for Python: its map's facts
    # are not reachable from here; the ranks are.
    facts = {"ranks": ranks}
    with open(os.path.join(OUT, name + ".json"), "w") as f:
        json.dump(facts, f)
    print("rendered %s: %s" % (name, json.dumps(facts)))


def render_one_rank(data):
    """A .mha, which ParaView's reader puts on rank 0 only: the representation
    must say how to distribute it, and the run must end (no collective build
    waiting for a rank without data)."""
    pvs = import_paraview()
    pvs.LoadPlugin(os.environ["VO_PLUGIN"], remote=True, ns=globals())
    reader = pvs.OpenDataFile(data)
    view = pvs.CreateView("RenderView")
    view.ViewSize = SIZE
    display = pvs.Show(reader, view)
    display.SetRepresentationType("Variance Occlusion Volume")
    pvs.ColorBy(display, ("POINTS", "MetaImage"))
    display.BlendMode = "Isosurface"
    display.IsosurfaceValues = [500.0]
    display.Shade = 1
    pvs.Render(view)
    pvs.SaveScreenshot(os.path.join(OUT, "one-rank.png"), view, ImageResolution=SIZE)
    print("rendered one-rank")


def read_png(path):
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    dims = image.GetDimensions()
    values = vtk_to_numpy(image.GetPointData().GetScalars())
    return values.reshape(dims[1], dims[0], -1)[:, :, :3].astype(float)


def compare_mode(mode, serial_path, distributed_path):
    import numpy
    serial = read_png(serial_path)
    distributed = read_png(distributed_path)
    if serial.shape != distributed.shape:
        print("FAILED: %s: picture sizes differ: %s, %s" % (mode, serial.shape, distributed.shape))
        return False
    difference = numpy.abs(serial - distributed)
    mean = float(difference.mean())
    worst = difference.max(axis=2)
    off = int((worst > 10).sum())
    pixels = worst.size
    covered = int((serial.max(axis=2) > 0).sum())
    print("paraview distributed %-9s np=2 vs np=1: mean difference %.3f/255 (goal <= 0.5), "
          "%d of %d pixels (%.3f%%, goal <= 0.1%%) off by more than 10/255; "
          "%d pixels show the volume" % (mode, mean, off, pixels, 100.0 * off / pixels, covered))
    ok = True
    if not all(math.isfinite(v) for v in (mean, float(serial.mean()), float(distributed.mean()))):
        print("FAILED: %s: NaN in the pictures' statistics" % mode)
        ok = False
    if not (mean <= 0.5) or not (off <= 0.001 * pixels):
        print("FAILED: %s: np=2 against np=1 outside the goals" % mode)
        ok = False
    if covered < pixels // 20:
        print("FAILED: %s: the surface covers %d pixels only" % (mode, covered))
        ok = False
    if float(serial[serial.max(axis=2) > 0].std()) < 5.0:
        print("FAILED: %s: a flat picture (no occlusion or shading at all)" % mode)
        ok = False
    return ok


def compare(serial, distributed):
    results = [compare_mode(mode, "%s-%s.png" % (serial, mode), "%s-%s.png" % (distributed, mode))
               for mode in MODES]
    if not all(results):
        return 1
    print("paraview distributed ok")
    return 0


if __name__ == "__main__":
    if sys.argv[1] == "render":
        render(sys.argv[2])
    elif sys.argv[1] == "one-rank":
        render_one_rank(sys.argv[2])
    elif sys.argv[1] == "client":
        render(sys.argv[4], server=(sys.argv[2], sys.argv[3]))
    elif sys.argv[1] == "compare":
        sys.exit(compare(sys.argv[2], sys.argv[3]))
    else:
        sys.exit("usage: render NAME | client HOST PORT NAME | one-rank FILE.mha | "
                 "compare SERIAL DISTRIBUTED (path prefixes)")
