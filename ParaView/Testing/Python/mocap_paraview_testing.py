"""Shared helpers of the plugin's pvbatch tests (run by ParaView/Testing/run-pvbatch.sh).

Environment: MOCAP_PARAVIEW_PLUGIN (the plugin's .so), MOCAP_SOURCE_DIR (the source tree),
MOCAP_DATA_DIR (the shared corpus; tests that need it skip without it), MOCAP_TEST_OUTPUT (a
scratch folder for screenshots and state files).
"""
import math
import os
import sys

from paraview import simple

SKIP_CODE = 77
FAILURES = []


def say(text):
    """Print straight to the process's stdout: pvbatch's own stream is lost by os._exit."""
    sys.__stdout__.write(text + "\n")
    sys.__stdout__.flush()


def plugin_path():
    return os.environ["MOCAP_PARAVIEW_PLUGIN"]


def load_plugin():
    """Load the MocapVTK plugin into this pvbatch session; its proxies join paraview.simple."""
    simple.LoadPlugin(plugin_path(), remote=False)


def source_file(relative):
    return os.path.join(os.environ["MOCAP_SOURCE_DIR"], relative)


def output_file(name):
    folder = os.environ.get("MOCAP_TEST_OUTPUT", ".")
    os.makedirs(folder, exist_ok=True)
    return os.path.join(folder, name)


def corpus_file_or_skip(relative):
    """The corpus file's path, or exit with ctest's skip code when the corpus is absent."""
    folder = os.environ.get("MOCAP_DATA_DIR", "")
    path = os.path.join(folder, relative) if folder else ""
    if not path or not os.path.isfile(path):
        say("SKIP: corpus file %s not found (MOCAP_DATA_DIR=%r)" % (relative, folder))
        os._exit(SKIP_CODE)
    return path


def check(condition, what):
    """Record one check; a failed one is printed and makes finish() exit 1."""
    if condition:
        say("ok   %s" % what)
    else:
        say("FAIL %s" % what)
        FAILURES.append(what)


def close(a, b, tolerance):
    return all(math.isfinite(x) and math.isfinite(y) and abs(x - y) <= tolerance
               for x, y in zip(a, b)) and len(a) == len(b)


def same_point(a, b):
    """Equal coordinates, where NaN (a missing sample) equals NaN."""
    return all(x == y or (x != x and y != y) for x, y in zip(a, b))


def finish():
    """Exit 1 when a check failed, 0 otherwise. The process ends at once: ParaView 5.11's
    teardown of views after ResetSession/LoadState can end in an X error (GLXBadContext) that
    turns a passed test into exit status 1."""
    if FAILURES:
        say("%d check(s) failed: %s" % (len(FAILURES), "; ".join(FAILURES)))
        os._exit(1)
    say("all checks passed")
    os._exit(0)


def skeleton_at(reader, time):
    """Update `reader` (an animated take reader proxy) at `time`; its skeleton (port 0)."""
    reader.UpdatePipeline(time)
    return reader.GetClientSideObject().GetOutputDataObject(0)


def take_of(reader):
    """The whole take (port 1) of an animated take reader proxy, brought up to date."""
    reader.UpdatePipeline()
    return reader.GetClientSideObject().GetOutputDataObject(1)


def field_value(data, name, index=0):
    array = data.GetFieldData().GetAbstractArray(name)
    if array is None:
        return None
    if hasattr(array, "GetValue") and array.GetDataTypeAsString() == "string":
        return array.GetValue(index)
    return array.GetTuple1(index)


def compare_images(image, baseline, threshold=10, max_average_error=2.0):
    """Compare the PNG `image` with the PNG `baseline` (vtkImageDifference); True if alike."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.vtkImagingCore import vtkImageDifference
    if not os.path.isfile(baseline):
        say("no baseline %s; the new image is %s" % (baseline, image))
        return False
    readers = []
    for path in (image, baseline):
        r = vtkPNGReader()
        r.SetFileName(path)
        r.Update()
        readers.append(r)
    diff = vtkImageDifference()
    diff.SetInputConnection(readers[0].GetOutputPort())
    diff.SetImageConnection(readers[1].GetOutputPort())
    diff.SetThreshold(threshold)
    diff.Update()
    error = diff.GetThresholdedError()
    say("image %s vs baseline %s: thresholded error %.3f (at most %.3f)"
          % (image, baseline, error, max_average_error))
    return error <= max_average_error
