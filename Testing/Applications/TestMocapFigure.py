"""End-to-end tests of mocap-figure: a figure with no display, no Xvfb, bad input and usage,
several inputs, SVG, and a video."""
import os
import shutil
import struct
import subprocess
import tempfile
import unittest

BIN = os.environ["MOCAP_BIN_DIR"]
SOURCE = os.environ["MOCAP_SOURCE_DIR"]
DATA = os.environ.get("MOCAP_DATA_DIR", "")
FIGURE = os.path.join(BIN, "mocap-figure")
SAMPLE = os.path.join(SOURCE, "Data", "01_01.bvh")


def run(args, env=None):
    environment = dict(os.environ)
    environment.pop("DISPLAY", None)  # every run here starts without a display
    if env:
        environment.update(env)
    return subprocess.run([FIGURE] + args, capture_output=True, text=True, env=environment,
                          timeout=300)


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n", path
    return struct.unpack(">II", head[16:24])


class MocapFigure(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="mocap-figure-")

    def test_figure_without_a_display(self):
        out = os.path.join(self.dir, "01_01.png")
        r = run([SAMPLE, "-o", out])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(png_size(out), (1600, 900))
        # A blank picture compresses to a few kB; the figure has strips, poses and a plot.
        self.assertGreater(os.path.getsize(out), 100000)

    def test_size_and_parts(self):
        out = os.path.join(self.dir, "small.png")
        r = run([SAMPLE, "-o", out, "--size", "800x400", "--parts", "index,poses"])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(png_size(out), (800, 400))

    def test_no_xvfb_is_a_one_line_message(self):
        out = os.path.join(self.dir, "none.png")
        r = run([SAMPLE, "-o", out], env={"PATH": "/nonexistent"})
        self.assertEqual(r.returncode, 1, r.stderr)
        lines = r.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, r.stderr)
        self.assertIn("install", lines[0])
        self.assertIn("xvfb", lines[0].lower())
        self.assertFalse(os.path.exists(out))

    def test_bad_input_and_usage(self):
        missing = os.path.join(self.dir, "missing.bvh")
        r = run([missing, "-o", os.path.join(self.dir, "x.png")])
        self.assertEqual(r.returncode, 1)
        self.assertIn("missing.bvh", r.stderr)
        r = run([SAMPLE, "-o", os.path.join(self.dir, "x.png"), "--parts", "index,sky"])
        self.assertEqual(r.returncode, 2)
        self.assertIn("sky", r.stderr)
        r = run([SAMPLE, "-o", os.path.join(self.dir, "x.tiff")])
        self.assertEqual(r.returncode, 2)
        r = run([SAMPLE, "-o", SAMPLE])
        self.assertEqual(r.returncode, 2)

    def test_several_inputs_make_a_folder_of_figures(self):
        folder = os.path.join(self.dir, "figures")
        inputs = [SAMPLE]
        if DATA and os.path.exists(os.path.join(DATA, "bvh-python", "test_mocapbank.bvh")):
            inputs.append(os.path.join(DATA, "bvh-python", "test_mocapbank.bvh"))
        else:
            inputs.append(os.path.join(SOURCE, "Data", "01_01.bvh"))
        r = run(inputs + ["-o", folder + "/", "--size", "640x480", "-j", "2"])
        self.assertEqual(r.returncode, 0, r.stderr)
        names = sorted(os.listdir(folder))
        self.assertEqual(len(names), 2, names)
        for name in names:
            self.assertEqual(png_size(os.path.join(folder, name)), (640, 480))

    def test_svg_of_the_plots(self):
        out = os.path.join(self.dir, "plots.svg")
        r = run([SAMPLE, "-o", out, "--size", "1000x700"])
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(out, encoding="utf-8", errors="replace") as f:
            svg = f.read()
        self.assertIn("<svg", svg)
        self.assertIn("time (s)", svg)
        self.assertIn("RightKnee", svg)

    @unittest.skipUnless(DATA and os.path.isfile(os.path.join(
        DATA, "c3d.org/sample_00/Motion Analysis Corporation/Walk1.c3d")), "no corpus")
    def test_marker_take_poses_get_the_body_models_bones(self):
        walk = os.path.join(DATA, "c3d.org/sample_00/Motion Analysis Corporation/Walk1.c3d")
        out = os.path.join(self.dir, "walk.png")
        r = run([walk, "-o", out, "--parts", "poses", "--size", "800x300"])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("poses: the body model's joints and bones (helen-hayes map)", r.stderr)
        self.assertEqual(png_size(out), (800, 300))

    def video_frame(self, video, second):
        """The frame of `video` at `second` as a PNG (ffmpeg), or None without ffmpeg."""
        if not shutil.which("ffmpeg"):
            return None
        png = os.path.join(self.dir, os.path.basename(video) + ".png")
        r = subprocess.run(["ffmpeg", "-nostdin", "-loglevel", "error", "-y", "-ss", str(second),
                            "-i", video, "-frames:v", "1", png], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        return png

    def test_video_theora_always(self):
        # VTK's own Ogg Theora writer, chosen even where ffmpeg is installed.
        out = os.path.join(self.dir, "take.mp4")
        r = run([SAMPLE, "-o", os.path.join(self.dir, "v.png"), "--size", "640x360",
                 "--video", out, "--fps", "2", "--video-size", "320x240",
                 "--video-encoder", "theora"])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertFalse(os.path.exists(out))
        ogv = os.path.join(self.dir, "take.ogv")
        self.assertIn("writing Ogg Theora to " + ogv, r.stderr)
        with open(ogv, "rb") as f:
            head = f.read(64)
        self.assertEqual(head[:4], b"OggS")
        self.assertIn(b"\x80theora", head)  # the Theora identification header
        self.assertGreater(os.path.getsize(ogv), 10000)
        # 22.9 s at 2 fps: 47 frames (ffmpeg, where installed, counts them and shows one).
        frame = self.video_frame(ogv, 5)
        if frame:
            self.assertEqual(png_size(frame), (320, 240))
        self.assertIn("(47 frames at 2 fps, 320x240)", r.stderr)

    @unittest.skipUnless(shutil.which("ffmpeg"), "ffmpeg is not installed")
    def test_video_through_ffmpeg(self):
        out = os.path.join(self.dir, "it's a take.mp4")  # a quote: no shell in between
        r = run([SAMPLE, "-o", os.path.join(self.dir, "v.png"), "--size", "640x360",
                 "--video", out, "--fps", "4", "--video-size", "320x240",
                 "--video-encoder", "ffmpeg"])
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(out, "rb") as f:
            self.assertEqual(f.read(12)[4:8], b"ftyp")
        probe = subprocess.run(["ffprobe", "-v", "error", "-select_streams", "v:0",
                                "-count_frames", "-show_entries",
                                "stream=codec_name,width,height,nb_read_frames",
                                "-of", "csv=p=0", out], capture_output=True, text=True)
        self.assertEqual(probe.returncode, 0, probe.stderr)
        # 22.925 s at 4 fps: round(22.925 x 4) + 1 = 93 frames, at k / 4 s.
        self.assertEqual(probe.stdout.strip(), "h264,320,240,93")
        self.assertEqual(png_size(self.video_frame(out, 5)), (320, 240))

    def test_video_encoder_ffmpeg_without_ffmpeg(self):
        # Said before anything is drawn, so no figure either.
        r = run([SAMPLE, "-o", os.path.join(self.dir, "v.png"), "--video",
                 os.path.join(self.dir, "v.mp4"), "--video-encoder", "ffmpeg"],
                env={"PATH": "/nonexistent"})
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "v.png")))
        self.assertIn("ffmpeg is not installed (apt-get install ffmpeg)", r.stderr)

    def test_figures_in_one_window_are_the_figures_made_alone(self):
        # A worker draws its figures one after another in one reused window: nothing of a
        # figure may stay in the next one (renderers, camera, scales, text). Two different
        # takes, each first in its own process, then both in one; the PNGs are written with
        # the same settings, so equal pixels are equal bytes.
        other = os.path.join(DATA, "bvh-python", "test_mocapbank.bvh") if DATA else ""
        if not os.path.isfile(other):
            other = os.path.join(SOURCE, "Data", "01_01.bvh")
        copy = os.path.join(self.dir, "second.bvh")  # the title names the file: the same
        shutil.copy(SAMPLE, copy)
        alone = []
        for i, take in enumerate([other, copy]):
            out = os.path.join(self.dir, "alone%d.png" % i)
            r = run([take, "-o", out, "--size", "800x450"])
            self.assertEqual(r.returncode, 0, r.stderr)
            alone.append(out)
        folder = os.path.join(self.dir, "together")
        r = run([other, copy, "-o", folder + "/", "--size", "800x450", "-j", "1"])
        self.assertEqual(r.returncode, 0, r.stderr)
        together = [os.path.join(folder, os.path.splitext(os.path.basename(other))[0] + ".png"),
                    os.path.join(folder, "second.png")]
        for a, b in zip(alone, together):
            with open(a, "rb") as fa, open(b, "rb") as fb:
                self.assertEqual(fa.read(), fb.read(), b + " differs from " + a)

    @unittest.skipUnless(DATA and os.path.isfile(os.path.join(
        DATA, "opensim-models/Pipelines/Gait2354_Simbody/subject01_walk1.trc")), "no corpus")
    def test_joints_the_markers_do_not_give_are_bridged(self):
        # Gait2354's walking trial has no knee markers (thigh and shank clusters only): the
        # hips and feet are joined across the missing knees, and the figure says so.
        walk = os.path.join(DATA, "opensim-models/Pipelines/Gait2354_Simbody/subject01_walk1.trc")
        out = os.path.join(self.dir, "walk1.png")
        r = run([walk, "-o", out, "--parts", "poses", "--size", "800x300"])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("not in the marker set: RightKnee, LeftKnee (a straight bone is drawn "
                      "across)", r.stderr)


    @unittest.skipUnless(DATA and os.path.isfile(os.path.join(
        DATA, "opensim-core/OpenSim/Common/Test/std_walking2_markers.trc")), "no corpus")
    def test_own_frame_times_off_the_rate_grid(self):
        # Every 10th row of walking2 at 250 Hz, each row keeping its time (0, 0.04, ... 4.992
        # s; MANIFEST.md): the strips are on the 250 Hz grid, so the poses are too (they were
        # picked on the grid and drawn at the rows' own times: empty panels), and it is said.
        trc = os.path.join(DATA, "opensim-core/OpenSim/Common/Test/std_walking2_markers.trc")
        out = os.path.join(self.dir, "std.png")
        r = run([trc, "-o", out, "--size", "800x600"])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("times are frame / 250 Hz: the file's own frame times (0 to 4.992 s) are "
                      "off that grid", r.stderr)
        # A take whose own times are on its grid gets no such note.
        walk = os.path.join(DATA, "opensim-models/Pipelines/Gait2354_Simbody/subject01_walk1.trc")
        if os.path.isfile(walk):
            r = run([walk, "-o", out, "--size", "800x600"])
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertNotIn("off that grid", r.stderr)


if __name__ == "__main__":
    unittest.main()
