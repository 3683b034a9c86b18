// The body model's evaluation: a BodyMap on a take into role positions and the waist and back
// frames, frame by frame.
#include "MocapBody.h"
#include "MocapBodyNames.h"

#include "MocapTakeView.h"

#include <algorithm>
#include <cmath>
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

  // Frames first: positions may be offsets in them.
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
      std::vector<int> pf, pt, sf, st;
      if (!Resolve(view, fs.Primary.From, what, pf, error) ||
          !Resolve(view, fs.Primary.To, what, pt, error) ||
          (!fs.SecondaryIsUp && (!Resolve(view, fs.Secondary.From, what, sf, error) ||
                                  !Resolve(view, fs.Secondary.To, what, st, error))))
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
        if (Centroid(view, pf, vf, a) && Centroid(view, pt, vf, b) &&
            (fs.SecondaryIsUp || (Centroid(view, sf, vf, c) && Centroid(view, st, vf, d))) &&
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
    if (ps.Type == PositionSource::None)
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

bool ResolveRestPoseAlignments(const TakeView& view, BodyMap& map, const Eigen::Vector3d& up,
                               std::string& error)
{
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
