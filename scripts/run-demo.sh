#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# Installs what is missing, builds, and runs the viewer on its built-in
# synthetic scene: it writes a PNG into the build folder and says where.
# Extra arguments go to the viewer (they win over the PNG path given here),
# e.g. --interactive, --shadows soft, or a volume file; --help lists them.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${BUILD_DIR:-build}"
./scripts/setup-debian.sh
./scripts/build.sh > /dev/null
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "$build/bin/vtkVarianceOcclusionViewer" \
  --output "$build/variance-occlusion-demo.png" "$@"
