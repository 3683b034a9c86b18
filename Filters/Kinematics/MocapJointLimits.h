// Range-of-motion limits (VTK-free kernel): a range per joint angle, the default table of
// normal values of the American Academy of Orthopaedic Surgeons (AAOS, "Joint Motion: Method
// of Measuring and Recording", 1965; the values as tabulated by Norkin & White, "Measurement
// of Joint Motion", and Greene & Heckman, "The Clinical Measurement of Joint Motion", AAOS
// 1994), JSON overrides, and the clamp: a joint outside its range is brought to the limit by
// one rotation of the distal segment and everything below it about the joint centre.
#ifndef MocapJointLimits_h
#define MocapJointLimits_h

#include "MocapJointAngles.h"
#include "MocapVTKFiltersKinematicsModule.h" // for export macro

#include <array>
#include <string>
#include <vector>

namespace mocap
{
namespace kinematics
{
/// Degrees: [component][0] minimum, [component][1] maximum; component 0 flexion, 1 abduction,
/// 2 rotation (signs as Angles). A component with minimum > maximum is not limited.
struct Range
{
  std::array<std::array<double, 2>, 3> Limits{};
  /// Where the values come from (e.g. "AAOS" or "ours: AAOS lists none").
  std::array<std::string, 3> Source;
};

struct LimitTable
{
  std::array<Range, JointCount> Joints;
  /// Shoulder flexion and rotation are not clamped where |abduction| exceeds this: the Z-X-Y
  /// sequence's gimbal lock is at 90 degrees of abduction, where they are not defined.
  double ShoulderGimbalGuard = 75.0;
};

/// The default table (Documentation/JointAngles.md lists it with its sources).
MOCAPVTKFILTERSKINEMATICS_EXPORT LimitTable DefaultLimits();

/**
 * Apply overrides from JSON text: an object whose keys are "<Joint>.<angle>" (e.g.
 * "LeftKnee.flexion") or "<Joint without side>.<angle>" (e.g. "Knee.flexion", both sides),
 * each with a [min, max] array in degrees, or null to remove the limit. Returns false with
 * `error` naming the key and the problem.
 */
MOCAPVTKFILTERSKINEMATICS_EXPORT bool ApplyLimitOverrides(const std::string& json,
                                                          LimitTable& table, std::string& error);

/// One clamped angle.
struct Clamp
{
  long long Frame = 0;
  Joint Which = Joint::LeftHip;
  int Component = 0;     ///< 0 flexion, 1 abduction, 2 rotation
  double Value = 0.0;    ///< the angle before, degrees
  double Limit = 0.0;    ///< the limit it was brought to
  double Rotation = 0.0; ///< the angle of the correcting rotation, degrees
};

/// The arrays of a skeleton take that the clamp moves.
struct SkeletonArrays
{
  long long Frames = 0;
  int Joints = 0;
  double* Positions = nullptr;    ///< 3 per sample
  double* Orientations = nullptr; ///< 4 (w, x, y, z) per sample
  std::uint8_t* Valid = nullptr;
  std::vector<int> Parents;
};

/**
 * Clamp every joint of every frame to `table`, proximal joints first (hips and shoulders, then
 * knees and elbows, then ankles), recomputing angles after each correction. `segments` say
 * which joint rotates each segment and its rest frame (SkeletonFrames); the correcting
 * rotation turns the distal segment's joint and all its descendants about the joint's
 * position (lengths are kept). Clamped samples get Valid 2. Returns the clamps.
 */
MOCAPVTKFILTERSKINEMATICS_EXPORT std::vector<Clamp> ClampSkeleton(SkeletonArrays& take,
                                                                  const LimitTable& table,
                                                                  const SkeletonSegments& segments,
                                                                  long long& clampedSamples);
} // namespace kinematics
} // namespace mocap

#endif
