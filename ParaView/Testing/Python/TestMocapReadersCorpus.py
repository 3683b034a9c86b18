"""Every data file of the shared corpus through File > Open in pvbatch: the reader chosen by
extension, its time steps (one per frame of the take: its FrameTimes where the rows keep their
own, else 1/FrameRate apart from StartTime) and the skeleton at the middle time (the take's
frame there, with UseBodyJoints off; with it on, a take without bones that a body map knows
shows the body model's 15 joints with bones). A file the reader rejects prints
the reader's error (naming the file) and is counted; it must not crash pvbatch."""
import os

import mocap_paraview_testing as t
from paraview import simple

t.load_plugin()
folder = os.path.dirname(t.corpus_file_or_skip("MANIFEST.md"))
check = t.check
READER = {"bvh": "MocapBVHReader", "c3d": "MocapC3DReader", "trc": "MocapTRCReader",
          "h5": "MocapHDF5Reader", "csv": "MocapSensorTableReader",
          "tsv": "MocapSensorTableReader", "sto": "MocapOpenSimSTOReader"}


files = []
for base, _, names in os.walk(folder):
    files += [os.path.join(base, n) for n in names
              if os.path.splitext(n)[1][1:].lower() in READER]
files.sort()
check(len(files) >= 20, "%d corpus take files" % len(files))
read = 0
bodies = 0
for path in files:
    name = os.path.relpath(path, folder)
    ext = os.path.splitext(path)[1][1:].lower()
    reader = simple.OpenDataFile(path)
    if reader is None or reader.GetXMLName() != READER[ext]:
        check(False, "%s: File > Open picks %s" % (name, READER[ext]))
        continue
    try:
        reader.UpdatePipeline()
        take = reader.GetClientSideObject().GetOutputDataObject(1)
        frames = 0
        fd = take.GetFieldData()
        names = fd.GetAbstractArray("JointNames")
        joints = names.GetNumberOfValues() if names else 0
        frames = take.GetNumberOfPoints() // joints if joints else 0
    except Exception as error:  # a failed update raises in some ParaView versions
        frames = 0
        t.say("%s: %s" % (name, error))
    if frames == 0:
        t.say("note %s: not read as a take (the reader's message is above)" % name)
        simple.Delete(reader)
        continue
    read += 1
    steps = list(reader.TimestepValues)
    rate = t.field_value(take, "FrameRate")
    start = t.field_value(take, "StartTime") or 0.0
    own = fd.GetAbstractArray("FrameTimes")  # rows that keep their own times (TRC, tables)
    times = ([own.GetTuple1(f) for f in range(frames)]
             if own is not None and own.GetNumberOfTuples() == frames and
             all(own.GetTuple1(f) < own.GetTuple1(f + 1) for f in range(frames - 1))
             else [start + f / rate for f in range(frames)])
    check(len(steps) == frames, "%s: %d time steps for %d frames" % (name, len(steps), frames))
    if len(steps) == frames and frames > 1:
        check(t.close(steps, times, 1e-9),
              "%s: times %.4f .. %.4f s (the take's frame times)" % (name, steps[0], steps[-1]))
        middle = frames // 2
        # Default: a take without bones shows the body model's joints when a map knows it.
        body = t.skeleton_at(reader, steps[middle])
        if body.GetNumberOfPoints() == 15 and joints != 15:
            bodies += 1
            check(body.GetNumberOfLines() > 0, "%s: body joints with bones (%d lines)"
                  % (name, body.GetNumberOfLines()))
            t.say("note %s: Skeleton output = the body model (%s map), %d bones"
                  % (name, t.field_value(body, "BodyMap"), body.GetNumberOfLines()))
        reader.UseBodyJoints = 0
        skeleton = t.skeleton_at(reader, steps[middle])
        same = skeleton.GetNumberOfPoints() == joints and all(
            t.same_point(skeleton.GetPoint(j), take.GetPoint(middle * joints + j))
            for j in range(joints))
        check(same, "%s: skeleton at %.4f s = take frame %d (%d joints)"
              % (name, steps[middle], middle, joints))
    simple.Delete(reader)
check(read >= 15, "%d of %d corpus files read as takes" % (read, len(files)))
t.say("%d takes without bones showed the body model's joints" % bodies)
t.finish()
