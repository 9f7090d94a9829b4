#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# Runs one of the plugin's tests: TEST.py under pvpython (installed, or
# extracted into the build tree where it cannot be installed), then, for
# the render test, its oracle under Debian's python3 and the system VTK.
#   run-pvpython-test.sh Render|State|Distributed|Server|GUI
# Environment (set by the main build's ctest): VO_PARAVIEW_ENV (the plugin
# build's variance-occlusion-paraview.env), VO_DATA, VO_OUT, VO_BASELINE,
# VO_VTK_PYTHONPATH, VO_VTK_LIBDIR, VO_PARAVIEW_NOT_BUILT (why the plugin
# was not built, where it was not). Exits 125 (ctest's skip) where the
# plugin, pvpython or the data are missing (Distributed and Server: pvbatch,
# pvserver, mpirun or xvfb-run).
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
test="${1:?usage: run-pvpython-test.sh Render|State|Distributed|Server|GUI}"
skip() { echo "SKIP: $*"; exit 125; }
[ -f "${VO_PARAVIEW_ENV:-}" ] ||
  skip "the ParaView plugin is not built: $(cat "${VO_PARAVIEW_NOT_BUILT:-/dev/null}" 2> /dev/null || echo "its build failed")"
plugin="$(sed -n 's/^plugin=//p' "$VO_PARAVIEW_ENV")"
root="$(sed -n 's/^python3_paraview=//p' "$VO_PARAVIEW_ENV")"
pvpython="$(ls "$root"/usr/bin/pvpython3* 2>/dev/null | head -n 1)"
[ -f "$plugin" ] || skip "no plugin at $plugin"
[ -x "$pvpython" ] || skip "no pvpython under $root (python3-paraview)"
echo "ParaView $(sed -n 's/^paraview_version=//p' "$VO_PARAVIEW_ENV"), pvpython $pvpython"
[ "$test" = Distributed ] || [ "$test" = Server ] || [ -f "$VO_DATA/headsq.mha" ] || skip "no $VO_DATA/headsq.mha"
rm -rf "$VO_OUT" && mkdir -p "$VO_OUT"
export VO_PLUGIN="$plugin" VO_PYTHON3_PARAVIEW="$root" VO_OUT VO_DATA
# pvpython gets an Xvfb of its own where xvfb-run is there, started with
# -noreset: by default an X server resets when its last client
# disconnects, and refuses connections while it resets. pvpython (ParaView's
# OpenGL capability check) disconnects and connects again at start-up, and
# on a loaded machine the reset lasted long enough for that connection to
# fail: "bad X server connection" about 3 s in, twice in fresh-clone CI runs
# and 3 times of 3 with another ctest run rendering beside it, none of 2
# with -noreset. That failure, before any of the test's code runs, still
# gets one retry (said in the log); any other failure fails.
pvpython_display=$((400 + $$ % 200))
xvfb_server="-screen 0 1280x1024x24 -noreset"
run_pvpython_once() {
  if command -v xvfb-run > /dev/null; then
    PYTHONPATH="$root/usr/lib/python3/dist-packages:$here" \
      xvfb-run -a -n "$pvpython_display" -e "$VO_OUT/xvfb-$$.log" -s "$xvfb_server" \
      "$pvpython" --force-offscreen-rendering "$@"
  else
    PYTHONPATH="$root/usr/lib/python3/dist-packages:$here" \
      "$pvpython" --force-offscreen-rendering "$@"
  fi
}
run_pvpython() {
  local log="$VO_OUT/pvpython-$$.log" status
  run_pvpython_once "$@" 2>&1 | tee "$log"
  status=${PIPESTATUS[0]}
  if [ "$status" -ne 0 ] && grep -q "bad X server connection" "$log"; then
    echo "pvpython could not open its X display at start-up: retrying once"
    sleep 2
    run_pvpython_once "$@" 2>&1 | tee "$log"
    status=${PIPESTATUS[0]}
  fi
  return "$status"
}
# mpirun -np NP pvbatch SCRIPT ARGS... on an Xvfb of its own (from display
# number DISPLAY on; a display two runs raced for hung ordered compositing),
# with --disable-xdisplay-test; OpenMPI as root needs the two flags. The
# output goes to LOG; the exit status is pvbatch's (124: the timeout).
run_pvbatch() {
  local np="$1" display="$2" log="$3"
  shift 3
  PYTHONPATH="$root/usr/lib/python3/dist-packages" timeout 400 \
    xvfb-run -a -n "$display" -s "$xvfb_server" \
    "$mpirun" --allow-run-as-root --oversubscribe -np "$np" \
    "$pvbatch" --disable-xdisplay-test "$script" "$@" > "$log" 2>&1
}
case "$test" in
  GUI)
    # The paraview GUI itself, three runs on an Xvfb of its own: the
    # panel shows the plugin's groups for its representation only.
    command -v paraview > /dev/null || skip "no paraview GUI"
    command -v Xvfb > /dev/null || skip "no Xvfb"
    version="$(sed -n 's/^paraview_version=//p' "$VO_PARAVIEW_ENV")"
    paraview --version 2>&1 | grep -q "version $version" ||
      skip "the paraview GUI is not ParaView $version, the plugin's"
    /usr/bin/python3 "$here/paraview-gui-check.py" "$VO_OUT"
    ;;
  Render)
    run_pvpython "$here/TestVarianceOcclusionParaViewRender.py" || exit 1
    PYTHONPATH="$VO_VTK_PYTHONPATH" LD_LIBRARY_PATH="$VO_VTK_LIBDIR" \
      /usr/bin/python3 "$here/compare-render.py" "$VO_OUT" "$VO_DATA" "$VO_BASELINE"
    ;;
  State)
    # Two processes: the state is written by one session and read by a
    # fresh one.
    run_pvpython "$here/TestVarianceOcclusionParaViewState.py" save || exit 1
    run_pvpython "$here/TestVarianceOcclusionParaViewState.py" load
    ;;
  Distributed)
    # mpirun -np 2 pvbatch against -np 1 on the same camera (the Wavelet,
    # split among the ranks).
    pvbatch="$(command -v pvbatch)" || skip "no pvbatch"
    mpirun="$(command -v mpirun)" || skip "no mpirun"
    command -v xvfb-run > /dev/null || skip "no xvfb-run"
    script="$here/TestVarianceOcclusionParaViewDistributed.py"
    display=$((200 + $$ % 500))
    for np in 1 2; do
      run_pvbatch "$np" "$display" "$VO_OUT/np$np.log" render "np$np"
      status=$?
      cat "$VO_OUT/np$np.log"
      [ "$status" -eq 0 ] && [ -f "$VO_OUT/np$np-hard.png" ] || { echo "FAILED: np=$np"; exit 1; }
      grep -q "ERROR" "$VO_OUT/np$np.log" && { echo "FAILED: errors at np=$np"; exit 1; }
      display=$((display + 1))
    done
    # A .mha is read on rank 0 only: a clear message, and the run ends.
    if [ -f "$VO_DATA/headsq.mha" ]; then
      run_pvbatch 2 "$display" "$VO_OUT/one-rank.log" one-rank "$VO_DATA/headsq.mha"
      [ "$?" -eq 0 ] && [ -f "$VO_OUT/one-rank.png" ] ||
        { cat "$VO_OUT/one-rank.log"; echo "FAILED: a .mha on one rank at np=2"; exit 1; }
      grep -q "held by some ranks only" "$VO_OUT/one-rank.log" ||
        { cat "$VO_OUT/one-rank.log"; echo "FAILED: no message for data on one rank"; exit 1; }
      echo "a .mha on rank 0 only: the run ended, with the message"
    fi
    PYTHONPATH="$VO_VTK_PYTHONPATH" LD_LIBRARY_PATH="$VO_VTK_LIBDIR" \
      /usr/bin/python3 "$script" compare "$VO_OUT/np1" "$VO_OUT/np2"
    ;;
  Server)
    # mpirun -np 2 pvserver with a pvpython client against pvbatch -np 1,
    # the same scene and camera as Distributed. The server gets an Xvfb of
    # its own and a port from this process's id; it ends when its client
    # disconnects (and at the latest by timeout).
    pvbatch="$(command -v pvbatch)" || skip "no pvbatch"
    pvserver="$(command -v pvserver)" || skip "no pvserver"
    mpirun="$(command -v mpirun)" || skip "no mpirun"
    command -v xvfb-run > /dev/null || skip "no xvfb-run"
    script="$here/TestVarianceOcclusionParaViewDistributed.py"
    display=$((700 + $$ % 200))
    run_pvbatch 1 "$display" "$VO_OUT/np1.log" render np1
    [ -f "$VO_OUT/np1-hard.png" ] || { cat "$VO_OUT/np1.log"; echo "FAILED: pvbatch np=1"; exit 1; }
    port=$((20000 + $$ % 20000))
    timeout 400 xvfb-run -a -n "$((display + 1))" -s "$xvfb_server" \
      "$mpirun" --allow-run-as-root --oversubscribe -np 2 \
      "$pvserver" --disable-xdisplay-test --force-offscreen-rendering --server-port="$port" \
      > "$VO_OUT/server.log" 2>&1 &
    server=$!
    for _ in $(seq 120); do
      grep -q "Accepting connection" "$VO_OUT/server.log" && break
      kill -0 "$server" 2> /dev/null || break
      sleep 0.5
    done
    grep -q "Accepting connection" "$VO_OUT/server.log" ||
      { kill "$server" 2> /dev/null; cat "$VO_OUT/server.log"; echo "FAILED: no pvserver"; exit 1; }
    PYTHONPATH="$root/usr/lib/python3/dist-packages:$here" timeout 400 \
      xvfb-run -a -n "$((display + 2))" -s "$xvfb_server" \
      "$pvpython" --force-offscreen-rendering "$script" client localhost "$port" server \
      2>&1 | tee "$VO_OUT/client.log"
    client=${PIPESTATUS[0]}
    # The server ends when its client disconnects; one whose client failed
    # to connect would wait for another: give it a minute.
    for _ in $(seq 120); do
      kill -0 "$server" 2> /dev/null || break
      sleep 0.5
    done
    kill "$server" 2> /dev/null
    wait "$server"
    cat "$VO_OUT/server.log"
    [ "$client" -eq 0 ] && [ -f "$VO_OUT/server-hard.png" ] || { echo "FAILED: client"; exit 1; }
    grep -q '"ranks": 2' "$VO_OUT/server.json" || { echo "FAILED: the server has not 2 ranks"; exit 1; }
    PYTHONPATH="$VO_VTK_PYTHONPATH" LD_LIBRARY_PATH="$VO_VTK_LIBDIR" \
      /usr/bin/python3 "$script" compare "$VO_OUT/np1" "$VO_OUT/server"
    ;;
  *) echo "unknown test $test"; exit 2 ;;
esac
