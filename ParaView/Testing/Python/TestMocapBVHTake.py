"""The plugin in pvbatch on a BVH take: open it by extension, step the animation, check the
skeleton against the take at two times, the motion index against an independent computation,
a screenshot against its baseline, and a state file saved and loaded back.

Take: Data/01_01.bvh (CMU subject 01, trial 01; 31 joints + 7 end sites, 2752 frames at
120 Hz; frame 0's root at 9.3722 17.8693 -17.3198, as MANIFEST.md says).
"""
import os
import sys

import mocap_paraview_testing as t
from paraview import simple

t.load_plugin()
path = t.source_file("Data/01_01.bvh")

reader = simple.OpenDataFile(path)
check = t.check
check(reader is not None and reader.GetXMLName() == "MocapBVHReader",
      "File > Open picks the MocapVTK BVH reader for .bvh (got %s)"
      % (reader.GetXMLName() if reader else None))
simple.RenameSource("walk", reader)

# Time steps: 2752 frames at 120 Hz from 0 s.
steps = list(reader.TimestepValues)
check(len(steps) == 2752, "2752 time steps (got %d)" % len(steps))
check(t.close([steps[0], steps[1], steps[-1]], [0.0, 1 / 120, 2751 / 120], 1e-9),
      "time steps 0, 1/120 .. 2751/120 s (got %r %r .. %r)" % (steps[0], steps[1], steps[-1]))
keeper = simple.GetTimeKeeper()
check(len(keeper.TimestepValues) == 2752, "the time keeper has the take's 2752 times")

take = t.take_of(reader)
joints = take.GetFieldData().GetAbstractArray("JointNames").GetNumberOfValues()
check(joints == 38 and take.GetNumberOfPoints() == 2752 * 38,
      "Take output: 38 joints x 2752 frames (got %d joints, %d points)"
      % (joints, take.GetNumberOfPoints()))


def check_skeleton_at(skeleton, frame, label):
    """Every joint of `skeleton` is the take's point frame * J + j."""
    check(skeleton.GetNumberOfPoints() == joints,
          "%s: %d skeleton points (got %d)" % (label, joints, skeleton.GetNumberOfPoints()))
    worst = 0.0
    for j in range(min(joints, skeleton.GetNumberOfPoints())):
        a = skeleton.GetPoint(j)
        b = take.GetPoint(frame * joints + j)
        worst = max(worst, max(abs(x - y) for x, y in zip(a, b)))
    check(worst == 0.0, "%s: skeleton = take frame %d exactly (largest difference %g)"
          % (label, frame, worst))
    shown = t.field_value(skeleton, "Frame")
    check(shown == frame, "%s: field data Frame = %d (got %s)" % (label, frame, shown))


# Step the animation as the GUI's VCR controls do, and look at what the view was given.
scene = simple.GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
view = simple.CreateView("RenderView")
view.ViewSize = [640, 480]
view.OrientationAxesVisibility = 0
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
display = simple.Show(reader, view)
display.SetRepresentationType("Wireframe")
display.LineWidth = 3
display.RenderPointsAsSpheres = 1
display.PointSize = 8
simple.ColorBy(display, None)
display.AmbientColor = display.DiffuseColor = [0.1, 0.2, 0.6]

scene.AnimationTime = 0.0
simple.Render(view)
skeleton = reader.GetClientSideObject().GetOutputDataObject(0)
check_skeleton_at(skeleton, 0, "animation time 0 s")
check(t.close(skeleton.GetPoint(0), [9.3722, 17.8693, -17.3198], 1e-4),
      "frame 0: Hips at 9.3722 17.8693 -17.3198 (MANIFEST.md; got %r)"
      % (skeleton.GetPoint(0),))
check(skeleton.GetNumberOfLines() == joints - 1,
      "one bone per non-root joint: %d lines (got %d)" % (joints - 1, skeleton.GetNumberOfLines()))

scene.AnimationTime = 5.0
simple.Render(view)
skeleton = reader.GetClientSideObject().GetOutputDataObject(0)
check_skeleton_at(skeleton, 600, "animation time 5 s")
# The root's position channels of the file's 601st motion line (frame 600, mid-jump).
check(t.close(skeleton.GetPoint(0), [8.6975, 20.6134, 17.4726], 1e-9),
      "frame 600: Hips at 8.6975 20.6134 17.4726, as in the file (got %r)"
      % (skeleton.GetPoint(0),))

# Between frames the nearest frame is shown: 5.004 s is nearer frame 600 than 601.
check_skeleton_at(t.skeleton_at(reader, 5.004), 600, "time 5.004 s")
check_skeleton_at(t.skeleton_at(reader, 2751 / 120), 2751, "last time")
scene.AnimationTime = 5.0

# Screenshot of the skeleton at 5 s against the baseline.
simple.ResetCamera(view)
view.CameraPosition = [150, 60, 220]
view.CameraFocalPoint = [0, 15, 0]
view.CameraViewUp = [0, 1, 0]
view.CameraParallelProjection = 0
simple.ResetCamera(view)
simple.Render(view)
image = t.output_file("TestMocapBVHTake.png")
simple.SaveScreenshot(image, view, ImageResolution=[640, 480])
baseline = t.source_file("ParaView/Testing/Data/Baseline/TestMocapBVHTake.png")
check(t.compare_images(image, baseline), "screenshot at 5 s matches its baseline")

# The motion index of the Take output, against the angles computed independently (numpy).
index = simple.MotionIndex(Input=simple.OutputPort(reader, 1))
index.UpdatePipeline()
image_data = index.GetClientSideObject().GetOutputDataObject(0)
dims = image_data.GetDimensions()
check(tuple(dims) == (2752, 9, 1), "motion index 2752 x 9 x 1 (got %r)" % (dims,))
check(t.close(image_data.GetSpacing()[:1], [1 / 120], 1e-12), "index x spacing 1/120 s")
rows = image_data.GetFieldData().GetAbstractArray("RowNames")
names = [rows.GetValue(i) for i in range(rows.GetNumberOfValues())] if rows else []
expected_rows = ["RightHand", "LeftHand", "RightElbow", "LeftElbow", "Waist", "RightKnee",
                 "LeftKnee", "RightFoot", "LeftFoot"]
check(names == expected_rows, "index RowNames are the paper's nine rows (got %r)" % names)
sys.path.insert(0, t.source_file("Filters/MotionIndex/Testing/Python"))
import check_index_bvh  # noqa: E402  (numpy only, no MocapVTK code)
dialect, angles, _ = check_index_bvh.index_angles(path)
values = image_data.GetPointData().GetArray("Angle")
worst = 0.0
for r, row in enumerate(expected_rows):
    for f in range(dims[0]):
        worst = max(worst, abs(values.GetValue(r * dims[0] + f) - angles[row][f]))
check(worst < 1e-6, "index angles = the independent numpy computation (%s map; largest "
      "difference %.3g degrees)" % (dialect, worst))

derivative = simple.MotionIndexDerivative(Input=index)
derivative.Mode = "Physical"
derivative.UpdatePipeline()
velocity = derivative.GetClientSideObject().GetOutputDataObject(0)
check(velocity.GetPointData().GetArray("AngularVelocity") is not None,
      "Motion Index Derivative (Physical) gives AngularVelocity")
keys = simple.KeyFrames(Input=index)
keys.UpdatePipeline()
table = keys.GetClientSideObject().GetOutputDataObject(0)
check(0 < table.GetNumberOfRows() <= 32, "Key Frames: 1 to 32 key frames (got %d)"
      % table.GetNumberOfRows())

# A take filter, then the Skeleton filter: frames 600-719 (5 s to 6 s) of the take animate on
# their own, and their skeleton at 5.5 s is the original take's frame 660.
clip = simple.ExtractFrames(Input=simple.OutputPort(reader, 1), Begin=600, End=720)
clip_skeleton = simple.SkeletonAtTime(Input=clip)
clip_steps = list(clip_skeleton.TimestepValues)
check(len(clip_steps) == 120 and t.close([clip_steps[0], clip_steps[-1]], [5.0, 719 / 120], 1e-9),
      "Extract Frames 600-720 then Skeleton At Time: 120 time steps, 5 s to 5.992 s (got %d)"
      % len(clip_steps))
clip_skeleton.UpdatePipeline(5.5)
part = clip_skeleton.GetClientSideObject().GetOutputDataObject(0)
check(t.field_value(part, "Frame") == 60, "clip at 5.5 s shows the clip's frame 60")
check(part.GetNumberOfPoints() == joints and
      all(part.GetPoint(j) == take.GetPoint(660 * joints + j) for j in range(joints)),
      "clip at 5.5 s = the take's frame 660")

# A state file saved and loaded back gives the same pipeline.
state = t.output_file("TestMocapBVHTake.pvsm")
if os.path.exists(state):
    os.remove(state)
simple.SaveState(state)
check(os.path.getsize(state) > 0, "state file written")
simple.ResetSession()
check(simple.FindSource("walk") is None, "after ResetSession the reader is gone")
simple.LoadState(state)
reader = simple.FindSource("walk")
check(reader is not None and reader.GetXMLName() == "MocapBVHReader",
      "LoadState brings the BVH reader back")
if reader is not None:
    check(os.path.samefile(reader.FileName, path), "with its FileName")
    check(len(reader.TimestepValues) == 2752, "and its 2752 time steps")
    take = t.take_of(reader)
    check_skeleton_at(t.skeleton_at(reader, 5.0), 600, "after LoadState, time 5 s")
    loaded_index = [p for p in simple.GetSources().values() if p.GetXMLName() == "MocapMotionIndex"]
    check(len(loaded_index) == 1, "LoadState brings the Motion Index back")
t.finish()
