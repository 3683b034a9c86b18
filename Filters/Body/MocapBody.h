// The body model of the motion index (Documentation/MotionIndex.md): the roles the index needs,
// the body map that says which joints, markers or sensors of a take play them, and the kernel
// that evaluates a map on a take into role positions and the waist and back sensor frames.
//
// The sensor frame convention: right-handed, x lateral pointing to the subject's LEFT, y up and
// z forward in the neutral standing pose. A role frame is stored as a 3x3 rotation matrix whose
// columns are the sensor's x, y, z axes in world (take) coordinates.
#ifndef MocapBody_h
#define MocapBody_h

#include "MocapVTKFiltersBodyModule.h" // for export macro

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "vtkType.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace mocap
{
class TakeView;

namespace body
{
/// The roles of the body model, in a fixed order.
enum class Role : int
{
  Waist = 0,
  Back,
  Head,
  RightShoulder,
  LeftShoulder,
  RightElbow,
  LeftElbow,
  RightHand,
  LeftHand,
  RightHip,
  LeftHip,
  RightKnee,
  LeftKnee,
  RightFoot,
  LeftFoot,
};
constexpr int RoleCount = 15;
/// The roles that carry a frame (orientation): the waist and the back.
constexpr int FrameRoleCount = 2;

/// "Waist", "RightShoulder", ...
MOCAPVTKFILTERSBODY_EXPORT const char* RoleName(Role role);
/// The role called `name` (exact, case-insensitive); false when there is none.
MOCAPVTKFILTERSBODY_EXPORT bool RoleFromName(const std::string& name, Role& role);

/// A direction between two centroids of markers (or joints): from -> to.
/// "@RightHip" in From / To stands for the position of a role fixed in a segment
/// (PositionSource::Fixed or Functional), e.g. a pelvis levelled between functional hip centres.
struct AxisFromPoints
{
  int Axis = -1; ///< 0 = x, 1 = y, 2 = z of the frame being built
  std::vector<std::string> From;
  std::vector<std::string> To;
};

/// Where a frame role (waist, back) gets its orientation.
struct FrameSource
{
  enum Kind
  {
    None,        ///< the role has no frame
    Orientation, ///< the Orientation of joint `Joint`, times an alignment
    Points       ///< built from marker positions: Primary axis exact, Secondary orthogonalised
  };
  enum AlignmentKind
  {
    Identity, ///< the joint's orientation already is the sensor frame (a sensor rig)
    RestPose, ///< the joint's local axes are the world axes in the rest pose (BVH); see docs
    Given,    ///< a fixed rotation `Alignment` (sensor axes in the joint's local frame)
    Calibration ///< the first valid frame is the neutral pose (OpenSense IMUs): the frame there
                ///< is (x left, y up, z forward), forward = the horizontal part of `Heading`
  };
  Kind Type = None;
  std::string Joint;
  AlignmentKind AlignmentType = Identity;
  Eigen::Quaterniond Alignment = Eigen::Quaterniond::Identity();
  /// Calibration: the sensor axis that points forward in the neutral pose (OpenSense's
  /// base_heading_axis; -z for its examples), of the joint `HeadingJoint` ("" = `Joint`).
  Eigen::Vector3d Heading{ 0.0, 0.0, -1.0 };
  std::string HeadingJoint;
  AxisFromPoints Primary;
  /// Points: the second axis; ignored when `SecondaryIsUp`.
  AxisFromPoints Secondary;
  /// Points: the second axis is the take's up direction (Secondary.Axis names which one), for
  /// a frame built from two points only (a pelvis from the ASIS or the hips alone). Such a
  /// frame is level by construction: it gives the limbs a lateral axis but no tilt, so the
  /// Waist row (the pelvis's forward tilt) is missing for it.
  bool SecondaryIsUp = false;
};

/// Where a role gets its position.
struct PositionSource
{
  enum Kind
  {
    None,         ///< the role is not mapped
    Points,       ///< the centroid of `Names`, plus `Offset` in frame `OffsetFrame`
    HipRegression, ///< Bell, Brand & Pedersen (1989) hip joint centre from the two ASIS markers
    Segment, ///< orientation only: the role `ParentRole` + `Length` along the sensor `Names[0]`'s
            ///< segment axis (the up direction turned by the sensor's rotation since its first
            ///< valid frame, times `Sign`), + `Offset` in `OffsetFrame`; metres when the take
            ///< has no length unit
    Fixed,  ///< a point fixed in a moving segment: `Names` is one oriented joint (a sensor: its
            ///< position and Orientation) or three or more markers (a cluster, posed each frame
            ///< by fitting `Reference`, their positions in the segment's frame); `Offset` is
            ///< the point in the segment's frame, in the take's length unit
    Functional ///< a joint centre from the take's own motion (MocapBodyFunctional.h): the
               ///< centre of rotation of segment `Distal` (SCoRE), or of the positions of role
               ///< `DistalRole` (sphere fit), in segment `Names` (a sensor or a cluster, as for
               ///< Fixed). ResolveRestPoseAlignments turns it into a Fixed source when the fit
               ///< passes its quality test and into `Fallback` (or None) otherwise; until then it
               ///< evaluates as `Fallback`
  };
  Kind Type = None;
  /// Points: the joints / markers averaged. HipRegression: {left ASIS, right ASIS}.
  std::vector<std::string> Names;
  /// Points: offset in metres in the frame `OffsetFrame`. HipRegression: the lateral, vertical
  /// and forward distances from the mid-ASIS point as fractions of the inter-ASIS distance.
  Eigen::Vector3d Offset = Eigen::Vector3d::Zero();
  /// "" (no offset), "self" (the sensor frame of the first of `Names`: its Orientation), or the
  /// name of a frame role ("Waist", "Back").
  std::string OffsetFrame;
  /// HipRegression: +1 left, -1 right.
  int Side = 0;
  /// Segment: the role this one hangs from (-1: the origin).
  int ParentRole = -1;
  /// Segment: the segment's length in metres (0: none).
  double Length = 0.0;
  /// Segment: +1 the segment points up in the neutral pose (the trunk), -1 down (limbs).
  double Sign = -1.0;
  /// Fixed (a cluster): the markers `Names` in the segment's frame, in the take's length unit.
  std::vector<Eigen::Vector3d> Reference;
  /// Functional: the distal segment (one sensor or three or more markers) for SCoRE ...
  std::vector<std::string> Distal;
  /// ... or the role whose positions are fitted by a sphere (-1: none).
  int DistalRole = -1;
  /// Functional: where the role comes from when the motion does not determine the centre (at
  /// most one entry; none: the role is then missing).
  std::vector<PositionSource> Fallback;
  /// An arm (a one-arm study: ACRO_tip, EPICl, STYLr) or a leg (Codamotion's unilateral
  /// acquisition: Hip, Knee, Ankle) whose labels carry no side: the map puts it on both sides,
  /// -1 on the right role, +1 on the left; ResolveRestPoseAlignments keeps the side the take
  /// shows (where the shoulder, else elbow, or the knee marker is in the pelvis or thorax
  /// frame) and clears the other role. 0: a sided source.
  int UnsidedArm = 0;
};

/// The quality test of a functional joint centre (Documentation/BodyModel.md).
struct FunctionalSettings
{
  /// Use functional centres where a map offers them (false: always the fallback).
  bool Enabled = true;
  /// The joint must move at least this far (degrees; FunctionalFit::Range).
  double MinimumRange = 20.0;
  /// The fit's RMS residual must be at most this fraction of its radius (the distance from the
  /// centre to the distal segment or point).
  double MaximumRelativeRms = 0.1;
};

/// Which joints, markers or sensors of a take play each role.
struct BodyMap
{
  std::string Name;
  std::array<PositionSource, RoleCount> Positions;
  std::array<FrameSource, FrameRoleCount> Frames; ///< [0] waist, [1] back
  /// Metres per unit of the offsets in this map (1 = offsets in metres).
  double OffsetUnit = 1.0;
  /// Per role, in words: where the role comes from, or why it is missing (for --explain).
  std::array<std::string, RoleCount> Notes;
  /// How each frame (waist, back) is built, or why it is missing.
  std::array<std::string, FrameRoleCount> FrameNotes;
  /// The world's up direction the map assumes, or zero for the take's UpAxis (OpenSense IMU
  /// orientations are in a Z-up world whatever the file says).
  Eigen::Vector3d Up = Eigen::Vector3d::Zero();
  /// The quality test of the map's functional joint centres.
  FunctionalSettings Functional;
  /// Per Functional role: the note of its fallback (where it comes from when the fit fails).
  std::array<std::string, RoleCount> FallbackNotes;

  bool HasRole(Role role) const
  {
    return this->Positions[static_cast<int>(role)].Type != PositionSource::None;
  }
  /// Every joint or marker name the map refers to.
  std::vector<std::string> ReferencedNames() const;
};

/// The result of evaluating a body map on a take: NaN marks a missing value.
struct BodyPose
{
  vtkIdType Frames = 0;
  /// F x RoleCount x 3, frame-major: role r at frame f starts at (f*RoleCount + r)*3.
  std::vector<double> Positions;
  /// F x 2 x 9: the 3x3 rotation (column-major, columns = sensor x, y, z in world) of the
  /// waist ([0]) and back ([1]) at frame f starts at (f*2 + k)*9.
  std::vector<double> FrameMatrices;
  std::array<bool, RoleCount> HasRole{};
  std::array<bool, FrameRoleCount> HasFrame{};
  /// The frame is levelled (FrameSource::SecondaryIsUp): it has no tilt of its own.
  std::array<bool, FrameRoleCount> FrameLevelled{};

  const double* Position(vtkIdType f, Role role) const
  {
    return this->Positions.data() + (f * RoleCount + static_cast<int>(role)) * 3;
  }
  const double* Frame(vtkIdType f, int k) const
  {
    return this->FrameMatrices.data() + (f * FrameRoleCount + k) * 9;
  }
};

/// Settings of the built-in sensor-rig map (offsets in metres, in the named sensor's frame).
struct SensorRigOffsets
{
  /// Left shoulder joint centre from the back sensor (x left, y up, z forward); the right one is
  /// mirrored (x negated).
  Eigen::Vector3d Shoulder{ 0.17, 0.05, 0.06 };
  /// Left hip joint centre from the waist sensor; the right one is mirrored.
  Eigen::Vector3d Hip{ 0.09, -0.08, 0.10 };
  /// Surface sensor -> joint centre, in each sensor's own frame, for the left side (mirrored for
  /// the right side): hand, elbow, knee, foot.
  Eigen::Vector3d Hand = Eigen::Vector3d::Zero();
  Eigen::Vector3d Elbow = Eigen::Vector3d::Zero();
  Eigen::Vector3d Knee = Eigen::Vector3d::Zero();
  Eigen::Vector3d Foot = Eigen::Vector3d::Zero();
};

/// Settings of the built-in marker-set maps (every set: Plug-in-Gait, Helen Hayes, ISB, ...).
struct MarkerSetSettings
{
  /// Shoulder joint centre below the acromion (SHO) marker, along the thorax's y, in metres.
  double ShoulderOffset = 0.05;
  /// Bell, Brand & Pedersen (1989): hip joint centre from mid-ASIS as fractions of the inter-ASIS
  /// distance: lateral, vertical (up), forward.
  Eigen::Vector3d HipRegression{ 0.36, -0.30, -0.22 };
};

/// The names of the built-in maps, in the order Auto tries them (ties go to the first).
MOCAPVTKFILTERSBODY_EXPORT std::vector<std::string> BuiltinMapNames();

/**
 * Build the built-in map `name` ("sensor-rig", "mixamo", "cmu", "biovision", "mocapbank", or a
 * marker set: "plug-in-gait", "helen-hayes", "cleveland", "cast", "codamotion", "bts",
 * "qualisys-isb", "opensim-gait2354", "opensim-rajagopal", "opensim-hamner", "motek-hbm",
 * "visual3d") for a take whose joints are `jointNames`. Names match case-insensitively and
 * ignoring punctuation and spaces; a "prefix:" namespace (Vicon subjects) is ignored except by
 * "mixamo", which requires "mixamorig:". The map holds every role the take allows (a partial
 * body is a valid map); `map.Notes` says for each role where it comes from or why it is
 * missing. Returns false when the map gives no role at all; `missing` then says why ("" else).
 */
MOCAPVTKFILTERSBODY_EXPORT bool MakeBuiltinMap(const std::string& name,
  const std::vector<std::string>& jointNames, bool hasOrientation, const SensorRigOffsets& rig,
  const MarkerSetSettings& markers, BodyMap& map, std::string& missing);

/**
 * The roles among `required` that `map` cannot give: a Waist or Back role also needs its frame.
 * The one "which roles are missing" rule of the body model.
 */
MOCAPVTKFILTERSBODY_EXPORT std::vector<Role> MissingRoles(
  const BodyMap& map, const std::vector<Role>& required);

/// "RightHand, LeftFoot" for a list of roles.
MOCAPVTKFILTERSBODY_EXPORT std::string JoinRoleNames(const std::vector<Role>& roles);

/**
 * Try every built-in map and keep the one that gives the most roles of `required` (the first
 * in BuiltinMapNames() order on a tie), even when it lacks some: a partial body is mapped.
 * Returns false only when no map gives any role of `required`; `error` then names the closest
 * map and what it lacks, "no body map matches: missing ... (closest built-in map: ...; ...)".
 */
MOCAPVTKFILTERSBODY_EXPORT bool ChooseBuiltinMap(const std::vector<std::string>& jointNames,
  bool hasOrientation, const std::vector<Role>& required, const SensorRigOffsets& rig,
  const MarkerSetSettings& markers, BodyMap& map, std::string& error);

/**
 * The map in words, for `--explain`: its name, then one line per role, "Role: <source>" or
 * "Role: missing (<why>)", and the waist and back frames.
 */
MOCAPVTKFILTERSBODY_EXPORT std::string ExplainBodyMap(const BodyMap& map);

/**
 * Parse a user map from JSON text (format in Documentation/MotionIndex.md). `base` is used when
 * the file says "base": "<builtin>" or "base": "auto" (it needs the take's names).
 */
MOCAPVTKFILTERSBODY_EXPORT bool ParseBodyMapJSON(const std::string& text,
  const std::vector<std::string>& jointNames, bool hasOrientation, BodyMap& map,
  std::string& error);

/**
 * Metres per take length unit ("mm", "cm", "m", "in", "ft" and their long names: the one table,
 * vtkMocapTake::MillimetresPerUnit). 0 for a unit that table does not know and for "" (a take
 * that does not record its unit, e.g. BVH): EvaluateBodyMap refuses such a take when the map
 * has offsets (which are in metres), and accepts it when it has none (skeleton maps).
 */
MOCAPVTKFILTERSBODY_EXPORT double MetresPerUnit(const std::string& units);

/// The unit vector of a take's UpAxis ("X", "Y", "Z", optionally signed "-Z"); +Y otherwise.
MOCAPVTKFILTERSBODY_EXPORT Eigen::Vector3d UpVector(const std::string& upAxis);

/**
 * Evaluate `map` on frames [firstFrame, firstFrame + numberOfFrames) (-1: to the end) of the take
 * seen by `view`; pose frame 0 is take frame firstFrame. Role positions and frames, NaN where an
 * input is missing (Valid = 0, NaN coordinates, a degenerate frame). `metresPerUnit` converts
 * the map's offsets to the take's units (MetresPerUnit; 0 = unknown, refused when the map has
 * an offset); `up` is the take's up direction. Returns false and sets `error` when a name of the
 * map is not in the take, or a map entry is inconsistent (e.g. an orientation frame on a take
 * without Orientation).
 */
MOCAPVTKFILTERSBODY_EXPORT bool EvaluateBodyMap(const TakeView& view, const BodyMap& map,
  double metresPerUnit, const Eigen::Vector3d& up, BodyPose& pose, std::string& error,
  vtkIdType firstFrame = 0, vtkIdType numberOfFrames = -1);

/**
 * The take's up direction as its body shows it: the signed world axis closest to the mean
 * vector from the feet (else knees, else hips) to the head (else back, else waist) over up to
 * 256 frames spread over the take, when that mean vector is within 45 degrees of the axis.
 * Returns true and sets `up` when that axis differs from `declared` (a TRC says nothing of its
 * up axis and is read as Y up, but OpenSim's exports of lab C3D files are often Z up); false
 * (and `up` = `declared`) when it agrees or the body cannot tell (no such roles, or a body
 * lying down). `map` must have its rest-pose alignments resolved.
 */
MOCAPVTKFILTERSBODY_EXPORT bool InferUp(const TakeView& view, const BodyMap& map,
  double metresPerUnit, const Eigen::Vector3d& declared, Eigen::Vector3d& up);

/**
 * `map` made ready to evaluate on the take seen by `view`, with the up direction it is
 * evaluated in: the map's own up where it fixes one (OpenSense IMUs: Z), else the take's
 * `upAxis` (UpVector), unless the body stands along another axis (InferUp: a Z-up lab file read
 * as a Y-up TRC), which then replaces it and sets `inferred`. The rest-pose alignments and
 * functional centres are resolved for that up (ResolveRestPoseAlignments). The one such rule of
 * the body model, used by every filter that evaluates a map (the motion index, the body joints).
 */
MOCAPVTKFILTERSBODY_EXPORT bool ResolveForTake(const TakeView& view, const std::string& upAxis,
  double metresPerUnit, BodyMap& map, Eigen::Vector3d& up, bool& inferred, std::string& error);

/**
 * The body as a skeleton rooted at the waist: the parent role of `role` (-1 for the Waist).
 * Back, RightHip, LeftHip -> Waist; Head, RightShoulder, LeftShoulder -> Back; Elbow ->
 * Shoulder; Hand -> Elbow; Knee -> Hip; Foot -> Knee (the same side).
 */
MOCAPVTKFILTERSBODY_EXPORT int RoleParent(Role role);

/**
 * Which axis of a segment sensor lies along the bone from the role's parent to the role, in the
 * sensor-rig convention (Documentation/SensorTable.md, "Sensor frames"): the elbow and hand
 * sensors' x (T-pose reference): +x on the left arm, -x on the right arm (x points to the
 * subject's left); the knee and foot sensors' -y (standing reference: the bone points down);
 * the back and head sensors' +y. Returns false for roles without a sensor of their own
 * (Waist, shoulders and hips, which are derived). `axis` 0, 1, 2 = x, y, z; `sign` +-1.
 */
MOCAPVTKFILTERSBODY_EXPORT bool BoneAxis(Role role, int& axis, int& sign);

/**
 * The body as a take (vtkMocapBodyJoints' kernel): `map` evaluated on every frame of `view`,
 * written as a take of RoleCount joints in role order. `positions` (F*RoleCount*3, frame-major)
 * get the role positions, NaN where missing; `orientations` (F*RoleCount*4, w x y z, may be
 * null) the Waist and Back sensor frames and, for a role that is one joint of an oriented take,
 * that joint's orientation; NaN where no orientation is known; `valid` (F*RoleCount) 0 where the
 * position is missing, 1 where it copies a measured sample as it is, 2 where it is computed
 * (a centroid, an offset, a regression). `map` must have had its rest-pose alignments resolved
 * (ResolveRestPoseAlignments). Returns false and sets `error` as EvaluateBodyMap does.
 */
MOCAPVTKFILTERSBODY_EXPORT bool BodyJoints(const TakeView& view, const BodyMap& map,
  double metresPerUnit, const Eigen::Vector3d& up, double* positions, double* orientations,
  std::uint8_t* valid, std::string& error);

/**
 * Replace every rest-pose alignment of `map` by the fixed rotation it gives on this take
 * (AlignmentType Given), so that EvaluateBodyMap can then run on any range of frames at a cost
 * proportional to the range (the rest-pose alignment itself averages over the whole take).
 */
MOCAPVTKFILTERSBODY_EXPORT bool ResolveRestPoseAlignments(const TakeView& view, BodyMap& map,
  const Eigen::Vector3d& up, std::string& error, double metresPerUnit = 0.0);

/**
 * Fit every Functional role of `map` on the whole take (called by ResolveRestPoseAlignments):
 * a role whose fit passes map.Functional's test becomes a Fixed source (the centre in its
 * proximal segment's frame) and its note gives the method and the quality figures; otherwise
 * it becomes its fallback (or missing) and the note says why. `metresPerUnit` as for
 * EvaluateBodyMap (needed when a sphere-fitted role has an offset).
 */
MOCAPVTKFILTERSBODY_EXPORT bool ResolveFunctionalCentres(const TakeView& view, BodyMap& map,
  const Eigen::Vector3d& up, double metresPerUnit, std::string& error);
} // namespace body
} // namespace mocap

#endif
