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

#include <string>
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
  /// SCoRE with exactly one undetermined direction (a hinge): that direction, as a unit vector
  /// in the proximal frame, and the matching move of the centre in the distal frame (moving the
  /// proximal centre by d * AxisProximal moves the distal one by d * AxisDistal). Zero otherwise.
  Eigen::Vector3d AxisProximal = Eigen::Vector3d::Zero();
  Eigen::Vector3d AxisDistal = Eigen::Vector3d::Zero();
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

/// The SCoRE residual (root mean square over the frames where both poses are valid) of the
/// centre `proximal` (in segment 1) / `distal` (in segment 2); NaN without such a frame.
MOCAPVTKFILTERSBODY_EXPORT double SCoRERms(const std::vector<SegmentPose>& proximalPoses,
  const std::vector<SegmentPose>& distalPoses, const Eigen::Vector3d& proximal,
  const Eigen::Vector3d& distal);

/// Hara, McGinley, Briggs, Baker & Sangeux 2016 ("Predicting the location of the hip joint
/// centres, impact of age group and sex", Scientific Reports 6:37707): the hip joint centre's
/// medio-lateral distance from the midpoint of the two ASIS, 8 + 0.086 LL mm, LL the leg length
/// (ASIS to medial malleolus) in mm. The two hips are twice this apart.
MOCAPVTKFILTERSBODY_EXPORT double HaraHipLateral(double legLengthMm);

/// The leg length LL of Hara et al. (ASIS to medial malleolus, mm) from the joint-centre lengths
/// of the femur (hip to knee) and shank (knee to ankle), mm: the leg read as straight, the ASIS
/// straight above the hip by Hara's vertical offset 9 + 0.078 LL and the medial malleolus at the
/// ankle centre's height, LL = femur + shank + 9 + 0.078 LL.
MOCAPVTKFILTERSBODY_EXPORT double LegLengthFromSegments(double femurMm, double shankMm);

/**
 * Two hinged hips of one proximal segment (a pelvis cluster): each centre slides along its own
 * undetermined axis (FunctionalFit::AxisProximal) until it is `halfWidth` from the mid-plane,
 * the plane through `midpoint` (proximal frame) normal to the mean of the two axes (the axes
 * are that plane's mirror images); right on the side of `right.Proximal`. Distal centres move
 * with them. False with `why` when an axis is missing or the two axes are more than 90 degrees
 * apart (then nothing is changed).
 */
MOCAPVTKFILTERSBODY_EXPORT bool PlaceHingedHips(FunctionalFit& right, FunctionalFit& left,
  const Eigen::Vector3d& midpoint, double halfWidth, std::string& why);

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
