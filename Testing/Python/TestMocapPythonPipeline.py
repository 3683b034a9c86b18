"""The Python face of MocapVTK: import next to vtk, read a take, run it through a pipeline."""
import os
import sys
import tempfile
import unittest

import vtk  # noqa: F401  (the point is that both import side by side)
import mocapvtk
from vtkmodules.util.numpy_support import vtk_to_numpy

SOURCE = os.environ.get("MOCAP_SOURCE_DIR", ".")
SAMPLE = os.path.join(SOURCE, "Data", "01_01.bvh")
TWO_JOINTS = """HIERARCHY
ROOT Hip
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Yrotation Xrotation Zrotation
  JOINT Knee
  {
    OFFSET 10 0 0
    CHANNELS 3 Xrotation Yrotation Zrotation
  }
}
MOTION
Frames: 1
Frame Time: 0.01
1 2 3 90 0 0 0 0 0
"""


class PythonPipeline(unittest.TestCase):
    def test_every_public_class_is_importable(self):
        # every vtkMocap*.h header of a module folder is a wrapped class
        names = []
        for kit in ("Common", "IO", "Filters", "Parallel", "Rendering"):
            for folder, _, files in os.walk(os.path.join(SOURCE, kit)):
                if "Testing" in folder:
                    continue
                names += [f[:-2] for f in files if f.startswith("vtkMocap") and f.endswith(".h")]
        self.assertGreater(len(names), 10)
        for name in names:
            self.assertTrue(hasattr(mocapvtk, name), name)

    def test_read_a_take_and_see_its_arrays_in_numpy(self):
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "two.bvh")
            with open(path, "w") as f:
                f.write(TWO_JOINTS)
            reader = mocapvtk.vtkMocapBVHReader()
            reader.SetFileName(path)
            reader.Update()
            take = reader.GetOutput()
            self.assertEqual(mocapvtk.vtkMocapTake.Validate(take), "")
            self.assertEqual(mocapvtk.vtkMocapTake.GetNumberOfJoints(take), 2)
            self.assertEqual(mocapvtk.vtkMocapTake.GetFrameRate(take), 100.0)
            points = vtk_to_numpy(take.GetPoints().GetData())
            # the hip turned 90 degrees about y sends its +x offset of 10 along -z
            self.assertAlmostEqual(points[1][0], 1.0, places=12)
            self.assertAlmostEqual(points[1][2], -7.0, places=12)
            quaternion = vtk_to_numpy(take.GetPointData().GetArray("Orientation"))[0]
            self.assertAlmostEqual(quaternion[0], 0.5 ** 0.5, places=12)  # w first
            self.assertAlmostEqual(quaternion[2], 0.5 ** 0.5, places=12)  # about y

    def test_a_pipeline_reader_to_csv(self):
        if not os.path.exists(SAMPLE):
            self.skipTest("Data/01_01.bvh not present")
        reader = mocapvtk.vtkMocapBVHReader()
        reader.SetFileName(SAMPLE)
        with tempfile.TemporaryDirectory() as folder:
            out = os.path.join(folder, "take.csv")
            writer = mocapvtk.vtkMocapCSVWriter()
            writer.SetInputConnection(reader.GetOutputPort())
            writer.SetFileName(out)
            self.assertEqual(writer.Write(), 1)
            with open(out) as f:
                lines = f.read().splitlines()
            # header lines of the sensor table (Documentation/CSV.md), then the column row
            self.assertEqual(lines[0], "MocapSensorTable,1")
            start = [line.split(",")[0] for line in lines].index("frame")
            self.assertIn("FrameRate,120", lines[:start])
            header = lines[start].split(",")
            rows = len(lines) - start - 1
            self.assertEqual(header[:3], ["frame", "time", "Hips.x"])
            self.assertEqual(rows, 2752)

    def test_the_readme_example_runs(self):
        readme = open(os.path.join(SOURCE, "README.md")).read()
        code = readme.split("```python\n", 1)[1].split("```", 1)[0]
        with tempfile.TemporaryDirectory() as folder:
            os.symlink(os.path.join(SOURCE, "Data"), os.path.join(folder, "Data"))
            os.mkdir(os.path.join(folder, "results"))
            here = os.getcwd()
            os.chdir(folder)
            try:
                exec(compile(code, "README.md", "exec"), {})
            finally:
                os.chdir(here)
            reader = vtk.vtkPNGReader()
            reader.SetFileName(os.path.join(folder, "results", "velocity.png"))
            reader.Update()
            # one column per frame, nine rows of 8 pixels
            self.assertEqual(reader.GetOutput().GetDimensions()[:2], (2752, 72))

    def test_a_bad_file_reports_an_error_not_a_crash(self):
        reader = mocapvtk.vtkMocapBVHReader()
        reader.SetFileName("/nonexistent/take.bvh")
        reader.GlobalWarningDisplayOff()
        vtk.vtkObject.GlobalWarningDisplayOff()
        reader.Update()
        vtk.vtkObject.GlobalWarningDisplayOn()
        self.assertNotEqual(reader.GetErrorCode(), 0)
        self.assertEqual(reader.GetOutput().GetNumberOfPoints(), 0)


if __name__ == "__main__":
    sys.exit(0 if unittest.main(exit=False).result.wasSuccessful() else 1)
