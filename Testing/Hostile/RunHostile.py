#!/usr/bin/env python3
"""Every program over every hostile file: mocap-make-hostile OUTDIR, then mocap-info (text and
--json) and mocap-convert (to .h5 and .csv) on each file it made. Each run must end by itself
within CPU_SECONDS of CPU time (and TIMEOUT seconds of wall time), under MEMORY bytes of
address space, with exit 0 (the file was fine) or 1 (a one-line message on stderr naming the
file); never a signal, never another status. A few files have a specific answer (issue 8),
checked below.

  RunHostile.py MAKE_HOSTILE OUTDIR   (MOCAP_BIN_DIR: the folder of the programs)

Failures that belong to another helper's open work are listed in KNOWN with the reason; they
are reported but do not fail the test (remove an entry once it is fixed: the test says so).
"""
import json
import os
import resource
import shutil
import signal
import subprocess
import sys
import time

# Bounded time is CPU time (RLIMIT_CPU, so a loaded machine does not fail a run that is merely
# slow to be scheduled); the wall-clock limit catches a run that waits forever (a named pipe).
CPU_SECONDS = 30
TIMEOUT = 180
MEMORY = 3 << 30

# path (relative to OUTDIR) -> why it is still expected to fail. Empty: the last entry (C3D
# ANALOG:USED 65535, issue 8 item 14) was fixed and removed; add one only with its reason.
KNOWN = {}


def limit():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY, MEMORY))
    resource.setrlimit(resource.RLIMIT_CPU, (CPU_SECONDS, CPU_SECONDS + 5))


def run(args):
    start = time.monotonic()
    try:
        p = subprocess.run(args, capture_output=True, timeout=TIMEOUT, preexec_fn=limit,
                           stdin=subprocess.DEVNULL)
        return p.returncode, p.stdout, p.stderr, time.monotonic() - start
    except subprocess.TimeoutExpired:
        return "timeout", b"", b"", TIMEOUT


def main():
    make, out = sys.argv[1], sys.argv[2]
    bindir = os.environ["MOCAP_BIN_DIR"]
    shutil.rmtree(out, ignore_errors=True)
    made = subprocess.run([make, out], capture_output=True)
    if made.returncode != 0:
        print(made.stderr.decode(errors="replace"))
        return 1
    listed = [line.split(b"\t")[0] for line in made.stdout.splitlines() if line]
    scratch = os.path.join(out, "_outputs")
    os.makedirs(scratch, exist_ok=True)
    failures, known_seen = [], []
    info = os.path.join(bindir, "mocap-info")
    convert = os.path.join(bindir, "mocap-convert")
    for relative in listed:
        if relative == b"HOSTILE.txt":
            continue
        key = relative.decode(errors="backslashreplace")
        if key in KNOWN:
            # run once, to see whether it is fixed, not four times into the timeout
            status, _, _, seconds = run([info, os.path.join(out.encode(), relative)])
            if status in (0, 1):
                print("KNOWN entry now passes, remove it:", key)
            else:
                known_seen.append("%s: %s (%.1f s)" % (key, KNOWN[key], seconds))
            continue
        path = os.path.join(out.encode(), relative)
        name = os.path.basename(relative)
        stem = os.path.splitext(name)[0][:200]
        runs = [
            [info, path],
            [info, "--json", path],
            [convert, path, os.path.join(scratch.encode(), stem + b".h5")],
            [convert, path, os.path.join(scratch.encode(), stem + b".csv")],
        ]
        for args in runs:
            status, stdout, stderr, seconds = run(args)
            shown = b" ".join(a if isinstance(a, bytes) else a.encode() for a in args)
            shown = shown.decode(errors="backslashreplace")
            problem = None
            if status == "timeout":
                problem = "did not end within %d s" % TIMEOUT
            elif status == -signal.SIGXCPU:
                problem = "used more than %d s of CPU" % CPU_SECONDS
            elif status < 0:
                problem = "killed by signal %d" % -status
            elif status not in (0, 1):
                problem = "exit %d" % status
            elif status == 1:
                lines = stderr.decode(errors="replace").strip().splitlines()
                if not lines or name.decode(errors="replace") not in lines[-1] and \
                        name not in stderr:
                    problem = "exit 1 without a message naming the file: %r" % stderr[-300:]
            elif "--json" in args:
                try:
                    json.loads(stdout)
                except ValueError as e:
                    problem = "--json printed no valid JSON: %s" % e
            if problem:
                key = relative.decode(errors="backslashreplace")
                entry = "%s: %s (%.1f s)" % (shown, problem, seconds)
                (known_seen if key in KNOWN else failures).append(entry)
    # Specific answers.
    def expect(condition, message):
        if not condition:
            failures.append(message)

    latin = os.path.join(out.encode(), b"names/caf\xe9-latin1.bvh")
    status, stdout, stderr, _ = run([info, "--json", latin])
    expect(status == 0, "mocap-info --json on a Latin-1 file name: exit %s %r" % (status, stderr))
    if status == 0:
        doc = json.loads(stdout)
        expect(doc["file"].endswith("caf\\xE9-latin1.bvh"),
               "the Latin-1 byte is escaped as \\xE9: %r" % doc["file"])
    status, stdout, stderr, _ = run([info, "--json",
                                     os.path.join(out, "bvh/latin1-joint-name.bvh")])
    names = [j["name"] for j in json.loads(stdout)["joints"]] if status == 0 else []
    expect("Kn\\xE9\\xE9" in names,
           "mocap-info --json escapes a Latin-1 joint name: exit %s %r %r" %
           (status, stderr, names))
    status, stdout, stderr, _ = run([info, "--json", os.path.join(out, "h5/multi-take.h5")])
    expect(status == 0 and json.loads(stdout).get("takes") == ["first", "second", "third"],
           "mocap-info lists the takes of a multi-take .h5: %r" % stdout[:300])
    status, stdout, _, _ = run([info, os.path.join(out, "h5/multi-take.h5")])
    expect(b"takes            3: first, second, third" in stdout,
           "mocap-info (text) lists the takes: %r" % stdout[:300])
    long_in = [p for p in listed if p.startswith(b"names/nnnn")][0]
    long_out = os.path.join(scratch.encode(), b"o" * 246 + b".csv")  # a 250-byte name
    status, _, stderr, _ = run([convert, os.path.join(out.encode(), long_in), long_out])
    expect(status == 0 and os.path.exists(long_out),
           "a 250-byte output name is writable: exit %s %r" % (status, stderr))
    left = [n for n in os.listdir(scratch) if n.startswith(".mocap-tmp-")]
    expect(not left, "temporaries left behind: %r" % left)

    for entry in known_seen:
        print("known (open elsewhere):", entry)
    for entry in failures:
        print("FAIL:", entry)
    print("%d files, %d runs each; %d failures, %d known" %
          (len(listed) - 1, 4, len(failures), len(known_seen)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
