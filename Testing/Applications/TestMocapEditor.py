"""mocap-editor driven by recorded interaction (vtkInteractorEventRecorder), headless: a drag
on the index strip, a cut, a second cut, an undo, a save; then the saved take and a screenshot
are checked against the input."""
import csv
import hashlib
import os
import struct
import subprocess
import tempfile
import unittest

BIN = os.environ["MOCAP_BIN_DIR"]
SOURCE = os.environ["MOCAP_SOURCE_DIR"]
EDITOR = os.path.join(BIN, "mocap-editor")
SAMPLE = os.path.join(SOURCE, "Data", "01_01.bvh")
W, H = 1000, 700
FRAMES, RATE = 2752, 120.0


def x_of(t):
    """The strip's plot area spans x = 110 .. W - 170 over the take's frames."""
    return int(round(110 + t / (FRAMES / RATE) * (W - 280)))


Y = int(0.24 * H)  # the middle of the strip (0.13 H .. 0.35 H)


def drag(t0, t1):
    return [f"LeftButtonPressEvent {x_of(t0)} {Y} 0 0 0 0 0",
            f"MouseMoveEvent {x_of((t0 + t1) / 2)} {Y} 0 0 0 0 0",
            f"MouseMoveEvent {x_of(t1)} {Y} 0 0 0 0 0",
            f"LeftButtonReleaseEvent {x_of(t1)} {Y} 0 0 0 0 0"]


def key(k):
    return f"CharEvent 0 0 0 0 {ord(k)} 1 {k}"


def rows(path):
    # a CSV take is a sensor table: header lines first, then the column row (Documentation/CSV.md)
    with open(path, newline="") as f:
        table = list(csv.reader(f))
    return table[[r[0] if r else "" for r in table].index("frame"):]


class MocapEditor(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="mocap-editor-")
        self.env = dict(os.environ)
        self.env.pop("DISPLAY", None)  # headless: the editor starts its own Xvfb to replay

    def run_editor(self, events, *extra):
        log = os.path.join(self.dir, "events.log")
        with open(log, "w") as f:
            # Stream version 1.0 (no version line): ctrl and shift are two fields.
            f.write("# mocap-editor test events\n" + "\n".join(events) + "\n")
        return subprocess.run([EDITOR, SAMPLE, "--size", f"{W}x{H}", "--play", log] +
                              list(extra), capture_output=True, text=True, env=self.env,
                              timeout=600)

    def test_drag_cut_undo_save(self):
        out = os.path.join(self.dir, "edited.bvh")
        shot = os.path.join(self.dir, "shot.png")
        events = drag(5.0, 7.0) + [key("x")] + drag(10.0, 11.0) + [key("x"), key("z"),
                                                                   key("s")]
        r = self.run_editor(events, "-o", out, "--screenshot", shot)
        self.assertEqual(r.returncode, 0, r.stderr)
        # Two cuts, one undone: one step remains; one save.
        self.assertIn("edits 1, saves 1", r.stdout, r.stdout + r.stderr)
        frames = int(r.stdout.split("frames")[-1])
        removed = FRAMES - frames
        # 2 s at 120 Hz, to the strip's pixel (22.9 s over 720 px: 0.032 s, 4 frames).
        self.assertTrue(240 - 10 <= removed <= 241 + 10, removed)
        self.assertTrue(os.path.exists(out))
        with open(shot, "rb") as f:
            head = f.read(24)
        self.assertEqual(head[:8], b"\x89PNG\r\n\x1a\n")
        self.assertEqual(struct.unpack(">II", head[16:24]), (W, H))
        self.assertGreater(os.path.getsize(shot), 20000)
        # The saved take: frames after the seam are the input's frames shifted by the cut.
        a = os.path.join(self.dir, "a.csv")
        b = os.path.join(self.dir, "b.csv")
        for src, dst in ((SAMPLE, a), (out, b)):
            c = subprocess.run([os.path.join(BIN, "mocap-convert"), src, dst],
                               capture_output=True, text=True)
            self.assertEqual(c.returncode, 0, c.stderr)
        ra, rb = rows(a), rows(b)
        self.assertEqual(len(rb) - 1, frames)
        # vtkMocapEditList moves the frames after a cut to continue from the root's position
        # and heading, so compare what that keeps: the root's height and the distances from
        # the root to the first joints (columns: frame, time, then x, y, z per joint).
        def shape(row):
            v = [float(x) for x in row[2:2 + 3 * 6]]
            root = v[0:3]
            dist = [sum((v[3 * j + k] - root[k]) ** 2 for k in range(3)) ** 0.5
                    for j in range(1, 6)]
            return [root[1]] + dist
        after = 1 + 1200  # a frame well after the seam (about frame 600)
        for x, y in zip(shape(rb[after]), shape(ra[after + removed])):
            self.assertAlmostEqual(x, y, places=3)
        # Before the seam (and its blend) nothing changed at all.
        for column in range(2, 20):
            self.assertAlmostEqual(float(rb[1 + 100][column]), float(ra[1 + 100][column]),
                                   places=3)

    def info(self, path):
        r = subprocess.run([os.path.join(BIN, "mocap-info"), path], capture_output=True,
                           text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        return r.stdout

    def test_fill_the_selection_then_undo(self):
        # Drag 5 s to 6 s (frames 600 to 719 at the strip's pixels), f, save as .h5 (keeps
        # Valid); then the same with z before the save.
        filled = os.path.join(self.dir, "filled.h5")
        r = self.run_editor(drag(5.0, 6.0) + [key("f"), key("s")], "-o", filled)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("edits 1, saves 1, frames 2752", r.stdout, r.stdout + r.stderr)
        said = [line for line in r.stderr.splitlines() if line.startswith("mocap-editor: fill ")]
        self.assertEqual(len(said), 1, r.stderr)
        first, end = (int(v) for v in said[0].split()[-1].split(":"))
        self.assertTrue(abs(first - 600) <= 4 and abs(end - 720) <= 4, said[0])
        # Every joint of every selected frame is re-interpolated: Valid 2, nothing else.
        self.assertIn("filled samples   %d " % ((end - first) * 38), self.info(filled))
        a = os.path.join(self.dir, "a.csv")
        b = os.path.join(self.dir, "b.csv")
        for src, dst in ((SAMPLE, a), (filled, b)):
            c = subprocess.run([os.path.join(BIN, "mocap-convert"), src, dst],
                               capture_output=True, text=True)
            self.assertEqual(c.returncode, 0, c.stderr)
        ra, rb = rows(a), rows(b)
        self.assertEqual(len(ra), len(rb))
        for f in (0, first - 1, end, 2751):  # outside the selection: the input's numbers
            self.assertEqual(
                [round(float(x), 6) for x in ra[1 + f][2:]],
                [round(float(x), 6) for x in rb[1 + f][2:]], f)
        # Inside, the hands (mid-hop swing) are not the input's any more.
        middle = (first + end) // 2
        changed = sum(1 for x, y in zip(ra[1 + middle][2:], rb[1 + middle][2:])
                      if abs(float(x) - float(y)) > 1e-3)
        self.assertGreater(changed, 10)
        undone = os.path.join(self.dir, "undone.h5")
        r = self.run_editor(drag(5.0, 6.0) + [key("f"), key("z"), key("s")], "-o", undone)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("edits 0, saves 1, frames 2752", r.stdout, r.stdout + r.stderr)
        self.assertIn("filled samples   0 ", self.info(undone))

    def test_help_lists_the_fill_key(self):
        r = subprocess.run([EDITOR, "--help"], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0)
        self.assertIn("fill the selection", r.stdout)

    def test_never_saves_over_the_input(self):
        r = subprocess.run([EDITOR, SAMPLE, "-o", SAMPLE, "--play", "/dev/null"],
                           capture_output=True, text=True, env=self.env, timeout=300)
        self.assertEqual(r.returncode, 2)
        self.assertIn("--overwrite", r.stderr)

    def test_help_overlay_changes_the_picture(self):
        plain = os.path.join(self.dir, "plain.png")
        helped = os.path.join(self.dir, "help.png")
        self.assertEqual(self.run_editor([], "--screenshot", plain).returncode, 0)
        self.assertEqual(self.run_editor([key("h")], "--screenshot", helped).returncode, 0)
        with open(plain, "rb") as f1, open(helped, "rb") as f2:
            self.assertNotEqual(hashlib.sha256(f1.read()).hexdigest(),
                                hashlib.sha256(f2.read()).hexdigest())

    def test_the_strip_image_and_the_cursor_are_drawn(self):
        # The strip is drawn once into an image shown as a texture, the cursor over it as a
        # line: after a click at 10 s the screenshot has the index's colours across the plot
        # area and the cursor's dark red (170, 0, 0) at x_of(10) over the strip's height, and
        # nowhere else in the strip (pixel rows counted from the bottom, as in VTK).
        from vtkmodules.vtkIOImage import vtkPNGReader
        from vtkmodules.util.numpy_support import vtk_to_numpy
        shot = os.path.join(self.dir, "cursor.png")
        click = [f"LeftButtonPressEvent {x_of(10.0)} {Y} 0 0 0 0 0",
                 f"LeftButtonReleaseEvent {x_of(10.0)} {Y} 0 0 0 0 0"]
        r = self.run_editor(click, "--screenshot", shot)
        self.assertEqual(r.returncode, 0, r.stderr)
        reader = vtkPNGReader()
        reader.SetFileName(shot)
        reader.Update()
        image = reader.GetOutput()
        self.assertEqual(image.GetDimensions()[:2], (W, H))
        rgb = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(H, W, -1)[:, :, :3]
        top, bottom = int(0.35 * H) - 3, int(0.13 * H) + 3
        strip = rgb[bottom:top, 112:W - 172].astype(int)
        white = (strip.min(axis=2) > 245).mean()
        self.assertLess(white, 0.02, "the strip image is missing")
        cursor = ((abs(strip[:, :, 0] - 170) <= 4) & (strip[:, :, 1] <= 4) &
                  (strip[:, :, 2] <= 4))
        columns = sorted(set(int(c) + 112 for c in cursor.nonzero()[1]))
        self.assertTrue(columns, "no cursor")
        self.assertLessEqual(max(abs(c - x_of(10.0)) for c in columns), 2, columns)
        self.assertGreater(cursor[:, x_of(10.0) - 112].mean(), 0.9)

    def run_loading(self, take, loading, events, *extra):
        """--play-loading: `loading` replayed while the take is still being read (the reading
        thread waits for it after the preview), then `events` once it is there."""
        logs = []
        for name, lines in (("loading.log", loading), ("events.log", events)):
            logs.append(os.path.join(self.dir, name))
            with open(logs[-1], "w") as f:
                f.write("# mocap-editor test events\n" + "\n".join(lines) + "\n")
        return subprocess.run([EDITOR, take, "--size", f"{W}x{H}", "--play-loading", logs[0],
                               "--play", logs[1]] + list(extra), capture_output=True,
                              text=True, env=self.env, timeout=600)

    def test_events_while_a_long_take_is_read(self):
        # 01_01 as .h5; --preview-frames 500 makes it "long": 1 frame in 6 (459 frames) is
        # shown first. While the take is read a click on the strip moves the cursor there and
        # an edit key is refused; once it is read the same drag, cut and save as always work.
        take = os.path.join(self.dir, "take.h5")
        c = subprocess.run([os.path.join(BIN, "mocap-convert"), SAMPLE, take],
                           capture_output=True, text=True)
        self.assertEqual(c.returncode, 0, c.stderr)
        out = os.path.join(self.dir, "edited.h5")
        click = [f"LeftButtonPressEvent {x_of(10.0)} {Y} 0 0 0 0 0",
                 f"LeftButtonReleaseEvent {x_of(10.0)} {Y} 0 0 0 0 0"]
        r = self.run_loading(take, click + [key("x")], drag(5.0, 7.0) + [key("x"), key("s")],
                             "--preview-frames", "500", "-o", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        line = [l for l in r.stdout.splitlines() if l.startswith("while reading")]
        self.assertEqual(len(line), 1, r.stdout)
        self.assertIn("(preview, 1 frame in 6): t = ", line[0])
        self.assertIn(" / 2752 (preview)", line[0])  # numbered as the take's frames
        t = float(line[0].split("t = ")[1].split()[0])
        self.assertAlmostEqual(t, 10.0, delta=0.1)  # the preview's frame nearest 10 s
        frame = int(line[0].split("  frame ")[1].split()[0])
        self.assertEqual(frame % 6, 0)
        self.assertAlmostEqual(frame, 1200, delta=12)
        self.assertIn("edits 0", line[0])
        self.assertIn("edits once the whole take is here", r.stderr)
        # Then the whole take: the drag and cut of test_drag_cut_undo_save, saved.
        self.assertIn("edits 1, saves 1", r.stdout, r.stdout + r.stderr)
        removed = FRAMES - int(r.stdout.split("frames")[-1])
        self.assertTrue(240 - 10 <= removed <= 241 + 10, removed)
        self.assertIn("frames           %d" % (FRAMES - removed), self.info(out))

    def test_events_while_a_short_take_is_read(self):
        # No preview (a .bvh): keys say the take is still being read, clicks do nothing.
        r = self.run_loading(SAMPLE, [f"LeftButtonPressEvent {x_of(10.0)} {Y} 0 0 0 0 0",
                                      f"LeftButtonReleaseEvent {x_of(10.0)} {Y} 0 0 0 0 0",
                                      key("x")], [key("c")])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("while reading (no preview): t = 0.000 s  frame 0 / 0", r.stdout)
        self.assertIn("the keys work once the take is here", r.stderr)
        self.assertIn("select a range on the strip first", r.stderr)  # c, once it is read
        self.assertIn("edits 0, saves 0, frames 2752", r.stdout)

    def test_bad_file(self):
        r = subprocess.run([EDITOR, os.path.join(self.dir, "none.bvh"), "--quit"],
                           capture_output=True, text=True, env=self.env, timeout=120)
        self.assertEqual(r.returncode, 1)
        self.assertIn("none.bvh", r.stderr)


if __name__ == "__main__":
    unittest.main()
