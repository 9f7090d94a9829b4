#!/usr/bin/env bash
# Installs the Debian 12 packages this project needs, only those missing.
# Nothing else is downloaded: VTK, GLM and Mesa all come from Debian.
set -euo pipefail
packages=(build-essential cmake libvtk9-dev vtk9 python3-vtk9 python3-numpy
          libglm-dev xvfb xauth libgl1-mesa-dri clang-format)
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
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
