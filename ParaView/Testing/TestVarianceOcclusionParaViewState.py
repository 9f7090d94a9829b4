# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
"""pvpython: the representation's properties survive a state file.

  save: shows headsq as "Variance Occlusion Volume", checks that every
        property of the plugin starts at its C++ default (the XML's
        default_values, which TestVarianceOcclusionParaViewXML checks
        against the mapper), sets each to a value other than its default
        (variance_occlusion_paraview.NON_DEFAULTS), plus two isovalues and
        the isosurface blend mode, renders, and saves state.pvsm.
  load: in a fresh pvpython session (another process), loads state.pvsm
        and checks the representation type and every property read back.
Fails on any property missing, at its default after loading, or different.
"""
import os
import sys

import variance_occlusion_paraview as vop

pvs = vop.pvs
state = os.path.join(vop.OUT, "state.pvsm")
ISOVALUES = [500.0, 1150.0]
failures = []


def same(a, b):
    try:
        return abs(float(a) - float(b)) <= 1e-9 * max(1.0, abs(float(b)))
    except (TypeError, ValueError):
        return str(a) == str(b)


def numeric(display, name):
    return display.SMProxy.GetProperty(name).GetElement(0)


vop.load_plugin()
XML_DEFAULTS = vop.xml_defaults()
if sys.argv[1] == "save":
    reader, view, display, camera = vop.headsq_scene()
    for name, value in vop.NON_DEFAULTS.items():
        if name not in display.ListProperties():
            failures.append(name + " missing")
            continue
        default = XML_DEFAULTS[name]
        if not same(numeric(display, name), default):
            failures.append("%s starts at %s, not its default %s" % (name, numeric(display, name), default))
        if same(value, default):
            failures.append("%s: the test value %s is its default" % (name, value))
        display.SMProxy.GetProperty(name).SetElement(0, value)
    display.SMProxy.UpdateVTKObjects()
    display.IsosurfaceValues = ISOVALUES
    pvs.Render(view)
    pvs.SaveState(state)
    print("saved %d properties to %s" % (len(vop.NON_DEFAULTS), state))
else:
    pvs.LoadState(state, data_directory=vop.DATA, restrict_to_data_directory=True)
    view = pvs.GetActiveView() or pvs.GetRenderViews()[0]
    displays = [pvs.GetDisplayProperties(source, view) for source in pvs.GetSources().values()]
    display = displays[0]
    if display.Representation != "Variance Occlusion Volume":
        failures.append("representation is %s" % display.Representation)
    for name, value in vop.NON_DEFAULTS.items():
        if name not in display.ListProperties():
            failures.append(name + " missing after loading")
            continue
        got = numeric(display, name)
        print("%-46s %s" % (name, got))
        if not same(got, value):
            failures.append("%s reads %s, saved %s" % (name, got, value))
    if [float(v) for v in display.IsosurfaceValues] != ISOVALUES:
        failures.append("isovalues %s" % list(display.IsosurfaceValues))
    if display.BlendMode != "Isosurface":
        failures.append("blend mode %s" % display.BlendMode)
    pvs.Render(view)
    print("loaded %s: %d properties checked" % (state, len(vop.NON_DEFAULTS)))
if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("paraview state ok")
