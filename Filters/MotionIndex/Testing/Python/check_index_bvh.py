#!/usr/bin/python3
"""Independent check of the motion index of a BVH take (numpy only, no MocapVTK code).

Usage: check_index_bvh.py FILE.bvh ANGLES.csv [--tolerance DEG] [--summary]

Parses the BVH with the tests' one reference parser (Testing/Support/Python/bvh_reference.py:
a joint's rotation is its rotation channels composed in file order; global = parent global *
local), casts the roles of the body model
from the joint names (CMU/MotionBuilder, Biovision, MocapBank dialects), builds the waist and
back sensor frames by the rest-pose alignment (x = mean over frames of the left-minus-right
hip or shoulder vector in the joint's local axes, orthogonalised against the up axis Y; y = up;
z = x cross y), and computes the nine feature angles of Documentation/MotionIndex.md:
theta = asin(v . n / |v|) for the limbs (n = the frame's x axis), asin(z . up) for the waist.
Compares them with ANGLES.csv (columns: Frame, Time, then one column per row) and exits 1 when
any differs by more than the tolerance (default 1e-6 degrees).
"""
import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..", "..", "..", "Testing", "Support", "Python"))
import bvh_reference  # noqa: E402

DIALECTS = [
    # name, waist, back candidates, (shoulder, elbow, hand, hip, knee, foot) for the left side
    ("cmu", "Hips", ["Spine2", "Spine1", "Spine"],
     ["LeftArm", "LeftForeArm", "LeftHand", "LeftUpLeg", "LeftLeg", "LeftFoot"]),
    ("biovision", "Hips", ["Chest2", "Chest"],
     ["LeftUpArm", "LeftLowArm", "LeftHand", "LeftUpLeg", "LeftLowLeg", "LeftFoot"]),
    ("mocapbank", "Hips", ["Chest2", "Chest"],
     ["LeftShoulder", "LeftElbow", "LeftWrist", "LeftHip", "LeftKnee", "LeftAnkle"]),
]
ROWS = ["RightHand", "LeftHand", "RightElbow", "LeftElbow", "Waist",
        "RightKnee", "LeftKnee", "RightFoot", "LeftFoot"]


def right(name):
    return "Right" + name[4:] if name.startswith("Left") else name


def cast_roles(names):
    for dialect, waist, backs, left in DIALECTS:
        back = next((b for b in backs if b in names), None)
        limbs = left + [right(x) for x in left]
        if waist in names and back and all(x in names for x in limbs):
            return dialect, waist, back, left
    raise SystemExit("no dialect matches the joints: %s" % sorted(names))


def aligned_frames(rot, lateral_world, up):
    # lateral in local axes, summed over frames
    lateral_local = np.einsum("fji,fj->i", rot, lateral_world)
    x = lateral_local / np.linalg.norm(lateral_local)
    y = up - np.dot(up, x) * x
    y /= np.linalg.norm(y)
    x2 = x
    z = np.cross(x2, y)
    # the frames' axes in world: R * [x y z]
    align = np.stack([x2, y, z], axis=1)
    return rot @ align


def index_angles(path):
    joints, motion, frame_time, _ = bvh_reference.parse(path)
    positions, rotations = bvh_reference.forward_kinematics(joints, motion)
    names = {j["name"]: k for k, j in enumerate(joints) if not j["end_site"]}
    dialect, waist, back, left = cast_roles(names)
    P = lambda n: positions[:, names[n]]
    rot = lambda n: rotations[:, names[n]]
    up = np.array([0.0, 1.0, 0.0])
    lsh, lel, lha, lhi, lkn, lfo = left
    rsh, rel, rha, rhi, rkn, rfo = [right(x) for x in left]
    waist_frame = aligned_frames(rot(waist), P(lhi) - P(rhi), up)
    back_frame = aligned_frames(rot(back), P(lsh) - P(rsh), up)

    def limb(a, b, frame):
        v = P(b) - P(a)
        n = frame[:, :, 0]
        s = np.einsum("fi,fi->f", v, n) / np.linalg.norm(v, axis=1)
        return np.degrees(np.arcsin(np.clip(s, -1, 1)))

    out = {
        "RightHand": limb(rsh, rha, back_frame), "LeftHand": limb(lsh, lha, back_frame),
        "RightElbow": limb(rsh, rel, back_frame), "LeftElbow": limb(lsh, lel, back_frame),
        "Waist": np.degrees(np.arcsin(np.clip(waist_frame[:, :, 2] @ up, -1, 1))),
        "RightKnee": limb(rhi, rkn, waist_frame), "LeftKnee": limb(lhi, lkn, waist_frame),
        "RightFoot": limb(rhi, rfo, waist_frame), "LeftFoot": limb(lhi, lfo, waist_frame),
    }
    return dialect, out, frame_time


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("bvh")
    parser.add_argument("csv")
    parser.add_argument("--tolerance", type=float, default=1e-6)
    parser.add_argument("--summary", action="store_true")
    args = parser.parse_args()
    dialect, expected, _ = index_angles(args.bvh)
    table = np.genfromtxt(args.csv, delimiter=",", names=True)
    worst = 0.0
    for row in ROWS:
        got = table[row]
        want = expected[row]
        if got.shape != want.shape:
            print("%s: %d frames in the CSV, %d in the BVH" % (row, got.size, want.size))
            return 1
        diff = np.max(np.abs(got - want))
        worst = max(worst, diff)
        if args.summary:
            print("%-10s min %7.2f max %7.2f mean %7.2f  |diff| max %.2e"
                  % (row, want.min(), want.max(), want.mean(), diff))
    print("%s map, %d frames: largest difference %.3g degrees (tolerance %g)"
          % (dialect, expected["Waist"].size, worst, args.tolerance))
    return 0 if worst <= args.tolerance and math.isfinite(worst) else 1


if __name__ == "__main__":
    sys.exit(main())
