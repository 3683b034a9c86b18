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
 * How the kernel computes the half-angle cosines and sines of the rotation channels, the only
 * part of its arithmetic that is not +, -, *, / or sqrt. It names the numbers a format 1.1+
 * take file recomputes (HDF5Schema.md, "derived arrays"), so both stay readable:
 * - Libm: std::cos and std::sin (glibc). Their last bit depends on the machine: glibc picks an
 *   FMA or an SSE2 implementation by CPU, and the two differ. What MocapVTK computed until
 *   2026-12-24; kept to read files named so.
 * - Portable: HalfAngleCosSin below, the same bits on every IEEE-754 machine (ctest's
 *   TestMocapBVHKinematics.WithoutFMA checks its pins under glibc's SSE2 maths), and cheaper:
 *   it runs on vector registers, where libm is called value by value. The default.
 */
enum class SinCos
{
  Libm = 1,
  Portable = 2
};

/**
 * cos and sin of half of `degrees` (an angle in degrees), from IEEE basic operations alone:
 * exact reduction to [-45, 45] degrees of the half angle, then fdlibm's minimax polynomials
 * (k_sin.c, k_cos.c) in radians. Within 2 ulp of the true values (tested against long double);
 * exactly 0 and +-1 at multiples of 90 degrees of the half angle; sin keeps the sign of zero.
 */
MOCAPVTKIOBVH_EXPORT void HalfAngleCosSin(double degrees, double& cosine, double& sine);

/**
 * Fill `positions` (frames x joints x 3) and `orientations` (frames x joints x 4, quaternions
 * w, x, y, z) from `motion` (frames x ChannelCount, degrees and file length units). Lengths
 * are multiplied by `lengthScale`. Work is split across `threads` threads by frame.
 */
MOCAPVTKIOBVH_EXPORT void ForwardKinematics(const Document& doc, const double* motion,
                                            std::size_t frames, double lengthScale,
                                            double* positions, double* orientations, int threads,
                                            SinCos sinCos = SinCos::Portable);
} // namespace bvh
} // namespace mocap

#endif
