"""A motion-capture pipeline in pvpython (or pvbatch) with the MocapVTK plugin.

Opens a take, shows its skeleton at its key frames beside its motion index (with the row
names), and writes what it made to OUTPUT_DIR: skeleton-<frame>.png at every key frame,
index.png (the layout of both views), key_frames.csv and pipeline.pvsm (a state file that
the ParaView GUI opens with File > Load State).

Usage: pvbatch --force-offscreen-rendering mocap_pipeline.py PLUGIN TAKE OUTPUT_DIR
  PLUGIN  the plugin library (e.g. build/paraview/lib/paraview-plugins/MocapVTK/MocapVTK.so)
  TAKE    a .bvh, .c3d, .trc, .h5, .csv, .tsv or .sto take the motion index can cast
"""
import os
import sys

from paraview import simple

if len(sys.argv) != 4:
    print(__doc__)
    sys.exit(2)
plugin, take_file, output = sys.argv[1:]
os.makedirs(output, exist_ok=True)
simple.LoadPlugin(plugin, remote=False)  # its readers and filters join paraview.simple

# A reader proxy per format; File > Open (OpenDataFile) chooses it by the file's extension.
reader = simple.OpenDataFile(take_file)
if reader is None:
    print("%s: no reader for this file" % take_file)
    sys.exit(1)
times = reader.TimestepValues
print("%s: %s, %d frames, %.3f s to %.3f s"
      % (take_file, reader.GetXMLLabel(), len(times), times[0], times[-1]))

# Whole-take filters take the reader's Take output (port 1); the Skeleton output (port 0)
# follows the animation time.
index = simple.MotionIndex(Input=simple.OutputPort(reader, 1))
keys = simple.KeyFrames(Input=index, MaximumNumberOfKeyFrames=6)
simple.SaveData(os.path.join(output, "key_frames.csv"), proxy=keys)
keys.UpdatePipeline()
table = keys.GetClientSideObject().GetOutput()
key_times = [table.GetColumnByName("Time").GetTuple1(i) for i in range(table.GetNumberOfRows())]
key_frames = [int(table.GetColumnByName("Frame").GetTuple1(i))
              for i in range(table.GetNumberOfRows())]
print("key frames: %s" % ", ".join("%d (%.2f s)" % kt for kt in zip(key_frames, key_times)))

layout = simple.CreateLayout("Motion capture")
skeleton_view = simple.CreateView("RenderView")
skeleton_view.OrientationAxesVisibility = 0
simple.AssignViewToLayout(view=skeleton_view, layout=layout, hint=0)
skeleton = simple.Show(reader, skeleton_view)
skeleton.SetRepresentationType("Wireframe")
skeleton.RenderPointsAsSpheres = 1
skeleton.PointSize = 8
skeleton.LineWidth = 3
simple.ColorBy(skeleton, ("POINTS", "Side"))
skeleton.LookupTable = simple.GetColorTransferFunction("Side")
skeleton.LookupTable.ApplyPreset("Rainbow Uniform", True)

index_view = simple.CreateView("RenderView")
index_view.OrientationAxesVisibility = 0
index_view.InteractionMode = "2D"
layout.SplitVertical(0, 0.55)
simple.AssignViewToLayout(view=index_view, layout=layout, hint=2)
strip = simple.Show(index, index_view)
strip.SetRepresentationType("Slice")
simple.ColorBy(strip, ("POINTS", "Colour"))
strip.MapScalars = 0
# The image is time (s) along x and one row per feature along y: stretch y so rows read well,
# and label the rows at their left end.
duration = times[-1] - times[0]
strip.Scale = [1, duration / 30, 1]
index.UpdatePipeline()
row_names = index.GetClientSideObject().GetOutput().GetFieldData().GetAbstractArray("RowNames")
for row in range(row_names.GetNumberOfValues()):
    label = simple.Text(Text=row_names.GetValue(row))
    shown = simple.Show(label, index_view)
    shown.TextPropMode = "Billboard 3D Text"
    shown.BillboardPosition = [times[0] - duration * 0.01, row * duration / 30, 0]
    shown.Justification = "Right"
    shown.FontSize = 12
    shown.Color = [0, 0, 0]
index_view.Background = [1, 1, 1]
for view in (skeleton_view, index_view):
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:  # before ParaView 5.10
        pass
skeleton_view.Background = [1, 1, 1]
simple.ResetCamera(index_view)
index_view.CameraParallelProjection = 1
simple.ResetCamera(index_view)

# Step the animation to each key frame and save the skeleton there.
scene = simple.GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
simple.SetActiveView(skeleton_view)
simple.ResetCamera(skeleton_view)
for frame, time in zip(key_frames, key_times):
    scene.AnimationTime = time
    simple.SaveScreenshot(os.path.join(output, "skeleton-%05d.png" % frame), skeleton_view,
                          ImageResolution=[640, 480])
simple.SaveScreenshot(os.path.join(output, "index.png"), layout, ImageResolution=[1200, 800])
simple.SaveState(os.path.join(output, "pipeline.pvsm"))
print("wrote %d skeleton pictures, index.png, key_frames.csv and pipeline.pvsm to %s"
      % (len(key_frames), output))
