# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
"""/usr/bin/python3 (the system VTK): the plugin's XML against the C++ mapper.

Needs no ParaView. For every property of
ParaView/Plugin/Representation/VarianceOcclusionRepresentation.xml
(VarianceOcclusion + a mapper parameter's name):
  - the parameter exists on the mapper or its vtkVarianceOcclusionParameters,
    and its C++ default equals the XML's default_values;
  - a range domain's bounds are the setter's clamps (below min reads min,
    above max reads max);
  - an enumeration's values are all accepted and kept;
  - it has documentation and is in exactly one PropertyGroup;
  - every group shows only while the representation is selected (a
    visibility decorator on Representation);
and every parameter with a setter on vtkVarianceOcclusionParameters (and
the mapper's OutputMode, MapBuildMode and composite precomputation switches) has a property, so that a new
parameter cannot be forgotten by the plugin.
"""
import os
import sys
import xml.etree.ElementTree as ET

import vtkvarianceocclusion as vo

here = os.path.dirname(os.path.abspath(__file__))
tree = ET.parse(os.path.join(here, "..", "Plugin", "Representation",
                             "VarianceOcclusionRepresentation.xml"))
PREFIX = "VarianceOcclusion"
failures = []
props = {e.get("name"): e for e in tree.iter()
         if e.tag.endswith("VectorProperty") and e.get("name", "").startswith(PREFIX)}
grouped = {}
for group in tree.iter("PropertyGroup"):
    for p in group.iter("Property"):
        grouped.setdefault(p.get("name"), []).append(group.get("label"))


def target(parameter):
    mapper = vo.vtkVarianceOcclusionVolumeMapper()
    if hasattr(mapper.GetOcclusionParameters(), "Set" + parameter):
        return mapper.GetOcclusionParameters()
    if hasattr(mapper, "Set" + parameter):
        return mapper
    return None


for name, e in props.items():
    parameter = name[len(PREFIX):]
    obj = target(parameter)
    if obj is None:
        failures.append("%s: no parameter %s in C++" % (name, parameter))
        continue
    get, set_ = getattr(obj, "Get" + parameter), getattr(obj, "Set" + parameter)
    default = float(e.get("default_values"))
    if abs(float(get()) - default) > 1e-12 * max(1.0, abs(default)):
        failures.append("%s: XML default %g, C++ %g" % (name, default, float(get())))
    if e.get("command") != "Set" + name:
        failures.append("%s: command %s" % (name, e.get("command")))
    if e.find("Documentation") is None or not e.find("Documentation").text.strip():
        failures.append(name + ": no documentation")
    if len(grouped.get(name, [])) != 1:
        failures.append("%s: in groups %s" % (name, grouped.get(name)))
    integer = e.tag.startswith("Int")
    cast = int if integer else float
    for domain in e:
        if domain.tag.endswith("RangeDomain"):
            if domain.get("min") is not None:
                low = cast(domain.get("min"))
                set_(low - 1)
                if float(get()) != float(low):
                    failures.append("%s: below min %s reads %s" % (name, low, get()))
            if domain.get("max") is not None:
                high = cast(domain.get("max"))
                set_(high + 1)
                if float(get()) != float(high):
                    failures.append("%s: above max %s reads %s" % (name, high, get()))
        if domain.tag == "EnumerationDomain":
            values = [int(x.get("value")) for x in domain.iter("Entry")]
            for v in values:
                set_(v)
                if int(get()) != v:
                    failures.append("%s: value %d reads %s" % (name, v, get()))
            set_(max(values) + 1)
            if int(get()) != max(values):
                failures.append("%s: more than the enumeration has reads %s" % (name, get()))
    set_(cast(default))
    print("%-46s default %-8g ok" % (name, default))

for group in tree.iter("PropertyGroup"):
    keyed = [d for d in group.iter("PropertyWidgetDecorator")
             if d.get("mode") == "visibility" and d.get("property") == "Representation"
             and d.get("value") == "Variance Occlusion Volume"]
    if len(keyed) != 1:
        failures.append("group %s: shown under every representation" % group.get("label"))

parameters = vo.vtkVarianceOcclusionParameters()
expected = sorted({m[3:] for m in dir(parameters)
                   if m.startswith("Set") and hasattr(parameters, "Get" + m[3:])}
                  | {"OutputMode", "MapBuildMode", "PrecomputeCompositeOcclusion",
                     "PrecomputeCompositeShadows", "CompositeLightVolumeLevel",
                     "CompositeDimLightVolumeLevel"})
# Setters of the form SetXToY are shortcuts of SetX, and the debug/global
# flags of vtkObject are not parameters.
expected = [p for p in expected
            if p not in ("Debug", "GlobalWarningDisplay", "ReferenceCount", "ObjectName")
            and not any(p.startswith(q + "To") for q in expected)]
missing = [p for p in expected if PREFIX + p not in props]
for p in missing:
    failures.append("C++ parameter %s has no property %s%s" % (p, PREFIX, p))
print("%d properties, %d C++ parameters" % (len(props), len(expected)))
if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("paraview xml ok")
