"""The plugin's newer proxies in pvbatch: Temporal Interpolator over a reader with default
settings, joint names as point data on request, Motion Index Table (the rows by name), Joint
Angles and Joint Limits on a BVH take; a Plug-in-Gait marker take (c3d.org sample_09
PlugInC3D.c3d) whose Skeleton output gets the body model's bones while its Take output keeps
the markers, and whose knee and hip flexion follow Vicon's own angles stored in the file; a
TRC whose rows keep irregular times (std_walking2_markers.trc: 0, 0.04, ..., 4.992 s); and an
HDF5 take (argument 1, made from Data/01_01.bvh by mocap-convert) equal to the BVH take."""
import math
import os
import sys

import mocap_paraview_testing as t
from paraview import servermanager, simple

t.load_plugin()
check = t.check
bvh = t.source_file("Data/01_01.bvh")
reader = simple.OpenDataFile(bvh)
take = t.take_of(reader)
J = 38

# Temporal Interpolator with every default: half way between frames 0 and 1 of the take.
interpolator = simple.TemporalInterpolator(Input=reader)
interpolator.UpdatePipeline(0.5 / 120)
mid = interpolator.GetClientSideObject().GetOutputDataObject(0)
check(mid is not None and mid.GetNumberOfPoints() == J,
      "Temporal Interpolator over the reader (defaults): %d points (got %s)"
      % (J, mid.GetNumberOfPoints() if mid else None))
if mid is not None and mid.GetNumberOfPoints() == J:
    want = [(a + b) / 2 for a, b in zip(take.GetPoint(0), take.GetPoint(J))]
    check(t.close(mid.GetPoint(0), want, 1e-9),
          "interpolated Hips at 0.5/120 s = mean of frames 0 and 1 (%r, got %r)"
          % (want, mid.GetPoint(0)))
    check(mid.GetPointData().GetAbstractArray("JointName") is None,
          "no string point array by default (PointNames off)")

reader.PointNames = 1
skeleton = t.skeleton_at(reader, 0.0)
names = skeleton.GetPointData().GetAbstractArray("JointName")
check(names is not None and names.GetValue(0) == "Hips",
      "PointNames on: point data JointName, joint 0 = Hips (got %s)"
      % (names.GetValue(0) if names else None))
reader.PointNames = 0

# Motion Index Table: the index rows as named columns, the same numbers as the image.
index = simple.MotionIndex(Input=simple.OutputPort(reader, 1))
table_proxy = simple.MotionIndexTable(Input=index)
table_proxy.UpdatePipeline()
image = index.GetClientSideObject().GetOutputDataObject(0)
table = table_proxy.GetClientSideObject().GetOutputDataObject(0)
rows = ["RightHand", "LeftHand", "RightElbow", "LeftElbow", "Waist", "RightKnee", "LeftKnee",
        "RightFoot", "LeftFoot"]
columns = [table.GetColumnName(c) for c in range(table.GetNumberOfColumns())]
check(columns == ["time"] + rows, "Motion Index Table columns: time + the 9 row names (got %r)"
      % columns)
check(table.GetNumberOfRows() == 2752, "Motion Index Table: 2752 rows (got %d)"
      % table.GetNumberOfRows())
angle = image.GetPointData().GetArray("Angle")
same = all(table.GetColumnByName(rows[r]).GetValue(f) == angle.GetValue(r * 2752 + f)
           for r in range(9) for f in (0, 1000, 2751))
check(same, "Motion Index Table values = the index image's Angle values")
check(t.close([table.GetColumnByName("time").GetValue(600)], [5.0], 1e-9),
      "Motion Index Table time of frame 600 = 5 s")

# Joint Angles and Joint Limits on the BVH take.
angles = simple.JointAngles(Input=simple.OutputPort(reader, 1))
angles.UpdatePipeline()
a = angles.GetClientSideObject().GetOutputDataObject(0)
knee = a.GetColumnByName("LeftKnee.flexion") if a else None
check(a is not None and a.GetNumberOfRows() == 2752 and knee is not None,
      "Joint Angles: 2752 rows with LeftKnee.flexion (got %s rows)"
      % (a.GetNumberOfRows() if a else None))
if knee is not None:
    values = [knee.GetValue(f) for f in range(a.GetNumberOfRows())]
    finite = [v for v in values if math.isfinite(v)]
    check(len(finite) > 2700 and -20 < min(finite) and max(finite) < 160 and
          max(finite) - min(finite) > 30,
          "LeftKnee.flexion of a jumping walk: finite, within -20..160 deg, moving > 30 deg "
          "(got %d finite, %.1f .. %.1f)" % (len(finite), min(finite or [0]), max(finite or [0])))
limits = simple.JointLimits(Input=simple.OutputPort(reader, 1))
limits.UpdatePipeline()
clamped = limits.GetClientSideObject().GetOutputDataObject(0)
report = limits.GetClientSideObject().GetOutputDataObject(1)
count = t.field_value(clamped, "ClampedSamples")
check(clamped.GetNumberOfPoints() == take.GetNumberOfPoints() and count is not None,
      "Joint Limits: the take's %d samples, field data ClampedSamples (got %d, %s)"
      % (take.GetNumberOfPoints(), clamped.GetNumberOfPoints(), count))
valid = clamped.GetPointData().GetArray("Valid")
moved = sum(1 for i in range(clamped.GetNumberOfPoints()) if valid.GetValue(i) == 2)
check(count is not None and moved == count,
      "Joint Limits: Valid 2 samples = ClampedSamples (%d, %s)" % (moved, count))
check(report.GetColumnByName("joint") is not None and report.GetColumnByName("limit") is not None,
      "Joint Limits output 1: a table with joint and limit columns")

# A Plug-in-Gait marker take: bones from the body model in the Skeleton output.
pig = t.corpus_file_or_skip("c3d.org/sample_09/PlugInC3D.c3d")
markers_reader = simple.OpenDataFile(pig)
markers = t.take_of(markers_reader)
marker_count = markers.GetFieldData().GetAbstractArray("JointNames").GetNumberOfValues()
body = t.skeleton_at(markers_reader, 1.0)
body_names = body.GetFieldData().GetAbstractArray("JointNames")
check(body.GetNumberOfPoints() == 15 and body_names.GetValue(0) == "Waist",
      "PlugInC3D Skeleton output: the body model's 15 joints from Waist (got %d points)"
      % body.GetNumberOfPoints())
check(body.GetNumberOfLines() >= 6,
      "PlugInC3D Skeleton output has the lower body's bones (got %d lines)"
      % body.GetNumberOfLines())
check(marker_count == 86, "its Take output keeps the 86 points (got %d)" % marker_count)
markers_reader.UseBodyJoints = 0
plain = t.skeleton_at(markers_reader, 1.0)
check(plain.GetNumberOfPoints() == 86 and plain.GetNumberOfLines() == 0,
      "UseBodyJoints off: the 86 points without bones (got %d, %d lines)"
      % (plain.GetNumberOfPoints(), plain.GetNumberOfLines()))
pig_angles = simple.JointAngles(Input=simple.OutputPort(markers_reader, 1))
pig_angles.UpdatePipeline()
pa = pig_angles.GetClientSideObject().GetOutputDataObject(0)
joint_names = [markers.GetFieldData().GetAbstractArray("JointNames").GetValue(j)
               for j in range(marker_count)]
valid = markers.GetPointData().GetArray("Valid")
for vicon, ours in (("LKneeAngles", "LeftKnee.flexion"), ("RHipAngles", "RightHip.flexion")):
    j = joint_names.index(vicon)
    column = pa.GetColumnByName(ours)
    xs, ys = [], []
    for f in range(pa.GetNumberOfRows()):
        v = column.GetValue(f)
        if valid.GetValue(f * marker_count + j) and math.isfinite(v):
            xs.append(v)
            ys.append(markers.GetPoint(f * marker_count + j)[0])
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    r = (sum((x - mx) * (y - my) for x, y in zip(xs, ys)) /
         math.sqrt(sum((x - mx) ** 2 for x in xs) * sum((y - my) ** 2 for y in ys)))
    check(n > 100 and r > 0.98, "Joint Angles %s follows Vicon's %s: r = %.4f over %d frames"
          % (ours, vicon, r, n))

# A TRC whose rows keep their own times.
trc = t.corpus_file_or_skip("opensim-core/OpenSim/Common/Test/std_walking2_markers.trc")
trc_reader = simple.OpenDataFile(trc)
trc_steps = list(trc_reader.TimestepValues)
check(len(trc_steps) == 126 and t.close([trc_steps[1], trc_steps[-1]], [0.04, 4.992], 1e-9),
      "std_walking2_markers.trc: 126 time steps, the rows' own 0.04 .. 4.992 s (got %d, %r)"
      % (len(trc_steps), trc_steps[-1:]))

# The HDF5 reader: the same take as the BVH it was converted from.
h5 = sys.argv[1] if len(sys.argv) > 1 else ""
check(os.path.isfile(h5), "the HDF5 take %s exists (made by mocap-convert)" % h5)
if os.path.isfile(h5):
    h5_reader = simple.OpenDataFile(h5)
    check(h5_reader is not None and h5_reader.GetXMLName() == "MocapHDF5Reader",
          "File > Open picks the MocapVTK HDF5 reader for .h5")
    h5_steps = list(h5_reader.TimestepValues)
    check(len(h5_steps) == 2752, "HDF5 take: 2752 time steps (got %d)" % len(h5_steps))
    h5_skeleton = t.skeleton_at(h5_reader, 5.0)
    bvh_skeleton = t.skeleton_at(reader, 5.0)
    worst = max(abs(x - y) for j in range(J)
                for x, y in zip(h5_skeleton.GetPoint(j), bvh_skeleton.GetPoint(j)))
    check(h5_skeleton.GetNumberOfPoints() == J and worst == 0.0,
          "HDF5 take at 5 s = the BVH take at 5 s (largest difference %g)" % worst)
t.finish()
