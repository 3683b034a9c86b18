"""Every reader and filter of the plugin is registered in pvbatch, with its extensions, its
"Motion Capture" menu category, and its properties with their defaults."""
import mocap_paraview_testing as t
from paraview import servermanager, simple

t.load_plugin()
check = t.check
pxm = servermanager.ActiveConnection.Session.GetSessionProxyManager()

READERS = {  # proxy -> extensions
    "MocapBVHReader": ["bvh"], "MocapC3DReader": ["c3d"], "MocapTRCReader": ["trc"],
    "MocapHDF5Reader": ["h5"], "MocapSensorTableReader": ["csv", "tsv"],
    "MocapOpenSimSTOReader": ["sto"],
}
PYTHON = {  # proxy -> its function in paraview.simple (from the label)
    "MocapSkeleton": "SkeletonAtTime", "MocapTrajectories": "Trajectories",
    "MocapMotionIndex": "MotionIndex", "MocapIndexDerivative": "MotionIndexDerivative",
    "MocapIndexStrip": "MotionIndexStrip", "MocapKeyFrames": "KeyFrames",
    "MocapExtractFrames": "ExtractFrames", "MocapRemoveFrames": "RemoveFrames",
    "MocapInsertTake": "InsertTake", "MocapConcatenateTakes": "ConcatenateTakes",
    "MocapResample": "ResampleTake", "MocapGapFill": "GapFill",
    "MocapBodyJoints": "BodyJoints", "MocapJointAngles": "JointAngles",
    "MocapJointLimits": "JointLimits", "MocapIndexTable": "MotionIndexTable",
}
FILTERS = {  # proxy -> {property: default}
    "MocapSkeleton": {"KeepMissingBones": 0, "PointNames": 0},
    "MocapTrajectories": {"Joints": "", "StartTime": 0.0, "EndTime": -1.0},
    "MocapMotionIndex": {"PlaneNormal": "X", "Rows": "", "BodyMap": "auto"},
    "MocapIndexDerivative": {"Mode": "PaperColour", "SmoothingWindow": 0.125,
                             "VelocityScale": 360.0, "AccelerationScale": 7200.0},
    "MocapIndexStrip": {"RowHeight": 8, "TargetWidth": 0},
    "MocapKeyFrames": {"MinimumSpacing": 0.25, "Threshold": 0.25,
                       "MaximumNumberOfKeyFrames": 32, "SmoothingWindow": 0.125},
    "MocapExtractFrames": {"Begin": 0.0, "End": -1.0, "RangeInSeconds": 0},
    "MocapRemoveFrames": {"Begin": 0.0, "End": -1.0, "RangeInSeconds": 0, "Align": 1,
                          "BlendFrames": 5},
    "MocapInsertTake": {"At": 0.0, "AtInSeconds": 0, "Align": 1, "BlendFrames": 5},
    "MocapConcatenateTakes": {"Align": 1, "BlendFrames": 5},
    "MocapResample": {"FrameRate": 60.0},
    "MocapGapFill": {"Method": "Auto", "AlphaMode": "Auto", "Alpha": 5.0, "MaxGap": 0,
                     "RestoreSegmentLengths": 1, "CorrectOrientations": 1},
    "MocapBodyJoints": {"BodyMap": "auto"},
    "MocapJointAngles": {"Source": "Auto"},
    "MocapJointLimits": {"LimitsFile": ""},
    "MocapIndexTable": {},
}

factory = servermanager.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
types = factory.GetSupportedFileTypes(servermanager.ActiveConnection.Session)
for name, extensions in READERS.items():
    check(pxm.GetPrototypeProxy("sources", name) is not None, "reader %s is registered" % name)
    check(callable(getattr(simple, name, None)), "pvpython: paraview.simple.%s" % name)
    for ext in extensions:
        check("*.%s" % ext in types, "File > Open lists *.%s" % ext)
    proxy = servermanager.CreateProxy("sources", name)
    check(proxy.GetProperty("FileName") is not None and
          proxy.GetProperty("TimestepValues") is not None,
          "%s has FileName and TimestepValues" % name)
    check(proxy.GetNumberOfOutputPorts() == 3 and
          [proxy.GetOutputPortName(i) for i in range(3)] == ["Skeleton", "Take", "Analog"],
          "%s has the outputs Skeleton, Take, Analog" % name)
    py = servermanager._getPyProxy(proxy)
    check(py.GetPropertyValue("UseBodyJoints") == 1 and py.GetPropertyValue("PointNames") == 0,
          "%s: UseBodyJoints defaults to on, PointNames to off" % name)

for name, defaults in FILTERS.items():
    prototype = pxm.GetPrototypeProxy("filters", name)
    check(prototype is not None, "filter %s is registered" % name)
    if prototype is None:
        continue
    check(callable(getattr(simple, PYTHON[name], None)),
          "pvpython: paraview.simple.%s" % PYTHON[name])
    hints = prototype.GetHints()
    menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
    check(menu is not None and menu.GetAttribute("category") == "Motion Capture",
          "%s is in the Motion Capture category" % name)
    proxy = servermanager._getPyProxy(servermanager.CreateProxy("filters", name))
    for prop, default in defaults.items():
        value = proxy.GetPropertyValue(prop)
        check(value == default, "%s.%s defaults to %r (got %r)" % (name, prop, default, value))
        doc = proxy.GetProperty(prop).GetDocumentation() if proxy.GetProperty(prop) else None
        check(doc is not None and len(doc.GetDescription().strip()) > 10,
              "%s.%s is documented" % (name, prop))
t.finish()
