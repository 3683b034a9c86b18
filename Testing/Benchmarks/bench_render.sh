#!/usr/bin/env bash
# Rendering speed (issue 12): figures per second for a 10-second take at 1600x900 under a
# private Xvfb, against a baseline in the same run (mocap-index drawing the same take's strip
# with no OpenGL, and, when OLD is set, an older build's mocap-figure); then the editor's open
# time on a one-hour take and its scrub frame rate. Medians of RUNS runs. Results and the
# command: Testing/Benchmarks/Rendering.md.
#   [OLD=DIR] Testing/Benchmarks/bench_render.sh [BUILD=build] [RUNS=3] [COPIES=20] [figures]
# OLD: a copy of an older build's bin/ and lib/ (cp -a build/bin build/lib DIR/), run with
# LD_LIBRARY_PATH=DIR/lib. A fourth argument "figures" stops after the figure part.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
runs=${2:-3}
copies=${3:-20}
only=${4:-}
work=$build/Testing/benchmarks/render
mkdir -p "$work/takes"
unset DISPLAY # the figures start their own Xvfb, as on a headless server
take10=$work/take10.bvh
[ -f "$take10" ] || "$build/bin/mocap-edit" Data/01_01.bvh "$take10" trim 0:1200 > /dev/null
rm -f "$work"/takes/*.bvh
for i in $(seq 1 "$copies"); do ln -sf "$(realpath "$take10")" "$work/takes/take$i.bvh"; done
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
python3 - "$build" "$work" "$runs" "$copies" "${OLD:-}" <<'PY'
import os, resource, statistics, subprocess, sys, time
build, work, runs, copies, old = sys.argv[1:6]
runs, copies = int(runs), int(copies)
takes = sorted(os.path.join(work, "takes", f) for f in os.listdir(os.path.join(work, "takes")))
def timed(cmd, env=None):
    """Wall and CPU (user + system of the process and the children it waited for: the
    private Xvfb included) of one run."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                   env=env)
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
def load():
    return " ".join(open("/proc/loadavg").read().split()[:3])
builds = [("new", os.path.join(build, "bin"), None)]
if old:
    env = dict(os.environ, LD_LIBRARY_PATH=os.path.join(old, "lib"))
    builds.append(("old", os.path.join(old, "bin"), env))
results = {name: {"one": [], "j1": [], "j2": []} for name, _, _ in builds}
for r in range(runs):  # interleaved: new, old, new, old, ...
    print(f"run {r + 1}: load average {load()}", flush=True)
    for name, bindir, env in builds:
        fig = os.path.join(bindir, "mocap-figure")
        res = results[name]
        res["one"].append(timed([fig, takes[0], "-o", os.path.join(work, name + "-one.png")], env))
        res["j1"].append(timed([fig] + takes + ["-o", os.path.join(work, name + "-out1/"),
                                                "-j", "1"], env))
        res["j2"].append(timed([fig] + takes + ["-o", os.path.join(work, name + "-out2/"),
                                                "-j", "2"], env))
def med(values, k):
    return statistics.median(v[k] for v in values)
def strips():
    t0 = time.perf_counter()
    for t in takes:
        subprocess.run([os.path.join(build, "bin", "mocap-index"), t,
                        os.path.join(work, "strip.png"), "--width", "1330"], check=True)
    return time.perf_counter() - t0
base = statistics.median(strips() for _ in range(runs))
for name, _, _ in builds:
    res = results[name]
    one_w, one_c = med(res["one"], 0), med(res["one"], 1)
    w1, c1 = med(res["j1"], 0), med(res["j1"], 1)
    w2, c2 = med(res["j2"], 0), med(res["j2"], 1)
    print(f"[{name}] one figure (process, private Xvfb, read, draw, PNG): {one_w:.2f} s wall, "
          f"{one_c:.2f} s CPU")
    print(f"[{name}] {copies} figures, 1 worker: {w1:.2f} s wall, {c1:.2f} s CPU = "
          f"{copies / c1:.2f} figures/s per core (CPU; {copies / w1:.2f} by wall); runs (wall, "
          f"CPU): " + ", ".join(f"({w:.2f}, {c:.2f})" for w, c in res["j1"]))
    print(f"[{name}] {copies} figures, 2 workers: {w2:.2f} s wall = {copies / w2:.2f} figures/s, "
          f"{c2:.2f} s CPU")
    print(f"[{name}] per figure after the first: {(c1 - one_c) / max(1, copies - 1):.3f} s CPU")
if old:
    print(f"ratio old / new, CPU of {copies} figures in 1 worker: "
          f"{med(results['old']['j1'], 1) / med(results['new']['j1'], 1):.2f}")
print(f"baseline, {copies} x mocap-index strip (no OpenGL): {base:.2f} s = "
      f"{copies / base:.2f} strips/s; figure / strip wall ratio {med(results['new']['j1'], 0) / base:.2f}")
print(f"load average at the end: {load()}")
PY
[ "$only" = figures ] && exit 0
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
