#!/usr/bin/env bash
# Runs one of the plugin's tests: TEST.py under the extracted pvpython, then,
# for the render test, its oracle under Debian's python3 and VTK 9.1.
#   run-pvpython-test.sh Render|State
# Environment (set by the main build's ctest): VO_PARAVIEW_ENV (the plugin
# build's variance-occlusion-paraview.env), VO_DATA, VO_OUT, VO_BASELINE,
# VO_VTK91_PYTHONPATH, VO_VTK91_LIBDIR. Exits 125 (ctest's skip) where the
# plugin, pvpython or the data are missing.
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
test="${1:?usage: run-pvpython-test.sh Render|State}"
skip() { echo "SKIP: $*"; exit 125; }
[ -f "${VO_PARAVIEW_ENV:-}" ] || skip "the ParaView plugin is not built (no ParaView 5.11 development package?)"
plugin="$(sed -n 's/^plugin=//p' "$VO_PARAVIEW_ENV")"
root="$(sed -n 's/^python3_paraview=//p' "$VO_PARAVIEW_ENV")"
pvpython="$(ls "$root"/usr/bin/pvpython3* 2>/dev/null | head -n 1)"
[ -f "$plugin" ] || skip "no plugin at $plugin"
[ -x "$pvpython" ] || skip "no extracted pvpython under $root"
[ -f "$VO_DATA/headsq.mha" ] || skip "no $VO_DATA/headsq.mha"
rm -rf "$VO_OUT" && mkdir -p "$VO_OUT"
export VO_PLUGIN="$plugin" VO_PYTHON3_PARAVIEW="$root" VO_OUT VO_DATA
run_pvpython() {
  PYTHONPATH="$root/usr/lib/python3/dist-packages:$here" \
    "$pvpython" --force-offscreen-rendering "$@"
}
case "$test" in
  Render)
    run_pvpython "$here/TestVarianceOcclusionParaViewRender.py" || exit 1
    PYTHONPATH="$VO_VTK91_PYTHONPATH" LD_LIBRARY_PATH="$VO_VTK91_LIBDIR" \
      /usr/bin/python3 "$here/compare-render.py" "$VO_OUT" "$VO_DATA" "$VO_BASELINE"
    ;;
  State)
    # Two processes: the state is written by one session and read by a
    # fresh one.
    run_pvpython "$here/TestVarianceOcclusionParaViewState.py" save || exit 1
    run_pvpython "$here/TestVarianceOcclusionParaViewState.py" load
    ;;
  *) echo "unknown test $test"; exit 2 ;;
esac
