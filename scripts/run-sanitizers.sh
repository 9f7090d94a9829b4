#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# Builds the project with AddressSanitizer and UndefinedBehaviorSanitizer into
# ./build-sanitize (or $SANITIZE_BUILD_DIR) and runs the C++ test suite there
# under a virtual X server. Any report fails the run. Leak checking stays on
# for the tests that draw nothing; rendering tests turn it off, since Mesa's
# driver keeps allocations until exit. The Python tests are left out: the
# interpreter is not instrumented, and so are the install and package tests, whose
# downstream program is not, and the ParaView plugin (not built here), which
# loads into ParaView's uninstrumented pvpython.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${SANITIZE_BUILD_DIR:-build-sanitize}"
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUILD_TESTING=ON \
  -DVARIANCE_OCCLUSION_WRAP_PYTHON=OFF -DVARIANCE_OCCLUSION_PARAVIEW_PLUGIN=OFF \
  -DPython3_EXECUTABLE=/usr/bin/python3 \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" > "$build.configure.log" 2>&1 \
  || { cat "$build.configure.log"; exit 1; }
cmake --build "$build" -j"$(nproc)"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
quiet="OcclusionMap(Reference|BadInput|Pipeline|Bimodal|HalfSpace|Anisotropic|Fuzz)|OcclusionReference|MomentBound|InputFuzz"
echo "== sanitizers: tests that draw nothing, with leak checking"
ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" \
  ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 900 -R "$quiet" -E "Python|Install|Package"
echo "== sanitizers: rendering tests, without leak checking"
ASAN_OPTIONS="detect_leaks=0:abort_on_error=1" xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
  ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 900 -E "$quiet|Python|Install|Package"
