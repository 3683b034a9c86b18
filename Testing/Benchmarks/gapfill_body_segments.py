"""Body-map segments on a marker take.

Hides mid-take gaps of the ankle markers (the body model's foot roles, whose parent roles are
the knee markers) of a Plug-in-Gait take, fills them with the spline and with Auto, with
vtkMocapGapFill's UseBodyMap on and off, and prints the RMSE against the hidden truth (file
units). Documentation/Interpolation.md ("Segment lengths") has the figures, measured with
commit d1546d1, where UseBodyMap gave marker takes segments; since then it gives them to sensor
rigs only, so on a marker take both columns agree.

    PYTHONPATH=build/lib/python3.11/dist-packages /usr/bin/python3 \\
      Testing/Benchmarks/gapfill_body_segments.py $D/c3d.org/sample_09/PlugInC3D.c3d
"""
import random
import sys

import mocapvtk
import vtk

SPLINE, AUTO = 3, 0


def main(path):
    reader = mocapvtk.vtkMocapC3DReader()
    reader.SetFileName(path)
    reader.Update()
    take = reader.GetOutput()
    names_array = take.GetFieldData().GetAbstractArray("JointNames")
    names = [names_array.GetValue(i) for i in range(names_array.GetNumberOfValues())]
    joints = len(names)
    frames = take.GetNumberOfPoints() // joints
    valid_array = take.GetPointData().GetArray("Valid")
    valid = [int(valid_array.GetValue(i)) for i in range(frames * joints)]
    rng = random.Random(3)
    for length in (10, 20, 40):
        gaps = []
        for name in ("LANK", "RANK"):
            j = names.index(name)
            knee = names.index(name.replace("ANK", "KNE"))
            for _ in range(8):
                for _ in range(500):
                    a = rng.randrange(5, frames - length - 5)
                    around = range(a - 3, a + length + 3)
                    ankle_ok = all(valid[f * joints + j] == 1 for f in around)
                    through = range(a - 1, a + length + 1)
                    knee_ok = all(valid[f * joints + knee] == 1 for f in through)
                    if ankle_ok and knee_ok:
                        gaps.append((j, a))
                        break
        results = {}
        for method in (SPLINE, AUTO):
            for body in (0, 1):
                squared, samples = 0.0, 0
                for j, a in gaps:
                    hidden = vtk.vtkPolyData()
                    hidden.DeepCopy(take)
                    flags = hidden.GetPointData().GetArray("Valid")
                    for f in range(a, a + length):
                        flags.SetValue(f * joints + j, 0)
                    fill = mocapvtk.vtkMocapGapFill()
                    fill.SetMethod(method)
                    fill.SetUseBodyMap(body)
                    fill.SetInputData(hidden)
                    fill.Update()
                    out = fill.GetOutput()
                    for f in range(a, a + length):
                        p, q = out.GetPoint(f * joints + j), take.GetPoint(f * joints + j)
                        squared += sum((p[d] - q[d]) ** 2 for d in range(3))
                        samples += 1
                key = ("spline" if method == SPLINE else "auto", "bodymap" if body else "none")
                results[key] = round((squared / max(samples, 1)) ** 0.5, 3)
        print(path.split("/")[-1], length, len(gaps), "gaps", results, flush=True)


if __name__ == "__main__":
    main(sys.argv[1])
