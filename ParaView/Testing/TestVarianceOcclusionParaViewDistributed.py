"""pvbatch (np ranks): the plugin on a distributed volume, one picture.

Run by run-pvpython-test.sh Distributed under
  mpirun --allow-run-as-root --oversubscribe -np N pvbatch --disable-xdisplay-test
      TestVarianceOcclusionParaViewDistributed.py render NAME
(np 1 and np 2), which writes $VO_OUT/NAME.png and NAME.json (the number of
ranks), and then
  /usr/bin/python3 TestVarianceOcclusionParaViewDistributed.py compare A.png B.png
(Debian's VTK 9.1 and numpy: no ParaView module is imported there).

The scene: ParaView's Wavelet source, 96^3 points, which pvbatch splits
among the ranks (and which makes the ghost layers the representation asks
for), as "Variance Occlusion Volume" at an isovalue of 130, opaque, shaded,
occlusion-only output (grey = 1 - occlusion), black background, a fixed
camera at 300x300. A correct picture shows the wavelet's grey blobby
isosurface, darker in its folds; np=2 against np=1: no seam where the
pieces meet. Goals: mean |difference| <= 0.5/255 over the RGB channels and
at most 0.1% of the pixels off by more than 10/255; the surface covers at
least 5% of the picture; NaN fails.
"""
import json
import math
import os
import sys

OUT = os.environ.get("VO_OUT", ".")
SIZE = [300, 300]
ISOVALUE = 130.0
HALF = 48  # whole extent -48..47: 96 points along each axis


def render(name):
    # pvbatch prepends //lib/python3/dist-packages, Debian's VTK 9.1 modules:
    # they crash ParaView's VTK 9.2 process. The extracted ParaView first.
    modules = os.path.join(os.environ["VO_PYTHON3_PARAVIEW"], "usr/lib/python3/dist-packages")
    sys.path[:] = [modules] + [p for p in sys.path if p != modules and
                               os.path.normpath(p) != "/lib/python3/dist-packages"]
    import paraview.simple as pvs
    from paraview import servermanager
    from paraview.modules.vtkRemotingCore import vtkProcessModule

    # Loaded where the representation is made: on every rank.
    pvs.LoadPlugin(os.environ["VO_PLUGIN"], remote=True, ns=globals())
    ranks = vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    source = pvs.Wavelet()
    source.WholeExtent = [-HALF, HALF - 1, -HALF, HALF - 1, -HALF, HALF - 1]
    view = pvs.CreateView("RenderView")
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
    display.VarianceOcclusionOutputMode = "Occlusion Only"
    pvs.Render(view)
    d = 2.4 * HALF * math.sqrt(3.0)
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraPosition = [0.6 * d, 0.5 * d, 0.62 * d]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30.0
    view.CameraParallelProjection = 0
    pvs.Render(view)
    pvs.SaveScreenshot(os.path.join(OUT, name + ".png"), view, ImageResolution=SIZE,
                       TransparentBackground=0)
    # The representation class is not wrapped for Python: its map's facts
    # are not reachable from here; the ranks are.
    facts = {"ranks": ranks}
    with open(os.path.join(OUT, name + ".json"), "w") as f:
        json.dump(facts, f)
    print("rendered %s: %s" % (name, json.dumps(facts)))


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


def compare(serial_path, distributed_path):
    import numpy
    serial = read_png(serial_path)
    distributed = read_png(distributed_path)
    if serial.shape != distributed.shape:
        print("FAILED: picture sizes differ: %s, %s" % (serial.shape, distributed.shape))
        return 1
    difference = numpy.abs(serial - distributed)
    mean = float(difference.mean())
    worst = difference.max(axis=2)
    off = int((worst > 10).sum())
    pixels = worst.size
    covered = int((serial.max(axis=2) > 0).sum())
    print("paraview distributed: np=2 vs np=1 occlusion only: mean difference %.3f/255 "
          "(goal <= 0.5), %d of %d pixels (%.3f%%, goal <= 0.1%%) off by more than 10/255; "
          "%d pixels show the volume" % (mean, off, pixels, 100.0 * off / pixels, covered))
    failed = False
    if not all(math.isfinite(v) for v in (mean, float(serial.mean()), float(distributed.mean()))):
        print("FAILED: NaN in the pictures' statistics")
        failed = True
    if not (mean <= 0.5) or not (off <= 0.001 * pixels):
        print("FAILED: np=2 against np=1 outside the goals")
        failed = True
    if covered < pixels // 20:
        print("FAILED: the surface covers %d pixels only" % covered)
        failed = True
    if float(serial[serial.max(axis=2) > 0].std()) < 5.0:
        print("FAILED: a flat occlusion picture (no occlusion at all)")
        failed = True
    if failed:
        return 1
    print("paraview distributed ok")
    return 0


if __name__ == "__main__":
    if sys.argv[1] == "render":
        render(sys.argv[2])
    elif sys.argv[1] == "compare":
        sys.exit(compare(sys.argv[2], sys.argv[3]))
    else:
        sys.exit("usage: render NAME | compare SERIAL.png DISTRIBUTED.png")
