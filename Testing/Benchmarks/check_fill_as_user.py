#!/usr/bin/python3
"""What the issue-10 owner says they will check, done as a user would: from the programs and
the files only, with h5py and numpy (no project code; SciPy is not a Debian package this
project installs, so the cubic spline is solved here with numpy).

For every take of the corpus it can read (or the ones given with --take):
* skeleton takes (BVH) go to `.h5` with `mocap-convert`; gaps are hidden by setting `Valid` to 0
  with h5py; marker takes (C3D, TRC) go to `.trc` and gaps are hidden by blanking the fields;
  the same marker gaps are also hidden through `.h5` (made from that TRC) with `Valid` 0, and
  the two routes must give the same fill;
* `mocap-fill` (Auto, and --method spline) fills them, and every other method (Bezier with
  alpha auto, 5 and fit, linear, PCHIP, rigid, PCA) must fill them too, with the same checks; the filled samples are compared with the
  hidden truth and with a not-a-knot cubic spline solved here (dense numpy system on the second
  derivatives, through the joint's measured samples, 60 each side of the gap);
* `Valid`: hidden samples 2, every other flag as it was; measured samples bit for bit;
* segment lengths (skeletons): every filled sample of a joint with a parent at the median
  length of its segment over the frames where both ends are measured, to 1e-9 relative (the
  spline solved here gets the same restoration before it is compared);
* the paper's Bezier (alpha 5 and 10, and alpha = auto on a parabola) on a take made for it;
* TRC blanks written the ways a user may (empty, spaces, NaN, one coordinate, a short row);
* joint limits: an elbow bent backwards in a BVH is brought back to its limit by
  `mocap-fill --limits default`, the other frames untouched, the segment lengths kept.

Usage (from the source folder, after a build):
  /usr/bin/python3 Testing/Benchmarks/check_fill_as_user.py --bin build/bin \
      --data /work/shared/data [--gaps 10] [--seed 2026] [--take FILE ...] [--keep DIR]
Prints one line per check and a table of RMSEs; exit 0 when every hard check passes, 1 when
one fails. The accuracy figures (Auto against the spline) are reported with the issue's
targets but are not hard checks: a handful of gaps per take is not the benchmark.
"""
import argparse
import csv
import os
import shutil
import subprocess
import sys
import tempfile

import h5py
import numpy as np

FAILURES = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what, flush=True)
    if not ok:
        FAILURES.append(what)
    return ok


def run(bindir, prog, *args, expect=0):
    r = subprocess.run([os.path.join(bindir, prog)] + [str(a) for a in args],
                       capture_output=True, text=True, timeout=900)
    if r.returncode != expect:
        raise RuntimeError("%s %s: exit %d (expected %d)\n%s%s" % (
            prog, " ".join(map(str, args)), r.returncode, expect, r.stdout, r.stderr))
    return r


# ----------------------------------------------------------------------------- files

def read_table(path):
    """The sensor-table CSV mocap-convert writes: (names, positions F x J x 3 with NaN where
    missing, orientations F x J x 4 or None)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    head = next(i for i, r in enumerate(rows) if r[:2] == ["frame", "time"])
    cols = rows[head][2:]
    names = [c[:-2] for c in cols if c.endswith(".x")]
    data = np.array([[float(v) if v.strip() else np.nan for v in r[2:]]
                     for r in rows[head + 1:] if r], dtype=float).reshape(-1, len(cols))
    j = len(names)
    pos = data[:, :3 * j].reshape(-1, j, 3)
    quat = data[:, 3 * j:7 * j].reshape(-1, j, 4) if len(cols) >= 7 * j else None
    return names, pos, quat


def h5_take(f):
    return f["takes"][list(f["takes"].keys())[0]]


def h5_array(ds):
    """A dataset's values, decoding the decimal encoding of HDF5Schema.md."""
    a = ds[...]
    if ds.attrs.get("encoding", b"") in (b"decimal", "decimal"):
        s = np.cumsum(a.astype(np.int64), axis=0)
        k = np.asarray(ds.attrs["decimal_exponents"]).reshape(1, -1)
        out = (s // 2).astype(float) / (10.0 ** k)
        out[s == 1] = -0.0
        return out
    return a


def h5_units(path):
    with h5py.File(path, "r") as f:
        fd = h5_take(f)["field_data"]
        u = np.asarray(fd["Units"][...]).reshape(-1)[0] if "Units" in fd else b""
    u = u.decode() if isinstance(u, bytes) else str(u)
    return u or "file units"


def read_h5(path):
    """(positions F x J x 3, Valid F x J, JointParents J or None, names)."""
    with h5py.File(path, "r") as f:
        t = h5_take(f)
        frames, joints = int(t.attrs["frames"]), int(t.attrs["joints"])
        pts = h5_array(t["points"])
        if pts.shape[0] == 0:
            raise RuntimeError(path + ": points are derived (a BVH take as read); no positions")
        valid = h5_array(t["point_data/Valid"]).reshape(frames, joints)
        parents = None
        if "JointParents" in t["field_data"]:
            parents = np.asarray(h5_array(t["field_data/JointParents"])).reshape(-1)
        names = [n.decode() if isinstance(n, bytes) else str(n)
                 for n in np.asarray(t["field_data/JointNames"][...]).reshape(-1)]
        return pts.reshape(frames, joints, 3), valid, parents, names


def hide_in_h5(source, target, gaps):
    shutil.copyfile(source, target)
    with h5py.File(target, "r+") as f:
        t = h5_take(f)
        joints = int(t.attrs["joints"])
        ds = t["point_data/Valid"]
        v = ds[...]
        for j, first, last in gaps:
            v[first * joints + j:(last + 1) * joints + j:joints] = 0
        ds[...] = v


def blank_in_trc(source, target, gaps):
    """Copy a TRC with the fields of (joint index, first, last) blank."""
    with open(source, newline="") as f:
        text = f.read()
    eol = "\r\n" if "\r\n" in text else "\n"
    lines = text.split(eol)
    head = next(i for i, line in enumerate(lines) if line.startswith("Frame#"))
    row = -1
    by_row = {}
    for j, first, last in gaps:
        for k in range(first, last + 1):
            by_row.setdefault(k, []).append(j)
    for i in range(head + 2, len(lines)):
        if not lines[i].strip():
            continue
        row += 1
        if row in by_row:
            fields = lines[i].split("\t")
            for j in by_row[row]:
                fields[2 + 3 * j:5 + 3 * j] = ["", "", ""]
            lines[i] = "\t".join(fields)
    with open(target, "w", newline="") as f:
        f.write(eol.join(lines))


# ----------------------------------------------------------------------------- references

def not_a_knot(x, y, at):
    """Not-a-knot cubic spline through (x, y) (y: n x 3) evaluated at `at`: the second
    derivatives M solve the usual continuity rows plus, at both ends, a continuous third
    derivative across the second knot (dense solve; n is ~120)."""
    n = len(x)
    h = np.diff(x)
    a = np.zeros((n, n))
    b = np.zeros((n, y.shape[1]))
    for i in range(1, n - 1):
        a[i, i - 1:i + 2] = h[i - 1], 2 * (h[i - 1] + h[i]), h[i]
        b[i] = 6 * ((y[i + 1] - y[i]) / h[i] - (y[i] - y[i - 1]) / h[i - 1])
    if n >= 4:
        a[0, :3] = h[1], -(h[0] + h[1]), h[0]
        a[-1, -3:] = h[-1], -(h[-2] + h[-1]), h[-2]
    else:  # natural ends for very short data
        a[0, 0] = a[-1, -1] = 1
    m = np.linalg.solve(a, b)
    out = []
    for v in at:
        i = min(max(int(np.searchsorted(x, v, side="right")) - 1, 0), n - 2)
        hi, u, w = h[i], v - x[i], x[i + 1] - v
        out.append(m[i] * w ** 3 / (6 * hi) + m[i + 1] * u ** 3 / (6 * hi)
                   + (y[i] / hi - m[i] * hi / 6) * w + (y[i + 1] / hi - m[i + 1] * hi / 6) * u)
    return np.array(out)


def own_spline(pos, measured, j, first, last, side=60):
    before = np.nonzero(measured[:first, j])[0][-side:]
    after = np.nonzero(measured[last + 1:, j])[0][:side] + last + 1
    x = np.concatenate([before, after]).astype(float)
    return not_a_knot(x, pos[x.astype(int), j], np.arange(first, last + 1, dtype=float))


def bezier(p0prev, p0, p3, p3next, a0, a3, t):
    p1, p2 = p0 + a0 * (p0 - p0prev), p3 + a3 * (p3 - p3next)
    t = np.asarray(t).reshape(-1, 1)
    return (1 - t) ** 3 * p0 + 3 * (1 - t) ** 2 * t * p1 + 3 * (1 - t) * t ** 2 * p2 + t ** 3 * p3


# ----------------------------------------------------------------------------- hiding

def choose_gaps(measured, length, count, rng, taken, roots_ok=True, parents=None):
    """Up to `count` gaps of `length` frames at random joints and places where the joint is
    measured from 2 frames before to 2 after, apart from each other and from the take's own
    gaps. `taken`: F x J bool of frames already used (updated)."""
    frames, joints = measured.shape
    gaps, tries = [], 0
    while len(gaps) < count and tries < 4000:
        tries += 1
        j = int(rng.integers(joints))
        if not roots_ok and parents is not None and parents[j] < 0:
            continue
        if frames < length + 10:
            break
        first = int(rng.integers(3, frames - length - 3))
        lo, hi = first - 3, first + length + 3
        if not measured[lo:hi, j].all() or taken[lo:hi, j].any():
            continue
        taken[lo - 5 if lo >= 5 else 0:hi + 5, j] = True
        gaps.append((j, first, first + length - 1))
    return gaps


def segment_lengths(pos, valid, hid, parents):
    """Per joint with a parent: the median |child - parent| over frames where both ends are
    measured and not hidden (the length the fill restores); NaN elsewhere."""
    lengths = np.full(len(parents), np.nan)
    for j, p in enumerate(parents):
        if p < 0:
            continue
        both = (valid[:, j] >= 1) & (valid[:, p] >= 1) & ~hid[:, j] & ~hid[:, p]
        if both.any():
            lengths[j] = np.median(np.linalg.norm(pos[both, j] - pos[both, p], axis=1))
    return lengths


def hidden_mask(shape, gaps):
    hid = np.zeros(shape, bool)
    for j, first, last in gaps:
        hid[first:last + 1, j] = True
    return hid


def rmse(errors):
    e = np.concatenate([x.reshape(-1, 3) for x in errors]) if errors else np.zeros((0, 3))
    return float(np.sqrt((e ** 2).sum(1).mean())) if len(e) else float("nan")


# ----------------------------------------------------------------------------- checks

OTHER_METHODS = [("bezier", "auto"), ("bezier", "5"), ("bezier", "fit"), ("linear", None),
                 ("pchip", None), ("rigid", None), ("pca", None)]


def other_methods(ctx, label, hidden, gaps, pos, valid, parents):
    """Every other method (and alpha) fills every hidden sample of the take, no method refuses
    it, and the Valid, bit-for-bit and length checks hold for each."""
    for method, alpha in OTHER_METHODS:
        fill_and_check(ctx, label, None, hidden, gaps, pos, valid, parents, method, alpha)


def fill_and_check(ctx, label, source, hidden, gaps, pos, valid, parents, method="auto",
                   alpha=None):
    """Run mocap-fill on `hidden` (a .h5 or .trc with the gaps hidden), write .h5, check Valid,
    bit-for-bit measured samples, lengths; return (filled positions, output Valid)."""
    if alpha is not None:
        method_label = "%s alpha=%s" % (method, alpha)
        extra = ["--alpha", alpha]
    else:
        method_label, extra = method, []
    out = os.path.join(ctx.tmp, "%s-%s.h5" % (label, method_label.replace(" ", "-")))
    report = out + ".csv"
    run(ctx.bin, "mocap-fill", hidden, out, "--method", method, "--report", report, *extra)
    method = method_label
    fpos, fvalid, _, _ = read_h5(out)
    hid = hidden_mask(valid.shape, gaps)
    ok_hidden = (fvalid[hid] == 2).all()
    others = ~hid
    ok_other = ((fvalid[others] == valid[others]) | ((valid[others] == 0) & (fvalid[others] == 2))
                ).all()
    meas = (valid >= 1) & ~hid
    same = np.array_equal(fpos[meas].view(np.uint64), pos[meas].view(np.uint64))
    check(ok_hidden and ok_other, "%s %s: Valid 2 on all %d hidden samples, other flags as they "
          "were (%d of the take's own gaps filled)" % (label, method, int(hid.sum()),
                                                       int(((valid == 0) & (fvalid == 2)).sum())))
    check(same, "%s %s: the %d measured samples are unchanged bit for bit" % (
        label, method, int(meas.sum())))
    with open(report) as f:
        rows = list(csv.DictReader(f))
    check(len(rows) >= len(gaps), "%s %s: report lists %d gaps (%d hidden)" % (
        label, method, len(rows), len(gaps)))
    if parents is not None and (parents >= 0).any():
        worst = 0.0
        lengths = segment_lengths(pos, valid, hid, parents)
        for j, p in enumerate(parents):
            length = lengths[j]
            filled = (fvalid[:, j] == 2)
            if p < 0 or not length > 0 or not filled.any():
                continue
            got = np.linalg.norm(fpos[filled, j] - fpos[filled, p], axis=1)
            worst = max(worst, float(np.max(np.abs(got - length)) / length))
        check(worst <= 1e-9, "%s %s: segment lengths of filled samples, worst relative error "
              "%.2g (<= 1e-9)" % (label, method, worst))
    return fpos, fvalid


def accuracy(ctx, label, gaps, truth, measured, fpos_auto, fpos_spline, unit, lengths=None,
             parents=None):
    """Per gap length: RMSE of Auto, of mocap-fill's spline, of the spline solved here. On a
    skeleton the spline solved here gets the segment length restored as Interpolation.md says
    (the filled child moved along parent -> child to the median length; the parent as filled)."""
    by_len = {}
    for j, first, last in gaps:
        ref = own_spline(truth, measured, j, first, last)
        if parents is not None and parents[j] >= 0 and lengths[j] >= 0:
            par = fpos_spline[first:last + 1, parents[j]]
            d = ref - par  # a zero-length segment puts the child on its parent
            ref = par + (lengths[j] * d / np.linalg.norm(d, axis=1, keepdims=True)
                         if lengths[j] > 0 else 0 * d)
        d = by_len.setdefault(last - first + 1, {"auto": [], "spline": [], "own": [],
                                                 "agree": 0.0})
        t = truth[first:last + 1, j]
        d["auto"].append(fpos_auto[first:last + 1, j] - t)
        d["spline"].append(fpos_spline[first:last + 1, j] - t)
        d["own"].append(ref - t)
        scale = max(1.0, float(np.abs(t).max()))
        d["agree"] = max(d["agree"], float(np.abs(fpos_spline[first:last + 1, j] - ref).max())
                         / scale)
    for length, d in sorted(by_len.items()):
        a, s, o = rmse(d["auto"]), rmse(d["spline"]), rmse(d["own"])
        target = 1.1 if length <= 10 else (0.35 if length >= 40 else None)
        ratio = a / o if o > 0 else float("nan")
        ctx.table.append((label, length, len(d["auto"]), unit, a, s, o, ratio, target))
        check(d["agree"] <= 1e-7, "%s %d frames: mocap-fill's spline = the spline solved here "
              "(worst %.1e relative)" % (label, length, d["agree"]))


def gaps_of_every_length(ctx, label, valid):
    """(measured mask, the gaps of every length of ctx.lengths), said so when there is none."""
    measured = valid >= 1
    taken = np.zeros(measured.shape, bool)
    gaps = []
    for length in ctx.lengths:
        gaps += choose_gaps(measured, length, ctx.gaps, ctx.rng, taken)
    if not gaps:
        print("skip  %s: no room for gaps (%d frames)" % (label, valid.shape[0]))
    return measured, gaps


def skeleton_take(ctx, path):
    label = os.path.basename(path)
    h5 = os.path.join(ctx.tmp, label + ".h5")
    table = os.path.join(ctx.tmp, label + ".csv")
    run(ctx.bin, "mocap-convert", path, h5)
    run(ctx.bin, "mocap-convert", h5, table)
    _, truth, _ = read_table(table)
    with h5py.File(h5, "r") as f:
        t = h5_take(f)
        frames, joints = int(t.attrs["frames"]), int(t.attrs["joints"])
        valid = t["point_data/Valid"][...].reshape(frames, joints)
        parents = np.asarray(h5_array(t["field_data/JointParents"])).reshape(-1)
    measured, gaps = gaps_of_every_length(ctx, label, valid)
    if not gaps:
        return
    hidden = os.path.join(ctx.tmp, label + "-hidden.h5")
    hide_in_h5(h5, hidden, gaps)
    fa, _ = fill_and_check(ctx, label + " (h5 Valid 0)", path, hidden, gaps, truth, valid,
                           parents, "auto")
    fs, _ = fill_and_check(ctx, label + " (h5 Valid 0)", path, hidden, gaps, truth, valid,
                           parents, "spline")
    other_methods(ctx, label + " (h5 Valid 0)", hidden, gaps, truth, valid, parents)
    lengths = segment_lengths(truth, valid, hidden_mask(valid.shape, gaps), parents)
    accuracy(ctx, label, gaps, truth, measured, fa, fs, h5_units(h5), lengths, parents)


def marker_take(ctx, path):
    label = os.path.basename(path)
    trc = os.path.join(ctx.tmp, label + ".trc")
    run(ctx.bin, "mocap-convert", path, trc)
    h5 = os.path.join(ctx.tmp, label + ".h5")
    run(ctx.bin, "mocap-convert", trc, h5)
    truth, valid, _, _ = read_h5(h5)
    measured, gaps = gaps_of_every_length(ctx, label, valid)
    if not gaps:
        return
    blank = os.path.join(ctx.tmp, label + "-blank.trc")
    blank_in_trc(trc, blank, gaps)
    hidden = os.path.join(ctx.tmp, label + "-hidden.h5")
    hide_in_h5(h5, hidden, gaps)
    fa, va = fill_and_check(ctx, label + " (TRC blank)", path, blank, gaps, truth, valid, None)
    fs, _ = fill_and_check(ctx, label + " (TRC blank)", path, blank, gaps, truth, valid, None,
                           "spline")
    ha, hv = fill_and_check(ctx, label + " (h5 Valid 0)", path, hidden, gaps, truth, valid, None)
    other_methods(ctx, label + " (TRC blank)", blank, gaps, truth, valid, None)
    diff = float(np.nanmax(np.abs(np.where(va[..., None] >= 1, fa - ha, 0.0))))
    check(diff == 0 and np.array_equal(va, hv), "%s: TRC blank fields and h5 Valid 0 give the "
          "same fill (max difference %.3g)" % (label, diff))
    # TRC in, TRC out: the written numbers are the filled ones.
    out_trc = os.path.join(ctx.tmp, label + "-filled.trc")
    run(ctx.bin, "mocap-fill", blank, out_trc)
    back = os.path.join(ctx.tmp, label + "-filled-back.h5")
    run(ctx.bin, "mocap-convert", out_trc, back)
    tp, tv, _, _ = read_h5(back)
    have = tv >= 1
    d2 = float(np.max(np.abs(np.where(have[..., None], tp - fa, 0.0))))
    check(np.array_equal(have, va >= 1) and d2 == 0, "%s: the filled TRC holds the filled "
          "values (max difference %.3g)" % (label, d2))
    accuracy(ctx, label, gaps, truth, measured, fa, fs, h5_units(h5))


def paper_formula(ctx):
    """A TRC made for it: marker A on a circle, B moving along a line as a parabola."""
    frames = 100
    f = np.arange(frames, dtype=float)
    a = np.stack([300 * np.cos(f / 12), 300 * np.sin(f / 12), 50 + f], axis=1)
    b = np.outer(f * f / 10, [1 / 3, 2 / 3, 2 / 3]) + [10, 20, 30]
    c = np.stack([f, -f, 0 * f + 7], axis=1)
    path = os.path.join(ctx.tmp, "made.trc")
    with open(path, "w") as out:
        out.write("PathFileType\t4\t(X/Y/Z)\tmade.trc\n")
        out.write("DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\t"
                  "OrigDataStartFrame\tOrigNumFrames\n")
        out.write("100\t100\t%d\t3\tmm\t100\t1\t%d\n" % (frames, frames))
        out.write("Frame#\tTime\tA\t\t\tB\t\t\tC\t\t\n")
        out.write("\t\tX1\tY1\tZ1\tX2\tY2\tZ2\tX3\tY3\tZ3\n\n")
        for k in range(frames):
            out.write("%d\t%r\t%s\n" % (k + 1, k / 100, "\t".join(
                repr(float(v)) for v in np.concatenate([a[k], b[k], c[k]]))))
    s, e = 39, 50  # A and B hidden at 40..49
    blank = os.path.join(ctx.tmp, "made-blank.trc")
    blank_in_trc(path, blank, [(0, s + 1, e - 1), (1, s + 1, e - 1)])
    t = (np.arange(s + 1, e) - s) / (e - s)
    for alpha in (5, 10):
        out = os.path.join(ctx.tmp, "made-bezier-%d.h5" % alpha)
        run(ctx.bin, "mocap-fill", blank, out, "--method", "bezier", "--alpha", alpha)
        got, _, _, _ = read_h5(out)
        want = bezier(a[s - 1], a[s], a[e], a[e + 1], alpha, alpha, t)
        err = float(np.abs(got[s + 1:e, 0] - want).max())
        check(err <= 1e-9, "paper's Bezier alpha=%d on a circle, 10-frame gap: worst difference "
              "from the formula %.2g mm" % (alpha, err))
    out = os.path.join(ctx.tmp, "made-bezier-auto.h5")
    run(ctx.bin, "mocap-fill", blank, out, "--method", "bezier", "--alpha", "auto")
    got, _, _, _ = read_h5(out)
    err = float(np.abs(got[s + 1:e, 1] - b[s + 1:e]).max())
    check(err <= 1e-6, "Bezier alpha=auto on a parabola along a line comes back exactly "
          "(worst %.2g mm)" % err)
    return path


def trc_blank_variants(ctx, path):
    """The ways a user may blank a marker in a TRC: empty fields, fields of spaces, NaN, only
    one coordinate blank, the last marker's fields dropped from the row. Each must read as that
    marker missing in frames 40..49 and be filled (Valid 2), nothing else."""
    with open(path) as f:
        lines = f.read().split("\n")
    head = next(i for i, line in enumerate(lines) if line.startswith("Frame#"))
    variants = {
        "empty fields": (0, lambda f: f[:2] + ["", "", ""] + f[5:]),
        "spaces": (0, lambda f: f[:2] + [" ", " ", " "] + f[5:]),
        "NaN": (0, lambda f: f[:2] + ["NaN", "NaN", "NaN"] + f[5:]),
        "only X blank": (0, lambda f: f[:2] + [""] + f[3:]),
        "last marker dropped from the row": (2, lambda f: f[:8]),
    }
    for name, (marker, edit) in variants.items():
        out_lines, row = list(lines), -1
        for i in range(head + 2, len(out_lines)):
            if not out_lines[i].strip():
                continue
            row += 1
            if 40 <= row <= 49:
                out_lines[i] = "\t".join(edit(out_lines[i].split("\t")))
        blank = os.path.join(ctx.tmp, "variant.trc")
        with open(blank, "w") as f:
            f.write("\n".join(out_lines))
        out = os.path.join(ctx.tmp, "variant.h5")
        run(ctx.bin, "mocap-fill", blank, out)
        _, valid, _, _ = read_h5(out)
        want = np.ones(valid.shape, valid.dtype)
        want[40:50, marker] = 2
        check(np.array_equal(valid, want), "TRC blanked by %s: read as missing and filled "
              "(Valid 2 on exactly those 10 samples)" % name)


def joint_limits(ctx, bvh):
    """Bend the left elbow of a BVH backwards in a stretch of frames, fill with --limits
    default, and read the angles back with mocap-angles."""
    with open(bvh) as f:
        text = f.read()
    head, motion = text.split("MOTION", 1)
    # Channel columns: walk the hierarchy for the joints' channel counts.
    order, counts = [], []
    for line in head.split("\n"):
        w = line.split()
        if w and w[0] in ("ROOT", "JOINT"):
            order.append(w[1])
        if w and w[0] == "CHANNELS":
            counts.append((int(w[1]), w[2:]))
    start = dict()
    col = 0
    for name, (n, chans) in zip(order, counts):
        start[name] = (col, chans)
        col += n
    elbow = next(n for n in order if n in ("LeftForeArm", "LeftElbow", "lelbow", "LeftLowArm"))
    lines = motion.strip("\n").split("\n")
    body = lines[2:]
    base, names, a0 = bvh_angles(ctx, "limits-base", text)
    fcol = names.index("LeftElbow.flexion")
    # Find the channel that straightens the elbow: try +-30 degrees on each rotation channel.
    c0, chans = start[elbow]
    best = None
    for i, ch in enumerate(chans):
        if "rotation" not in ch:
            continue
        for sign in (1, -1):
            trial = bent_bvh(head, lines, body, c0 + i, sign * 30.0, range(0, 1))
            _, _, a1 = bvh_angles(ctx, "limits-try", trial)
            change = a1[0, fcol] - a0[0, fcol]
            if best is None or change < best[0]:
                best = (change, c0 + i, sign)
    _, column, sign = best
    # Bend it backwards: enough to reach 20 degrees past full extension in frames 100..149.
    bent_frames = range(100, 150)
    need = (a0[100:150, fcol].max() + 20.0) * abs(30.0 / best[0])
    bent = bent_bvh(head, lines, body, column, sign * need, bent_frames)
    bent_path, _, a1 = bvh_angles(ctx, "limits-bent", bent)
    out = os.path.join(ctx.tmp, "limits-fixed.h5")
    r = run(ctx.bin, "mocap-fill", bent_path, out, "--limits", "default")
    fixed_angles = os.path.join(ctx.tmp, "limits-fixed.csv")
    run(ctx.bin, "mocap-angles", out, fixed_angles)
    _, a2 = read_angles(fixed_angles)
    lo = float(np.nanmin(a1[100:150, fcol]))
    after = float(np.nanmin(a2[100:150, fcol]))
    print("      elbow bent to %.1f deg flexion; after --limits default %.2f deg" % (lo, after))
    check(lo < -10 and abs(after) <= 0.5, "joint limits: the left elbow bent to %.1f deg comes "
          "back to its limit (%.2f deg; AAOS elbow flexion 0..150)" % (lo, after))
    # The real take has poses outside the default ranges of its own: fill it unbent too.
    out0 = os.path.join(ctx.tmp, "limits-base-fixed.h5")
    run(ctx.bin, "mocap-fill", base, out0, "--limits", "default")
    fixed0, _, _, _ = read_h5(out0)
    fixed1, _, _, _ = read_h5(out)
    others = [k for k in range(len(a0)) if k not in bent_frames]
    same = np.array_equal(fixed0[others].view(np.uint64), fixed1[others].view(np.uint64))
    check(same, "joint limits: the %d frames not bent come out as without the bend, bit for "
          "bit" % len(others))
    table_base = os.path.join(ctx.tmp, "limits-base-pos.csv")
    run(ctx.bin, "mocap-convert", base, table_base)
    _, pb, _ = read_table(table_base)
    inside = [k for k in others if np.array_equal(fixed0[k].view(np.uint64), pb[k].view(np.uint64))]
    check(len(inside) > 0, "joint limits: %d of the %d frames not bent are inside every range "
          "and left untouched bit for bit" % (len(inside), len(others)))
    table0 = os.path.join(ctx.tmp, "limits-bent-pos.csv")
    run(ctx.bin, "mocap-convert", bent_path, table0)
    _, p0, _ = read_table(table0)
    fpos, _, parents, _ = read_h5(out)
    worst = 0.0
    for j, p in enumerate(parents):
        if p >= 0:
            l0 = np.linalg.norm(p0[:, j] - p0[:, p], axis=1)
            l1 = np.linalg.norm(fpos[:, j] - fpos[:, p], axis=1)
            worst = max(worst, float(np.max(np.abs(l1 - l0) / np.maximum(l0, 1e-12))))
    check(worst <= 1e-9, "joint limits: segment lengths kept (worst %.2g relative)" % worst)
    print("      " + r.stdout.strip().replace("\n", "\n      "))


def bvh_angles(ctx, name, text):
    """Write the BVH `text` as NAME.bvh and return (its path, mocap-angles' columns, values)."""
    path = os.path.join(ctx.tmp, name + ".bvh")
    with open(path, "w") as f:
        f.write(text)
    table = os.path.join(ctx.tmp, name + ".csv")
    run(ctx.bin, "mocap-angles", path, table)
    return (path,) + read_angles(table)


def read_angles(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names = rows[0][2:]
    return names, np.array([[float(v) if v else np.nan for v in r[2:]] for r in rows[1:] if r])


def bent_bvh(head, lines, body, column, degrees, frames):
    out = list(body)
    for k in frames:
        v = out[k].split()
        v[column] = repr(float(v[column]) + degrees)
        out[k] = " ".join(v)
    return head + "MOTION\n" + "\n".join(lines[:2] + out) + "\n"


# ----------------------------------------------------------------------------- main

SKELETONS = ["assimp-BVH/01_01.bvh", "bvh-python/test_mocapbank.bvh", "bvhio/example.bvh"]
MARKERS = ["opensim-models/Pipelines/Gait2354_Simbody/subject01_walk1.trc",
           "c3d.org/sample_09/PlugInC3D.c3d", "c3d.org/sample_01/Eb015pi.c3d",
           "ezc3d-testFiles/Qualisys.c3d", "BTKData/TRCSamples/MOTEK/T.trc",
           "opensim-core/OpenSim/Tests/shared/walking2.c3d",
           "c3d.org/sample_00/Motion Analysis Corporation/Sample_Jump2.c3d",
           "ezc3d-testFiles/Vicon.c3d"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", default="build/bin")
    ap.add_argument("--data", default=os.environ.get("MOCAP_DATA_DIR", "/work/shared/data"))
    ap.add_argument("--gaps", type=int, default=10, help="gaps per length and take")
    ap.add_argument("--lengths", default="5,10,20,40")
    ap.add_argument("--seed", type=int, default=2026)
    ap.add_argument("--take", action="append", help="a take (skeleton if .bvh)")
    ap.add_argument("--keep", help="keep the files in this folder")
    args = ap.parse_args()
    ctx = argparse.Namespace(bin=os.path.abspath(args.bin), gaps=args.gaps,
                             lengths=[int(v) for v in args.lengths.split(",")],
                             rng=np.random.default_rng(args.seed), table=[])
    tmp = tempfile.TemporaryDirectory()
    ctx.tmp = args.keep or tmp.name
    os.makedirs(ctx.tmp, exist_ok=True)
    takes = args.take or [os.path.join(args.data, p) for p in SKELETONS + MARKERS]
    for path in takes:
        if not os.path.exists(path):
            print("skip  %s: not there" % path)
            continue
        print("== " + path, flush=True)
        try:
            (skeleton_take if path.endswith(".bvh") else marker_take)(ctx, path)
        except RuntimeError as e:
            check(False, "%s: %s" % (path, e))
    print("== the paper's formula on a take made for it")
    made = paper_formula(ctx)
    print("== TRC blank fields, written the ways a user may")
    trc_blank_variants(ctx, made)
    bvh = os.path.join(args.data, "assimp-BVH/01_01.bvh")
    if os.path.exists(bvh):
        print("== joint limits on impossible poses: " + bvh)
        try:
            joint_limits(ctx, bvh)
        except RuntimeError as e:
            check(False, "joint limits: %s" % e)
    print("\n| take | gap | gaps | unit | auto RMSE | mocap-fill spline | own spline | auto / "
          "own spline | target |")
    print("|---|---|---|---|---|---|---|---|---|")
    for label, length, n, unit, a, s, o, ratio, target in ctx.table:
        mark = "" if target is None else ("<= %.2f %s" % (target, "met" if (
            ratio <= target or a < 1e-6) else "MISSED"))
        print("| %s | %d | %d | %s | %.4g | %.4g | %.4g | %.3g | %s |" % (
            label, length, n, unit, a, s, o, ratio, mark))
    print("\n%d hard checks failed" % len(FAILURES))
    for f in FAILURES:
        print("  " + f)
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
