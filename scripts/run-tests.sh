#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# Installs what is missing, builds, and runs every test under a virtual X
# server (Mesa llvmpipe renders; Debian's VTK draws only through X).
# Arguments go to ctest, e.g. -R DropIn.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup-debian.sh
./scripts/build.sh
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
  ctest --test-dir "${BUILD_DIR:-build}" --output-on-failure -j"$(nproc)" --timeout 900 "$@"
