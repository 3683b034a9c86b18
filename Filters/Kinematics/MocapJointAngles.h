// Joint angles (VTK-free kernel): ISB segment frames of a take (Wu et al. 2002, 2005) and the
// flexion, ab-adduction and axial rotation of hips, knees, ankles, shoulders and elbows from
// them, by the joint coordinate system's Cardan sequence Z-X-Y (Grood & Suntay 1983).
// Documentation/JointAngles.md states every axis and sign.
//
// Segment frames are rotation matrices whose columns are the segment's ISB axes in world
// coordinates: X anterior, Y superior (from the distal joint towards the proximal one), Z to
// the subject's right, for both sides.
#ifndef MocapJointAngles_h
#define MocapJointAngles_h

#include "MocapVTKFiltersKinematicsModule.h" // for export macro

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <string>
#include <vector>

namespace mocap
{
class TakeView;

namespace kinematics
{
enum class Segment : int
{
  Pelvis = 0,
  Thorax,
  LeftThigh,
  RightThigh,
  LeftShank,
  RightShank,
  LeftFoot,
  RightFoot,
  LeftUpperArm,
  RightUpperArm,
  LeftForearm,
  RightForearm
};
constexpr int SegmentCount = 12;

enum class Joint : int
{
  LeftHip = 0,
  RightHip,
  LeftKnee,
  RightKnee,
  LeftAnkle,
  RightAnkle,
  LeftShoulder,
  RightShoulder,
  LeftElbow,
  RightElbow
};
constexpr int JointCount = 10;

/// "LeftHip", ... as in the CSV column names.
MOCAPVTKFILTERSKINEMATICS_EXPORT const char* JointName(Joint joint);
/// The proximal and distal segments of a joint.
MOCAPVTKFILTERSKINEMATICS_EXPORT Segment ProximalSegment(Joint joint);
MOCAPVTKFILTERSKINEMATICS_EXPORT Segment DistalSegment(Joint joint);
MOCAPVTKFILTERSKINEMATICS_EXPORT bool IsLeft(Joint joint);

/// Flexion, abduction, rotation in degrees (flexion, abduction and internal rotation positive;
/// the ankle's flexion is dorsiflexion).
struct Angles
{
  double Flexion = 0.0;
  double Abduction = 0.0;
  double Rotation = 0.0;
};

/// R = Rz(a) Rx(b) Ry(c): the angles a, b, c in radians, b in [-pi/2, pi/2].
MOCAPVTKFILTERSKINEMATICS_EXPORT void CardanZXY(const Eigen::Matrix3d& R, double& a, double& b,
                                                double& c);
MOCAPVTKFILTERSKINEMATICS_EXPORT Eigen::Matrix3d FromCardanZXY(double a, double b, double c);

/// The angles of `joint` from the world frames of its proximal and distal segments.
MOCAPVTKFILTERSKINEMATICS_EXPORT Angles JointAngles(Joint joint, const Eigen::Matrix3d& proximal,
                                                    const Eigen::Matrix3d& distal);
/// The relative rotation (distal in proximal) that gives `angles` at `joint`.
MOCAPVTKFILTERSKINEMATICS_EXPORT Eigen::Matrix3d RelativeRotation(Joint joint,
                                                                  const Angles& angles);

/// World frames of every segment at every frame; a frame is valid only where `Has` is set.
struct SegmentFrames
{
  long long Frames = 0;
  /// F x SegmentCount rotation matrices.
  std::vector<Eigen::Matrix3d> R;
  std::vector<char> Has;
  /// Where each segment came from (a joint name, or the markers), for the docs and messages.
  std::array<std::string, SegmentCount> Source;

  const Eigen::Matrix3d& At(long long f, Segment s) const
  {
    return this->R[f * SegmentCount + static_cast<int>(s)];
  }
  bool Valid(long long f, Segment s) const
  {
    return this->Has[f * SegmentCount + static_cast<int>(s)] != 0;
  }
};

/// Which joint of a skeleton take rotates each segment, and its rest-pose ISB frame.
struct SkeletonSegments
{
  std::array<int, SegmentCount> Joint{};
  std::array<Eigen::Matrix3d, SegmentCount> Rest;
};

/**
 * Segment frames of a skeleton take with global orientations (BVH): the body's rest frame from
 * the rest pose (up: waist to back; right: left hip to right hip), each limb segment's rest
 * frame turned from it by the smallest rotation that brings Y onto the bone (so a T-pose's arms
 * are at 90 degrees of abduction, a rest pose with legs down at 0), and at frame f the segment's
 * joint orientation times its rest frame. `roleJoints` gives the joint indices of the body
 * model's roles Waist, Back, L/R Shoulder, Elbow, Hand, Hip, Knee, Foot (-1 where absent), as
 * named in `RoleOrder`.
 */
constexpr int RoleOrderCount = 14;
MOCAPVTKFILTERSKINEMATICS_EXPORT extern const char* const RoleOrder[RoleOrderCount];
MOCAPVTKFILTERSKINEMATICS_EXPORT bool SkeletonFrames(
  const TakeView& take, const std::array<int, RoleOrderCount>& roleJoints, SegmentFrames& frames,
  std::string& error, SkeletonSegments* segments = nullptr);

/**
 * Segment frames of a sensor rig (Documentation/SensorTable.md: each sensor's x to the
 * subject's left, y up, z forward in the reference pose, standing with the arms out in a
 * T-pose). Each sensor lies on the bone from its parent joint to its own
 * (mocap::body::BoneAxis): pelvis = waist sensor, thorax = back sensor, thigh = knee sensor,
 * shank = foot sensor, upper arm = elbow sensor, forearm = hand sensor; no sensor turns with the
 * foot, so there is no foot frame and no ankle angle. A segment's ISB frame is its sensor's
 * orientation times a fixed rest frame: X = z, Y = y, Z = -x, with the arms' Y turned onto the
 * bone by the smallest rotation (the T-pose is 90 degrees of abduction). `roles` as for
 * SkeletonFrames (the sensors of the roles Waist, Back, Elbow, Hand, Knee, Foot).
 */
MOCAPVTKFILTERSKINEMATICS_EXPORT bool SensorFrames(const TakeView& take,
                                                   const std::array<int, RoleOrderCount>& roles,
                                                   SegmentFrames& frames, std::string& error);
/// Plug-in-Gait marker names for the lower body (one side's names, L prefix; R mirrored).
struct LowerBodyMarkers
{
  int LASI = -1, RASI = -1, LPSI = -1, RPSI = -1, SACR = -1;
  std::array<int, 2> THI{ -1, -1 }, KNE{ -1, -1 }, TIB{ -1, -1 }, ANK{ -1, -1 }, HEE{ -1, -1 },
    TOE{ -1, -1 }; ///< [0] left, [1] right
};
/// Find the markers by name (case-insensitive, "Subject:" prefix ignored); false if a pelvis
/// marker set is missing.
MOCAPVTKFILTERSKINEMATICS_EXPORT bool FindLowerBodyMarkers(const std::vector<std::string>& names,
                                                           LowerBodyMarkers& markers,
                                                           std::string& missing);
/**
 * Pelvis, thigh, shank and foot frames from Plug-in-Gait-style markers: pelvis from the ASIS and
 * PSIS (or sacrum) markers; hip centre by Bell et al. (1989) regression (`hipRegression`:
 * lateral, down, back as fractions of the inter-ASIS distance); thigh Y from the lateral knee
 * marker to the hip centre, X normal to the plane of hip centre, knee and thigh markers; shank
 * likewise with knee, ankle and tibia markers; foot X from heel to toe.
 */
MOCAPVTKFILTERSKINEMATICS_EXPORT void MarkerFrames(const TakeView& take,
                                                   const LowerBodyMarkers& markers,
                                                   const Eigen::Vector3d& hipRegression,
                                                   SegmentFrames& frames);

/// F x JointCount angles; NaN where a joint's two segments are not both valid.
MOCAPVTKFILTERSKINEMATICS_EXPORT std::vector<Angles> ComputeAngles(const SegmentFrames& frames);
} // namespace kinematics
} // namespace mocap

#endif
