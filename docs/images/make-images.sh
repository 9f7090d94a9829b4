#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# Makes the README's pictures with the viewer: for the synthetic scene and
# each scan in ../shared/data, three views side by side: Phong only, with
# ambient occlusion, and with occlusion plus soft shadows. Scans that are
# missing are skipped. Run after a build (BUILD_DIR, default build).
set -euo pipefail
cd "$(dirname "$0")/../.."
viewer="${BUILD_DIR:-build}/bin/vtkVarianceOcclusionViewer"
data=../shared/data
out=docs/images
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# triptych NAME VIEWER-ARGS...: NAME.png, 3 x 400 wide.
triptych() {
  local name="$1"
  shift
  local views=("--no-occlusion" "" "--shadows soft")
  local files=()
  for i in 0 1 2; do
    # shellcheck disable=SC2086 # the view's options are words
    xvfb-run -a -s "-screen 0 1280x1024x24" "$viewer" "$@" ${views[$i]} \
      --size 400,400 --frames 2 --output "$work/$name-$i.png" | grep -E "^time|^isovalue"
    files+=("$work/$name-$i.png")
  done
  /usr/bin/python3 - "$out/$name.png" "${files[@]}" <<'PY'
import sys
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkFiltersCore import vtkImageAppend
append = vtkImageAppend()
append.SetAppendAxis(0)
for name in sys.argv[2:]:
    reader = vtkPNGReader()
    reader.SetFileName(name)
    reader.Update()
    append.AddInputData(reader.GetOutput())
writer = vtkPNGWriter()
writer.SetInputConnection(append.GetOutputPort())
writer.SetFileName(sys.argv[1])
writer.Write()
PY
  echo "wrote $out/$name.png"
}

triptych synthetic-scene
# Isovalues from the data README; the bunny's out-of-view ring (>= 60000,
# with a noisy edge) is masked; the bunny's and headsq's z axes point down.
if [ -f "$data/engine.mha" ]; then triptych engine "$data/engine.mha" --isovalue 80; fi
if [ -f "$data/bunny.mha" ]; then
  triptych bunny "$data/bunny.mha" --isovalue 1500 --mask-above 2500 --roll 180 --elevation -30
fi
if [ -f "$data/foot.mha" ]; then triptych foot "$data/foot.mha" --isovalue 120 --zoom 1.5; fi
if [ -f "$data/headsq.mha" ]; then
  triptych headsq "$data/headsq.mha" --isovalue 500 --levels 3 --roll 180 --azimuth 160 \
    --elevation 20
fi
