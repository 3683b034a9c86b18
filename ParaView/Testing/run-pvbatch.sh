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
# A private X server on a random high display number: X servers of other processes on this
# machine may hold low numbers in the abstract socket namespace without a lock file visible
# here, and a client would then reach that server ("bad X server connection"); so neither
# xvfb-run -a nor Xvfb -displayfd (both start low) is used.
xvfb=""
trap '[ -z "$xvfb" ] || kill "$xvfb" 2> /dev/null || true' EXIT
start_xvfb() {
  local display=$((1000 + RANDOM % 20000))
  while [ -e "/tmp/.X$display-lock" ] || [ -e "/tmp/.X11-unix/X$display" ]; do
    display=$((display + 1))
  done
  Xvfb ":$display" -screen 0 1280x1024x24 -nolisten tcp > "$output/xvfb.log" 2>&1 &
  xvfb=$!
  for _ in $(seq 300); do
    [ -S "/tmp/.X11-unix/X$display" ] && break
    kill -0 "$xvfb" 2> /dev/null || break
    sleep 0.1
  done
  if [ ! -S "/tmp/.X11-unix/X$display" ]; then
    echo "run-pvbatch.sh: Xvfb :$display did not start (log: $output/xvfb.log)" >&2
    exit 1
  fi
  export DISPLAY=":$display"
}

# Should pvbatch still abort with "bad X server connection", that (and only that) is retried
# once, on another display number.
for attempt in 1 2; do
  start_xvfb
  status=0
  pvbatch --force-offscreen-rendering "$@" > "$output/pvbatch.log" 2>&1 || status=$?
  cat "$output/pvbatch.log"
  kill "$xvfb" 2> /dev/null || true
  wait "$xvfb" 2> /dev/null || true
  xvfb=""
  if [ "$status" -ne 134 ] || ! grep -q "bad X server connection" "$output/pvbatch.log"; then
    break
  fi
  echo "run-pvbatch.sh: pvbatch could not connect to Xvfb; once more on a new server" >&2
done
exit "$status"
