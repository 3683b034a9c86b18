"""The take database from Python: add a take, query it, find a clip cut from it."""
import os
import shutil
import tempfile
import unittest

import vtk  # noqa: F401
import mocapvtk

SOURCE = os.environ.get("MOCAP_SOURCE_DIR", ".")
SAMPLE = os.path.join(SOURCE, "Data", "01_01.bvh")


class PythonDatabase(unittest.TestCase):
    def test_add_query_and_similar(self):
        folder = tempfile.mkdtemp(prefix="mocapdb-py-")
        try:
            reader = mocapvtk.vtkMocapBVHReader()
            reader.SetFileName(SAMPLE)
            reader.Update()
            take = reader.GetOutput()
            db = mocapvtk.vtkMocapDatabase()
            db.SetPath(os.path.join(folder, "db"))
            self.assertTrue(db.AddTake(take, SAMPLE, "BVH", ""), db.GetLastError())
            self.assertEqual(db.GetNumberOfTakes(), 1)
            self.assertEqual(db.GetTakeName(0), "01_01")
            table = vtk.vtkTable()
            self.assertTrue(db.Query("duration > 20 and frame_rate >= 100", table))
            self.assertEqual(table.GetNumberOfRows(), 1)
            self.assertEqual(table.GetValueByName(0, "Frames").ToInt(), 2752)
            self.assertTrue(db.Query("duration > 30", table))
            self.assertEqual(table.GetNumberOfRows(), 0)
            self.assertFalse(db.Query("durration > 30", table))
            self.assertIn("unknown field", db.GetLastError())
            found = vtk.vtkTable()
            self.assertTrue(db.Similar(take, 600, 899, found), db.GetLastError())
            self.assertEqual(found.GetValueByName(0, "Name").ToString(), "01_01")
            self.assertLessEqual(abs(found.GetValueByName(0, "FirstFrame").ToInt() - 600), 4)
            self.assertEqual(found.GetValueByName(0, "Distance").ToDouble(), 0.0)
        finally:
            shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    unittest.main(verbosity=2)
