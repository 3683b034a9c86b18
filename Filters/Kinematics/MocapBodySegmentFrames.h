// Segment frames from the body model (VTK-free kernel): for a take of any marker set, IMU set or
// sensor rig that the body model recognises (Filters/Body), as vtkMocapBodyJoints gives it — the
// body's 15 roles as joints, with the waist and back sensor frames as orientations.
//
// Pelvis and thorax are the waist and back frames turned to the ISB axes. A limb segment has
// two points only (its proximal and distal joint centres), which fix its long axis Y but not
// its turn about it: its frame is the proximal segment's frame turned by the smallest rotation
// that brings the proximal Y onto the segment's Y (a swing). Flexion and ab-adduction are
// therefore measured, and axial rotation is not: SwingOnly marks those segments, and the angles
// of a joint whose distal segment is swing-only have no rotation (NaN), never a made-up 0.
#ifndef MocapBodySegmentFrames_h
#define MocapBodySegmentFrames_h

#include "MocapJointAngles.h"

#include <array>
#include <vector>

namespace mocap
{
class TakeView;
namespace kinematics
{
/// Segments whose frame fixes only the long axis (no axial reference).
using SwingOnlySegments = std::array<bool, SegmentCount>;

/**
 * Segment frames from `body`, a take of the body model's roles in mocap::body::Role order
 * (vtkMocapBodyJoints' output): pelvis from the Waist frame, thorax from the Back frame, thighs
 * hip to knee, shanks knee to foot (the ankle centre), upper arms shoulder to elbow, forearms
 * elbow to hand; no feet (the roles have no toe). A segment is missing at a frame where one of
 * its points or its proximal frame is. Returns false with `error` when `body` is not such a take.
 */
bool BodySegmentFrames(const TakeView& body, SegmentFrames& frames, SwingOnlySegments& swingOnly,
                       std::string& error);

/// Axial rotation NaN for every joint whose distal segment is swing-only.
void ClearUndefinedRotations(const SwingOnlySegments& swingOnly, long long frames,
                             std::vector<Angles>& angles);
} // namespace kinematics
} // namespace mocap

#endif
