#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# Installs the build tree BUILD into a temporary prefix, then builds and runs
# a downstream C++ program with find_package(VarianceOcclusion), runs the
# installed programs, and imports
# the Python package from the prefix with nothing but PYTHONPATH set (its
# extension finds the library through its RUNPATH).
set -euo pipefail
build="$1"
source_dir="$(cd "$(dirname "$0")" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
cmake -S "$source_dir" -B "$work/downstream" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release > "$work/configure.log" 2>&1 || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/downstream" > "$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
"$work/downstream/downstream"
# The installed programs run from the prefix with no environment set. grep
# reads all the help (no -q): one that stops at the first match can leave a
# long help writing into a closed pipe, which pipefail counts as a failure.
"$work/prefix/bin/vtkVarianceOcclusionViewer" --help | grep "Usage: " > /dev/null \
  && echo "viewer runs"
"$work/prefix/bin/vtkVarianceOcclusionFidelityReport" --help | grep "Usage: " > /dev/null \
  && echo "fidelity report runs"
package="$(find "$work/prefix" -name __init__.py -path "*vtkvarianceocclusion*" | head -n 1)"
if [ -n "$package" ]; then
  PYTHONPATH="$(dirname "$(dirname "$package")")" /usr/bin/python3 -c \
    "import vtkvarianceocclusion as vo; print(vo.vtkVarianceOcclusionVolumeMapper().GetClassName(), 'imported ok')"
fi
