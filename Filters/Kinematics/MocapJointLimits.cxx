#include "MocapJointLimits.h"

#include "MocapQuaternion.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace mocap
{
namespace kinematics
{
namespace
{
constexpr double Degrees = 180.0 / 3.14159265358979323846;
const char* const ComponentNames[3] = { "flexion", "abduction", "rotation" };

void Set(LimitTable& t, Joint j, int component, double lo, double hi, const char* source)
{
  t.Joints[static_cast<int>(j)].Limits[component] = { lo, hi };
  t.Joints[static_cast<int>(j)].Source[component] = source;
}
} // namespace

LimitTable DefaultLimits()
{
  LimitTable t;
  const char* aaos = "AAOS";
  const char* ours = "ours (AAOS lists no range)";
  for (int side = 0; side < 2; ++side)
  {
    auto J = [side](Joint left)
    {
      return static_cast<Joint>(static_cast<int>(left) + side);
    };
    // Hip: flexion 120, extension 30, abduction 45, adduction 30, rotation 45 / 45.
    Set(t, J(Joint::LeftHip), 0, -30, 120, aaos);
    Set(t, J(Joint::LeftHip), 1, -30, 45, aaos);
    Set(t, J(Joint::LeftHip), 2, -45, 45, aaos);
    // Knee: flexion 135, extension 0; no frontal or axial range in the table.
    Set(t, J(Joint::LeftKnee), 0, 0, 135, aaos);
    Set(t, J(Joint::LeftKnee), 1, -15, 15, ours);
    Set(t, J(Joint::LeftKnee), 2, -30, 30, ours);
    // Ankle: dorsiflexion 20, plantar flexion 50; inversion 35, eversion 15 (subtalar,
    // the floating axis here, eversion as abduction).
    Set(t, J(Joint::LeftAnkle), 0, -50, 20, aaos);
    Set(t, J(Joint::LeftAnkle), 1, -35, 15, aaos);
    Set(t, J(Joint::LeftAnkle), 2, -30, 30, ours);
    // Shoulder: flexion 180, extension 60, abduction 180; internal rotation 70, external 90.
    Set(t, J(Joint::LeftShoulder), 0, -60, 180, aaos);
    Set(t, J(Joint::LeftShoulder), 1, -30, 180, "AAOS (abduction); adduction 30 ours");
    Set(t, J(Joint::LeftShoulder), 2, -90, 70, aaos);
    // Elbow: flexion 150, extension 0; forearm pronation / supination 80 / 80 about the
    // forearm's long axis; the carrying angle is no motion: ours.
    Set(t, J(Joint::LeftElbow), 0, 0, 150, aaos);
    Set(t, J(Joint::LeftElbow), 1, -25, 25, ours);
    Set(t, J(Joint::LeftElbow), 2, -80, 80, aaos);
  }
  return t;
}

bool ApplyLimitOverrides(const std::string& text, LimitTable& table, std::string& error)
{
  nlohmann::json doc;
  try
  {
    doc = nlohmann::json::parse(text);
  }
  catch (const nlohmann::json::exception& e)
  {
    error = std::string("not valid JSON: ") + e.what();
    return false;
  }
  if (!doc.is_object())
  {
    error = "the limits file must hold one JSON object of \"<Joint>.<angle>\": [min, max]";
    return false;
  }
  for (auto it = doc.begin(); it != doc.end(); ++it)
  {
    const std::string key = it.key();
    const auto dot = key.find('.');
    const std::string joint = key.substr(0, dot);
    const std::string angle = dot == std::string::npos ? "" : key.substr(dot + 1);
    int component = -1;
    for (int c = 0; c < 3; ++c)
    {
      if (angle == ComponentNames[c])
      {
        component = c;
      }
    }
    std::vector<int> joints;
    for (int j = 0; j < JointCount; ++j)
    {
      const std::string name = JointName(static_cast<Joint>(j));
      const std::string sideless = name.substr(name.rfind("Left", 0) == 0 ? 4 : 5);
      if (joint == name || joint == sideless)
      {
        joints.push_back(j);
      }
    }
    if (component < 0 || joints.empty())
    {
      error = "\"" + key + "\": not a joint angle (e.g. \"LeftKnee.flexion\", \"Hip.rotation\")";
      return false;
    }
    std::array<double, 2> range{ 1.0, -1.0 }; // null: no limit
    if (!it.value().is_null())
    {
      if (!it.value().is_array() || it.value().size() != 2 || !it.value()[0].is_number() ||
          !it.value()[1].is_number())
      {
        error = "\"" + key + "\": give [min, max] in degrees, or null";
        return false;
      }
      range = { it.value()[0].get<double>(), it.value()[1].get<double>() };
      if (!(range[0] <= range[1]) || !std::isfinite(range[0]) || !std::isfinite(range[1]))
      {
        error = "\"" + key + "\": min must not exceed max";
        return false;
      }
    }
    for (int j : joints)
    {
      table.Joints[j].Limits[component] = range;
      table.Joints[j].Source[component] = "user";
    }
  }
  return true;
}

std::vector<Clamp> ClampSkeleton(SkeletonArrays& take, const LimitTable& table,
                                 const SkeletonSegments& segments, long long& clampedSamples)
{
  std::vector<Clamp> clamps;
  clampedSamples = 0;
  const int J = take.Joints;
  // Each joint's subtree (itself first), moved together by a correction.
  std::vector<std::vector<int>> subtree(J);
  for (int j = 0; j < J; ++j)
  {
    subtree[j].push_back(j);
    for (std::size_t i = 0; i < subtree[j].size(); ++i)
    {
      for (int c = 0; c < J; ++c)
      {
        if (take.Parents[c] == subtree[j][i] && c != j)
        {
          subtree[j].push_back(c);
        }
      }
    }
  }
  const Joint order[JointCount] = { Joint::LeftHip,       Joint::RightHip,   Joint::LeftShoulder,
                                    Joint::RightShoulder, Joint::LeftKnee,   Joint::RightKnee,
                                    Joint::LeftElbow,     Joint::RightElbow, Joint::LeftAnkle,
                                    Joint::RightAnkle };
  auto frameOf = [&](long long f, Segment s, Eigen::Matrix3d& R)
  {
    const int j = segments.Joint[static_cast<int>(s)];
    if (j < 0 || !take.Valid[f * J + j])
    {
      return false;
    }
    R = QuaternionFromWXYZ(take.Orientations + 4 * (f * J + j)).normalized().toRotationMatrix() *
      segments.Rest[static_cast<int>(s)];
    return true;
  };
  std::vector<char> touched(J);
  for (long long f = 0; f < take.Frames; ++f)
  {
    std::fill(touched.begin(), touched.end(), 0);
    for (Joint joint : order)
    {
      const Segment ps = ProximalSegment(joint), ds = DistalSegment(joint);
      const int distalJoint = segments.Joint[static_cast<int>(ds)];
      Eigen::Matrix3d P, D;
      if (distalJoint < 0 || !frameOf(f, ps, P) || !frameOf(f, ds, D))
      {
        continue;
      }
      const Angles a = JointAngles(joint, P, D);
      double v[3] = { a.Flexion, a.Abduction, a.Rotation };
      const Range& range = table.Joints[static_cast<int>(joint)];
      const bool shoulder = joint == Joint::LeftShoulder || joint == Joint::RightShoulder;
      const bool gimbal = shoulder && std::abs(a.Abduction) > table.ShoulderGimbalGuard;
      bool changed = false;
      Clamp record[3];
      int records = 0;
      for (int c = 0; c < 3; ++c)
      {
        const auto& lim = range.Limits[c];
        if (lim[0] > lim[1] || (gimbal && c != 1))
        {
          continue;
        }
        const double clamped = std::min(lim[1], std::max(lim[0], v[c]));
        if (clamped != v[c])
        {
          record[records++] = Clamp{ f, joint, c, v[c], clamped, 0.0 };
          v[c] = clamped;
          changed = true;
        }
      }
      if (!changed)
      {
        continue;
      }
      // The one rotation (about the axis it defines) that takes the distal segment to the
      // clamped angles: Q = P R' (P R)^-1 = P R' D^T.
      const Eigen::Matrix3d target = P * RelativeRotation(joint, Angles{ v[0], v[1], v[2] });
      const Eigen::Quaterniond Q(target * D.transpose());
      const double angle = Eigen::AngleAxisd(Q).angle() * Degrees;
      for (int r = 0; r < records; ++r)
      {
        record[r].Rotation = angle;
        clamps.push_back(record[r]);
      }
      const Eigen::Vector3d centre(take.Positions + 3 * (f * J + distalJoint));
      for (int j : subtree[distalJoint])
      {
        const long long i = f * J + j;
        Eigen::Map<Eigen::Vector3d> x(take.Positions + 3 * i);
        x = centre + Q * (x - centre);
        Eigen::Quaterniond q = (Q * QuaternionFromWXYZ(take.Orientations + 4 * i)).normalized();
        if (q.w() < 0.0)
        {
          q.coeffs() = -q.coeffs();
        }
        QuaternionToWXYZ(q, take.Orientations + 4 * i);
        if (take.Valid[i] != 0)
        {
          take.Valid[i] = 2;
        }
        touched[j] = 1;
      }
    }
    for (int j = 0; j < J; ++j)
    {
      clampedSamples += touched[j];
    }
  }
  return clamps;
}
} // namespace kinematics
} // namespace mocap
