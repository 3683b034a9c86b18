"""End-to-end tests of mocap-db: a database built from real takes, queries checked against
answers computed here from the listed records, a clip cut from a take found at its source,
damage and a killed add, and a batch run under mpirun compared byte for byte with the serial
one."""
import filecmp
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

BIN = os.environ["MOCAP_BIN_DIR"]
SOURCE = os.environ["MOCAP_SOURCE_DIR"]
CORPUS = os.environ.get("MOCAP_DATA_DIR", "")
SAMPLE = os.path.join(SOURCE, "Data", "01_01.bvh")
DB = os.path.join(BIN, "mocap-db")
# hwloc (inside OpenMPI) probes the X display for GPUs; when another test's X server goes away
# meanwhile, Xlib ends the rank ("X connection to :2 broken"). The batch needs no display.
MPI_ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1", HWLOC_COMPONENTS="-gl")
MPI_ENV.pop("DISPLAY", None)


def run(*args, timeout=300):
    return subprocess.run([DB] + list(args), capture_output=True, text=True, timeout=timeout)


def cut_bvh(path, first, count, out):
    """Frames [first, first + count) of a BVH file as a new BVH file."""
    with open(path) as f:
        lines = f.read().splitlines()
    motion = lines.index("MOTION")
    header = lines[:motion + 1]
    frame_time = lines[motion + 2]
    frames = lines[motion + 3:]
    with open(out, "w") as f:
        f.write("\n".join(header + ["Frames: %d" % count, frame_time] +
                          frames[first:first + count]) + "\n")


def corpus_takes():
    files = []
    if CORPUS:
        for root, _, names in os.walk(CORPUS):
            for n in names:
                if n.lower().endswith((".bvh", ".c3d", ".trc")):
                    files.append(os.path.join(root, n))
    return sorted(files)


def tree(folder):
    out = {}
    for root, _, names in os.walk(folder):
        for n in names:
            p = os.path.join(root, n)
            with open(p, "rb") as f:
                out[os.path.relpath(p, folder)] = f.read()
    return out


class Database(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="mocapdb-")
        cls.db = os.path.join(cls.tmp, "db")
        cls.bad = os.path.join(cls.tmp, "bad.bvh")
        with open(cls.bad, "w") as f:
            f.write("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n")
        cls.walk = os.path.join(cls.tmp, "walk.bvh")
        cut_bvh(SAMPLE, 0, 1200, cls.walk)
        cls.added = run("add", cls.db, SAMPLE, cls.walk, cls.bad, *corpus_takes(), "--tag", "cmu")
        cls.listed = json.loads(run("list", cls.db, "--json").stdout)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_a_bad_file_is_reported_and_skipped_and_the_rest_added(self):
        self.assertEqual(self.added.returncode, 1, self.added.stderr)
        self.assertIn("bad.bvh", self.added.stderr)
        self.assertIn("(skipped)", self.added.stderr)
        names = [t["name"] for t in self.listed]
        self.assertIn("01_01", names)
        self.assertIn("walk", names)
        self.assertNotIn("bad", names)

    def test_records_have_the_interface_keys_and_values(self):
        sample = next(t for t in self.listed if t["name"] == "01_01")
        for key in ("name", "frames", "frame_rate", "duration", "source", "format", "tags"):
            self.assertIn(key, sample)
        self.assertEqual(sample["frames"], 2752)  # MANIFEST.md
        self.assertAlmostEqual(sample["frame_rate"], 120.0, places=2)
        self.assertAlmostEqual(sample["duration"], 2752 / sample["frame_rate"], places=9)
        self.assertEqual(sample["source"], os.path.abspath(SAMPLE))
        self.assertEqual(sample["format"], "BVH")
        self.assertEqual(sample["tags"], ["cmu"])
        walk = next(t for t in self.listed if t["name"] == "walk")
        self.assertEqual(walk["frames"], 1200)

    def test_queries_agree_with_the_records(self):
        cases = {
            "duration > 5 and frame_rate >= 100":
                lambda t: t["duration"] > 5 and t["frame_rate"] >= 100,
            "frames < 500 or format = C3D": lambda t: t["frames"] < 500 or t["format"] == "C3D",
            "not duration > 5": lambda t: not t["duration"] > 5,
            "tag = cmu and format = BVH": lambda t: "cmu" in t["tags"] and t["format"] == "BVH",
            "RightKnee.max > 30":
                lambda t: any(r["name"] == "RightKnee" and r["samples"] > 0 and r["max"] > 30
                              for r in t["index_rows"]),
        }
        for expr, keep in cases.items():
            with self.subTest(expr=expr):
                r = run("query", self.db, expr, "--json")
                self.assertEqual(r.returncode, 0, r.stderr)
                got = sorted(t["name"] for t in json.loads(r.stdout))
                want = sorted(t["name"] for t in self.listed if keep(t))
                self.assertEqual(got, want)

    def test_a_malformed_query_is_bad_usage(self):
        r = run("query", self.db, "durationn > 3")
        self.assertEqual(r.returncode, 2)
        self.assertIn("unknown field 'durationn'", r.stderr)

    def test_a_clip_ranks_its_source_first(self):
        clip = os.path.join(self.tmp, "clip.bvh")
        cut_bvh(SAMPLE, 1500, 360, clip)
        r = run("similar", self.db, clip, "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        ranked = json.loads(r.stdout)
        self.assertEqual(ranked[0]["name"], "01_01")
        self.assertLessEqual(abs(ranked[0]["first_frame"] - 1500), 4)
        self.assertLessEqual(abs(ranked[0]["last_frame"] - 1859), 4)
        self.assertLess(ranked[0]["distance"], 1.0)
        # walk.bvh holds frames 0-1199 only: not this clip.
        brute = json.loads(run("similar", self.db, clip, "--json", "--brute-force").stdout)
        self.assertEqual(ranked, brute)
        # a clip given by frames of a longer file
        r = run("similar", self.db, SAMPLE, "--frames", "300:599", "--json", "--results", "2")
        ranked = json.loads(r.stdout)
        self.assertEqual(len(ranked), 2)
        self.assertEqual({ranked[0]["name"], ranked[1]["name"]}, {"01_01", "walk"})
        self.assertEqual(ranked[0]["distance"], 0.0)
        self.assertEqual(run("similar", self.db, SAMPLE, "--frames", "9:3").returncode, 1)
        self.assertEqual(run("similar", self.db, SAMPLE, "--frames", "x").returncode, 2)


class Damage(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="mocapdb-")
        self.db = os.path.join(self.tmp, "db")
        self.walk = os.path.join(self.tmp, "walk.bvh")
        cut_bvh(SAMPLE, 0, 600, self.walk)
        self.assertEqual(run("add", self.db, SAMPLE, self.walk).returncode, 0)

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_check_names_the_damaged_take(self):
        self.assertEqual(run("check", self.db, "--deep").returncode, 0)
        record = next(t for t in json.loads(run("list", self.db, "--json").stdout)
                      if t["name"] == "walk")
        path = os.path.join(self.db, "takes", record["id"] + ".h5")
        with open(path, "r+b") as f:
            f.seek(os.path.getsize(path) // 2)
            f.write(b"\x00\xff\x00\xff")
        r = run("check", self.db)
        self.assertEqual(r.returncode, 1)
        self.assertIn("damaged: walk", r.stdout)
        self.assertIn("walk", r.stderr)
        self.assertNotIn("damaged: 01_01", r.stdout)

    def test_remove_rewrites_no_other_take_and_extract_round_trips(self):
        listed = json.loads(run("list", self.db, "--json").stdout)
        sample = next(t for t in listed if t["name"] == "01_01")
        path = os.path.join(self.db, "takes", sample["id"] + ".h5")
        before = os.stat(path).st_mtime_ns
        self.assertEqual(run("remove", self.db, "walk").returncode, 0)
        self.assertEqual(os.stat(path).st_mtime_ns, before)
        self.assertEqual([t["name"] for t in json.loads(run("list", self.db, "--json").stdout)],
                         ["01_01"])
        self.assertEqual(run("remove", self.db, "walk").returncode, 1)
        out = os.path.join(self.tmp, "back.trc")
        r = run("extract", self.db, "01_01", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(os.path.getsize(out) > 0)

    def test_a_killed_add_leaves_the_database_as_it_was(self):
        before = run("list", self.db, "--json").stdout
        folder = os.path.join(self.tmp, "many")
        os.mkdir(folder)
        for i in range(30):
            cut_bvh(SAMPLE, i, 2000, os.path.join(folder, "t%02d.bvh" % i))
        # Killed as soon as its first take file appears: the add is under way (its workers
        # writing take files), long before its commit. A fixed delay could outlast the add.
        takes = os.path.join(self.db, "takes")
        known = set(os.listdir(takes))
        p = subprocess.Popen([DB, "add", self.db, folder], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE)
        deadline = time.time() + 120
        while p.poll() is None and time.time() < deadline and set(os.listdir(takes)) <= known:
            time.sleep(0.005)
        p.send_signal(signal.SIGKILL)
        p.communicate()
        self.assertEqual(p.returncode, -signal.SIGKILL, "the add ended before it was killed")
        self.assertEqual(run("list", self.db, "--json").stdout, before)
        self.assertEqual(run("check", self.db).returncode, 0)
        # and the next add completes
        r = run("add", self.db, os.path.join(folder, "t00.bvh"))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("note:", run("check", self.db).stdout)

    def test_add_on_several_processes_is_the_serial_add(self):
        folder = os.path.join(self.tmp, "jobs")
        os.mkdir(folder)
        files = []
        for i, (first, count) in enumerate([(0, 300), (500, 900), (40, 120), (1000, 600),
                                            (200, 200)]):
            files.append(os.path.join(folder, "j%d.bvh" % i))
            cut_bvh(SAMPLE, first, count, files[-1])
        # a bad file, and the same bytes twice (the second is skipped)
        bad = os.path.join(folder, "bad.bvh")
        with open(bad, "w") as f:
            f.write("HIERARCHY\nROOT Hips\n{\n")
        files += [bad, files[1]]
        runs = {}
        for jobs in ("1", "3"):
            db = os.path.join(self.tmp, "jobs-db-" + jobs)
            r = run("add", db, *files, "--jobs", jobs)
            self.assertEqual(r.returncode, 1, r.stderr)
            records = json.loads(run("list", db, "--json").stdout)
            for record in records:
                record.pop("added")
            takes = {k: v for k, v in tree(db).items() if k.startswith(("takes", "series"))}
            runs[jobs] = (r.stdout, r.stderr, records, takes)
        serial, parallel = runs["1"], runs["3"]
        self.assertEqual(parallel[0], serial[0])  # added ... / skipped ... lines, in order
        self.assertEqual(parallel[1], serial[1])
        self.assertEqual([t["name"] for t in serial[2]], ["j0", "j1", "j2", "j3", "j4"])
        self.assertIn("skipped %s: already in the database as j1" % files[1], serial[0])
        self.assertEqual(parallel[2], serial[2])
        self.assertEqual(sorted(parallel[3]), ["series/00000%d.f32" % i for i in range(1, 6)] +
                         ["takes/00000%d.h5" % i for i in range(1, 6)])
        self.assertEqual(parallel[3], serial[3])


@unittest.skipUnless(shutil.which("mpirun"), "mpirun is not installed (openmpi-bin)")
class Batch(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="mocapdb-")
        cls.db = os.path.join(cls.tmp, "db")
        files = []
        for i, (first, count) in enumerate([(0, 900), (100, 400), (700, 1500), (50, 200),
                                            (1200, 1000)]):
            path = os.path.join(cls.tmp, "cut%d.bvh" % i)
            cut_bvh(SAMPLE, first, count, path)
            files.append(path)
        bad = os.path.join(cls.tmp, "noindex.trc")
        if CORPUS and os.path.exists(os.path.join(
                CORPUS, "opensim-core/OpenSim/Common/Test/exampleFormat.trc")):
            files.append(os.path.join(CORPUS, "opensim-core/OpenSim/Common/Test/exampleFormat.trc"))
        assert run("add", cls.db, SAMPLE, *files).returncode == 0

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def batch(self, action, out, ranks=None):
        cmd = [DB, "batch", self.db, action, out]
        if ranks:
            cmd = ["mpirun", "-np", str(ranks), "--oversubscribe"] + cmd
        return subprocess.run(cmd, capture_output=True, text=True, timeout=600, env=MPI_ENV)

    def test_mpi_runs_are_byte_identical_to_the_serial_run(self):
        for action in ("convert:h5", "index", "fill"):
            with self.subTest(action=action):
                serial = os.path.join(self.tmp, "serial-" + action.replace(":", "-"))
                r = self.batch(action, serial)
                self.assertIn(r.returncode, (0, 1), r.stderr)
                reference = tree(serial)
                self.assertIn("batch.json", reference)
                self.assertGreaterEqual(len(reference), 7)
                for ranks in (2, 4):
                    out = os.path.join(self.tmp, "mpi%d-%s" % (ranks, action.replace(":", "-")))
                    m = self.batch(action, out, ranks)
                    self.assertEqual(m.returncode, r.returncode, m.stderr)
                    self.assertIn("batch: ", m.stderr)
                    self.assertIn("%d rank(s)" % ranks, m.stderr)
                    self.assertEqual(tree(out), reference)

    def test_fill_fills_the_gaps(self):
        # Vicon.c3d has 305 missing samples of 29,580 (mocap-info); the filled take has none,
        # and says all 305 were filled (Valid 2).
        vicon = os.path.join(CORPUS or "", "ezc3d-testFiles/Vicon.c3d")
        if not CORPUS or not os.path.exists(vicon):
            self.skipTest("corpus file not available (set MOCAP_DATA_DIR): Vicon.c3d")
        db = os.path.join(self.tmp, "db-fill")
        self.assertEqual(run("add", db, vicon).returncode, 0)
        out = os.path.join(self.tmp, "filled")
        r = run("batch", db, "fill", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        report = json.load(open(os.path.join(out, "batch.json")))
        self.assertEqual([(e["name"], e["status"], e["output"]) for e in report],
                         [("Vicon", "done", "Vicon.h5")])
        before = subprocess.run([os.path.join(BIN, "mocap-info"), vicon], capture_output=True,
                                text=True).stdout
        after = subprocess.run([os.path.join(BIN, "mocap-info"), os.path.join(out, "Vicon.h5")],
                               capture_output=True, text=True).stdout
        self.assertRegex(before, r"missing samples\s+305 of 29580")
        self.assertRegex(after, r"missing samples\s+0 of 29580")
        self.assertRegex(after, r"filled samples\s+305 ")

    def test_figures_are_made_by_mocap_figure(self):
        if not os.path.exists(os.path.join(BIN, "mocap-figure")):
            self.skipTest("mocap-figure is not built")
        out = os.path.join(self.tmp, "figures")
        r = self.batch("figure", out)
        report = {e["name"]: e for e in json.load(open(os.path.join(out, "batch.json")))}
        self.assertEqual(report["01_01"]["status"], "done", r.stderr)
        with open(os.path.join(out, "01_01.png"), "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        self.assertFalse([n for n in os.listdir(os.path.join(out, ".done"))
                          if n.endswith(".h5")])

    def test_a_second_run_resumes(self):
        out = os.path.join(self.tmp, "resume")
        first = self.batch("convert:trc", out)
        report = json.load(open(os.path.join(out, "batch.json")))
        self.assertTrue(all(e["status"] in ("done", "failed") for e in report), report)
        os.remove(os.path.join(out, report[0]["output"]))
        second = self.batch("convert:trc", out, 2)
        self.assertEqual(second.returncode, first.returncode, second.stderr)
        report = json.load(open(os.path.join(out, "batch.json")))
        self.assertEqual(report[0]["status"], "done")
        self.assertTrue(all(e["status"] == "skipped" for e in report[1:]
                            if e["status"] != "failed"), report)


if __name__ == "__main__":
    unittest.main(verbosity=2)
