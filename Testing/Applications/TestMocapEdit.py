"""End-to-end tests of mocap-edit and of BVH writing through the programs, checked with the
independent numpy BVH reader (bvh_reference.py) and the exit-status contract (0 success,
1 bad input, 2 bad usage; a failed edit writes nothing)."""
import json
import os
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Support",
                                "Python"))
import bvh_reference  # noqa: E402
from app_testing import CORPUS_BVH, SAMPLE, corpus, run  # noqa: E402


class BVHWrittenBack(unittest.TestCase):
    def test_every_bvh_converts_to_the_same_hierarchy_and_angles(self):
        files = [SAMPLE] + [p for p in (corpus(f) for f in CORPUS_BVH) if p]
        with tempfile.TemporaryDirectory() as tmp:
            for path in files:
                with self.subTest(path=path):
                    out = os.path.join(tmp, "out.bvh")
                    r = run("mocap-convert", path, out)
                    self.assertEqual(r.returncode, 0, r.stderr)
                    ja, ma, ta, _ = bvh_reference.parse(path)
                    jb, mb, tb, _ = bvh_reference.parse(out)
                    self.assertEqual([j["name"] for j in ja], [j["name"] for j in jb])
                    self.assertEqual([j["parent"] for j in ja], [j["parent"] for j in jb])
                    self.assertEqual([j["channels"] for j in ja], [j["channels"] for j in jb])
                    for a, b in zip(ja, jb):
                        np.testing.assert_allclose(a["offset"], b["offset"], atol=5e-7)
                    self.assertAlmostEqual(ta, tb, places=12)
                    self.assertEqual(ma.shape, mb.shape)
                    np.testing.assert_allclose(ma, mb, atol=5e-7, rtol=0)

    def test_marker_only_take_to_bvh_is_refused(self):
        path = corpus("opensim-core/OpenSim/Common/Test/exampleFormat.trc")
        if not path:
            self.skipTest("corpus not available")
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "markers.bvh")
            r = run("mocap-convert", path, out)
            self.assertEqual(r.returncode, 1)
            self.assertIn("no orientations", r.stderr)
            self.assertFalse(os.path.exists(out))


class Edit(unittest.TestCase):
    def test_cut_and_resample_bvh(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "edited.bvh")
            r = run("mocap-edit", SAMPLE, out, "cut", "600:900", "resample", "60")
            self.assertEqual(r.returncode, 0, r.stderr)
            joints, motion, frame_time, _ = bvh_reference.parse(out)
            self.assertEqual(motion.shape[0], (2752 - 300 - 1) // 2 + 1)
            self.assertAlmostEqual(frame_time, 1 / 60, places=10)
            # Frame 100 at 60 Hz is frame 200 at 120 Hz, before the cut: the same pose.
            ja, ma, _, _ = bvh_reference.parse(SAMPLE)
            pa, _ = bvh_reference.forward_kinematics(ja, ma[200:201])
            pb, _ = bvh_reference.forward_kinematics(joints, motion[100:101])
            np.testing.assert_allclose(pa, pb, atol=1e-4)
            info = json.loads(run("mocap-info", "--json", out).stdout)
            self.assertEqual(info["frames"], 1226)

    def test_c3d_trim_keeps_events_and_analog(self):
        path = corpus("c3d.org/sample_01/Eb015pi.c3d")
        if not path:
            self.skipTest("corpus not available")
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "trimmed.c3d")
            r = run("mocap-edit", path, out, "trim", "5s:9s")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("RIC at 2.72", r.stderr)  # the note: the event cut away
            info = json.loads(run("mocap-info", "--json", out).stdout)
            self.assertEqual(info["frames"], 200)
            self.assertAlmostEqual(info["start_time"], 5.0, places=6)
            self.assertEqual(info["analog_channels"], 16)
            self.assertEqual([e["label"] for e in info["events"]], ["RHS", "RTO"])
            self.assertAlmostEqual(info["events"][0]["time"], 5.40, places=4)

    def test_list_file_and_in_place(self):
        with tempfile.TemporaryDirectory() as tmp:
            work = os.path.join(tmp, "take.h5")
            self.assertEqual(run("mocap-convert", SAMPLE, work).returncode, 0)
            listing = os.path.join(tmp, "edits.txt")
            with open(listing, "w") as f:
                f.write("# a stance phase twice\ncopy 2s:3s\npaste 0 ; trim 0:480\n")
            r = run("mocap-edit", work, work, "--list", listing)
            self.assertEqual(r.returncode, 2)  # IN would be overwritten
            r = run("mocap-edit", work, work, "--list", listing, "--in-place")
            self.assertEqual(r.returncode, 0, r.stderr)
            info = json.loads(run("mocap-info", "--json", work).stdout)
            self.assertEqual(info["frames"], 480)

    def test_bad_edits_write_nothing(self):
        other = corpus("bvhio/example.bvh")
        cases = [
            (["cut", "2000:3000"], 1, "beyond the take's 2752 frames"),
            (["copy", "300:200"], 1, "reversed"),
            (["splice", "1:2"], 2, "unknown action 'splice'"),
            (["paste", "10"], 1, "clipboard is empty"),
            (["cut", "1:2", "resample"], 2, "needs a frame rate"),
        ]
        if other:
            cases.append((["append", other], 1, "different joints"))
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "never.bvh")
            for actions, status, says in cases:
                with self.subTest(actions=actions):
                    r = run("mocap-edit", SAMPLE, out, *actions)
                    self.assertEqual(r.returncode, status, r.stderr)
                    self.assertIn(says, r.stderr)
                    self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
                    self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main()
