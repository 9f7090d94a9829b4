#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main program on its
# built-in synthetic scene. Extra arguments go to the program.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup-debian.sh
./scripts/build.sh > /dev/null
xvfb-run -a -s "-screen 0 1280x1024x24" "${BUILD_DIR:-build}/bin/vtkVarianceOcclusionDemo" "$@"
