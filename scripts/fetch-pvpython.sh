#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# Extracts Debian's python3-paraview (pvpython, ParaView's Python modules and
# the wrapping hierarchy files of ParaView's VTK) into a folder of the build
# tree, without installing it: python3-paraview Conflicts with python3-vtk9,
# so installing it would remove libvtk9-dev and the system VTK's Python
# (Debian 12 and 13; unstable installs it).
#
#   scripts/fetch-pvpython.sh [--download] DESTINATION
#
# DESTINATION/root then holds usr/bin/pvpython3.* and
# usr/lib/python3/dist-packages. The .deb is the version that matches the
# installed paraview, from $PYTHON3_PARAVIEW_DEB, apt's cache (where
# scripts/setup-debian.sh downloads it) or /tmp; with --download, where none
# has it, from `apt-get download` (no root needed; CMake passes --download
# where VARIANCE_OCCLUSION_DOWNLOAD_PVPYTHON is on). Nothing goes outside
# DESTINATION.
set -euo pipefail
download=0
if [ "${1:-}" = --download ]; then
  download=1
  shift
fi
dest="${1:?usage: fetch-pvpython.sh [--download] DESTINATION}"
mkdir -p "$dest"
dest="$(cd "$dest" && pwd)"
version="$(dpkg-query -W -f='${Version}' paraview 2>/dev/null || true)"
if [ -z "$version" ]; then
  echo "fetch-pvpython: the paraview package is not installed" >&2
  exit 1
fi
stamp="$dest/root/.extracted-$version"
if [ -f "$stamp" ]; then
  exit 0
fi
file="python3-paraview_${version/*:/}_$(dpkg --print-architecture).deb"
deb=""
for candidate in "${PYTHON3_PARAVIEW_DEB:-}" "/var/cache/apt/archives/$file" "/tmp/$file"; do
  if [ -n "$candidate" ] && [ -f "$candidate" ]; then
    deb="$candidate"
    break
  fi
done
# Not in apt's cache (scripts/setup-debian.sh puts it there): download it if asked.
if [ -z "$deb" ] && [ "$download" = 1 ] &&
  (cd "$dest" && apt-get download -qq "python3-paraview=$version" > /dev/null 2>&1); then
  deb="$dest/$file"
fi
if [ -z "$deb" ] || [ ! -f "$deb" ]; then
  echo "fetch-pvpython: no $file in apt's cache (scripts/setup-debian.sh puts it there);" \
    "set PYTHON3_PARAVIEW_DEB to a copy, or configure with" \
    "-DVARIANCE_OCCLUSION_DOWNLOAD_PVPYTHON=ON to download it" >&2
  exit 1
fi
rm -rf "$dest/root"
dpkg-deb -x "$deb" "$dest/root"
touch "$stamp"
echo "fetch-pvpython: python3-paraview $version extracted into $dest/root"
