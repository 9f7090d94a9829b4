#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# Installs the Debian packages this project needs, only those missing, on
# Debian 12, 13 or unstable. Nothing is built: VTK, ParaView, GLM and Mesa
# all come from the suite's own packages, whatever their versions.
#
# pvpython is in python3-paraview. Where that package would remove others
# (Debian 12 and 13: it Conflicts with python3-vtk9, on which libvtk9-dev
# depends), it is not installed: its .deb is only downloaded into apt's
# cache, and the build extracts it into the build tree
# (scripts/fetch-pvpython.sh). Where it installs cleanly (unstable, whose
# ParaView is built on the system VTK), it is installed.
set -euo pipefail
packages=(build-essential cmake file libvtk9-dev vtk9 python3-vtk9 python3-numpy
          libglm-dev xvfb xauth libgl1-mesa-dri clang-format
          paraview paraview-dev openmpi-bin)
installed() {
  dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"
}
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
updated=false
update() {
  if ! $updated; then
    $sudo apt-get update -qq
    updated=true
  fi
}
# Refuses any plan that removes a package.
install() {
  if apt-get -s install --no-install-recommends "$@" | grep -q '^Remv '; then
    echo "setup: installing $* would remove packages; refusing:" >&2
    apt-get -s install --no-install-recommends "$@" | grep '^Remv ' >&2
    exit 1
  fi
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "$@"
}

missing=()
for p in "${packages[@]}"; do
  installed "$p" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  update
  install "${missing[@]}"
fi

if ! installed python3-paraview; then
  update
  if apt-get -s install --no-install-recommends python3-paraview | grep -q '^Remv '; then
    version="$(dpkg-query -W -f='${Version}' paraview)"
    file="python3-paraview_${version/*:/}_$(dpkg --print-architecture).deb"
    if [ ! -f "/var/cache/apt/archives/$file" ]; then
      echo "setup: python3-paraview would remove python3-vtk9; downloading it for extraction only"
      (cd /var/cache/apt/archives &&
        $sudo apt-get download -qq -o APT::Sandbox::User=root "python3-paraview=$version")
    fi
  else
    echo "setup: installing python3-paraview"
    install python3-paraview
  fi
fi
echo "setup: all packages present"
