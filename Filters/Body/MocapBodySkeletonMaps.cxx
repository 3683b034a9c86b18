// Built-in body maps for skeletons (BVH dialects) and for the paper's 11-sensor rig.
#include "MocapBodyMaps.h"
#include "MocapBodyNames.h"

namespace mocap
{
namespace body
{
using namespace names;

namespace
{
struct SkeletonDialect
{
  const char* Name;
  const char* Prefix; // required name prefix ("" for none)
  std::vector<std::string> Waist, Back, Head, Shoulder, Elbow, Hand, Hip, Knee, Foot;
};

const std::vector<SkeletonDialect>& SkeletonDialects()
{
  static const std::vector<SkeletonDialect> dialects = {
    { "cmu", "", { "hips" }, { "spine2", "spine1", "spine" }, { "head" }, { "leftarm" },
      { "leftforearm" }, { "lefthand" }, { "leftupleg" }, { "leftleg" }, { "leftfoot" } },
    { "mixamo", "mixamorig", { "hips" }, { "spine2", "spine1", "spine" }, { "head" },
      { "leftarm" }, { "leftforearm" }, { "lefthand" }, { "leftupleg" }, { "leftleg" },
      { "leftfoot" } },
    { "biovision", "", { "hips" }, { "chest2", "chest" }, { "head" }, { "leftuparm" },
      { "leftlowarm" }, { "lefthand" }, { "leftupleg" }, { "leftlowleg" }, { "leftfoot" } },
    { "mocapbank", "", { "hips" }, { "chest2", "chest" }, { "head" }, { "leftshoulder" },
      { "leftelbow" }, { "leftwrist" }, { "lefthip" }, { "leftknee" }, { "leftankle" } },
  };
  return dialects;
}

// Sets the role from the first candidate the take has, or notes what was tried.
std::string Take(BodyMap& map, Role role, const Resolver& r, const std::vector<std::string>& c,
  const Eigen::Vector3d& offset = Eigen::Vector3d::Zero(), const std::string& frame = "")
{
  const std::string found = r.Find(c);
  if (found.empty())
  {
    map.Notes[RoleIndex(role)] = "missing (no joint named " + JoinCandidates(c) + ")";
    return found;
  }
  map.Positions[RoleIndex(role)] = PointsOf({ found }, offset, frame);
  map.Notes[RoleIndex(role)] = found;
  return found;
}
} // namespace

std::vector<std::string> SkeletonMapNames()
{
  std::vector<std::string> out;
  for (const auto& d : SkeletonDialects())
  {
    out.emplace_back(d.Name);
  }
  return out;
}

bool MakeSkeletonMap(const std::string& name, const std::vector<std::string>& names,
  bool hasOrientation, BodyMap& map)
{
  const SkeletonDialect* found = nullptr;
  for (const auto& d : SkeletonDialects())
  {
    if (name == d.Name)
    {
      found = &d;
    }
  }
  if (!found)
  {
    return false;
  }
  const SkeletonDialect& d = *found;
  map = BodyMap();
  map.Name = d.Name;
  const Resolver r(names, d.Prefix);
  const std::string waist = Take(map, Role::Waist, r, d.Waist);
  const std::string back = Take(map, Role::Back, r, d.Back);
  Take(map, Role::Head, r, d.Head);
  const struct
  {
    Role LeftRole;
    const std::vector<std::string>* Candidates;
  } limbs[] = { { Role::LeftShoulder, &d.Shoulder }, { Role::LeftElbow, &d.Elbow },
    { Role::LeftHand, &d.Hand }, { Role::LeftHip, &d.Hip }, { Role::LeftKnee, &d.Knee },
    { Role::LeftFoot, &d.Foot } };
  for (const auto& limb : limbs)
  {
    for (bool right : { true, false })
    {
      Take(map, right ? Mirror(limb.LeftRole) : limb.LeftRole, r, Side(*limb.Candidates, right));
    }
  }
  // Frames: the joints' own orientations; a skeleton without them (joint positions only)
  // falls back to frames from the hips and shoulders.
  auto position = [&](Role role) { return map.Positions[RoleIndex(role)].Names; };
  const bool hips = map.HasRole(Role::LeftHip) && map.HasRole(Role::RightHip);
  const bool shoulders = map.HasRole(Role::LeftShoulder) && map.HasRole(Role::RightShoulder);
  for (int k = 0; k < FrameRoleCount; ++k)
  {
    const std::string& joint = k == 0 ? waist : back;
    FrameSource& f = map.Frames[k];
    if (!joint.empty() && hasOrientation)
    {
      f.Type = FrameSource::Orientation;
      f.Joint = joint;
      f.AlignmentType = FrameSource::RestPose;
      map.FrameNotes[k] = "orientation of " + joint + " aligned by the rest pose";
    }
    else if (k == 0 && hips)
    {
      f = LevelFrame(position(Role::RightHip), position(Role::LeftHip));
      map.FrameNotes[k] = "from the hips, levelled (the take has no joint orientations)";
    }
    else if (k == 1 && shoulders && hips)
    {
      auto mid = position(Role::RightHip);
      const auto l = position(Role::LeftHip);
      mid.insert(mid.end(), l.begin(), l.end());
      auto top = position(Role::RightShoulder);
      const auto ls = position(Role::LeftShoulder);
      top.insert(top.end(), ls.begin(), ls.end());
      f = ShouldersOverPelvisFrame(mid, top, position(Role::RightShoulder),
        position(Role::LeftShoulder));
      map.FrameNotes[k] = "from the shoulders over the hips (the take has no joint orientations)";
    }
    else
    {
      map.FrameNotes[k] = joint.empty() ? "missing (no " + std::string(k ? "back" : "waist") +
          " joint)"
                                        : "missing (no joint orientations and no two " +
          std::string(k ? "shoulders and hips" : "hips") + ")";
    }
  }
  return true;
}

bool MakeSensorRigMap(const std::vector<std::string>& names, bool hasOrientation,
  const SensorRigOffsets& rig, BodyMap& map)
{
  map = BodyMap();
  map.Name = "sensor-rig";
  const Resolver r(names);
  if (!hasOrientation)
  {
    // A sensor rig is position and orientation sensors: without orientations it is not one.
    for (auto& n : map.Notes)
    {
      n = "missing (a sensor rig needs the Orientation array)";
    }
    map.FrameNotes = { map.Notes[0], map.Notes[0] };
    return true;
  }
  const Eigen::Vector3d mirror(-1.0, 1.0, 1.0);
  const std::string waist = Take(map, Role::Waist, r, { "waist", "pelvis" });
  const std::string back = Take(map, Role::Back, r, { "back", "chest", "torso", "trunk" });
  Take(map, Role::Head, r, { "head" });
  if (!waist.empty())
  {
    map.Frames[0].Type = FrameSource::Orientation;
    map.Frames[0].Joint = waist;
    map.FrameNotes[0] = "orientation of the " + waist + " sensor";
    map.Positions[RoleIndex(Role::LeftHip)] = PointsOf({ waist }, rig.Hip, "Waist");
    map.Positions[RoleIndex(Role::RightHip)] =
      PointsOf({ waist }, rig.Hip.cwiseProduct(mirror), "Waist");
    map.Notes[RoleIndex(Role::LeftHip)] = map.Notes[RoleIndex(Role::RightHip)] =
      waist + " + the hip offset in the waist sensor's frame";
  }
  else
  {
    map.FrameNotes[0] = "missing (no waist sensor)";
    map.Notes[RoleIndex(Role::LeftHip)] = map.Notes[RoleIndex(Role::RightHip)] =
      "missing (derived from the waist sensor, which the take lacks)";
  }
  if (!back.empty())
  {
    map.Frames[1].Type = FrameSource::Orientation;
    map.Frames[1].Joint = back;
    map.FrameNotes[1] = "orientation of the " + back + " sensor";
    map.Positions[RoleIndex(Role::LeftShoulder)] = PointsOf({ back }, rig.Shoulder, "Back");
    map.Positions[RoleIndex(Role::RightShoulder)] =
      PointsOf({ back }, rig.Shoulder.cwiseProduct(mirror), "Back");
    map.Notes[RoleIndex(Role::LeftShoulder)] = map.Notes[RoleIndex(Role::RightShoulder)] =
      back + " + the shoulder offset in the back sensor's frame";
  }
  else
  {
    map.FrameNotes[1] = "missing (no back sensor)";
    map.Notes[RoleIndex(Role::LeftShoulder)] = map.Notes[RoleIndex(Role::RightShoulder)] =
      "missing (derived from the back sensor, which the take lacks)";
  }
  // Shoulders and hips from the motion where it allows (Documentation/BodyModel.md): the elbow
  // (knee) centre's path in the back (waist) sensor's frame lies on a sphere about the shoulder
  // (hip); the offsets above are the fallback. Only when the rig's elbow (knee) offset moves
  // the sensor to the joint centre: a surface sensor below the elbow or knee is carried round
  // by that joint's own flexion, and its path is no sphere about the shoulder or hip.
  for (const auto& joint : { std::make_pair(Role::LeftShoulder, Role::LeftElbow),
         std::make_pair(Role::RightShoulder, Role::RightElbow),
         std::make_pair(Role::LeftHip, Role::LeftKnee),
         std::make_pair(Role::RightHip, Role::RightKnee) })
  {
    PositionSource& p = map.Positions[RoleIndex(joint.first)];
    const bool elbow = joint.second == Role::LeftElbow || joint.second == Role::RightElbow;
    if (p.Type == PositionSource::None)
    {
      continue;
    }
    if ((elbow ? rig.Elbow : rig.Knee).isZero())
    {
      map.Notes[RoleIndex(joint.first)] += std::string(" (no functional centre: the ") +
        (elbow ? "elbow" : "knee") + " offset is zero, so the sensor is not at the joint)";
      continue;
    }
    PositionSource functional;
    functional.Type = PositionSource::Functional;
    functional.Names = p.Names;
    functional.DistalRole = RoleIndex(joint.second);
    functional.Fallback.push_back(p);
    map.FallbackNotes[RoleIndex(joint.first)] = map.Notes[RoleIndex(joint.first)];
    map.Notes[RoleIndex(joint.first)] = "functional centre (sphere fit of the " +
      std::string(RoleName(joint.second)) + " in the " + p.Names.front() + " sensor's frame), " +
      "else " + map.Notes[RoleIndex(joint.first)];
    p = functional;
  }
  const struct
  {
    Role LeftRole;
    std::vector<std::string> Candidates;
    const Eigen::Vector3d* Offset;
  } limbs[] = { { Role::LeftHand, { "lefthand", "lhand", "leftwrist" }, &rig.Hand },
    { Role::LeftElbow, { "leftelbow", "lelbow" }, &rig.Elbow },
    { Role::LeftKnee, { "leftknee", "lknee" }, &rig.Knee },
    { Role::LeftFoot, { "leftfoot", "lfoot", "leftankle" }, &rig.Foot } };
  for (const auto& limb : limbs)
  {
    for (bool right : { true, false })
    {
      const Eigen::Vector3d offset = right ? limb.Offset->cwiseProduct(mirror) : *limb.Offset;
      Take(map, right ? Mirror(limb.LeftRole) : limb.LeftRole, r, Side(limb.Candidates, right),
        offset, offset.isZero() ? "" : "self");
    }
  }
  return true;
}
bool MakeIMUMap(const std::vector<std::string>& names, bool hasOrientation,
  const SensorRigOffsets& rig, BodyMap& map)
{
  map = BodyMap();
  map.Name = "opensense";
  // OpenSense writes IMU orientations in a Z-up world (its sensor_to_opensim_rotations turn Z
  // into OpenSim's Y) and calibrates on the first frame, the subject standing in the model's
  // default pose, facing along the pelvis IMU's -z (base_heading_axis).
  map.Up = Eigen::Vector3d::UnitZ();
  const Resolver r(names);
  if (!hasOrientation)
  {
    for (auto& n : map.Notes)
    {
      n = "missing (OpenSense IMUs need the Orientation array)";
    }
    return true;
  }
  const std::string pelvis = r.Find({ "pelvisimu" });
  const std::string torso = r.Find({ "torsoimu", "thoraximu" });
  auto segment = [&](Role role, int parent, const std::string& imu, double length, double sign,
                   const Eigen::Vector3d& offset, const char* frame) {
    PositionSource p;
    p.Type = PositionSource::Segment;
    p.ParentRole = parent;
    if (!imu.empty())
    {
      p.Names = { imu };
    }
    p.Length = imu.empty() ? 0.0 : length;
    p.Sign = sign;
    p.Offset = offset;
    p.OffsetFrame = offset.isZero() ? "" : frame;
    map.Positions[RoleIndex(role)] = p;
  };
  if (pelvis.empty())
  {
    map.FrameNotes[0] = "missing (no pelvis_imu: the calibration needs its heading)";
    for (auto& n : map.Notes)
    {
      n = map.FrameNotes[0];
    }
    return true;
  }
  FrameSource& waist = map.Frames[0];
  waist.Type = FrameSource::Orientation;
  waist.Joint = pelvis;
  waist.AlignmentType = FrameSource::Calibration;
  map.FrameNotes[0] =
    pelvis + " turned since the first frame (calibration pose: standing, facing its -z)";
  segment(Role::Waist, -1, "", 0.0, 1.0, Eigen::Vector3d::Zero(), "");
  map.Notes[RoleIndex(Role::Waist)] = "the origin (an orientation-only take has no positions)";
  const Eigen::Vector3d mirror(-1.0, 1.0, 1.0);
  for (bool right : { true, false })
  {
    const Role hip = right ? Role::RightHip : Role::LeftHip;
    segment(hip, RoleIndex(Role::Waist), "", 0.0, -1.0,
      right ? Eigen::Vector3d(rig.Hip.cwiseProduct(mirror)) : rig.Hip, "Waist");
    map.Notes[RoleIndex(hip)] = "the waist + the hip offset in the pelvis frame";
  }
  if (!torso.empty())
  {
    FrameSource& back = map.Frames[1];
    back.Type = FrameSource::Orientation;
    back.Joint = torso;
    back.AlignmentType = FrameSource::Calibration;
    back.HeadingJoint = pelvis;
    map.FrameNotes[1] = torso + " turned since the first frame (trunk aligned with the pelvis "
                                "in the calibration pose)";
    // Winter (2009) segment lengths for a 1.75 m adult, in metres.
    segment(Role::Back, RoleIndex(Role::Waist), torso, 0.45, 1.0, Eigen::Vector3d::Zero(), "");
    map.Notes[RoleIndex(Role::Back)] = "0.45 m up " + torso + "'s trunk axis from the waist";
    for (bool right : { true, false })
    {
      const Role shoulder = right ? Role::RightShoulder : Role::LeftShoulder;
      segment(shoulder, RoleIndex(Role::Back), "", 0.0, -1.0,
        right ? Eigen::Vector3d(rig.Shoulder.cwiseProduct(mirror)) : rig.Shoulder, "Back");
      map.Notes[RoleIndex(shoulder)] = "the back + the shoulder offset in the trunk frame";
    }
  }
  else
  {
    map.FrameNotes[1] = "missing (no torso_imu)";
    for (Role role : { Role::Back, Role::RightShoulder, Role::LeftShoulder })
    {
      map.Notes[RoleIndex(role)] = map.FrameNotes[1];
    }
  }
  map.Notes[RoleIndex(Role::Head)] = "missing (OpenSense has no head IMU in its models)";
  const struct
  {
    Role LeftRole;
    Role LeftParent;
    const char* Body; // OpenSim body of the IMU
    const char* Alternative;
    double Length;
  } limbs[] = { { Role::LeftKnee, Role::LeftHip, "femur", "", 0.43 },
    { Role::LeftFoot, Role::LeftKnee, "tibia", "", 0.43 },
    { Role::LeftElbow, Role::LeftShoulder, "humerus", "", 0.33 },
    { Role::LeftHand, Role::LeftElbow, "radius", "ulna", 0.26 } };
  for (const auto& limb : limbs)
  {
    for (bool right : { true, false })
    {
      const Role role = right ? Mirror(limb.LeftRole) : limb.LeftRole;
      const Role parent = right ? Mirror(limb.LeftParent) : limb.LeftParent;
      const std::string side = right ? "r" : "l";
      std::vector<std::string> keys{ std::string(limb.Body) + side + "imu" };
      if (*limb.Alternative)
      {
        keys.push_back(std::string(limb.Alternative) + side + "imu");
      }
      const std::string imu = r.Find(keys);
      if (imu.empty() || !map.HasRole(parent))
      {
        map.Notes[RoleIndex(role)] = imu.empty()
          ? "missing (no " + JoinCandidates(keys) + ")"
          : "missing (" + std::string(RoleName(parent)) + " is missing)";
        continue;
      }
      segment(role, RoleIndex(parent), imu, limb.Length, -1.0, Eigen::Vector3d::Zero(), "");
      map.Notes[RoleIndex(role)] = std::to_string(limb.Length).substr(0, 4) + " m down " + imu +
        "'s segment axis from " + RoleName(parent);
    }
  }
  return true;
}
} // namespace body
} // namespace mocap
