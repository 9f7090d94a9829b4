#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# Fuzzes the map builder and the programs' input path for as long as asked:
#   ./scripts/fuzz.sh [ITERATIONS] [SEED]
# (default 100000 iterations of each from seed 1) on the build in ./build (or
# $BUILD_DIR). A failure prints the seed (map) or leaves the mutated file in
# build/fuzz (input): add it to Testing/Data/Fuzz.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${BUILD_DIR:-build}"
iterations="${1:-100000}"
seed="${2:-1}"
VARIANCE_OCCLUSION_FUZZ_ITERATIONS="$iterations" VARIANCE_OCCLUSION_FUZZ_SEED="$seed" \
  "$build/bin/vtkVarianceOcclusionMapCxxTests" TestVarianceOcclusionMapFuzz | tail -n 3
"$build/bin/vtkVarianceOcclusionInputFuzz" "$build/fuzz" "$iterations" "$seed" \
  Testing/Data/Fuzz/input-corpus 2>/dev/null | tail -n 1
