#!/usr/bin/env python3
"""The take-database benchmark (Testing/Benchmarks/Database.md has the latest figures).

Makes N takes by cutting and varying real takes (Data/01_01.bvh, and the corpus's
test_mocapbank.bvh when MOCAP_DATA_DIR is set): a random start and length, every 1st, 2nd or
4th frame (120, 60 or 30 Hz) and a shifted root position. Then times, with the programs in
BIN: `mocap-db add` of all of them (split into reading the sources and the database's own
work), a feature query (median of several runs), a similarity search against the brute-force
DTW (medians; the rankings must be equal), and `mocap-db batch ... index` on 1, 2 and 4 ranks.

    python3 Testing/Benchmarks/bench_database.py build/bin /tmp/dbbench [N]

With --query-only in place of N, only the query part runs, on the database WORK/db made by an
earlier run (its index is rewritten first by tagging and untagging a take, so that it is the
current program's), and a query's instruction count is measured with callgrind when valgrind is
installed (steady on a loaded machine, unlike times).
"""
import json
import os
import random
import re
import resource
import shutil
import statistics
import subprocess
import sys
import time

BIN, WORK = sys.argv[1], sys.argv[2]
QUERY_ONLY = len(sys.argv) > 3 and sys.argv[3] == "--query-only"
N = int(sys.argv[3]) if len(sys.argv) > 3 and not QUERY_ONLY else 1000
HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def load(path):
    with open(path) as f:
        lines = f.read().splitlines()
    motion = lines.index("MOTION")
    frame_time = float(lines[motion + 2].split(":")[1])
    return lines[:motion + 1], frame_time, [l for l in lines[motion + 3:] if l.strip()]


def make_takes(folder):
    sources = [os.path.join(SOURCE, "Data", "01_01.bvh")]
    corpus = os.environ.get("MOCAP_DATA_DIR", "")
    extra = os.path.join(corpus, "bvh-python", "test_mocapbank.bvh")
    if corpus and os.path.exists(extra):
        sources.append(extra)
    loaded = [load(s) for s in sources]
    rnd = random.Random(13)
    os.makedirs(folder, exist_ok=True)
    sizes = 0
    for i in range(N):
        header, frame_time, frames = loaded[i % len(loaded)]
        step = rnd.choice([1, 2, 4]) if frame_time < 0.02 else 1
        count = rnd.randint(120, 600)
        span = min(len(frames), count * step)
        first = rnd.randint(0, len(frames) - span)
        shift = rnd.uniform(-50, 50)
        out = []
        for line in frames[first:first + span:step]:
            values = line.split()
            values[0] = "%.4f" % (float(values[0]) + shift)
            out.append(" ".join(values))
        path = os.path.join(folder, "take%04d.bvh" % i)
        with open(path, "w") as f:
            f.write("\n".join(header + ["Frames: %d" % len(out),
                                        "Frame Time: %.7f" % (frame_time * step)] + out) + "\n")
        sizes += os.path.getsize(path)
    return sizes


CPU = []  # user + system seconds of the last timed command (the machine is shared)


def timed(cmd):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    r = subprocess.run(cmd, capture_output=True, text=True, env=ENV)
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    CPU.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
    return wall, r


def bench_query(mocapdb, db):
    expr = "duration > 5 and frame_rate >= 60 and RightKnee.max > 5"
    takes = len(json.loads(subprocess.run([mocapdb, "list", db, "--json"], check=True,
                                          capture_output=True, text=True).stdout))
    # The full program's start (VTK, HDF5 and MPI libraries, no takes): a query of an empty
    # database (it has no index, so mocap-db hands the query to mocap-db-full).
    empty = os.path.join(WORK, "empty-db")
    shutil.rmtree(empty, ignore_errors=True)
    subprocess.run([mocapdb, "create", empty], check=True, capture_output=True)
    starts, start_cpu = [], []
    for _ in range(7):
        starts.append(timed([mocapdb, "query", empty, expr, "--json"])[0])
        start_cpu.append(CPU[-1])
    # With the query index (what the program does), then with the catalog (index moved away).
    walls, cpus, inner, inner_cpu, outputs = [], [], [], [], set()
    for _ in range(7):
        seconds, r = timed([mocapdb, "query", db, expr, "--json", "--stats"])
        walls.append(seconds)
        cpus.append(CPU[-1])
        m = re.search(r"query index read and select ([0-9.e-]+) s \(CPU ([0-9.e-]+) s\), "
                      r"(\d+) matched", r.stderr)
        inner.append(float(m.group(1)))
        inner_cpu.append(float(m.group(2)))
        matched = int(m.group(3))
        outputs.add(r.stdout)
    index = os.path.join(db, "mocapdb.index")
    os.rename(index, index + ".away")
    cwalls, ccpus, selects, reads = [], [], [], []
    for _ in range(7):
        seconds, r = timed([mocapdb, "query", db, expr, "--json", "--stats"])
        cwalls.append(seconds)
        ccpus.append(CPU[-1])
        m = re.search(r"catalog read ([0-9.e-]+) s, select ([0-9.e-]+) s, (\d+) matched", r.stderr)
        reads.append(float(m.group(1)))
        selects.append(float(m.group(2)))
        outputs.add(r.stdout)
    os.rename(index + ".away", index)
    ms = lambda v: 1e3 * statistics.median(v)
    print("query '%s': %d of %d matched; medians of 7 (load average %.1f):" % (
        expr, matched, takes, os.getloadavg()[0]))
    print("  query index: read + select %.1f ms wall, %.1f ms CPU in the program; whole "
          "program %.1f ms wall, %.1f ms CPU" % (ms(inner), ms(inner_cpu), ms(walls), ms(cpus)))
    print("  catalog (index moved away): catalog read %.1f ms, select %.2f ms; whole program "
          "%.1f ms wall, %.1f ms CPU" % (ms(reads), ms(selects), ms(cwalls), ms(ccpus)))
    print("  the full program's start (a query of an empty database): %.1f ms wall, %.1f ms CPU; "
          "same output both ways: %s; index %.2f MB, catalog %.2f MB" % (
              ms(starts), ms(start_cpu), len(outputs) == 1, os.path.getsize(index) / 1e6,
              os.path.getsize(os.path.join(db, "mocapdb.msgpack")) / 1e6))

    if shutil.which("valgrind"):
        counts = []
        for args in (["query", empty, expr, "--json"], ["query", db, expr, "--json"]):
            r = subprocess.run(["valgrind", "--trace-children=yes", "--tool=callgrind",
                                "--callgrind-out-file=/dev/null", mocapdb] + args,
                               capture_output=True, text=True, env=ENV)
            counts.append(int(re.search(r"refs: +([0-9,]+)", r.stderr).group(1).replace(",", "")))
        print("  instructions (callgrind, whole program): the full program's start (empty "
              "database) %.1f M; the query of %d takes through the index %.1f M" % (
                  counts[0] / 1e6, takes, counts[1] / 1e6))


def main():
    if QUERY_ONLY:
        mocapdb, db = os.path.join(BIN, "mocap-db"), os.path.join(WORK, "db")
        first = json.loads(subprocess.run([mocapdb, "list", db, "--json"], check=True,
                                          capture_output=True, text=True).stdout)[0]["name"]
        for extra in ([], ["--remove"]):
            subprocess.run([mocapdb, "tag", db, first, "bench-probe"] + extra, check=True,
                           capture_output=True)
        bench_query(mocapdb, db)
        return
    shutil.rmtree(WORK, ignore_errors=True)
    takes, db = os.path.join(WORK, "takes"), os.path.join(WORK, "db")
    size = make_takes(takes)
    print("%d takes, %.1f MB of BVH" % (N, size / 1e6))
    mocapdb = os.path.join(BIN, "mocap-db")

    # One process, then one worker per core (the default): the same records and files.
    serial_db = os.path.join(WORK, "db-serial")
    seconds, r = timed([mocapdb, "add", serial_db, takes, "--stats", "--jobs", "1"])
    print("add --jobs 1: %.1f s (%.1f takes/s), CPU %.1f s, load average %.1f; %s" % (
        seconds, N / seconds, CPU[-1], os.getloadavg()[0], r.stderr.strip()))
    seconds, r = timed([mocapdb, "add", db, takes, "--stats"])
    print("add (one worker per core, %d cores): %.1f s (%.1f takes/s), CPU %.1f s, load average "
          "%.1f; %s" % (os.cpu_count(), seconds, N / seconds, CPU[-1], os.getloadavg()[0],
                        r.stderr.strip()))
    shutil.rmtree(serial_db, ignore_errors=True)
    print("  take files: %.1f MB for %.1f MB of BVH" % (
        sum(os.path.getsize(os.path.join(db, "takes", f))
            for f in os.listdir(os.path.join(db, "takes"))) / 1e6, size / 1e6))

    bench_query(mocapdb, db)
    clip = os.path.join(takes, "take0007.bvh")
    with open(clip) as f:
        clip_rate = 1.0 / float(re.search(r"Frame Time: *([0-9.]+)", f.read()).group(1))
    fast, slow = [], []
    for _ in range(3):
        _, r = timed([mocapdb, "similar", db, clip, "--frames", "30:89", "--json", "--stats"])
        fast.append(float(re.search(r"; ([0-9.e-]+) s", r.stderr).group(1)))
        pruned, fast_stats = json.loads(r.stdout), r.stderr.strip()
        _, r = timed([mocapdb, "similar", db, clip, "--frames", "30:89", "--json", "--stats",
                      "--brute-force"])
        slow.append(float(re.search(r"; ([0-9.e-]+) s", r.stderr).group(1)))
        brute = json.loads(r.stdout)
    print("similar (60-frame clip of take0007, top 10): pruned %.3f s, brute force %.3f s "
          "(medians of 3): %.1fx; same ranking: %s; first: %s %d:%d" % (
              statistics.median(fast), statistics.median(slow),
              statistics.median(slow) / statistics.median(fast), pruned == brute,
              pruned[0]["name"], pruned[0]["first_frame"], pruned[0]["last_frame"]))
    source = [i for i, m in enumerate(pruned) if m["name"] == "take0007"]
    print("  clip at %.0f Hz; its source take0007 ranks %s (distance %s); the first's distance "
          "%.3g (the 1,000 takes are cut from 2 recordings, so other takes hold the same motion)"
          % (clip_rate, source[0] + 1 if source else "below 10",
             "%.3g" % pruned[source[0]]["distance"] if source else "-", pruned[0]["distance"]))
    print("  " + fast_stats)

    reference = None
    for ranks in (1, 2, 4):
        out = os.path.join(WORK, "index-%d" % ranks)
        cmd = [mocapdb, "batch", db, "index", out]
        if ranks > 1:
            cmd = ["mpirun", "--oversubscribe", "-np", str(ranks)] + cmd
        seconds, r = timed(cmd)
        with open(os.path.join(out, "batch.json"), "rb") as f:
            report = f.read()
        same = reference is None or report == reference
        reference = reference or report
        print("batch index, %d rank(s): %.1f s (%.1f takes/s), exit %d, report identical to "
              "1 rank: %s, load average %.1f" % (ranks, seconds, N / seconds, r.returncode, same,
                                                 os.getloadavg()[0]))


if __name__ == "__main__":
    main()
