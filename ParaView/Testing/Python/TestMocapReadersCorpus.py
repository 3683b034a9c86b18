"""Every data file of the shared corpus through File > Open in pvbatch: the reader chosen by
extension, its time steps (one per frame of the take, 1/FrameRate apart from StartTime) and
the skeleton at the middle time (the take's frame there). A file the reader rejects prints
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
    check(len(steps) == frames, "%s: %d time steps for %d frames" % (name, len(steps), frames))
    if len(steps) == frames and frames > 1:
        check(t.close([steps[0], steps[-1]], [start, start + (frames - 1) / rate], 1e-9),
              "%s: times %.4f .. %.4f s at %g Hz" % (name, steps[0], steps[-1], rate))
        middle = frames // 2
        skeleton = t.skeleton_at(reader, steps[middle])
        same = skeleton.GetNumberOfPoints() == joints and all(
            t.same_point(skeleton.GetPoint(j), take.GetPoint(middle * joints + j))
            for j in range(joints))
        check(same, "%s: skeleton at %.4f s = take frame %d (%d joints)"
              % (name, steps[middle], middle, joints))
    simple.Delete(reader)
check(read >= 15, "%d of %d corpus files read as takes" % (read, len(files)))
t.finish()
