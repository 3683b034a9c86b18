// The body model's roles, the choice among the built-in maps, and the one "which roles are
// missing" rule. The maps themselves: MocapBodySkeletonMaps.cxx (skeletons, sensor rig),
// MocapBodyMarkerSets.cxx (marker sets); user maps: MocapBodyJSON.cxx; evaluation:
// MocapBodyEvaluate.cxx.
#include "MocapBody.h"
#include "MocapBodyMaps.h"
#include "MocapBodyNames.h"

#include "vtkMocapTake.h"

#include <algorithm>
#include <array>
#include <deque>
#include <mutex>
#include <sstream>
#include <tuple>

namespace mocap
{
namespace body
{
using names::Lower;
using names::RoleIndex;

namespace
{
const char* const RoleNames[RoleCount] = { "Waist", "Back", "Head", "RightShoulder",
  "LeftShoulder", "RightElbow", "LeftElbow", "RightHand", "LeftHand", "RightHip", "LeftHip",
  "RightKnee", "LeftKnee", "RightFoot", "LeftFoot" };

int FrameOf(Role r)
{
  return r == Role::Waist ? 0 : (r == Role::Back ? 1 : -1);
}
} // namespace

const char* RoleName(Role role)
{
  const int i = static_cast<int>(role);
  return (i >= 0 && i < RoleCount) ? RoleNames[i] : "";
}

bool RoleFromName(const std::string& name, Role& role)
{
  const std::string key = Lower(name);
  for (int i = 0; i < RoleCount; ++i)
  {
    if (Lower(RoleNames[i]) == key)
    {
      role = static_cast<Role>(i);
      return true;
    }
  }
  return false;
}

std::vector<std::string> BodyMap::ReferencedNames() const
{
  std::vector<std::string> out;
  for (const auto& p : this->Positions)
  {
    out.insert(out.end(), p.Names.begin(), p.Names.end());
  }
  for (const auto& f : this->Frames)
  {
    if (f.Type == FrameSource::Orientation)
    {
      out.push_back(f.Joint);
    }
    for (const auto* a : { &f.Primary, &f.Secondary })
    {
      out.insert(out.end(), a->From.begin(), a->From.end());
      out.insert(out.end(), a->To.begin(), a->To.end());
    }
  }
  return out;
}

std::vector<std::string> BuiltinMapNames()
{
  std::vector<std::string> out{ "sensor-rig", "opensense" };
  const auto skeletons = SkeletonMapNames();
  // mixamo first: its prefix makes it the more specific of the two CMU-like dialects.
  out.push_back("mixamo");
  for (const auto& s : skeletons)
  {
    if (s != "mixamo")
    {
      out.push_back(s);
    }
  }
  for (const auto& m : MarkerSetNames())
  {
    out.push_back(m);
  }
  out.push_back("clusters");
  return out;
}

std::vector<Role> MissingRoles(const BodyMap& map, const std::vector<Role>& required)
{
  std::vector<Role> missing;
  for (Role r : required)
  {
    const int k = FrameOf(r);
    if (!map.HasRole(r) || (k >= 0 && map.Frames[k].Type == FrameSource::None))
    {
      missing.push_back(r);
    }
  }
  return missing;
}

std::string JoinRoleNames(const std::vector<Role>& roles)
{
  std::string s;
  for (std::size_t i = 0; i < roles.size(); ++i)
  {
    s += (i ? ", " : "") + std::string(RoleName(roles[i]));
  }
  return s;
}

namespace
{
// The roles a map lacks, with its reasons: "RightHand (missing (...)), ...".
std::string MissingText(const BodyMap& map, const std::vector<Role>& missing)
{
  std::string s;
  for (Role r : missing)
  {
    const int k = FrameOf(r);
    const std::string& why = map.HasRole(r) && k >= 0 ? map.FrameNotes[k] : map.Notes[RoleIndex(r)];
    s += (s.empty() ? "" : "; ") + std::string(RoleName(r)) + ": " + why;
  }
  return s;
}

std::vector<Role> AllRoles()
{
  std::vector<Role> all;
  for (int r = 0; r < RoleCount; ++r)
  {
    all.push_back(static_cast<Role>(r));
  }
  return all;
}
} // namespace

bool MakeBuiltinMap(const std::string& name, const std::vector<std::string>& jointNames,
  bool hasOrientation, const SensorRigOffsets& rig, const MarkerSetSettings& markers,
  BodyMap& map, std::string& missing)
{
  const std::string key = Lower(name);
  missing.clear();
  bool known = false;
  if (key == "sensor-rig")
  {
    known = MakeSensorRigMap(jointNames, hasOrientation, rig, map);
  }
  else if (key == "opensense")
  {
    known = MakeIMUMap(jointNames, hasOrientation, rig, map);
  }
  else if (key == "clusters")
  {
    known = MakeClusterMap(jointNames, map);
  }
  else
  {
    known = MakeSkeletonMap(key, jointNames, hasOrientation, map) ||
      MakeMarkerSetMap(key, jointNames, markers, map);
  }
  if (!known)
  {
    map = BodyMap();
    missing = "no built-in body map is called \"" + name + "\"";
    return false;
  }
  const auto lacked = MissingRoles(map, AllRoles());
  if (lacked.size() == static_cast<std::size_t>(RoleCount))
  {
    missing = MissingText(map, lacked);
    return false;
  }
  return true;
}

namespace
{
bool ChooseBuiltinMapUncached(const std::vector<std::string>& jointNames, bool hasOrientation,
  const std::vector<Role>& required, const SensorRigOffsets& rig,
  const MarkerSetSettings& markers, BodyMap& map, std::string& error)
{
  // Score: the roles of `required` given; then a skeleton, rig or IMU map before a marker set
  // (a skeleton's "LeftShoulder" or "LHipJoint" also reads as a marker name); then, between
  // marker sets that give the same roles through shared spellings, how many of the set's own
  // names the take has.
  const auto markerSets = MarkerSetNames();
  std::tuple<std::size_t, int, int> best{ 0, -1, -1 };
  BodyMap chosen;
  std::string closest;
  std::size_t closestLacked = required.size() + 1;
  for (const auto& name : BuiltinMapNames())
  {
    BodyMap candidate;
    std::string why;
    MakeBuiltinMap(name, jointNames, hasOrientation, rig, markers, candidate, why);
    const auto lacked = MissingRoles(candidate, required);
    const std::size_t given = required.size() - lacked.size();
    const bool markerSet = name == "clusters" ||
      std::find(markerSets.begin(), markerSets.end(), name) != markerSets.end();
    const auto score = std::make_tuple(given, markerSet ? 0 : 1, MarkerSetVote(name, jointNames));
    if (given > 0 && score > best)
    {
      best = score;
      chosen = candidate;
    }
    if (lacked.size() < closestLacked)
    {
      closestLacked = lacked.size();
      closest = "missing " + JoinRoleNames(lacked) + " (closest built-in map: " + name + "; " +
        MissingText(candidate, lacked) + ")";
    }
  }
  if (std::get<0>(best) == 0)
  {
    map = BodyMap();
    if (closestLacked == required.size())
    {
      // Nothing at all: name a few of the take's labels rather than every map's every role.
      std::string some;
      for (std::size_t i = 0; i < jointNames.size() && i < 6; ++i)
      {
        some += (i ? ", " : "") + jointNames[i];
      }
      error = "no body map matches: missing every role (no built-in map - sensor rig, IMUs, "
              "skeletons, " +
        std::to_string(MarkerSetNames().size()) +
        " marker sets, segment clusters - knows a joint or marker name of this take: " + some +
        (jointNames.size() > 6 ? ", ..." : "") + "; give a user body map)";
      return false;
    }
    error = "no body map matches: " + closest;
    return false;
  }
  map = chosen;
  error.clear();
  return true;
}

// The last choices made: every take of a collection (a database's add, a batch) usually has
// the same labels, and trying every built-in map on them was a tenth of `mocap-db add`.
struct ChoiceCache
{
  struct Entry
  {
    std::vector<std::string> JointNames;
    bool HasOrientation = false;
    std::vector<Role> Required;
    std::array<double, 18> Rig{};
    std::array<double, 4> Markers{};
    bool Found = false;
    BodyMap Map;
    std::string Error;
  };
  std::mutex Mutex;
  std::deque<Entry> Entries; // most recent first
};

std::array<double, 18> RigKey(const SensorRigOffsets& rig)
{
  std::array<double, 18> key{};
  const Eigen::Vector3d* parts[] = { &rig.Shoulder, &rig.Hip, &rig.Hand, &rig.Elbow, &rig.Knee,
    &rig.Foot };
  for (int i = 0; i < 6; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      key[static_cast<std::size_t>(3 * i + k)] = (*parts[i])(k);
    }
  }
  return key;
}
} // namespace

bool ChooseBuiltinMap(const std::vector<std::string>& jointNames, bool hasOrientation,
  const std::vector<Role>& required, const SensorRigOffsets& rig,
  const MarkerSetSettings& markers, BodyMap& map, std::string& error)
{
  static ChoiceCache cache;
  constexpr std::size_t CacheSize = 8;
  ChoiceCache::Entry key;
  key.JointNames = jointNames;
  key.HasOrientation = hasOrientation;
  key.Required = required;
  key.Rig = RigKey(rig);
  key.Markers = { markers.ShoulderOffset, markers.HipRegression.x(), markers.HipRegression.y(),
    markers.HipRegression.z() };
  auto same = [&key](const ChoiceCache::Entry& e) {
    return e.HasOrientation == key.HasOrientation && e.Rig == key.Rig &&
      e.Markers == key.Markers && e.Required == key.Required && e.JointNames == key.JointNames;
  };
  {
    const std::lock_guard<std::mutex> lock(cache.Mutex);
    const auto hit = std::find_if(cache.Entries.begin(), cache.Entries.end(), same);
    if (hit != cache.Entries.end())
    {
      map = hit->Map;
      error = hit->Error;
      return hit->Found;
    }
  }
  key.Found =
    ChooseBuiltinMapUncached(jointNames, hasOrientation, required, rig, markers, map, error);
  key.Map = map;
  key.Error = error;
  const std::lock_guard<std::mutex> lock(cache.Mutex);
  cache.Entries.push_front(std::move(key));
  if (cache.Entries.size() > CacheSize)
  {
    cache.Entries.pop_back();
  }
  return cache.Entries.front().Found;
}

std::string ExplainBodyMap(const BodyMap& map)
{
  std::ostringstream os;
  os << "body map: " << map.Name << "\n";
  for (int r = 0; r < RoleCount; ++r)
  {
    const PositionSource& p = map.Positions[r];
    os << "  " << RoleNames[r] << ": ";
    const std::string& note = map.Notes[r];
    if (p.Type == PositionSource::None)
    {
      os << (note.empty() ? "missing" : note);
    }
    else
    {
      os << (note.empty() ? names::JoinNames(p.Names) : note);
      if (p.Type == PositionSource::Points && !p.OffsetFrame.empty() && !p.Offset.isZero())
      {
        os << " [offset (" << p.Offset.x() << ", " << p.Offset.y() << ", " << p.Offset.z()
           << ") m in " << p.OffsetFrame << "]";
      }
    }
    os << "\n";
    if (r < FrameRoleCount)
    {
      os << "  " << RoleNames[r] << " frame: "
         << (map.FrameNotes[r].empty()
                ? (map.Frames[r].Type == FrameSource::None ? "missing" : "given")
                : map.FrameNotes[r])
         << "\n";
    }
  }
  return os.str();
}

double MetresPerUnit(const std::string& units)
{
  return vtkMocapTake::MillimetresPerUnit(units) / 1000.0;
}

Eigen::Vector3d UpVector(const std::string& upAxis)
{
  std::string a = Lower(upAxis);
  double sign = 1.0;
  if (!a.empty() && (a[0] == '-' || a[0] == '+'))
  {
    sign = a[0] == '-' ? -1.0 : 1.0;
    a = a.substr(1);
  }
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  if (a == "x")
  {
    up = Eigen::Vector3d::UnitX();
  }
  else if (a == "z")
  {
    up = Eigen::Vector3d::UnitZ();
  }
  return sign * up;
}
} // namespace body
} // namespace mocap
