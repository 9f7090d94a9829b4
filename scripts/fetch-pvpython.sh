#!/usr/bin/env bash
# Extracts Debian's python3-paraview (pvpython, ParaView's Python modules and
# the wrapping hierarchy files of ParaView's VTK) into a folder of the build
# tree, without installing it: python3-paraview Conflicts with python3-vtk9,
# so installing it would remove libvtk9-dev and Debian's VTK 9.1 Python.
#
#   scripts/fetch-pvpython.sh DESTINATION
#
# DESTINATION/root then holds usr/bin/pvpython3.11 and
# usr/lib/python3/dist-packages. The .deb comes from `apt-get download`
# (no root needed) of the version that matches the installed paraview; where
# apt cannot download it, a copy of that exact version in apt's cache,
# /tmp or $PYTHON3_PARAVIEW_DEB is used. Nothing goes outside DESTINATION.
set -euo pipefail
dest="${1:?usage: fetch-pvpython.sh DESTINATION}"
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
if (cd "$dest" && apt-get download -qq "python3-paraview=$version" >/dev/null 2>&1); then
  deb="$dest/$file"
else
  for candidate in "${PYTHON3_PARAVIEW_DEB:-}" "/var/cache/apt/archives/$file" "/tmp/$file"; do
    if [ -n "$candidate" ] && [ -f "$candidate" ]; then
      deb="$candidate"
      break
    fi
  done
fi
if [ -z "$deb" ] || [ ! -f "$deb" ]; then
  echo "fetch-pvpython: cannot download python3-paraview $version (no network?);" \
    "set PYTHON3_PARAVIEW_DEB to a copy of $file" >&2
  exit 1
fi
rm -rf "$dest/root"
dpkg-deb -x "$deb" "$dest/root"
touch "$stamp"
echo "fetch-pvpython: python3-paraview $version extracted into $dest/root"
