"""The plugin in pvbatch on a C3D take (corpus: c3d.org/sample_01/Eb015pr.c3d, 26 markers,
450 frames at 50 Hz, 16 analog channels at 200 Hz): open it by extension, its time steps, the
markers at two animation times against the take and against BTK's published values
(MANIFEST.md: point 17 at frame 16 is (285, 222.4166, 564.4166), point 0 at frame 8 has
x = 250.4166), and the analog output (analog 0, sample 0 = -26.6599)."""
import mocap_paraview_testing as t
from paraview import simple

t.load_plugin()
path = t.corpus_file_or_skip("c3d.org/sample_01/Eb015pr.c3d")
check = t.check

reader = simple.OpenDataFile(path)
check(reader is not None and reader.GetXMLName() == "MocapC3DReader",
      "File > Open picks the MocapVTK C3D reader for .c3d")
# The markers themselves (a body map now knows this set: with UseBodyJoints on, the Skeleton
# output would be the body model's 15 joints; TestMocapReadersCorpus checks that side).
reader.UseBodyJoints = 0
steps = list(reader.TimestepValues)
check(len(steps) == 450 and t.close([steps[0], steps[-1]], [0.0, 449 / 50], 1e-9),
      "450 time steps from 0 to 8.98 s (got %d, %r .. %r)" % (len(steps), steps[0], steps[-1]))

take = t.take_of(reader)
markers = take.GetFieldData().GetAbstractArray("JointNames").GetNumberOfValues()
check(markers == 26, "26 markers (got %d)" % markers)

scene = simple.GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
view = simple.CreateView("RenderView")
simple.Show(reader, view)
for frame, point, want in ((16, 17, [285.0, 222.4166, 564.4166]), (8, 0, None)):
    scene.AnimationTime = frame / 50
    simple.Render(view)
    skeleton = reader.GetClientSideObject().GetOutputDataObject(0)
    check(skeleton.GetNumberOfPoints() == markers,
          "time %.2f s: %d points (got %d)" % (frame / 50, markers, skeleton.GetNumberOfPoints()))
    same = all(t.same_point(skeleton.GetPoint(j), take.GetPoint(frame * markers + j))
               for j in range(min(markers, skeleton.GetNumberOfPoints())))
    check(same, "time %.2f s: the markers are the take's frame %d" % (frame / 50, frame))
    got = skeleton.GetPoint(point)
    if want:
        check(t.close(got, want, 1e-4), "frame 16, point 17 = BTK's %r (got %r)" % (want, got))
    else:
        check(abs(got[0] - 250.4166) <= 1e-4, "frame 8, point 0: x = 250.4166 (got %r)" % got[0])

analog = reader.GetClientSideObject().GetOutputDataObject(2)
check(analog.GetNumberOfRows() == 1800 and analog.GetNumberOfColumns() == 17,
      "Analog output: 1800 samples x (Time + 16 channels) (got %d x %d)"
      % (analog.GetNumberOfRows(), analog.GetNumberOfColumns()))
if analog.GetNumberOfColumns() > 1 and analog.GetNumberOfRows() > 0:
    value = analog.GetColumn(1).GetTuple1(0)
    check(abs(value - -26.6599) <= 1e-3, "analog 0, sample 0 = -26.6599 (got %r)" % value)

# Gap Fill on the Take output: every missing sample is either filled (Valid 2) or reported
# skipped, and the measured samples are unchanged.
fill = simple.GapFill(Input=simple.OutputPort(reader, 1))
fill.UpdatePipeline()
filled = fill.GetClientSideObject().GetOutputDataObject(0)
valid_in = take.GetPointData().GetArray("Valid")
valid_out = filled.GetPointData().GetArray("Valid")
n = take.GetNumberOfPoints()
missing = sum(1 for i in range(n) if valid_in.GetValue(i) == 0)
made = sum(1 for i in range(n) if valid_out.GetValue(i) == 2)
count_filled = t.field_value(filled, "FilledSamples")
count_skipped = t.field_value(filled, "SkippedSamples")
check(count_filled is not None and made == count_filled and
      count_filled + count_skipped == missing,
      "Gap Fill: %d missing = %s filled (Valid 2: %d) + %s skipped"
      % (missing, count_filled, made, count_skipped))
check(all(filled.GetPoint(i) == take.GetPoint(i) for i in range(n) if valid_in.GetValue(i) == 1),
      "Gap Fill leaves the measured samples unchanged")
t.finish()
