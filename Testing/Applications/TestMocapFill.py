"""End-to-end tests of mocap-fill (Documentation/Interpolation.md): gaps blanked in a TRC made
from the sample take are filled, checked against the hidden truth and against the formulas
computed here with numpy (linear, the paper's Bezier, alpha = auto from an independent spline);
the report, the Valid flags (through
mocap-info), the boundary rules, the exit-status contract (0 success, 1 bad input, 2 bad usage),
messages that name the file, atomic output and the refusal to overwrite the input."""
import csv
import json
import os
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Support",
                                "Python"))
from app_testing import SAMPLE, corpus, digest, run  # noqa: E402


def read_trc(path):
    """(names, frames x markers x 3 array with NaN for blank or NaN fields) of a TRC file."""
    with open(path) as f:
        lines = f.read().split("\n")
    head = next(i for i, line in enumerate(lines) if line.startswith("Frame#"))
    names = [n for n in lines[head].split("\t")[2:] if n]
    rows = []
    for line in lines[head + 2:]:
        if not line.strip():
            continue
        fields = line.split("\t")
        values = [float(v) if v.strip() else np.nan for v in fields[2:2 + 3 * len(names)]]
        values += [np.nan] * (3 * len(names) - len(values))
        rows.append(values)
    return names, np.array(rows).reshape(len(rows), len(names), 3)


def blank_trc(source, target, gaps):
    """Copy the TRC `source` to `target` with the fields of (marker, first, last) blank."""
    with open(source) as f:
        lines = f.read().split("\n")
    head = next(i for i, line in enumerate(lines) if line.startswith("Frame#"))
    names = [n for n in lines[head].split("\t")[2:] if n]
    row = 0
    for i in range(head + 2, len(lines)):
        if not lines[i].strip():
            continue
        fields = lines[i].split("\t")
        for name, first, last in gaps:
            if first <= row <= last:
                m = names.index(name)
                fields[2 + 3 * m:5 + 3 * m] = ["", "", ""]
        lines[i] = "\t".join(fields)
        row += 1
    with open(target, "w") as f:
        f.write("\n".join(lines))


def bezier(p0prev, p0, p3, p3next, alpha, t):
    p1 = p0 + alpha * (p0 - p0prev)
    p2 = p3 + alpha * (p3 - p3next)
    return ((1 - t) ** 3 * p0 + 3 * (1 - t) ** 2 * t * p1 + 3 * (1 - t) * t ** 2 * p2
            + t ** 3 * p3)


def not_a_knot_slopes(x, y, at):
    """Slopes at `at` of the not-a-knot cubic spline through (x, y) (y: n x 3), solved here as
    one dense system for the pieces' polynomial coefficients: interpolation at both ends of each
    piece, first and second derivatives continuous at the inner knots, the third continuous at
    the second and the last-but-one knots."""
    n = len(x)
    rows, rhs = [], []

    def row(piece, values):
        r = np.zeros(4 * (n - 1))
        for i, v in values:
            r[4 * piece + i] = v
        return r

    for i in range(n - 1):  # piece i: c0 + c1 u + c2 u^2 + c3 u^3, u = x - x[i]
        h = x[i + 1] - x[i]
        rows += [row(i, [(0, 1)]), row(i, [(0, 1), (1, h), (2, h * h), (3, h ** 3)])]
        rhs += [y[i], y[i + 1]]
    for i in range(n - 2):
        h = x[i + 1] - x[i]
        for d in (1, 2):
            left = [(1, 1), (2, 2 * h), (3, 3 * h * h)] if d == 1 else [(2, 2), (3, 6 * h)]
            r = row(i, left)
            r[4 * (i + 1) + d] = -1 if d == 1 else -2
            rows.append(r)
            rhs.append(np.zeros(3))
    for i in (0, n - 3):
        r = row(i, [(3, 1)])
        r[4 * (i + 1) + 3] = -1
        rows.append(r)
        rhs.append(np.zeros(3))
    c = np.linalg.solve(np.array(rows), np.array(rhs))
    out = []
    for v in at:
        i = min(max(int(np.searchsorted(x, v, side="right")) - 1, 0), n - 2)
        u = v - x[i]
        out.append(c[4 * i + 1] + 2 * c[4 * i + 2] * u + 3 * c[4 * i + 3] * u * u)
    return out


def bezier_auto(p, k, s, e):
    """The Bezier with alpha = auto (Documentation/Interpolation.md): per end, the data's
    velocity (the spline's slope through the 40 measured samples each side) projected on the
    paper's tangent direction, alpha = (e - s) / 3 * v.d / d.d."""
    x = np.array(list(range(s - 39, s + 1)) + list(range(e, e + 40)), dtype=float)
    v0, v3 = not_a_knot_slopes(x, p[x.astype(int)], [s, e])
    d0, d3 = p[s] - p[s - 1], p[e + 1] - p[e]
    a0 = (e - s) / 3 * v0.dot(d0) / d0.dot(d0)
    a3 = (e - s) / 3 * v3.dot(d3) / d3.dot(d3)
    p1, p2 = p[s] + a0 * d0, p[e] - a3 * d3
    t = (k - s) / (e - s)
    return ((1 - t) ** 3 * p[s] + 3 * (1 - t) ** 2 * t * p1 + 3 * (1 - t) * t ** 2 * p2
            + t ** 3 * p[e])


# LeftLeg (the knee) frames 600..619, RightHand 1000..1039, Head 0..4 (at the start of the take).
GAPS = [("LeftLeg", 600, 619), ("RightHand", 1000, 1039), ("Head", 0, 4)]


class FillTake(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.truth_path = os.path.join(cls.tmp.name, "truth.trc")
        r = run("mocap-convert", SAMPLE, cls.truth_path)
        assert r.returncode == 0, r.stderr
        cls.names, cls.truth = read_trc(cls.truth_path)
        cls.gaps_path = os.path.join(cls.tmp.name, "gaps.trc")
        blank_trc(cls.truth_path, cls.gaps_path, GAPS)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def fill(self, *options, out="filled.trc"):
        path = os.path.join(self.tmp.name, out)
        r = run("mocap-fill", self.gaps_path, path, *options)
        self.assertEqual(r.returncode, 0, r.stderr)
        return r, path

    def test_blanked_input_reads_as_missing(self):
        _, gaps = read_trc(self.gaps_path)
        self.assertEqual(int(np.isnan(gaps[:, :, 0]).sum()), 20 + 40 + 5)

    def test_linear_and_bezier_match_the_formulas(self):
        for options, formula in (
                (("--method", "linear"),
                 lambda p, k, s, e: p[s] + (k - s) / (e - s) * (p[e] - p[s])),
                (("--method", "bezier", "--alpha", "5"),
                 lambda p, k, s, e: bezier(p[s - 1], p[s], p[e], p[e + 1], 5.0, (k - s) / (e - s))),
                (("--method", "bezier"), bezier_auto)):
            with self.subTest(options=options):
                _, path = self.fill(*options)
                names, filled = read_trc(path)
                self.assertEqual(names, self.names)
                for name, first, last in GAPS[:2]:
                    p = self.truth[:, names.index(name)]
                    s, e = first - 1, last + 1
                    expected = np.array([formula(p, k, s, e) for k in range(first, last + 1)])
                    np.testing.assert_allclose(filled[first:last + 1, names.index(name)],
                                               expected, rtol=0, atol=1e-9)

    def test_measured_samples_unchanged_and_start_gap_skipped(self):
        _, path = self.fill("--method", "spline")
        _, filled = read_trc(path)
        hidden = np.zeros(filled.shape[:2], dtype=bool)
        for name, first, last in GAPS:
            hidden[first:last + 1, self.names.index(name)] = True
        # Every measured sample as it was (the TRC writer's shortest round-trip text).
        np.testing.assert_array_equal(filled[~hidden], self.truth[~hidden])
        # The gap at the start of the take has no frame before it: left missing.
        self.assertTrue(np.isnan(filled[0:5, self.names.index("Head")]).all())

    def test_spline_and_auto_close_to_the_hidden_truth(self):
        # The sample's units: 1/0.45 inch (CMU). Errors stated in file units; the knee moves about
        # 0.5 units per frame at 120 Hz in this walk.
        for method, bound_knee, bound_hand in (("spline", 0.2, 1.5), ("auto", 0.2, 1.5)):
            with self.subTest(method=method):
                _, path = self.fill("--method", method)
                _, filled = read_trc(path)
                for (name, first, last), bound in zip(GAPS[:2], (bound_knee, bound_hand)):
                    m = self.names.index(name)
                    err = np.linalg.norm(filled[first:last + 1, m] - self.truth[first:last + 1, m],
                                         axis=1)
                    self.assertLess(np.sqrt(np.mean(err ** 2)), bound, (name, method))
                    # and far better than nothing moving (the previous frame held)
                    held = np.linalg.norm(self.truth[first:last + 1, m] - self.truth[first - 1, m],
                                          axis=1)
                    self.assertLess(np.sqrt(np.mean(err ** 2)), 0.5 * np.sqrt(np.mean(held ** 2)))

    def test_report_summary_and_valid_flags(self):
        report = os.path.join(self.tmp.name, "report.csv")
        r, path = self.fill("--method", "spline", "--report", report, out="filled.h5")
        self.assertIn("3 gaps, 60 samples filled, 5 skipped", r.stdout)
        self.assertIn("filled by spline: 2 gaps, 60 samples", r.stdout)
        self.assertIn("at the start of the take", r.stdout)
        with open(report, newline="") as f:
            rows = list(csv.reader(f))
        self.assertEqual(rows[0], ["joint", "first_frame", "last_frame", "frames", "method",
                                   "filled", "note"])
        got = {(row[0], int(row[1]), int(row[2])): row for row in rows[1:]}
        self.assertEqual(set(got), {(n, a, b) for n, a, b in GAPS})
        self.assertEqual(got[("LeftLeg", 600, 619)][3:6], ["20", "spline", "1"])
        self.assertEqual(got[("Head", 0, 4)][5], "0")
        self.assertIn("start of the take", got[("Head", 0, 4)][6])
        info = json.loads(run("mocap-info", "--json", path).stdout)
        self.assertEqual(info["filled_samples"], 60)
        self.assertEqual(info["missing_samples"], 5)

    def test_max_gap_skips_longer_gaps(self):
        report = os.path.join(self.tmp.name, "report-max.csv")
        r, _ = self.fill("--max-gap", "30", "--report", report)
        self.assertIn("20 samples filled", r.stdout)
        with open(report, newline="") as f:
            rows = {(row[0], row[1]): row for row in csv.reader(f)}
        self.assertEqual(rows[("RightHand", "1000")][5], "0")
        self.assertIn("longer than the maximum gap of 30 frames", rows[("RightHand", "1000")][6])

    def test_bvh_skeleton_gap_through_h5(self):
        # A BVH has no gaps; the program fills nothing and writes every joint unchanged.
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "same.h5")
            r = run("mocap-fill", SAMPLE, out)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("0 gaps, 0 samples filled, 0 skipped", r.stdout)
            info = json.loads(run("mocap-info", "--json", out).stdout)
            self.assertEqual(info["frames"], 2752)
            self.assertEqual(info["filled_samples"], 0)


class Contract(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.addCleanup(self.tmp.cleanup)
        self.take = os.path.join(self.tmp.name, "take.trc")
        blank_trc_source = os.path.join(self.tmp.name, "source.trc")
        self.assertEqual(run("mocap-convert", SAMPLE, blank_trc_source).returncode, 0)
        blank_trc(blank_trc_source, self.take, [("LeftLeg", 100, 109)])

    def path(self, name):
        return os.path.join(self.tmp.name, name)

    def test_usage_errors_exit_2_and_write_nothing(self):
        out = self.path("out.trc")
        for args, message in (
                (["--method", "magic"], "unknown method 'magic'"),
                (["--alpha", "many"], "'many' is not a number, auto or fit"),
                (["--max-gap", "-3"], "--max-gap"),
                (["--limits", self.path("nope.json")], "is not none, default or a file"),
                ([], None)):
            with self.subTest(args=args):
                if message is None:
                    r = run("mocap-fill", self.take)  # OUT missing
                else:
                    r = run("mocap-fill", self.take, out, *args)
                self.assertEqual(r.returncode, 2, r.stderr)
                if message:
                    self.assertIn(message, r.stderr)
                self.assertFalse(os.path.exists(out))
        r = run("mocap-fill", self.take, self.path("out.xyz"))
        self.assertEqual(r.returncode, 2)
        self.assertIn("out.xyz", r.stderr)

    def test_refuses_to_overwrite_the_input(self):
        before = digest(self.take)
        link = self.path("link.trc")
        os.symlink(self.take, link)
        for out in (self.take, link):
            with self.subTest(out=out):
                r = run("mocap-fill", self.take, out)
                self.assertEqual(r.returncode, 2, r.stderr)
                self.assertIn(os.path.basename(self.take), r.stderr)
                self.assertEqual(digest(self.take), before)
        # the report may not be OUT either
        r = run("mocap-fill", self.take, self.path("o.trc"), "--report", self.path("o.trc"))
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertFalse(os.path.exists(self.path("o.trc")))

    def test_bad_input_exits_1_names_the_file_and_keeps_the_old_output(self):
        out = self.path("out.trc")
        with open(out, "w") as f:
            f.write("previous contents\n")
        bad = self.path("broken.bvh")
        with open(bad, "w") as f:
            f.write("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n")
        for source in (bad, self.path("missing.trc")):
            with self.subTest(source=source):
                r = run("mocap-fill", source, out)
                self.assertEqual(r.returncode, 1, r.stderr)
                self.assertIn(os.path.basename(source), r.stderr)
                with open(out) as f:
                    self.assertEqual(f.read(), "previous contents\n")
        # a force-plate table is not a take
        sto = corpus("opensim-core/OpenSim/Common/Test/std_walking2_grfs.sto")
        if sto:
            r = run("mocap-fill", sto, out)
            self.assertEqual(r.returncode, 1, r.stderr)
        self.assertEqual(sorted(os.listdir(self.tmp.name)),
                         sorted(["take.trc", "source.trc", "out.trc", "broken.bvh"]))

    def test_success_replaces_the_output_atomically(self):
        out = self.path("out.trc")
        with open(out, "w") as f:
            f.write("previous contents\n")
        r = run("mocap-fill", self.take, out, "--method", "linear")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("1 gaps, 10 samples filled", r.stdout)
        names, filled = read_trc(out)
        self.assertFalse(np.isnan(filled).any())
        # nothing left beside it (the writer's temporary file is renamed over OUT)
        self.assertEqual(sorted(os.listdir(self.tmp.name)),
                         sorted(["take.trc", "source.trc", "out.trc"]))


if __name__ == "__main__":
    unittest.main()
