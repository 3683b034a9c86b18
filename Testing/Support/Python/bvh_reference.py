"""An independent BVH reader and forward kinematics in numpy, written from the BVH format
description, to check mocap-convert's CSV: the same joints, positions and orientations.

It shares no code with the C++ reader: its own tokenizer, its own rotation matrices (built as
products of elementary rotations in the file's channel order), its own quaternion extraction.
The one reference BVH parser of the tests (the applications' tests, the motion index's
independent check, the ParaView plugin's tests): import it, do not write another.
"""
import numpy as np


def parse(path):
    tokens = open(path, "rb").read().decode("latin-1").split()
    i = 0
    joints = []  # dicts: name, parent, offset, channels
    stack = []
    channel_count = 0

    def take():
        nonlocal i
        i += 1
        return tokens[i - 1]

    assert take() == "HIERARCHY"
    while True:
        t = take()
        if t in ("ROOT", "JOINT"):
            name = take()
            # names with spaces: read until '{'
            while tokens[i] != "{":
                name += " " + take()
            joints.append({"name": name, "parent": stack[-1] if stack else -1,
                           "offset": np.zeros(3), "channels": [], "first": channel_count,
                           "end_site": False})
            stack.append(len(joints) - 1)
        elif t == "End":
            take()  # Site
            parent = stack[-1]
            joints.append({"name": joints[parent]["name"] + "_End", "parent": parent,
                           "offset": np.zeros(3), "channels": [], "first": channel_count,
                           "end_site": True})
            stack.append(len(joints) - 1)
        elif t == "OFFSET":
            joints[stack[-1]]["offset"] = np.array([float(take()) for _ in range(3)])
        elif t == "CHANNELS":
            n = int(take())
            joints[stack[-1]]["channels"] = [take() for _ in range(n)]
            joints[stack[-1]]["first"] = channel_count
            channel_count += n
        elif t == "{":
            pass
        elif t == "}":
            stack.pop()
        elif t == "MOTION":
            break
    assert take() == "Frames:"
    declared = int(take())
    assert take() == "Frame" and take() == "Time:"
    frame_time = float(take())
    values = np.array([float(v) for v in tokens[i:]])
    frames = len(values) // channel_count
    motion = values[: frames * channel_count].reshape(frames, channel_count)
    return joints, motion, frame_time, declared


def elementary(axis, degrees):
    a = np.radians(degrees)
    c, s = np.cos(a), np.sin(a)
    m = np.zeros(a.shape + (3, 3))
    if axis == "X":
        m[..., 0, 0] = 1; m[..., 1, 1] = c; m[..., 1, 2] = -s; m[..., 2, 1] = s; m[..., 2, 2] = c
    elif axis == "Y":
        m[..., 1, 1] = 1; m[..., 0, 0] = c; m[..., 0, 2] = s; m[..., 2, 0] = -s; m[..., 2, 2] = c
    else:
        m[..., 2, 2] = 1; m[..., 0, 0] = c; m[..., 0, 1] = -s; m[..., 1, 0] = s; m[..., 1, 1] = c
    return m


def forward_kinematics(joints, motion):
    """Global positions (F, J, 3) and rotation matrices (F, J, 3, 3)."""
    frames = motion.shape[0]
    positions = np.zeros((frames, len(joints), 3))
    rotations = np.zeros((frames, len(joints), 3, 3))
    for j, joint in enumerate(joints):
        local = np.broadcast_to(np.eye(3), (frames, 3, 3)).copy()
        translation = np.broadcast_to(joint["offset"], (frames, 3)).copy()
        for k, channel in enumerate(joint["channels"]):
            column = motion[:, joint["first"] + k]
            if channel.endswith("rotation"):
                local = local @ elementary(channel[0].upper(), column)
            else:
                # a position channel is the joint's whole local translation on its axis: it
                # replaces OFFSET there (Blender's and bvhio's reading; BVH.md)
                translation[:, "XYZ".index(channel[0].upper())] = column
        p = joint["parent"]
        if p < 0:
            rotations[:, j] = local
            positions[:, j] = translation
        else:
            rotations[:, j] = rotations[:, p] @ local
            positions[:, j] = positions[:, p] + np.einsum("fij,fj->fi", rotations[:, p],
                                                          translation)
    return positions, rotations


def quaternions(rotations):
    """(w, x, y, z) from rotation matrices (Shepperd's method), w >= 0."""
    m = rotations
    w = np.sqrt(np.maximum(0, 1 + m[..., 0, 0] + m[..., 1, 1] + m[..., 2, 2])) / 2
    x = np.sqrt(np.maximum(0, 1 + m[..., 0, 0] - m[..., 1, 1] - m[..., 2, 2])) / 2
    y = np.sqrt(np.maximum(0, 1 - m[..., 0, 0] + m[..., 1, 1] - m[..., 2, 2])) / 2
    z = np.sqrt(np.maximum(0, 1 - m[..., 0, 0] - m[..., 1, 1] + m[..., 2, 2])) / 2
    x = np.copysign(x, m[..., 2, 1] - m[..., 1, 2])
    y = np.copysign(y, m[..., 0, 2] - m[..., 2, 0])
    z = np.copysign(z, m[..., 1, 0] - m[..., 0, 1])
    return np.stack([w, x, y, z], axis=-1)


def matrices(q):
    """Rotation matrices from (w, x, y, z) quaternions."""
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
    ], -2)
