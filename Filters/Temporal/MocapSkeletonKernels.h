// Kernels of the skeleton and trajectory views of a take: which frame a time falls on, which
// side of the body a joint is on, the bones of a skeleton and the measured runs of a joint.
// Plain arrays only; no VTK pipeline.
#ifndef MocapSkeletonKernels_h
#define MocapSkeletonKernels_h

#include "MocapVTKFiltersTemporalModule.h" // for export macro

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace mocap
{
namespace skeleton
{
/// Side of the body a joint belongs to, from its name.
enum Side : std::uint8_t
{
  Centre = 0,
  Left = 1,
  Right = 2
};

/**
 * The frame nearest to time `t` (seconds) in a take of `frames` frames at `rate` frames per
 * second starting at `start`, clamped to [0, frames - 1]; 0 when frames or rate is not
 * positive.
 */
MOCAPVTKFILTERSTEMPORAL_EXPORT long long FrameAtTime(
  double t, double start, double rate, long long frames);

/**
 * The frame whose time in `times` (`frames` values, increasing) is nearest to `t`, clamped to
 * [0, frames - 1]; the earlier frame on a tie; 0 when frames is not positive.
 */
MOCAPVTKFILTERSTEMPORAL_EXPORT long long FrameAtTime(
  double t, const double* times, long long frames);

/**
 * Whether `times` (`frames` values) can serve as frame times: every value finite and each
 * larger than the one before.
 */
MOCAPVTKFILTERSTEMPORAL_EXPORT bool AreFrameTimes(const double* times, long long frames);

/**
 * The side of a joint or marker from its name, by the conventions of the formats we read:
 * "Left..."/"Right..." anywhere (LeftUpLeg, Character1_RightHand), a leading L or R before an
 * upper-case letter, digit or separator (LHipJoint, RFHD, L_IAS, R.ASIS), a leading "l_"/"r_"
 * or a trailing "_l"/"_r"/".L"/".R" (OpenSim, Blender), "gauche"/"droite". A subject prefix
 * up to ':' (Vicon "Daphnee:LASI") is ignored. Everything else is Centre.
 */
MOCAPVTKFILTERSTEMPORAL_EXPORT Side JointSide(const std::string& name);

/// Whether a joint's name marks it as the head ("Head", "head", "HEAD_TOP"; not "Forehead").
MOCAPVTKFILTERSTEMPORAL_EXPORT bool IsHeadName(const std::string& name);

/**
 * The bones of a skeleton: (parent, child) for every joint whose parent is a valid index
 * other than itself, in joint order.
 */
MOCAPVTKFILTERSTEMPORAL_EXPORT std::vector<std::pair<int, int>> Bones(
  const int* parents, int joints);

/**
 * The runs [first, last] (inclusive frame numbers) of frames in [begin, end) at which a joint
 * is not missing: valid[f * stride] != 0. A gap of missing frames splits a run.
 */
MOCAPVTKFILTERSTEMPORAL_EXPORT std::vector<std::pair<long long, long long>> PresentRuns(
  const std::uint8_t* valid, long long stride, long long begin, long long end);
} // namespace skeleton
} // namespace mocap

#endif
