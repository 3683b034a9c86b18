#include "MocapBodySegmentFrames.h"

#include "MocapBody.h"
#include "MocapTakeView.h"

#include <cmath>
#include <limits>

namespace mocap
{
namespace kinematics
{
namespace
{
using body::Role;
using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;

// The body model's sensor frame (x to the subject's left, y up, z forward) as ISB axes
// (X forward, Y up, Z right): columns z, y, -x.
Mat3 IsbFromSensorFrame(const Eigen::Quaterniond& q)
{
  const Mat3 s = q.normalized().toRotationMatrix();
  Mat3 r;
  r.col(0) = s.col(2);
  r.col(1) = s.col(1);
  r.col(2) = -s.col(0);
  return r;
}

struct Limb
{
  Segment Self;
  Segment Proximal;
  Role From; // the proximal joint centre
  Role To;   // the distal one
};

// Proximal segments come first, so each limb finds its proximal frame already built.
const Limb Limbs[] = {
  { Segment::LeftThigh, Segment::Pelvis, Role::LeftHip, Role::LeftKnee },
  { Segment::RightThigh, Segment::Pelvis, Role::RightHip, Role::RightKnee },
  { Segment::LeftShank, Segment::LeftThigh, Role::LeftKnee, Role::LeftFoot },
  { Segment::RightShank, Segment::RightThigh, Role::RightKnee, Role::RightFoot },
  { Segment::LeftUpperArm, Segment::Thorax, Role::LeftShoulder, Role::LeftElbow },
  { Segment::RightUpperArm, Segment::Thorax, Role::RightShoulder, Role::RightElbow },
  { Segment::LeftForearm, Segment::LeftUpperArm, Role::LeftElbow, Role::LeftHand },
  { Segment::RightForearm, Segment::RightUpperArm, Role::RightElbow, Role::RightHand },
};
} // namespace

bool BodySegmentFrames(const TakeView& body, SegmentFrames& frames, SwingOnlySegments& swingOnly,
                       std::string& error)
{
  if (body.Joints() != body::RoleCount || !body.HasOrientation())
  {
    error = "not a take of the body model's roles (vtkMocapBodyJoints' output)";
    return false;
  }
  const long long F = body.Frames();
  frames.Frames = F;
  frames.R.assign(static_cast<std::size_t>(F * SegmentCount), Mat3::Identity());
  frames.Has.assign(static_cast<std::size_t>(F * SegmentCount), 0);
  frames.Source.fill("");
  swingOnly.fill(false);
  frames.Source[static_cast<int>(Segment::Pelvis)] = "the body model's waist frame";
  frames.Source[static_cast<int>(Segment::Thorax)] = "the body model's back frame";
  for (const Limb& limb : Limbs)
  {
    swingOnly[static_cast<int>(limb.Self)] = true;
    frames.Source[static_cast<int>(limb.Self)] = std::string(body::RoleName(limb.From)) + " to " +
      body::RoleName(limb.To) + " (no axial rotation)";
  }
  auto index = [](long long f, Segment s) { return f * SegmentCount + static_cast<int>(s); };
  auto position = [&](long long f, Role r, Vec3& p)
  {
    const int j = static_cast<int>(r);
    if (!body.Valid(f, j))
    {
      return false;
    }
    p = body.Position(f, j);
    return p.allFinite();
  };
  for (long long f = 0; f < F; ++f)
  {
    const std::pair<Segment, Role> trunk[] = { { Segment::Pelvis, Role::Waist },
                                               { Segment::Thorax, Role::Back } };
    for (const auto& t : trunk)
    {
      const Eigen::Quaterniond q = body.Orientation(f, static_cast<int>(t.second));
      if (q.coeffs().allFinite() && q.norm() > 0.5)
      {
        frames.R[index(f, t.first)] = IsbFromSensorFrame(q);
        frames.Has[index(f, t.first)] = 1;
      }
    }
    for (const Limb& limb : Limbs)
    {
      Vec3 from, to;
      if (!frames.Has[index(f, limb.Proximal)] || !position(f, limb.From, from) ||
          !position(f, limb.To, to) || (from - to).norm() <= 0.0)
      {
        continue;
      }
      const Mat3& proximal = frames.R[index(f, limb.Proximal)];
      const Vec3 y = (from - to).normalized(); // ISB Y: from the distal joint to the proximal
      const Vec3 py = proximal.col(1);
      if (py.dot(y) < -1.0 + 1e-9)
      {
        continue; // turned exactly upside down: no smallest rotation
      }
      const Mat3 swing = Eigen::Quaterniond::FromTwoVectors(py, y).toRotationMatrix();
      frames.R[index(f, limb.Self)] = swing * proximal;
      frames.Has[index(f, limb.Self)] = 1;
    }
  }
  return true;
}

void ClearUndefinedRotations(const SwingOnlySegments& swingOnly, long long frames,
                             std::vector<Angles>& angles)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int j = 0; j < JointCount; ++j)
  {
    if (!swingOnly[static_cast<int>(DistalSegment(static_cast<Joint>(j)))])
    {
      continue;
    }
    for (long long f = 0; f < frames; ++f)
    {
      angles[static_cast<std::size_t>(f * JointCount + j)].Rotation = nan;
    }
  }
}
} // namespace kinematics
} // namespace mocap
