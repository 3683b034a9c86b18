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
xvfb=""
fifo="$(mktemp -u "${TMPDIR:-/tmp}/mocap-xvfb.XXXXXX")"
trap '[ -z "$xvfb" ] || kill "$xvfb" 2> /dev/null || true; rm -f "$fifo"' EXIT
start_xvfb() {
  rm -f "$fifo"
  mkfifo "$fifo"
  Xvfb -displayfd 5 -screen 0 1280x1024x24 -nolisten tcp 5> "$fifo" > "$output/xvfb.log" 2>&1 &
  xvfb=$!
  local display=""
  read -r -t 60 display < "$fifo" || true
  if [ -z "$display" ]; then
    echo "run-pvbatch.sh: Xvfb did not start (log: $output/xvfb.log)" >&2
    exit 1
  fi
  export DISPLAY=":$display"
}

# Seen once on a loaded machine: pvbatch aborts with "bad X server connection" on a server
# that had just said it was ready. That (and only that) is retried once, on a new server.
for attempt in 1 2; do
  start_xvfb
  status=0
  pvbatch --force-offscreen-rendering "$@" > >(tee "$output/pvbatch.log") 2>&1 || status=$?
  wait "$!" 2> /dev/null || true
  kill "$xvfb" 2> /dev/null || true
  wait "$xvfb" 2> /dev/null || true
  xvfb=""
  if [ "$status" -ne 134 ] || ! grep -q "bad X server connection" "$output/pvbatch.log"; then
    break
  fi
  echo "run-pvbatch.sh: pvbatch could not connect to Xvfb; once more on a new server" >&2
done
exit "$status"
