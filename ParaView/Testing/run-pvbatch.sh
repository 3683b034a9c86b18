#!/usr/bin/env bash
# Runs one plugin test script in pvbatch under Xvfb. Run inside the ParaView chroot (the ctest
# tests of ParaView/Testing/CMakeLists.txt call it through ParaView/chroot/run-in-chroot.sh).
#
# Usage: run-pvbatch.sh PLUGIN_BUILD_DIR OUTPUT_DIR SCRIPT.py [ARG]...
# Exit 77 (skip) when the plugin is not built, unless MOCAP_REQUIRE_PARAVIEW=1 (CI), when that
# is a failure.
set -euo pipefail
source_dir="$(cd "$(dirname "$0")/../.." && pwd)"
plugin_build="$1" output="$2"
shift 2
plugin="$plugin_build/lib/paraview-plugins/MocapVTK/MocapVTK.so"
if [ ! -f "$plugin" ]; then
  echo "the ParaView plugin is not built ($plugin): cmake --build build --target paraview-plugin"
  [ "${MOCAP_REQUIRE_PARAVIEW:-0}" = 1 ] && exit 1
  exit 77
fi
mkdir -p "$output"
export MOCAP_PARAVIEW_PLUGIN="$plugin" MOCAP_SOURCE_DIR="$source_dir" MOCAP_TEST_OUTPUT="$output"
export PYTHONPATH="$source_dir/ParaView/Testing/Python${PYTHONPATH:+:$PYTHONPATH}"
export LD_LIBRARY_PATH="$plugin_build/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
# A private X server: Xvfb picks a free display itself (-displayfd), which xvfb-run -a cannot
# do reliably when other X servers of the machine are not visible in this chroot's /tmp.
fifo="$(mktemp -u "${TMPDIR:-/tmp}/mocap-xvfb.XXXXXX")"
mkfifo "$fifo"
Xvfb -displayfd 5 -screen 0 1280x1024x24 -nolisten tcp 5> "$fifo" > "$output/xvfb.log" 2>&1 &
xvfb=$!
trap 'kill "$xvfb" 2> /dev/null || true; rm -f "$fifo"' EXIT
display=""
read -r -t 60 display < "$fifo" || true
if [ -z "$display" ]; then
  echo "run-pvbatch.sh: Xvfb did not start (log: $output/xvfb.log)" >&2
  exit 1
fi
export DISPLAY=":$display"
status=0
pvbatch --force-offscreen-rendering "$@" || status=$?
exit "$status"
