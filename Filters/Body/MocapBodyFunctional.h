// Functional joint centres (the body model's kernel, VTK-free): the centre of rotation of one
// segment relative to another, estimated from the take's own motion. Documentation/BodyModel.md,
// "Functional joint centres", says when the body maps use them and how the quality is judged.
//
// * SCoRE, the symmetrical centre of rotation estimation (Ehrig, Taylor, Duda & Heller 2006,
//   "A survey of formal methods for determining the centre of rotation of ball joints",
//   J. Biomech. 39:2798-2809): two segments with known poses (R1, t1), (R2, t2) per frame; the
//   joint centre is the point c1 fixed in segment 1 and c2 fixed in segment 2 that coincide best,
//   min sum |R1 c1 + t1 - R2 c2 - t2|^2, a linear least-squares problem in (c1, c2).
// * A sphere fit: the trajectory of one point of the distal segment, expressed in the proximal
//   segment's frame, lies on a sphere about the joint centre (the "pivot" method); used where the
//   distal segment's pose is not known but one of its points is (a sensor rig's elbow or knee).
#ifndef MocapBodyFunctional_h
#define MocapBodyFunctional_h

#include "MocapVTKFiltersBodyModule.h" // for export macro

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace mocap
{
namespace body
{
/// The pose of a rigid segment at one frame: world point = R * local + T.
struct SegmentPose
{
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d T = Eigen::Vector3d::Zero();
  bool Valid = false;
};

/// The result of a functional fit and its quality figures.
struct FunctionalFit
{
  /// The centre in the proximal segment's frame (and, SCoRE only, in the distal one's).
  Eigen::Vector3d Proximal = Eigen::Vector3d::Zero();
  Eigen::Vector3d Distal = Eigen::Vector3d::Zero();
  /// Root-mean-square residual, in the take's length unit: SCoRE, the distance between the
  /// centre as seen from the two segments; sphere fit, the distance of the points from the
  /// sphere.
  double Rms = 0.0;
  /// How far the joint moved, in degrees: the largest angle between a frame's relative rotation
  /// (SCoRE) or centre-to-point direction (sphere fit) and their mean. A fit over a motion of a
  /// few degrees is not determined, whatever its residual.
  double Range = 0.0;
  /// Sphere fit: the radius; SCoRE: the larger of the distances from the centre to the two
  /// segments' origins (a sensor, a cluster's centroid). In the take's length unit.
  double Radius = 0.0;
  /// SCoRE: 1 when the motion was planar (a hinge) and the centre along the axis was taken as
  /// the point nearest the prior guess.
  int Hinge = 0;
  /// The frames used.
  int Frames = 0;
};

/**
 * The pose of a marker cluster: the rotation and translation that carry `reference` (the
 * markers' positions in the segment's own frame) onto `current` (their positions now; a
 * non-finite entry is a missing marker) in the least-squares sense (Kabsch / Soderkvist &
 * Wedin 1993). False when fewer than three markers are present or they are collinear.
 */
MOCAPVTKFILTERSBODY_EXPORT bool FitClusterPose(const std::vector<Eigen::Vector3d>& reference,
  const std::vector<Eigen::Vector3d>& current, SegmentPose& pose);

/**
 * SCoRE between `proximal` and `distal` (the same frames; invalid poses skipped). `prior1` and
 * `prior2` (in the two segments' frames) are used only along a direction the motion leaves
 * undetermined (a hinge's axis): there the centre is the point nearest the priors. False when
 * fewer than 10 frames are valid.
 */
MOCAPVTKFILTERSBODY_EXPORT bool FitSCoRE(const std::vector<SegmentPose>& proximal,
  const std::vector<SegmentPose>& distal, const Eigen::Vector3d& prior1,
  const Eigen::Vector3d& prior2, FunctionalFit& fit);

/**
 * The centre and radius of the sphere that best fits `points` (non-finite entries skipped):
 * the algebraic (linear) fit refined by Gauss-Newton on the geometric distances. The centre is
 * stored in fit.Proximal. False when fewer than 10 points are valid or they are coplanar.
 */
MOCAPVTKFILTERSBODY_EXPORT bool FitSphere(
  const std::vector<Eigen::Vector3d>& points, FunctionalFit& fit);
} // namespace body
} // namespace mocap

#endif
