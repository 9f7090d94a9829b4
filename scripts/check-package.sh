#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# Builds the Debian package of a build tree with CPack (nothing is
# installed) and checks what it holds and what it depends on. A stage of
# .ci/run, on each Debian suite, after the test command built the tree.
#   scripts/check-package.sh [BUILD]     (default: $BUILD_DIR, else build)
set -euo pipefail
build="$(cd "${1:-${BUILD_DIR:-build}}" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
(cd "$build" && cpack -G DEB -B "$work" > "$work/cpack.log" 2>&1) || { cat "$work/cpack.log"; exit 1; }
deb="$(find "$work" -maxdepth 1 -name '*.deb' | head -n 1)"
[ -n "$deb" ] || { echo "no .deb made"; cat "$work/cpack.log"; exit 1; }
contents="$(dpkg-deb -c "$deb")"
depends="$(dpkg-deb -f "$deb" Depends)"
missing=0
for wanted in libvtkRenderingVarianceOcclusion.so libvtkFiltersVarianceOcclusion.so \
  libvtkTestingVarianceOcclusion.so VarianceOcclusionConfig.cmake \
  VarianceOcclusionFilters-targets.cmake vtkVarianceOcclusionABINamespace.h \
  bin/vtkVarianceOcclusionViewer bin/vtkVarianceOcclusionFidelityReport \
  vtkvarianceocclusion/__init__.py vtkVarianceOcclusionVolumeMapper.h \
  doc/variance-occlusion/copyright; do
  if ! grep -q "$wanted" <<< "$contents"; then
    echo "the package lacks $wanted"
    missing=1
  fi
done
# The Debian package of the VTK library this build linked (libvtk9.1 on
# Debian 12, libvtk9.3t64 on 13, libvtk9.6 on unstable).
library="$(find "$build" -name 'libvtkRenderingVarianceOcclusion.so*' -type f | head -n 1)"
common="$(ldd "$library" | sed -n 's/.*=> \(.*libvtkCommonCore[^ ]*\) .*/\1/p' | head -n 1)"
vtk_package="$(dpkg-query -S "$(readlink -f "$common")" 2> /dev/null | head -n 1 | cut -d: -f1)"
[ -n "$vtk_package" ] || { echo "no Debian package holds $common, the VTK library linked"; exit 1; }
for wanted in "$vtk_package" python3-vtk9; do
  if ! grep -q "$wanted" <<< "$depends"; then
    echo "the package does not depend on $wanted (Depends: $depends)"
    missing=1
  fi
done
# What "apt install ./the.deb" would do on this machine, simulated (no root
# needed, nothing installed): apt must resolve every dependency from the
# Debian archive and install the package.
if command -v apt-get > /dev/null; then
  simulation="$(apt-get -s install --no-install-recommends "$deb" 2>&1)" || {
    echo "apt cannot install the package:"; echo "$simulation"; missing=1; }
  if ! grep -q "^Inst variance-occlusion" <<< "$simulation"; then
    echo "apt's simulated install does not install the package:"; echo "$simulation"
    missing=1
  fi
fi
[ "$missing" -eq 0 ] && echo "package ok: $(basename "$deb"), Depends: $depends; apt resolves it"
