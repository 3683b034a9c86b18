"""Seam jumps of edits (Documentation/Editing.md) on a BVH take: the largest frame-to-frame
joint displacement around each seam against the 99th percentile of that displacement over the
source take. Usage: source build/mocapvtk-env.sh; /usr/bin/python3 edit_seams.py FILE.bvh"""
import sys
import numpy as np
import mocapvtk
from vtkmodules.util.numpy_support import vtk_to_numpy

path = sys.argv[1]
r = mocapvtk.vtkMocapBVHReader(); r.SetFileName(path); r.Update()
take = r.GetOutput()
J = mocapvtk.vtkMocapTake.GetNumberOfJoints(take)

def jumps(t):
    p = vtk_to_numpy(t.GetPoints().GetData()).reshape(-1, J, 3)
    return np.r_[0.0, np.linalg.norm(np.diff(p, axis=0), axis=2).max(axis=1)]

typical = np.percentile(jumps(take), 99, method="inverted_cdf")
print(f"{path}: 99th percentile of frame-to-frame joint displacement {typical:.4f}")
for blend in (5, 10):
    for align in (True, False):
        for actions in ("cut 600:900", "cut 1200:1260", "copy 300:700; paste 2000",
                        "copy 2400:2700; paste 150"):
            l = mocapvtk.vtkMocapEditList(); l.SetBlendFrames(blend); l.SetAlign(align)
            l.SetSource(take); assert l.ApplyActions(actions), l.GetLastError()
            j = jumps(l.GetOutput())
            worst = [j[max(1, s - blend - 1):s + blend + 2].max()
                     for s in (l.GetLastSeam(i) for i in range(l.GetNumberOfLastSeams()))]
            print(f"  blend {blend:2d} align {str(align):5s} {actions:28s} seam worst "
                  + ", ".join(f"{w:.3f}" for w in worst)
                  + ("  OK" if max(worst) <= typical else "  ABOVE"))
