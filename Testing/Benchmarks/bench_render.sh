#!/usr/bin/env bash
# Rendering speed (issue 12): figures per second for a 10-second take at 1600x900 under a
# private Xvfb, against a baseline in the same run (mocap-index drawing the same take's strip
# with no OpenGL); then the editor's open time on a one-hour take and its scrub frame rate.
# Medians of RUNS runs. Results and the command: Testing/Benchmarks/Rendering.md.
#   Testing/Benchmarks/bench_render.sh [BUILD=build] [RUNS=3] [COPIES=20]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
runs=${2:-3}
copies=${3:-20}
work=$build/Testing/benchmarks/render
mkdir -p "$work/takes"
unset DISPLAY # the figures start their own Xvfb, as on a headless server
take10=$work/take10.bvh
[ -f "$take10" ] || "$build/bin/mocap-edit" Data/01_01.bvh "$take10" trim 0:1200 > /dev/null
for i in $(seq 1 "$copies"); do ln -sf "$(realpath "$take10")" "$work/takes/take$i.bvh"; done
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
python3 - "$build" "$work" "$runs" "$copies" <<'PY'
import os, statistics, subprocess, sys, time
build, work, runs, copies = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
takes = sorted(os.path.join(work, "takes", f) for f in os.listdir(os.path.join(work, "takes")))
def timed(cmd):
    t = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t
def median(cmd):
    return statistics.median(timed(cmd) for _ in range(runs))
fig = os.path.join(build, "bin", "mocap-figure")
one = median([fig, takes[0], "-o", os.path.join(work, "one.png")])
j1 = median([fig] + takes + ["-o", os.path.join(work, "out1/"), "-j", "1"])
j2 = median([fig] + takes + ["-o", os.path.join(work, "out2/"), "-j", "2"])
def strips():
    t0 = time.perf_counter()
    for t in takes:
        subprocess.run([os.path.join(build, "bin", "mocap-index"), t,
                        os.path.join(work, "strip.png"), "--width", "1330"], check=True)
    return time.perf_counter() - t0
base = statistics.median(strips() for _ in range(runs))
print(f"one figure (process, private Xvfb, read, draw, PNG): {one:.2f} s")
print(f"{copies} figures, 1 worker:  {j1:.2f} s = {copies / j1:.2f} figures/s per core")
print(f"{copies} figures, 2 workers: {j2:.2f} s = {copies / j2:.2f} figures/s")
print(f"baseline, {copies} x mocap-index strip (no OpenGL): {base:.2f} s = "
      f"{copies / base:.2f} strips/s; figure / strip time ratio {j1 / base:.2f}")
PY
big=$work/hour.bvh
[ -f "$work/hour.h5" ] || {
  python3 Testing/Benchmarks/make_big_bvh.py Data/01_01.bvh "$big" 432000
  "$build/bin/mocap-convert" "$big" "$work/hour.h5"
}
# The editor: open (window, the preview of a long .h5 take, the whole take read and editable;
# wall and CPU of the process) and scrub, on the hour take and on CMU 01_01.
for f in "$work/hour.h5" "$big" Data/01_01.bvh; do
  [ -f "$f" ] || continue
  for r in $(seq 1 "$runs"); do
    echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
    "$build/bin/mocap-editor" "$f" --quit --scrub 300 --size 1280x800 2> /dev/null
  done
done
