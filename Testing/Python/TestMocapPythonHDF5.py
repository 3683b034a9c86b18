"""The take file read with h5py alone, as Documentation/HDF5Schema.md tells a reader to: the
format 1.1+ decimal-encoded BVH channels decode to the numbers of the BVH text, bit for bit
(numpy parses the text itself here), the derived placeholders say what they are, and the
1.0 layout's points are those the VTK reader gives."""
import os
import tempfile
import unittest

import numpy as np
import vtk  # noqa: F401
from vtk.util.numpy_support import vtk_to_numpy

import mocapvtk

try:
    import h5py
except ImportError:  # Debian's python3-h5py (setup.sh installs it)
    h5py = None

SOURCE = os.environ.get("MOCAP_SOURCE_DIR", ".")
SAMPLE = os.path.join(SOURCE, "Data", "01_01.bvh")


def bvh_motion_from_text(path):
    lines = open(path).read().split("\n")
    start = lines.index("MOTION") + 3
    rows = [line.split() for line in lines[start:] if line.strip()]
    return np.array([[float(t) for t in row] for row in rows])


def decode_decimal(dataset):
    """The recipe of HDF5Schema.md: running sums down the columns, s // 2 / 10**k, odd = -0.0."""
    s = np.cumsum(dataset[...].astype(np.int64), axis=0)
    k = dataset.attrs["decimal_exponents"]
    values = (s >> 1) / np.power(10.0, k)
    values[(s & 1) == 1] = -0.0
    return values


@unittest.skipIf(h5py is None, "h5py is not installed")
class PythonHDF5(unittest.TestCase):
    def write(self, compact):
        reader = mocapvtk.vtkMocapBVHReader()
        reader.SetFileName(SAMPLE)
        reader.Update()
        folder = tempfile.mkdtemp(prefix="mocap-h5py-", dir=os.environ.get("MOCAP_TEMP_DIR"))
        path = os.path.join(folder, "take.h5")
        writer = mocapvtk.vtkMocapHDF5Writer()
        writer.SetInputData(reader.GetOutput())
        writer.SetFileName(path)
        writer.SetCompact(compact)
        self.assertEqual(writer.Write(), 1)
        return reader.GetOutput(), path

    def test_compact_file(self):
        take, path = self.write(1)
        with h5py.File(path, "r") as f:
            self.assertEqual(f.attrs["mocapvtk_format_version"].decode(), "1.2")
            t = f["takes"]["take"]
            self.assertEqual(t.attrs["frames"], 2752)
            motion = t["field_data"]["BVH:Motion"]
            self.assertEqual(motion.attrs["encoding"].decode(), "decimal")
            decoded = decode_decimal(motion)
            text = bvh_motion_from_text(SAMPLE)
            self.assertEqual(decoded.shape, (2752, 96))
            # the same 64 bits, the sign of every zero included
            self.assertTrue(np.array_equal(decoded.view(np.uint64), text.view(np.uint64)))
            self.assertGreater(np.count_nonzero(np.signbit(decoded) & (decoded == 0)), 0)
            self.assertEqual(t["points"].shape, (0, 3))
            self.assertEqual(t["points"].attrs["derived"].decode(), "bvh_forward_kinematics_portable")
            self.assertEqual(t["points"].attrs["tuples"], 2752 * 38)
            self.assertEqual(t["point_data"]["Orientation"].shape, (0, 4))
            valid = t["point_data"]["Valid"][...].reshape(2752, 38)
            self.assertTrue((valid == 1).all())

    def test_plain_file(self):
        take, path = self.write(0)
        with h5py.File(path, "r") as f:
            self.assertEqual(f.attrs["mocapvtk_format_version"].decode(), "1.0")
            t = f["takes"]["take"]
            xyz = t["points"][...]
            expected = vtk_to_numpy(take.GetPoints().GetData())
            self.assertTrue(np.array_equal(xyz.view(np.uint64), expected.view(np.uint64)))
            names = [s.decode() for s in t["field_data"]["JointNames"][:, 0]]
            self.assertEqual(names[0], "Hips")

    def test_large_file_chunks_pass_hdf5s_own_checks(self):
        """Datasets of 1 MiB or more are filtered and checksummed by the writer itself, on all
        cores (and read back by the reader's own chunk decoder): here HDF5, under h5py, inflates
        them and verifies their Fletcher-32 sums, and gets the VTK reader's numbers."""
        lines = open(SAMPLE).read().split("\n")
        motion = lines.index("MOTION")
        rows = [line for line in lines[motion + 3:] if line.strip()]
        rows = (rows * 4)[:10000]  # 10,000 frames: points 9.1 MB, orientations 12.2 MB
        folder = tempfile.mkdtemp(prefix="mocap-h5py-", dir=os.environ.get("MOCAP_TEMP_DIR"))
        bvh = os.path.join(folder, "long.bvh")
        with open(bvh, "w") as out:
            out.write("\n".join(lines[:motion + 1] + ["Frames: %d" % len(rows)]
                                + [lines[motion + 2]] + rows) + "\n")
        reader = mocapvtk.vtkMocapBVHReader()
        reader.SetFileName(bvh)
        reader.Update()
        path = os.path.join(folder, "long.h5")
        writer = mocapvtk.vtkMocapHDF5Writer()
        writer.SetInputData(reader.GetOutput())
        writer.SetFileName(path)
        writer.SetCompact(0)
        self.assertEqual(writer.Write(), 1)
        with h5py.File(path, "r") as f:
            t = f["takes"]["take"]
            self.assertTrue(t["points"].fletcher32)
            self.assertGreaterEqual(t["points"].id.get_storage_size(), 1 << 20)
            xyz = t["points"][...]
            wxyz = t["point_data"]["Orientation"][...]
        take = reader.GetOutput()
        self.assertEqual(xyz.shape, (10000 * 38, 3))
        self.assertTrue(np.array_equal(
            xyz.view(np.uint64), vtk_to_numpy(take.GetPoints().GetData()).view(np.uint64)))
        self.assertTrue(np.array_equal(
            wxyz.view(np.uint64),
            vtk_to_numpy(take.GetPointData().GetArray("Orientation")).view(np.uint64)))


if __name__ == "__main__":
    unittest.main()
