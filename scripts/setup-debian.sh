#!/usr/bin/env bash
# Installs the Debian 12 packages this project needs, only those missing.
# Nothing else is downloaded: VTK, GLM and Mesa all come from Debian.
# paraview and paraview-dev (the plugin's ParaView 5.11) install next to
# libvtk9-dev only without their recommends: those pull python3-paraview,
# which Conflicts with python3-vtk9 and so removes libvtk9-dev. pvpython is
# extracted from python3-paraview into the build tree instead
# (scripts/fetch-pvpython.sh), never installed.
set -euo pipefail
packages=(build-essential cmake libvtk9-dev vtk9 python3-vtk9 python3-numpy
          libglm-dev xvfb xauth libgl1-mesa-dri clang-format
          paraview paraview-dev)
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
$sudo apt-get update -qq
# Refuse any plan that removes a package (python3-paraview would take
# libvtk9-dev and python3-vtk9 with it).
if apt-get -s install --no-install-recommends "${missing[@]}" | grep -q '^Remv '; then
  echo "setup: installing ${missing[*]} would remove packages; refusing:" >&2
  apt-get -s install --no-install-recommends "${missing[@]}" | grep '^Remv ' >&2
  exit 1
fi
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
