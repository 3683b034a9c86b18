// The body model's evaluation: a BodyMap on a take into role positions and the waist and back
// frames, frame by frame.
#include "MocapBody.h"
#include "MocapBodyFunctional.h"
#include "MocapBodyNames.h"

#include "MocapTakeView.h"

#include <algorithm>
#include <array>
#include <utility>
#include <cmath>
#include <cstdio>
#include <limits>

namespace mocap
{
namespace body
{
using names::RoleIndex;

namespace
{
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();

bool Resolve(const TakeView& view, const std::vector<std::string>& names, const char* what,
             std::vector<int>& joints, std::string& error)
{
  joints.clear();
  for (const auto& n : names)
  {
    const int j = view.JointIndex(n);
    if (j < 0)
    {
      error = std::string("body map: ") + what + " refers to \"" + n +
        "\", which is not a joint or marker of the take";
      return false;
    }
    joints.push_back(j);
  }
  if (joints.empty())
  {
    error = std::string("body map: ") + what + " names no joint or marker";
    return false;
  }
  return true;
}

// The centroid of `joints` at frame f; false when any is missing.
bool Centroid(const TakeView& view, const std::vector<int>& joints, vtkIdType f, double* out)
{
  double s[3] = { 0.0, 0.0, 0.0 };
  for (int j : joints)
  {
    if (view.Valid(f, j) == 0)
    {
      return false;
    }
    const auto p = view.Position(f, j);
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
    {
      return false;
    }
    s[0] += p.x();
    s[1] += p.y();
    s[2] += p.z();
  }
  const double n = static_cast<double>(joints.size());
  out[0] = s[0] / n;
  out[1] = s[1] / n;
  out[2] = s[2] / n;
  return true;
}

bool OrientationAt(const TakeView& view, int joint, vtkIdType f, Eigen::Matrix3d& r)
{
  if (view.Valid(f, joint) == 0)
  {
    return false;
  }
  Eigen::Quaterniond q = view.Orientation(f, joint);
  const double n = q.norm();
  if (!std::isfinite(n) || n < 1e-9)
  {
    return false;
  }
  q.coeffs() /= n;
  r = q.toRotationMatrix();
  return true;
}

// Completes a right-handed frame from two unit axes i (exact) and j (orthogonalised).
bool CompleteFrame(int i, const Eigen::Vector3d& a, int j, const Eigen::Vector3d& b,
                   Eigen::Matrix3d& r)
{
  const double na = a.norm();
  if (!(na > 1e-12))
  {
    return false;
  }
  const Eigen::Vector3d ea = a / na;
  Eigen::Vector3d eb = b - b.dot(ea) * ea;
  const double nb = eb.norm();
  if (!(nb > 1e-9 * b.norm()) || !(nb > 0.0))
  {
    return false;
  }
  eb /= nb;
  const int k = 3 - i - j;
  const bool cyclic = (j == (i + 1) % 3);
  const Eigen::Vector3d ek = cyclic ? ea.cross(eb) : eb.cross(ea);
  r.col(i) = ea;
  r.col(j) = eb;
  r.col(k) = ek;
  return true;
}

// The orientation at the first frame where `joint` is valid; false when there is none.
bool FirstOrientation(const TakeView& view, int joint, Eigen::Matrix3d& r)
{
  for (vtkIdType f = 0; f < view.Frames(); ++f)
  {
    if (OrientationAt(view, joint, f, r))
    {
      return true;
    }
  }
  return false;
}

// A Segment role: its parent's position (already evaluated: parents come first in Role
// order), plus Length along the sensor's segment axis, plus Offset in its frame.
bool EvaluateSegment(const TakeView& view, const BodyMap& map, int ri, const Eigen::Vector3d& up,
  double metresPerUnit, vtkIdType first, BodyPose& pose, std::string& error)
{
  const PositionSource& ps = map.Positions[ri];
  const char* what = RoleName(static_cast<Role>(ri));
  if (ps.ParentRole >= ri)
  {
    error = std::string("body map: ") + what + " hangs from a role evaluated after it";
    return false;
  }
  const double scale = metresPerUnit > 0.0 ? 1.0 / metresPerUnit : 1.0;
  int joint = -1;
  Eigen::Matrix3d calibration = Eigen::Matrix3d::Identity();
  if (!ps.Names.empty() && ps.Length != 0.0)
  {
    std::vector<int> j;
    if (!Resolve(view, { ps.Names[0] }, what, j, error))
    {
      return false;
    }
    if (!view.HasOrientation())
    {
      error = std::string("body map: ") + what + " comes from a sensor's orientation, but the " +
        "take has no Orientation array";
      return false;
    }
    joint = j[0];
    Eigen::Matrix3d r0;
    if (!FirstOrientation(view, joint, r0))
    {
      return true; // never valid: the role stays missing
    }
    calibration = r0.transpose();
  }
  int frameRole = -1;
  if (!ps.Offset.isZero())
  {
    frameRole = ps.OffsetFrame == "Back" ? 1 : 0;
  }
  for (vtkIdType f = 0; f < pose.Frames; ++f)
  {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    if (ps.ParentRole >= 0)
    {
      const double* q = pose.Position(f, static_cast<Role>(ps.ParentRole));
      p = Eigen::Vector3d(q[0], q[1], q[2]);
    }
    if (joint >= 0)
    {
      Eigen::Matrix3d r;
      if (!OrientationAt(view, joint, first + f, r))
      {
        continue;
      }
      p += scale * ps.Length * (r * calibration * (ps.Sign * up));
    }
    if (frameRole >= 0)
    {
      const double* m = pose.Frame(f, frameRole);
      p += scale * (Eigen::Map<const Eigen::Matrix3d>(m) * ps.Offset);
    }
    double* out = pose.Positions.data() + (f * RoleCount + ri) * 3;
    out[0] = p.x();
    out[1] = p.y();
    out[2] = p.z();
  }
  return true;
}

// A map whose Functional roles are their fallbacks (the map before ResolveFunctionalCentres).
BodyMap WithFallbacks(const BodyMap& map)
{
  BodyMap out = map;
  for (auto& p : out.Positions)
  {
    if (p.Type == PositionSource::Functional)
    {
      p = p.Fallback.empty() ? PositionSource() : PositionSource(p.Fallback.front());
    }
  }
  return out;
}

bool IsRoleReference(const std::string& name)
{
  return !name.empty() && name[0] == '@';
}

// The take's joints and the map's roles ("@Role") named by a frame axis.
bool ResolvePoints(const TakeView& view, const BodyMap& map, const std::vector<std::string>& names,
  const char* what, std::vector<int>& joints, std::vector<int>& roles, std::string& error)
{
  std::vector<std::string> plain;
  roles.clear();
  for (const auto& n : names)
  {
    if (!IsRoleReference(n))
    {
      plain.push_back(n);
      continue;
    }
    Role r;
    if (!RoleFromName(n.substr(1), r))
    {
      error = std::string("body map: ") + what + " refers to \"" + n + "\", which is not a role";
      return false;
    }
    const auto type = map.Positions[RoleIndex(r)].Type;
    if (type != PositionSource::Fixed && type != PositionSource::None)
    {
      error = std::string("body map: ") + what + " refers to the role " + n.substr(1) +
        ", which is not fixed in a segment";
      return false;
    }
    roles.push_back(RoleIndex(r));
  }
  joints.clear();
  if (plain.empty() && !roles.empty())
  {
    return true;
  }
  return Resolve(view, plain, what, joints, error);
}

// The centroid of joints and (already evaluated) role positions at pose frame f.
bool PointCentroid(const TakeView& view, const BodyPose& pose, const std::vector<int>& joints,
  const std::vector<int>& roles, vtkIdType f, vtkIdType takeFrame, double* out)
{
  double s[3] = { 0.0, 0.0, 0.0 };
  if (!joints.empty() && !Centroid(view, joints, takeFrame, s))
  {
    return false;
  }
  const double nj = static_cast<double>(joints.size());
  s[0] *= nj;
  s[1] *= nj;
  s[2] *= nj;
  for (int r : roles)
  {
    const double* p = pose.Position(f, static_cast<Role>(r));
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      return false;
    }
    s[0] += p[0];
    s[1] += p[1];
    s[2] += p[2];
  }
  const double n = nj + static_cast<double>(roles.size());
  if (n == 0.0)
  {
    return false;
  }
  out[0] = s[0] / n;
  out[1] = s[1] / n;
  out[2] = s[2] / n;
  return true;
}

// A segment's pose at take frame f: one oriented joint (a sensor), or a marker cluster fitted
// to `reference`.
bool SegmentPoseAt(const TakeView& view, const std::vector<int>& joints,
  const std::vector<Eigen::Vector3d>& reference, vtkIdType f, SegmentPose& pose,
  std::vector<Eigen::Vector3d>& scratch)
{
  pose.Valid = false;
  if (reference.empty())
  {
    Eigen::Matrix3d r;
    if (joints.size() != 1 || !OrientationAt(view, joints[0], f, r))
    {
      return false;
    }
    const Eigen::Vector3d t = view.Position(f, joints[0]);
    if (!t.allFinite())
    {
      return false;
    }
    pose.R = r;
    pose.T = t;
    pose.Valid = true;
    return true;
  }
  scratch.assign(joints.size(), Eigen::Vector3d::Constant(NaN));
  for (std::size_t i = 0; i < joints.size(); ++i)
  {
    if (view.Valid(f, joints[i]) != 0)
    {
      scratch[i] = view.Position(f, joints[i]);
    }
  }
  return FitClusterPose(reference, scratch, pose);
}

// A cluster's markers in its own frame: their positions, less their centroid, at the first
// frame where all are present. False when there is none or fewer than three markers.
bool ClusterReference(const TakeView& view, const std::vector<int>& joints,
  std::vector<Eigen::Vector3d>& reference)
{
  reference.clear();
  if (joints.size() < 3)
  {
    return false;
  }
  for (vtkIdType f = 0; f < view.Frames(); ++f)
  {
    double c[3];
    if (!Centroid(view, joints, f, c))
    {
      continue;
    }
    for (int j : joints)
    {
      reference.push_back(view.Position(f, j) - Eigen::Vector3d(c[0], c[1], c[2]));
    }
    return true;
  }
  return false;
}

// A Fixed role on frames [first, first + pose.Frames).
bool EvaluateFixed(const TakeView& view, const PositionSource& ps, int ri, vtkIdType first,
  BodyPose& pose, std::string& error)
{
  const char* what = RoleName(static_cast<Role>(ri));
  std::vector<int> joints;
  if (!Resolve(view, ps.Names, what, joints, error))
  {
    return false;
  }
  if (ps.Reference.empty() && (joints.size() != 1 || !view.HasOrientation()))
  {
    error = std::string("body map: ") + what +
      " is fixed in a segment that is neither one oriented joint nor a marker cluster";
    return false;
  }
  if (!ps.Reference.empty() && ps.Reference.size() != joints.size())
  {
    error = std::string("body map: ") + what + " has a cluster reference of the wrong size";
    return false;
  }
  SegmentPose seg;
  std::vector<Eigen::Vector3d> scratch;
  for (vtkIdType f = 0; f < pose.Frames; ++f)
  {
    if (!SegmentPoseAt(view, joints, ps.Reference, first + f, seg, scratch))
    {
      continue;
    }
    const Eigen::Vector3d p = seg.R * ps.Offset + seg.T;
    double* out = pose.Positions.data() + (f * RoleCount + ri) * 3;
    out[0] = p.x();
    out[1] = p.y();
    out[2] = p.z();
  }
  return true;
}

void StoreFrame(BodyPose& pose, vtkIdType f, int k, const Eigen::Matrix3d* r)
{
  double* out = pose.FrameMatrices.data() + (f * FrameRoleCount + k) * 9;
  for (int i = 0; i < 9; ++i)
  {
    out[i] = r ? r->data()[i] : NaN;
  }
}
} // namespace

bool EvaluateBodyMap(const TakeView& view, const BodyMap& map, double metresPerUnit,
                     const Eigen::Vector3d& takeUp, BodyPose& pose, std::string& error,
                     vtkIdType firstFrame, vtkIdType numberOfFrames)
{
  for (const auto& p : map.Positions)
  {
    if (p.Type == PositionSource::Functional)
    {
      // Not resolved on this take: evaluate the fallbacks.
      return EvaluateBodyMap(view, WithFallbacks(map), metresPerUnit, takeUp, pose, error,
        firstFrame, numberOfFrames);
    }
  }
  const Eigen::Vector3d up = map.Up.isZero() ? takeUp : Eigen::Vector3d(map.Up.normalized());
  const vtkIdType first = std::max<vtkIdType>(0, std::min(firstFrame, view.Frames()));
  const vtkIdType frames = numberOfFrames < 0
    ? view.Frames() - first
    : std::min<vtkIdType>(numberOfFrames, view.Frames() - first);
  // Keep the buffers' capacity: the filters call this block after block.
  pose.HasRole.fill(false);
  pose.HasFrame.fill(false);
  pose.FrameLevelled.fill(false);
  pose.Frames = frames;
  pose.Positions.assign(static_cast<std::size_t>(frames) * RoleCount * 3, NaN);
  pose.FrameMatrices.assign(static_cast<std::size_t>(frames) * FrameRoleCount * 9, NaN);
  // Offsets are in metres (times OffsetUnit): a take whose unit is unknown cannot use them.
  bool hasOffset = false;
  for (const auto& p : map.Positions)
  {
    hasOffset = hasOffset || (p.Type == PositionSource::Points && !p.Offset.isZero());
  }
  if (hasOffset && !(metresPerUnit > 0.0))
  {
    error = "body map " + map.Name + ": its offsets are in metres, but the take's length unit " +
      "is not known (give the unit, e.g. --file-units mm, or use a map without offsets)";
    return false;
  }
  const double offsetScale = hasOffset ? map.OffsetUnit / metresPerUnit : 1.0;

  // Roles fixed in a segment first (frames may be built on them), then the frames (positions
  // may be offsets in them).
  for (int ri = 0; ri < RoleCount; ++ri)
  {
    if (map.Positions[ri].Type == PositionSource::Fixed)
    {
      if (!EvaluateFixed(view, map.Positions[ri], ri, first, pose, error))
      {
        return false;
      }
      pose.HasRole[ri] = true;
    }
  }
  for (int k = 0; k < FrameRoleCount; ++k)
  {
    const FrameSource& fs = map.Frames[k];
    const char* what = k == 0 ? "the Waist frame" : "the Back frame";
    if (fs.Type == FrameSource::None)
    {
      continue;
    }
    pose.HasFrame[k] = true;
    pose.FrameLevelled[k] = fs.Type == FrameSource::Points && fs.SecondaryIsUp;
    if (fs.Type == FrameSource::Orientation)
    {
      if (!view.HasOrientation())
      {
        error = std::string("body map: ") + what +
          " comes from joint orientations, but the take has no Orientation array";
        return false;
      }
      std::vector<int> joint;
      if (!Resolve(view, { fs.Joint }, what, joint, error))
      {
        return false;
      }
      Eigen::Matrix3d align = Eigen::Matrix3d::Identity();
      if (fs.AlignmentType == FrameSource::Given)
      {
        align = fs.Alignment.toRotationMatrix();
      }
      else if (fs.AlignmentType == FrameSource::Calibration)
      {
        // The first valid frame is the neutral pose: there the frame is (left, up, forward),
        // forward the horizontal part of the sensor's heading axis.
        Eigen::Matrix3d r0, h0;
        std::vector<int> heading;
        if (!Resolve(view, { fs.HeadingJoint.empty() ? fs.Joint : fs.HeadingJoint }, what,
              heading, error))
        {
          return false;
        }
        if (!FirstOrientation(view, joint[0], r0) || !FirstOrientation(view, heading[0], h0))
        {
          continue;
        }
        Eigen::Matrix3d neutral;
        if (!CompleteFrame(1, up, 2, h0 * fs.Heading, neutral))
        {
          continue;
        }
        align = r0.transpose() * neutral;
      }
      else if (fs.AlignmentType == FrameSource::RestPose)
      {
        // Rest-pose alignment: the lateral axis is the mean of (left - right) in the joint's
        // local axes; the up axis is the take's up, which in the rest pose is the local up.
        // The hips give the waist's lateral axis, the shoulders the back's; either pair does
        // for the other frame of a partial skeleton.
        Role left = k == 0 ? Role::LeftHip : Role::LeftShoulder;
        Role right = k == 0 ? Role::RightHip : Role::RightShoulder;
        if (!map.HasRole(left) || !map.HasRole(right))
        {
          left = k == 0 ? Role::LeftShoulder : Role::LeftHip;
          right = k == 0 ? Role::RightShoulder : Role::RightHip;
        }
        const auto& pl = map.Positions[RoleIndex(left)];
        const auto& pr = map.Positions[RoleIndex(right)];
        std::vector<int> jl, jr;
        if (pl.Type == PositionSource::None || pr.Type == PositionSource::None)
        {
          // No left-right pair at all: the frame cannot be aligned and stays missing.
          pose.HasFrame[k] = false;
          continue;
        }
        if (!Resolve(view, pl.Names, RoleName(left), jl, error) ||
          !Resolve(view, pr.Names, RoleName(right), jr, error))
        {
          return false;
        }
        Eigen::Vector3d lateral = Eigen::Vector3d::Zero();
        for (vtkIdType f = 0; f < view.Frames(); ++f)
        {
          double a[3], b[3];
          Eigen::Matrix3d r;
          if (OrientationAt(view, joint[0], f, r) && Centroid(view, jl, f, a) &&
              Centroid(view, jr, f, b))
          {
            lateral += r.transpose() * Eigen::Vector3d(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
          }
        }
        if (!CompleteFrame(0, lateral, 1, up, align))
        {
          // No valid frame or a degenerate skeleton: every frame stays missing.
          continue;
        }
      }
      for (vtkIdType f = 0; f < frames; ++f)
      {
        Eigen::Matrix3d r;
        if (OrientationAt(view, joint[0], first + f, r))
        {
          const Eigen::Matrix3d s = r * align;
          StoreFrame(pose, f, k, &s);
        }
      }
    }
    else
    {
      std::vector<int> pf, pt, sf, st, rpf, rpt, rsf, rst;
      if (!ResolvePoints(view, map, fs.Primary.From, what, pf, rpf, error) ||
          !ResolvePoints(view, map, fs.Primary.To, what, pt, rpt, error) ||
          (!fs.SecondaryIsUp &&
            (!ResolvePoints(view, map, fs.Secondary.From, what, sf, rsf, error) ||
              !ResolvePoints(view, map, fs.Secondary.To, what, st, rst, error))))
      {
        return false;
      }
      if (fs.Primary.Axis < 0 || fs.Primary.Axis > 2 || fs.Secondary.Axis < 0 ||
          fs.Secondary.Axis > 2 || fs.Primary.Axis == fs.Secondary.Axis)
      {
        error = std::string("body map: ") + what + " needs two different axes";
        return false;
      }
      for (vtkIdType f = 0; f < frames; ++f)
      {
        double a[3], b[3], c[3], d[3];
        Eigen::Matrix3d r;
        const vtkIdType vf = first + f;
        if (fs.SecondaryIsUp)
        {
          // The second axis is the take's up: c = origin, d = up.
          c[0] = c[1] = c[2] = 0.0;
          d[0] = up.x();
          d[1] = up.y();
          d[2] = up.z();
        }
        if (PointCentroid(view, pose, pf, rpf, f, vf, a) &&
            PointCentroid(view, pose, pt, rpt, f, vf, b) &&
            (fs.SecondaryIsUp || (PointCentroid(view, pose, sf, rsf, f, vf, c) &&
                                   PointCentroid(view, pose, st, rst, f, vf, d))) &&
            CompleteFrame(fs.Primary.Axis, Eigen::Vector3d(b[0] - a[0], b[1] - a[1], b[2] - a[2]),
                          fs.Secondary.Axis, Eigen::Vector3d(d[0] - c[0], d[1] - c[1], d[2] - c[2]),
                          r))
        {
          StoreFrame(pose, f, k, &r);
        }
      }
    }
  }

  for (int ri = 0; ri < RoleCount; ++ri)
  {
    const PositionSource& ps = map.Positions[ri];
    if (ps.Type == PositionSource::None || ps.Type == PositionSource::Fixed)
    {
      continue;
    }
    const char* what = RoleName(static_cast<Role>(ri));
    if (ps.Type == PositionSource::Segment)
    {
      if (!EvaluateSegment(view, map, ri, up, metresPerUnit, first, pose, error))
      {
        return false;
      }
      pose.HasRole[ri] = true;
      continue;
    }
    std::vector<int> joints;
    if (!Resolve(view, ps.Names, what, joints, error))
    {
      return false;
    }
    pose.HasRole[ri] = true;
    if (ps.Type == PositionSource::HipRegression)
    {
      if (joints.size() != 2 || map.Frames[0].Type == FrameSource::None)
      {
        error = std::string("body map: ") + what +
          " by Bell et al. (1989) needs the two ASIS markers and a Waist (pelvis) frame";
        return false;
      }
      const std::vector<int> leftASIS{ joints[0] }, rightASIS{ joints[1] };
      for (vtkIdType f = 0; f < frames; ++f)
      {
        double l[3], r[3];
        const double* frame = pose.Frame(f, 0);
        if (!Centroid(view, leftASIS, first + f, l) || !Centroid(view, rightASIS, first + f, r) ||
            !std::isfinite(frame[0]))
        {
          continue;
        }
        const Eigen::Map<const Eigen::Matrix3d> axes(frame);
        const Eigen::Vector3d lv(l[0], l[1], l[2]), rv(r[0], r[1], r[2]);
        const double width = (lv - rv).norm();
        const Eigen::Vector3d c = 0.5 * (lv + rv) +
          width *
            (ps.Side * ps.Offset.x() * axes.col(0) + ps.Offset.y() * axes.col(1) +
             ps.Offset.z() * axes.col(2));
        double* out = pose.Positions.data() + (f * RoleCount + ri) * 3;
        out[0] = c.x();
        out[1] = c.y();
        out[2] = c.z();
      }
      continue;
    }
    int frameRole = -1;
    bool self = false;
    if (!ps.OffsetFrame.empty() && !ps.Offset.isZero())
    {
      Role fr;
      if (ps.OffsetFrame == "self")
      {
        self = true;
        if (!view.HasOrientation())
        {
          error = std::string("body map: ") + what +
            " has an offset in its own sensor frame, but the take has no Orientation array";
          return false;
        }
      }
      else if (RoleFromName(ps.OffsetFrame, fr) && (fr == Role::Waist || fr == Role::Back))
      {
        frameRole = fr == Role::Waist ? 0 : 1;
        if (map.Frames[frameRole].Type == FrameSource::None)
        {
          error = std::string("body map: ") + what + " has an offset in the " + ps.OffsetFrame +
            " frame, which the map does not define";
          return false;
        }
      }
      else
      {
        error = std::string("body map: ") + what + " has an offset in an unknown frame \"" +
          ps.OffsetFrame + "\"";
        return false;
      }
    }
    const Eigen::Vector3d offset = ps.Offset * offsetScale;
    for (vtkIdType f = 0; f < frames; ++f)
    {
      double c[3];
      if (!Centroid(view, joints, first + f, c))
      {
        continue;
      }
      Eigen::Vector3d p(c[0], c[1], c[2]);
      if (self)
      {
        Eigen::Matrix3d r;
        if (!OrientationAt(view, joints[0], first + f, r))
        {
          continue;
        }
        p += r * offset;
      }
      else if (frameRole >= 0)
      {
        const double* frame = pose.Frame(f, frameRole);
        if (!std::isfinite(frame[0]))
        {
          continue;
        }
        p += Eigen::Map<const Eigen::Matrix3d>(frame) * offset;
      }
      double* out = pose.Positions.data() + (f * RoleCount + ri) * 3;
      out[0] = p.x();
      out[1] = p.y();
      out[2] = p.z();
    }
  }
  return true;
}

namespace
{
// An arm with unsided labels (PositionSource::UnsidedArm) is on the side its shoulder (else
// elbow) marker lies, in the pelvis's frame (else the thorax's: x points to the subject's left),
// over up to 64 frames spread over the take; the other side's roles are cleared.
bool ResolveUnsidedArms(const TakeView& view, BodyMap& map, const Eigen::Vector3d& up,
  double metresPerUnit, std::string& error)
{
  BodyMap probe = map;
  bool any = false;
  for (auto& p : probe.Positions)
  {
    any = any || p.UnsidedArm != 0;
    p.UnsidedArm = 0;
  }
  if (!any)
  {
    return true;
  }
  // The arm's side from its shoulder (else elbow) marker, a leg's from its knee marker.
  Role probeRole = Role::LeftKnee;
  for (Role candidate : { Role::LeftShoulder, Role::LeftElbow, Role::LeftKnee })
  {
    if (map.Positions[RoleIndex(candidate)].UnsidedArm != 0)
    {
      probeRole = candidate;
      break;
    }
  }
  const std::string limb = probeRole == Role::LeftKnee ? "leg" : "arm";
  const vtkIdType frames = view.Frames();
  const vtkIdType step = std::max<vtkIdType>(1, frames / 64);
  int leftVotes = 0, rightVotes = 0;
  BodyPose pose;
  for (vtkIdType f = 0; f < frames; f += step)
  {
    if (!EvaluateBodyMap(view, WithFallbacks(probe), metresPerUnit, up, pose, error, f, 1))
    {
      return false;
    }
    for (int k = 0; k < FrameRoleCount; ++k)
    {
      const double* m = pose.Frame(0, k);
      const double* origin = pose.Position(0, k == 0 ? Role::Waist : Role::Back);
      const double* q = pose.Position(0, probeRole);
      const Eigen::Vector3d x(m[0], m[1], m[2]), o(origin[0], origin[1], origin[2]);
      const Eigen::Vector3d p(q[0], q[1], q[2]);
      if (x.allFinite() && o.allFinite() && p.allFinite())
      {
        ((p - o).dot(x) > 0.0 ? leftVotes : rightVotes) += 1;
        break;
      }
    }
  }
  const int votes = leftVotes + rightVotes;
  const int keep = votes == 0 || leftVotes == rightVotes ? 0 : (leftVotes > rightVotes ? 1 : -1);
  for (int ri = 0; ri < RoleCount; ++ri)
  {
    PositionSource& p = map.Positions[ri];
    if (p.UnsidedArm == 0)
    {
      continue;
    }
    if (p.UnsidedArm == keep)
    {
      p.UnsidedArm = 0;
      map.Notes[ri] += "; " + std::to_string(keep > 0 ? leftVotes : rightVotes) + " of " +
        std::to_string(votes) + " frames sampled put it on the " + (keep > 0 ? "left" : "right");
      continue;
    }
    p = PositionSource();
    map.Notes[ri] = keep == 0
      ? "missing (" + std::string(limb == "arm" ? "an arm" : "a leg") +
        " with unsided labels, and no pelvis or thorax frame tells its side)"
      : "missing (the " + limb + " with unsided labels is on the " +
        (keep > 0 ? "left" : "right") + ")";
  }
  return true;
}
} // namespace

bool ResolveRestPoseAlignments(const TakeView& view, BodyMap& map, const Eigen::Vector3d& up,
                               std::string& error, double metresPerUnit)
{
  if (!ResolveUnsidedArms(view, map, up, metresPerUnit, error) ||
    !ResolveFunctionalCentres(view, map, up, metresPerUnit, error))
  {
    return false;
  }
  for (int k = 0; k < FrameRoleCount; ++k)
  {
    FrameSource& fs = map.Frames[k];
    if (fs.Type != FrameSource::Orientation || fs.AlignmentType != FrameSource::RestPose)
    {
      continue;
    }
    // Evaluate only this frame, on one frame (the alignment itself uses every frame), and read
    // the alignment back as R^T * S.
    BodyMap one;
    one.Frames[k] = fs;
    for (Role side : { Role::LeftHip, Role::RightHip, Role::LeftShoulder, Role::RightShoulder })
    {
      one.Positions[RoleIndex(side)] = map.Positions[RoleIndex(side)];
      one.Positions[RoleIndex(side)].OffsetFrame.clear();
      one.Positions[RoleIndex(side)].Offset.setZero();
    }
    const bool pair = (one.HasRole(Role::LeftHip) && one.HasRole(Role::RightHip)) ||
      (one.HasRole(Role::LeftShoulder) && one.HasRole(Role::RightShoulder));
    if (!pair)
    {
      fs = FrameSource();
      map.FrameNotes[k] = "missing (the rest-pose alignment needs two hips or two shoulders)";
      continue;
    }
    std::vector<int> joint;
    if (!Resolve(view, { fs.Joint }, "a frame", joint, error))
    {
      return false;
    }
    // Any frame with a valid orientation gives the alignment.
    Eigen::Matrix3d r;
    vtkIdType f = 0;
    while (f < view.Frames() && !OrientationAt(view, joint[0], f, r))
    {
      ++f;
    }
    if (f == view.Frames())
    {
      continue; // no valid orientation at all: every frame stays missing anyway
    }
    BodyPose pose;
    if (!EvaluateBodyMap(view, one, 1.0, up, pose, error, f, 1))
    {
      return false;
    }
    const double* s = pose.Frame(0, k);
    if (!std::isfinite(s[0]))
    {
      continue;
    }
    const Eigen::Matrix3d align = r.transpose() * Eigen::Map<const Eigen::Matrix3d>(s);
    fs.AlignmentType = FrameSource::Given;
    fs.Alignment = Eigen::Quaterniond(align).normalized();
  }
  return true;
}
} // namespace body
} // namespace mocap

namespace mocap
{
namespace body
{
bool InferUp(const TakeView& view, const BodyMap& map, double metresPerUnit,
  const Eigen::Vector3d& declared, Eigen::Vector3d& up)
{
  up = declared;
  const vtkIdType frames = view.Frames();
  if (frames < 1 || !map.Up.isZero())
  {
    return false;
  }
  const Role lowers[][2] = { { Role::LeftFoot, Role::RightFoot },
    { Role::LeftKnee, Role::RightKnee }, { Role::LeftHip, Role::RightHip } };
  const Role uppers[] = { Role::Head, Role::Back, Role::Waist };
  const vtkIdType step = std::max<vtkIdType>(1, frames / 256);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  BodyPose pose;
  std::string error;
  for (vtkIdType f = 0; f < frames; f += step)
  {
    if (!EvaluateBodyMap(view, map, metresPerUnit, declared, pose, error, f, 1))
    {
      return false;
    }
    auto at = [&](Role r, Eigen::Vector3d& p) {
      const double* q = pose.Position(0, r);
      p = Eigen::Vector3d(q[0], q[1], q[2]);
      return p.allFinite();
    };
    Eigen::Vector3d top, a, b;
    bool haveTop = false;
    for (Role r : uppers)
    {
      if (!haveTop && at(r, top))
      {
        haveTop = true;
      }
    }
    for (const auto& pair : lowers)
    {
      if (haveTop && at(pair[0], a) && at(pair[1], b))
      {
        const Eigen::Vector3d v = top - 0.5 * (a + b);
        if (v.norm() > 0.0)
        {
          sum += v.normalized();
          ++count;
        }
        break;
      }
    }
  }
  if (count == 0 || !(sum.norm() > 0.0))
  {
    return false;
  }
  const Eigen::Vector3d mean = sum.normalized();
  Eigen::Index axis = 0;
  mean.cwiseAbs().maxCoeff(&axis);
  if (std::abs(mean[axis]) < std::cos(M_PI / 4))
  {
    return false;
  }
  Eigen::Vector3d found = Eigen::Vector3d::Zero();
  found[axis] = mean[axis] > 0.0 ? 1.0 : -1.0;
  if ((found - declared).norm() < 1e-9)
  {
    return false;
  }
  up = found;
  return true;
}

bool ResolveForTake(const TakeView& view, const std::string& upAxis, double metresPerUnit,
  BodyMap& map, Eigen::Vector3d& up, bool& inferred, std::string& error)
{
  inferred = false;
  up = map.Up.isZero() ? UpVector(upAxis) : Eigen::Vector3d(map.Up.normalized());
  BodyMap resolved = map;
  if (!ResolveRestPoseAlignments(view, resolved, up, error, metresPerUnit))
  {
    return false;
  }
  Eigen::Vector3d body;
  if (InferUp(view, resolved, metresPerUnit, up, body))
  {
    // Fitted again: the rest-pose alignments and the levelled frames depend on the up.
    inferred = true;
    up = body;
    resolved = map;
    if (!ResolveRestPoseAlignments(view, resolved, up, error, metresPerUnit))
    {
      return false;
    }
  }
  map = resolved;
  return true;
}

int RoleParent(Role role)
{
  switch (role)
  {
    case Role::Waist:
      return -1;
    case Role::Back:
    case Role::RightHip:
    case Role::LeftHip:
      return RoleIndex(Role::Waist);
    case Role::Head:
    case Role::RightShoulder:
    case Role::LeftShoulder:
      return RoleIndex(Role::Back);
    case Role::RightElbow:
      return RoleIndex(Role::RightShoulder);
    case Role::LeftElbow:
      return RoleIndex(Role::LeftShoulder);
    case Role::RightHand:
      return RoleIndex(Role::RightElbow);
    case Role::LeftHand:
      return RoleIndex(Role::LeftElbow);
    case Role::RightKnee:
      return RoleIndex(Role::RightHip);
    case Role::LeftKnee:
      return RoleIndex(Role::LeftHip);
    case Role::RightFoot:
      return RoleIndex(Role::RightKnee);
    case Role::LeftFoot:
      return RoleIndex(Role::LeftKnee);
  }
  return -1;
}

bool BoneAxis(Role role, int& axis, int& sign)
{
  switch (role)
  {
    case Role::LeftElbow:
    case Role::LeftHand:
      axis = 0;
      sign = 1;
      return true;
    case Role::RightElbow:
    case Role::RightHand:
      axis = 0;
      sign = -1;
      return true;
    case Role::RightKnee:
    case Role::LeftKnee:
    case Role::RightFoot:
    case Role::LeftFoot:
      axis = 1;
      sign = -1;
      return true;
    case Role::Back:
    case Role::Head:
      axis = 1;
      sign = 1;
      return true;
    default:
      return false;
  }
}

bool BodyJoints(const TakeView& view, const BodyMap& map, double metresPerUnit,
  const Eigen::Vector3d& up, double* positions, double* orientations, std::uint8_t* valid,
  std::string& error)
{
  const vtkIdType frames = view.Frames();
  // Per role: the one joint it copies as it is (no offset, no centroid), or -1.
  std::array<int, RoleCount> copies;
  copies.fill(-1);
  for (int r = 0; r < RoleCount; ++r)
  {
    const PositionSource& p = map.Positions[r];
    if (p.Type == PositionSource::Points && p.Names.size() == 1 &&
      (p.Offset.isZero() || p.OffsetFrame.empty()))
    {
      copies[r] = view.JointIndex(p.Names[0]);
    }
  }
  constexpr vtkIdType block = 4096;
  BodyPose pose;
  for (vtkIdType first = 0; first < frames; first += block)
  {
    if (!EvaluateBodyMap(
          view, map, metresPerUnit, up, pose, error, first, std::min(block, frames - first)))
    {
      return false;
    }
    for (vtkIdType f = 0; f < pose.Frames; ++f)
    {
      const vtkIdType tf = first + f;
      for (int r = 0; r < RoleCount; ++r)
      {
        const double* p = pose.Position(f, static_cast<Role>(r));
        const vtkIdType s = tf * RoleCount + r;
        std::copy(p, p + 3, positions + 3 * s);
        const bool ok = std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
        valid[s] = !ok ? 0 : (copies[r] >= 0 && view.Valid(tf, copies[r]) == 1 ? 1 : 2);
        if (!orientations)
        {
          continue;
        }
        double* q = orientations + 4 * s;
        std::fill(q, q + 4, NaN);
        if (r < FrameRoleCount)
        {
          const double* m = pose.Frame(f, r);
          if (std::isfinite(m[0]))
          {
            const Eigen::Matrix3d rotation = Eigen::Map<const Eigen::Matrix3d>(m);
            QuaternionToWXYZ(Eigen::Quaterniond(rotation).normalized(), q);
          }
        }
        else if (copies[r] >= 0 && view.HasOrientation() && view.Valid(tf, copies[r]) != 0)
        {
          QuaternionToWXYZ(view.Orientation(tf, copies[r]), q);
        }
      }
    }
  }
  return true;
}
} // namespace body
} // namespace mocap

namespace mocap
{
namespace body
{
namespace
{
std::string Fixed1(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f", v);
  return buf;
}

// A SCoRE fit between two clusters with no fallback (the clusters map) that passed its test.
struct UsedFit
{
  bool Ok = false;
  FunctionalFit Fit;
  std::vector<std::string> Proximal, Distal;
  std::vector<SegmentPose> A, B; // the two segments' poses over the sampled frames
};

// The mean, over the sampled frames, of a direction fixed in the segment posed by `poses`, seen
// in the frame posed by `frame` (the same frames); zero when no frame has both.
Eigen::Vector3d MeanDirection(const std::vector<SegmentPose>& frame,
  const std::vector<SegmentPose>& poses, const Eigen::Vector3d& direction)
{
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t f = 0; f < frame.size() && f < poses.size(); ++f)
  {
    if (frame[f].Valid && poses[f].Valid)
    {
      sum += frame[f].R.transpose() * (poses[f].R * direction);
    }
  }
  return sum;
}

// Cluster hips that are hinges (a walk's flexion leaves each centre undetermined along its
// axis, where the prior, the midpoint of the clusters, puts it far out): both are moved along
// their axes to Hara et al.'s width from the leg length the take's own knee and ankle centres
// give, either side of the plane midway between the thigh clusters. The knee and ankle centres
// of the same leg, hinges too with priors as far out, are moved along their own axes by the
// hip's medio-lateral move, so that the leg keeps the frontal-plane alignment its clusters give
// (Documentation/BodyModel.md, "Segment clusters").
void ConstrainHingedHips(
  BodyMap& map, std::array<UsedFit, RoleCount>& used, double metresPerUnit)
{
  const int ri = RoleIndex(Role::RightHip), li = RoleIndex(Role::LeftHip);
  UsedFit& r = used[ri];
  UsedFit& l = used[li];
  if (!r.Ok || !l.Ok || r.Proximal != l.Proximal ||
    (r.Fit.AxisProximal.isZero() && l.Fit.AxisProximal.isZero()))
  {
    return; // not two cluster hips, or the motion determined them
  }
  auto unapplied = [&](const std::string& why) {
    for (int k : { ri, li })
    {
      map.Notes[k] += "; hip width not constrained: " + why;
    }
  };
  if (!(metresPerUnit > 0.0))
  {
    unapplied("the take's length unit is not known");
    return;
  }
  const double mm = 1000.0 * metresPerUnit;
  // The plane midway between the thigh clusters, in the pelvis cluster's frame.
  Eigen::Vector3d mid = Eigen::Vector3d::Zero();
  int n = 0;
  for (std::size_t f = 0; f < r.A.size() && f < r.B.size() && f < l.B.size(); ++f)
  {
    if (r.A[f].Valid && r.B[f].Valid && l.B[f].Valid)
    {
      mid += r.A[f].R.transpose() * (0.5 * (r.B[f].T + l.B[f].T) - r.A[f].T);
      ++n;
    }
  }
  if (n == 0)
  {
    unapplied("no frame has the pelvis and both thigh clusters");
    return;
  }
  mid /= n;
  // Per side: the hip, knee and ankle roles (the chain of clusters, where complete).
  struct Leg
  {
    int Hip, Knee, Ankle;
    bool Chain = false;
    double Shift = 0.0; // the hip's medio-lateral move (along the mid-plane's normal)
  };
  Leg legs[2] = { { ri, RoleIndex(Role::RightKnee), RoleIndex(Role::RightFoot) },
    { li, RoleIndex(Role::LeftKnee), RoleIndex(Role::LeftFoot) } };
  for (Leg& leg : legs)
  {
    const UsedFit& hip = used[leg.Hip];
    const UsedFit& knee = used[leg.Knee];
    const UsedFit& ankle = used[leg.Ankle];
    leg.Chain = knee.Ok && ankle.Ok && knee.Proximal == hip.Distal &&
      ankle.Proximal == knee.Distal;
  }
  std::array<FunctionalFit, RoleCount> original;
  for (int k = 0; k < RoleCount; ++k)
  {
    original[k] = used[k].Fit;
  }
  double legLength = 0.0, half = 0.0;
  std::string why;
  // The femur's length depends a little on where the centres sit on their axes: three rounds,
  // each from the fits as SCoRE left them.
  for (int round = 0; round < 3; ++round)
  {
    double sum = 0.0;
    int sides = 0;
    for (const Leg& leg : legs)
    {
      if (leg.Chain)
      {
        const double femur = (used[leg.Hip].Fit.Distal - used[leg.Knee].Fit.Proximal).norm();
        const double shank = (used[leg.Knee].Fit.Distal - used[leg.Ankle].Fit.Proximal).norm();
        sum += LegLengthFromSegments(femur * mm, shank * mm);
        ++sides;
      }
    }
    for (int k = 0; k < RoleCount; ++k)
    {
      used[k].Fit = original[k];
    }
    if (sides == 0)
    {
      unapplied("no leg has functional hip, knee and ankle centres to give its length");
      return;
    }
    legLength = sum / sides;
    half = HaraHipLateral(legLength) / mm;
    if (!PlaceHingedHips(r.Fit, l.Fit, mid, half, why))
    {
      unapplied(why);
      return;
    }
    // The mid-plane's normal, right to left hip reversed: from the left hip to the right.
    const Eigen::Vector3d u = (original[ri].Proximal - original[li].Proximal).normalized();
    for (Leg& leg : legs)
    {
      leg.Shift = (used[leg.Hip].Fit.Proximal - original[leg.Hip].Proximal).dot(u);
      if (!leg.Chain)
      {
        continue;
      }
      // Knee: its axis in the thigh cluster; ankle: in the shank cluster; both seen in the
      // pelvis cluster through the poses the fits sampled.
      const std::vector<SegmentPose>& pelvis = r.A;
      for (int k : { leg.Knee, leg.Ankle })
      {
        FunctionalFit& fit = used[k].Fit;
        if (fit.AxisProximal.isZero())
        {
          continue; // the motion determined it
        }
        Eigen::Vector3d axis;
        if (k == leg.Knee)
        {
          axis = MeanDirection(pelvis, used[k].A, fit.AxisProximal);
        }
        else
        {
          // The shank's poses are the knee fit's distal ones.
          axis = MeanDirection(pelvis, used[leg.Knee].B, fit.AxisProximal);
        }
        const double along = axis.normalized().dot(u);
        if (axis.isZero() || !(std::abs(along) > 0.5))
        {
          continue;
        }
        const double d = leg.Shift / along;
        fit.Proximal += d * fit.AxisProximal;
        fit.Distal += d * fit.AxisDistal;
      }
    }
  }
  double rms[RoleCount];
  bool passes = true;
  for (int k = 0; k < RoleCount; ++k)
  {
    rms[k] = used[k].Ok ? SCoRERms(used[k].A, used[k].B, used[k].Fit.Proximal,
                            used[k].Fit.Distal)
                        : 0.0;
    passes = passes &&
      (!used[k].Ok || rms[k] <= map.Functional.MaximumRelativeRms * original[k].Radius);
  }
  const std::string rule = "hip width " + Fixed1(2.0 * half * mm) +
    " mm (Hara et al. 2016, 2 x (8 + 0.086 LL), leg length LL " + Fixed1(legLength) +
    " mm from the femur and shank centres), either side of the plane midway between the thigh "
    "clusters";
  if (!passes)
  {
    for (int k = 0; k < RoleCount; ++k)
    {
      used[k].Fit = original[k];
    }
    unapplied(rule + " would raise a residual above " +
      Fixed1(100.0 * map.Functional.MaximumRelativeRms) + "% of its radius");
    return;
  }
  auto tell = [&](int k, const std::string& what) {
    const std::string text = "; " + what + ": moved " +
      Fixed1((used[k].Fit.Proximal - original[k].Proximal).norm()) + ", rms " +
      Fixed1(original[k].Rms) + " -> " + Fixed1(rms[k]);
    const std::size_t at = map.Notes[k].rfind("); else ");
    map.Notes[k].insert(at == std::string::npos ? map.Notes[k].size() : at, text);
    map.Positions[k].Offset = used[k].Fit.Proximal;
  };
  for (const Leg& leg : legs)
  {
    tell(leg.Hip, "on the axis at the " + rule);
    for (int k : { leg.Knee, leg.Ankle })
    {
      if (leg.Chain && !(used[k].Fit.Proximal - original[k].Proximal).isZero())
      {
        tell(k, "on the axis, moved with the hip (" + Fixed1(leg.Shift) + " across)");
      }
    }
  }
}
} // namespace

bool ResolveFunctionalCentres(const TakeView& view, BodyMap& map, const Eigen::Vector3d& up,
  double metresPerUnit, std::string& error)
{
  bool any = false;
  for (const auto& p : map.Positions)
  {
    any = any || p.Type == PositionSource::Functional;
  }
  if (!any)
  {
    return true;
  }
  const BodyMap fallbacks = WithFallbacks(map);
  BodyPose distalPose;
  bool distalEvaluated = false;
  const vtkIdType frames = view.Frames();
  // Up to 4000 frames spread over the take: enough for the fit, bounded cost.
  const vtkIdType stride = std::max<vtkIdType>(1, frames / 4000);
  std::vector<Eigen::Vector3d> scratch;
  std::array<UsedFit, RoleCount> used;
  for (int ri = 0; ri < RoleCount; ++ri)
  {
    PositionSource& ps = map.Positions[ri];
    if (ps.Type != PositionSource::Functional)
    {
      continue;
    }
    const char* what = RoleName(static_cast<Role>(ri));
    const std::string fallbackNote =
      map.FallbackNotes[ri].empty() ? std::string("missing") : map.FallbackNotes[ri];
    auto useFallback = [&](const std::string& why) {
      const PositionSource fallback =
        ps.Fallback.empty() ? PositionSource() : PositionSource(ps.Fallback.front());
      ps = fallback;
      map.Notes[ri] = (fallback.Type == PositionSource::None ? "missing" : fallbackNote) +
        " (functional centre not used: " + why + ")";
    };
    if (!map.Functional.Enabled)
    {
      useFallback("functional centres are off");
      continue;
    }
    std::vector<int> prox, dist;
    if (!Resolve(view, ps.Names, what, prox, error) ||
      (!ps.Distal.empty() && !Resolve(view, ps.Distal, what, dist, error)))
    {
      return false;
    }
    // A segment is one oriented joint (a sensor) or a cluster of three or more markers.
    std::vector<Eigen::Vector3d> proxRef, distRef;
    const bool proxSensor = prox.size() == 1 && view.HasOrientation();
    const bool distSensor = dist.size() == 1 && view.HasOrientation();
    if ((!proxSensor && !ClusterReference(view, prox, proxRef)) ||
      (!ps.Distal.empty() && !distSensor && !ClusterReference(view, dist, distRef)))
    {
      useFallback("a segment needs an oriented sensor or three markers present together");
      continue;
    }
    std::vector<SegmentPose> a, b;
    for (vtkIdType f = 0; f < frames; f += stride)
    {
      SegmentPose pa, pb;
      SegmentPoseAt(view, prox, proxRef, f, pa, scratch);
      a.push_back(pa);
      if (!ps.Distal.empty())
      {
        SegmentPoseAt(view, dist, distRef, f, pb, scratch);
        b.push_back(pb);
      }
    }
    FunctionalFit fit;
    bool fitted = false;
    std::string method;
    std::string distalName;
    auto evaluateFallbacks = [&](std::string& why) {
      if (!distalEvaluated &&
        EvaluateBodyMap(view, fallbacks, metresPerUnit, up, distalPose, why))
      {
        distalEvaluated = true;
      }
      return distalEvaluated;
    };
    if (!ps.Distal.empty())
    {
      // Prior (used only along a direction the motion leaves undetermined, as a hinge's axis):
      // the role's fallback where it has one (Bell et al.'s regression for a hip on a landmark
      // pelvis), else the point midway between the two segments.
      const bool fromFallback = !ps.Fallback.empty() &&
        ps.Fallback.front().Type != PositionSource::None;
      std::string why;
      if (fromFallback && !evaluateFallbacks(why))
      {
        useFallback(why);
        continue;
      }
      Eigen::Vector3d p1 = Eigen::Vector3d::Zero(), p2 = Eigen::Vector3d::Zero();
      int n = 0;
      vtkIdType f = 0;
      for (std::size_t i = 0; i < a.size(); ++i, f += stride)
      {
        if (a[i].Valid && b[i].Valid)
        {
          Eigen::Vector3d prior = 0.5 * (a[i].T + b[i].T);
          if (fromFallback)
          {
            const double* q = distalPose.Position(f, static_cast<Role>(ri));
            prior = Eigen::Vector3d(q[0], q[1], q[2]);
            if (!prior.allFinite())
            {
              continue;
            }
          }
          p1 += a[i].R.transpose() * (prior - a[i].T);
          p2 += b[i].R.transpose() * (prior - b[i].T);
          ++n;
        }
      }
      if (n > 0)
      {
        fitted = FitSCoRE(a, b, p1 / n, p2 / n, fit);
      }
      method = "SCoRE";
      distalName = names::JoinNames(ps.Distal);
    }
    else if (ps.DistalRole >= 0 && ps.DistalRole < RoleCount)
    {
      std::string why;
      if (!evaluateFallbacks(why))
      {
        useFallback(why);
        continue;
      }
      std::vector<Eigen::Vector3d> points;
      vtkIdType f = 0;
      for (std::size_t i = 0; i < a.size(); ++i, f += stride)
      {
        const double* q = distalPose.Position(f, static_cast<Role>(ps.DistalRole));
        const Eigen::Vector3d p(q[0], q[1], q[2]);
        points.push_back(a[i].Valid && p.allFinite()
            ? Eigen::Vector3d(a[i].R.transpose() * (p - a[i].T))
            : Eigen::Vector3d::Constant(NaN));
      }
      fitted = FitSphere(points, fit);
      method = "sphere fit";
      distalName = RoleName(static_cast<Role>(ps.DistalRole));
    }
    const std::string where = method + " of " + distalName + " in " +
      names::JoinNames(ps.Names) + " over " + std::to_string(fit.Frames) + " frames";
    if (!fitted)
    {
      useFallback(method + " found no centre (" + std::to_string(fit.Frames) +
        " frames with both segments)");
      continue;
    }
    const std::string figures = "range " + Fixed1(fit.Range) + " deg, rms " + Fixed1(fit.Rms) +
      " = " + Fixed1(100.0 * fit.Rms / std::max(fit.Radius, 1e-12)) + "% of radius " +
      Fixed1(fit.Radius) +
      (fit.Hinge ? std::string(", a hinge: on the axis nearest ") +
          (ps.Fallback.empty() ? "the segments" : "the fallback")
                 : std::string());
    if (fit.Range < map.Functional.MinimumRange)
    {
      useFallback(where + ": " + figures + "; the joint moves less than " +
        Fixed1(map.Functional.MinimumRange) + " deg");
      continue;
    }
    if (!(fit.Rms <= map.Functional.MaximumRelativeRms * fit.Radius))
    {
      useFallback(where + ": " + figures + "; the residual is above " +
        Fixed1(100.0 * map.Functional.MaximumRelativeRms) + "% of the radius");
      continue;
    }
    if (!ps.Distal.empty() && ps.Fallback.empty())
    {
      UsedFit& u = used[ri];
      u.Ok = true;
      u.Fit = fit;
      u.Proximal = ps.Names;
      u.Distal = ps.Distal;
      u.A = std::move(a); // not used below
      u.B = std::move(b);
    }
    PositionSource fixed;
    fixed.Type = PositionSource::Fixed;
    fixed.Names = ps.Names;
    fixed.Reference = proxRef;
    fixed.Offset = fit.Proximal;
    ps = fixed;
    map.Notes[ri] = "functional centre: " + where + " (" + figures + "); else " + fallbackNote;
  }
  ConstrainHingedHips(map, used, metresPerUnit);
  // A frame built on a role that is now missing is missing too.
  for (int k = 0; k < FrameRoleCount; ++k)
  {
    FrameSource& fs = map.Frames[k];
    if (fs.Type != FrameSource::Points)
    {
      continue;
    }
    std::string broken;
    for (const auto* axis : { &fs.Primary, &fs.Secondary })
    {
      for (const auto* list : { &axis->From, &axis->To })
      {
        for (const auto& n : *list)
        {
          Role r;
          if (broken.empty() && IsRoleReference(n) && RoleFromName(n.substr(1), r) &&
            !map.HasRole(r))
          {
            broken = std::string("missing (built on ") + n.substr(1) + ", which is missing: " +
              map.Notes[RoleIndex(r)] + ")";
          }
        }
      }
    }
    if (!broken.empty())
    {
      fs = FrameSource();
      map.FrameNotes[k] = broken;
    }
  }
  return true;
}
} // namespace body
} // namespace mocap
