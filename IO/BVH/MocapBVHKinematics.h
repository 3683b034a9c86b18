// Forward kinematics of a BVH hierarchy: per frame, each joint's global rotation and position.
// A joint's local transform is a translation, then the rotations of its rotation channels
// composed in the order the file lists them
// (R = R_c1 * R_c2 * R_c3, so "Zrotation Xrotation Yrotation" gives Rz * Rx * Ry).
// The translation is OFFSET, except on the axes the joint has a position channel for: there
// the channel's value replaces OFFSET's (a position channel holds the whole local translation,
// as MotionBuilder writes it on every joint and as Blender and bvhio read it). The root follows
// the same rule; its OFFSET is (0, 0, 0) in nearly every file, where nothing changes.
// global = parent global * local. An End Site takes its parent's rotation.
#ifndef MocapBVHKinematics_h
#define MocapBVHKinematics_h

#include "MocapBVHParser.h"
#include "MocapVTKIOBVHModule.h" // for export macro

#include <cstddef>

namespace mocap
{
namespace bvh
{
/**
 * Fill `positions` (frames x joints x 3) and `orientations` (frames x joints x 4, quaternions
 * w, x, y, z) from `motion` (frames x ChannelCount, degrees and file length units). Lengths
 * are multiplied by `lengthScale`. Work is split across `threads` threads by frame.
 */
MOCAPVTKIOBVH_EXPORT void ForwardKinematics(const Document& doc, const double* motion,
  std::size_t frames, double lengthScale, double* positions, double* orientations, int threads);
} // namespace bvh
} // namespace mocap

#endif
