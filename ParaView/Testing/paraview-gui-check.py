# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
"""The plugin in the paraview GUI itself, under an Xvfb of its own.

    paraview-gui-check.py OUT_DIR

Environment: VO_PLUGIN (the plugin), VO_PYTHON3_PARAVIEW (the root holding
ParaView's Python modules), VO_DATA (headsq.mha). Starts `paraview` three
times on a 1600x1600 screen with paraview-gui-scene.py, and grabs the whole
screen from the Xvfb frame buffer (-fbdir, an XWD file) once the view has
rendered and the window stopped changing:
  A: the plugin loaded, headsq in "Variance Occlusion Volume";
  B: the plugin loaded, headsq in ParaView's own "Volume";
  C: no plugin, "Volume".
Checks, each able to fail:
  - A and B show the head: at least 3% of the render view's pixels are not
    its background;
  - the plugin's groups appear only for its representation: the left dock
    column (pipeline browser and properties panel) of B equals C's pixel
    for pixel (at most 0.2% of its pixels differ), and A's differs from B's
    (at least 1%).
Writes OUT_DIR/gui-A.png, gui-B.png and gui-C.png. Exits 125 (ctest's skip)
without paraview or Xvfb.
"""
import os
import shutil
import struct
import subprocess
import sys
import time

import numpy as np
from PIL import Image

HERE = os.path.dirname(os.path.abspath(__file__))
SIZE = 1600


def read_xwd(path):
    """The XWD frame buffer Xvfb keeps in a file, as an RGB array."""
    data = open(path, "rb").read()
    fields = struct.unpack(">25I", data[:100])
    header, width, height = fields[0], fields[4], fields[5]
    byte_order, bytes_per_line, colors = fields[7], fields[12], fields[19]
    offset = header + 12 * colors
    image = Image.frombuffer("RGBX", (width, height), data[offset:offset + bytes_per_line * height],
                             "raw", "BGRX" if byte_order == 0 else "XRGB", bytes_per_line, 1)
    return np.asarray(image.convert("RGB"))


def grab(out, name, display, framebuffer, plugin, representation):
    """Runs paraview for one case; returns the screen once settled."""
    done = os.path.join(out, "done-" + name)
    if os.path.exists(done):
        os.remove(done)
    env = dict(os.environ, DISPLAY=":%d" % display, VO_DONE=done,
               VO_REPRESENTATION=representation, VO_PLUGIN=plugin,
               PYTHONPATH=os.path.join(os.environ["VO_PYTHON3_PARAVIEW"],
                                       "usr/lib/python3/dist-packages"))
    log = open(os.path.join(out, "paraview-%s.log" % name), "w")
    gui = subprocess.Popen(["paraview", "--dr", "--script=" + os.path.join(HERE, "paraview-gui-scene.py"),
                            "-geometry", "%dx%d+0+0" % (SIZE, SIZE)],
                           env=env, stdout=log, stderr=subprocess.STDOUT)
    # Settled: drawn (not one colour) and the same on three grabs 3 s apart.
    # A loaded machine draws the window, then the panel, seconds late.
    screen, previous, same, deadline = None, None, 0, time.time() + 300
    try:
        while time.time() < deadline and gui.poll() is None:
            time.sleep(3)
            if not os.path.exists(done):
                continue
            screen = read_xwd(framebuffer)
            drawn = screen.reshape(-1, 3).std(axis=0).max() > 1.0
            same = same + 1 if drawn and previous is not None and np.array_equal(screen, previous) else 0
            if same >= 2:
                break
            previous = screen
        else:
            screen = None
    finally:
        gui.terminate()
        try:
            gui.wait(20)
        except subprocess.TimeoutExpired:
            gui.kill()
    if screen is None:
        sys.exit("FAILED: paraview (%s) did not render and settle; see paraview-%s.log" % (name, name))
    Image.fromarray(screen).save(os.path.join(out, "gui-%s.png" % name))
    return screen


def view_column(screen):
    """The render view's left edge (a run of its background colour on the
    middle row) and the background colour."""
    region = screen[SIZE // 5:4 * SIZE // 5, SIZE // 2:]
    colors, counts = np.unique(region.reshape(-1, 3), axis=0, return_counts=True)
    background = colors[np.argmax(counts)]
    row = np.all(screen[SIZE // 2] == background, axis=1)
    for x in range(SIZE - 20):
        if row[x:x + 20].all():
            return x, background
    return SIZE // 4, background


def dock_difference(p, q, x0):
    """The share of the dock column's pixels (left of the render view) that differ."""
    return float(np.any(p[:, :x0] != q[:, :x0], axis=2).mean())


def main():
    out = sys.argv[1]
    if not shutil.which("paraview") or not shutil.which("Xvfb"):
        print("SKIP: no paraview GUI or no Xvfb")
        sys.exit(125)
    os.makedirs(out, exist_ok=True)
    fbdir = os.path.join(out, "framebuffer")
    os.makedirs(fbdir, exist_ok=True)
    display = 300 + os.getpid() % 200
    server = subprocess.Popen(["Xvfb", ":%d" % display, "-screen", "0", "%dx%dx24" % (SIZE, SIZE),
                               "-fbdir", fbdir, "-noreset"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        time.sleep(2)
        framebuffer = os.path.join(fbdir, "Xvfb_screen0")
        plugin = os.environ["VO_PLUGIN"]
        a = grab(out, "A", display, framebuffer, plugin, "Variance Occlusion Volume")
        b = grab(out, "B", display, framebuffer, plugin, "Volume")
        c = grab(out, "C", display, framebuffer, "", "Volume")
        # On a loaded machine ParaView 5.11's panel can keep the groups of the
        # representation Show made before the script changed it (measured:
        # 0.19 of the dock, B or C, under two busy cores; 0.0000 idle). A real
        # difference repeats: each case gets two more tries.
        for attempt in range(2):
            if dock_difference(b, c, view_column(a)[0]) <= 0.002:
                break
            print("panel: B and C differ; trying both again")
            b = grab(out, "B", display, framebuffer, plugin, "Volume")
            c = grab(out, "C", display, framebuffer, "", "Volume")
    finally:
        server.terminate()
        server.wait(20)
    failures = []
    x0, background = view_column(a)
    print("%-48s %d px" % ("render view's left edge", x0))
    for name, screen in (("A", a), ("B", b)):
        view = screen[SIZE // 5:4 * SIZE // 5, x0 + 10:]
        shown = float(np.any(view != background, axis=2).mean())
        ok = shown >= 0.03
        failures += [] if ok else ["%s shows no volume" % name]
        print("%-48s %.3f (>= 0.03) %s" % ("%s: render view not background" % name, shown,
                                          "ok" if ok else "FAILED"))

    def column_difference(p, q):
        return dock_difference(p, q, x0)

    same = column_difference(b, c)
    ok = same <= 0.002
    failures += [] if ok else ["the plugin's properties show on the stock Volume"]
    print("%-48s %.4f (<= 0.002) %s" % ("panel: Volume with plugin against without", same,
                                        "ok" if ok else "FAILED"))
    shown = column_difference(a, b)
    ok = shown >= 0.01
    failures += [] if ok else ["the plugin's groups do not show for its representation"]
    print("%-48s %.4f (>= 0.01) %s" % ("panel: its representation against Volume", shown,
                                       "ok" if ok else "FAILED"))
    if failures:
        print("FAILED: " + "; ".join(failures))
        sys.exit(1)
    print("paraview gui ok")


main()
