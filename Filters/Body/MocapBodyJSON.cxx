// The body model's user maps: JSON text to a BodyMap (format in Documentation/MotionIndex.md).
#include "MocapBody.h"
#include "MocapBodyNames.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace mocap
{
namespace body
{
using names::Lower;
using names::RoleIndex;

namespace
{
using nlohmann::json;

bool ReadNames(const json& j, std::vector<std::string>& out, std::string& error,
               const std::string& where)
{
  out.clear();
  if (j.is_string())
  {
    out.push_back(j.get<std::string>());
    return true;
  }
  if (j.is_array() && !j.empty())
  {
    for (const auto& e : j)
    {
      if (!e.is_string())
      {
        error = where + ": expected a name or a list of names";
        return false;
      }
      out.push_back(e.get<std::string>());
    }
    return true;
  }
  error = where + ": expected a name or a non-empty list of names";
  return false;
}

bool ReadVector(const json& j, Eigen::Vector3d& v, std::string& error, const std::string& where)
{
  if (!j.is_array() || j.size() != 3)
  {
    error = where + ": expected [x, y, z]";
    return false;
  }
  for (int i = 0; i < 3; ++i)
  {
    if (!j[i].is_number())
    {
      error = where + ": expected three numbers";
      return false;
    }
    v[i] = j[i].get<double>();
    if (!std::isfinite(v[i]))
    {
      error = where + ": not a finite number";
      return false;
    }
  }
  return true;
}

bool ReadAxis(const json& j, AxisFromPoints& a, std::string& error, const std::string& where)
{
  if (!j.is_object() || !j.contains("axis") || !j["axis"].is_string() || !j.contains("from") ||
      !j.contains("to"))
  {
    error = where + ": expected {\"axis\": \"x|y|z\", \"from\": [...], \"to\": [...]}";
    return false;
  }
  const std::string axis = Lower(j["axis"].get<std::string>());
  if (axis != "x" && axis != "y" && axis != "z")
  {
    error = where + ": axis must be \"x\", \"y\" or \"z\"";
    return false;
  }
  a.Axis = axis[0] - 'x';
  return ReadNames(j["from"], a.From, error, where + ".from") &&
    ReadNames(j["to"], a.To, error, where + ".to");
}

bool ReadRole(const json& j, Role role, BodyMap& map, std::string& error)
{
  const std::string where = std::string("roles.") + RoleName(role);
  const int ri = RoleIndex(role);
  const int fi = role == Role::Waist ? 0 : (role == Role::Back ? 1 : -1);
  if (j.is_null())
  {
    map.Positions[ri] = PositionSource();
    map.Notes[ri] = "missing (removed by the user map)";
    if (fi >= 0)
    {
      map.Frames[fi] = FrameSource();
      map.FrameNotes[fi] = map.Notes[ri];
    }
    return true;
  }
  if (!j.is_object())
  {
    error = where + ": expected an object";
    return false;
  }
  PositionSource p;
  if (j.contains("method"))
  {
    if (!j["method"].is_string() || Lower(j["method"].get<std::string>()) != "bell1989")
    {
      error = where + ".method: the only method is \"bell1989\" (hip joint centre)";
      return false;
    }
    p.Type = PositionSource::HipRegression;
    if (!j.contains("asis") || !ReadNames(j["asis"], p.Names, error, where + ".asis"))
    {
      if (error.empty())
      {
        error = where + ": bell1989 needs \"asis\": [left ASIS, right ASIS]";
      }
      return false;
    }
    if (p.Names.size() != 2)
    {
      error = where + ".asis: expected [left ASIS, right ASIS]";
      return false;
    }
    const std::string side = j.value("side", std::string());
    if (side != "left" && side != "right")
    {
      error = where + ".side: expected \"left\" or \"right\"";
      return false;
    }
    p.Side = side == "left" ? 1 : -1;
    p.Offset = MarkerSetSettings().HipRegression;
    if (j.contains("coefficients") &&
        !ReadVector(j["coefficients"], p.Offset, error, where + ".coefficients"))
    {
      return false;
    }
  }
  else
  {
    const char* key = j.contains("joint") ? "joint"
      : j.contains("joints")              ? "joints"
      : j.contains("markers")             ? "markers"
                                          : nullptr;
    if (!key)
    {
      error = where + ": expected \"joint\", \"joints\", \"markers\" or \"method\"";
      return false;
    }
    p.Type = PositionSource::Points;
    if (!ReadNames(j[key], p.Names, error, where + "." + key))
    {
      return false;
    }
    if (j.contains("offset"))
    {
      if (!ReadVector(j["offset"], p.Offset, error, where + ".offset"))
      {
        return false;
      }
      p.OffsetFrame = j.value("offsetFrame", std::string("self"));
      Role fr;
      if (p.OffsetFrame != "self" &&
          !(RoleFromName(p.OffsetFrame, fr) && (fr == Role::Waist || fr == Role::Back)))
      {
        error = where + ".offsetFrame: expected \"self\", \"Waist\" or \"Back\"";
        return false;
      }
      if (p.OffsetFrame != "self")
      {
        p.OffsetFrame = RoleName(fr);
      }
    }
  }
  map.Positions[ri] = p;
  map.Notes[ri] = "user map: " +
    std::string(p.Type == PositionSource::HipRegression ? "Bell et al. (1989) from " : "") +
    names::JoinNames(p.Names);
  if (j.contains("frame"))
  {
    if (fi < 0)
    {
      error = where + ".frame: only Waist and Back carry a frame";
      return false;
    }
    FrameSource f;
    const json& jf = j["frame"];
    if (jf.is_string() && Lower(jf.get<std::string>()) == "orientation")
    {
      f.Type = FrameSource::Orientation;
      f.Joint = j.value("frameJoint", p.Names.empty() ? std::string() : p.Names[0]);
      const json alignment = j.value("alignment", json("identity"));
      if (alignment.is_string() && alignment.get<std::string>() == "identity")
      {
        f.AlignmentType = FrameSource::Identity;
      }
      else if (alignment.is_string() && alignment.get<std::string>() == "rest-pose")
      {
        f.AlignmentType = FrameSource::RestPose;
      }
      else if (alignment.is_array() && alignment.size() == 4 &&
               std::all_of(alignment.begin(), alignment.end(),
                           [](const json& e)
                           { return e.is_number() && std::isfinite(e.get<double>()); }))
      {
        f.AlignmentType = FrameSource::Given;
        f.Alignment = Eigen::Quaterniond(alignment[0].get<double>(), alignment[1].get<double>(),
                                         alignment[2].get<double>(), alignment[3].get<double>());
        if (!(f.Alignment.norm() > 1e-9))
        {
          error = where + ".alignment: a zero quaternion";
          return false;
        }
        f.Alignment.normalize();
      }
      else
      {
        error = where + ".alignment: expected \"identity\", \"rest-pose\" or [w, x, y, z]";
        return false;
      }
    }
    else if (jf.is_object())
    {
      f.Type = FrameSource::Points;
      if (!jf.contains("primary") || !jf.contains("secondary"))
      {
        error = where + ".frame: expected \"primary\" and \"secondary\" axes";
        return false;
      }
      if (!ReadAxis(jf["primary"], f.Primary, error, where + ".frame.primary") ||
          !ReadAxis(jf["secondary"], f.Secondary, error, where + ".frame.secondary"))
      {
        return false;
      }
      if (f.Primary.Axis == f.Secondary.Axis)
      {
        error = where + ".frame: the primary and secondary axes must differ";
        return false;
      }
    }
    else
    {
      error = where + ".frame: expected \"orientation\" or {\"primary\": ..., \"secondary\": ...}";
      return false;
    }
    map.Frames[fi] = f;
    map.FrameNotes[fi] = "user map";
  }
  return true;
}
} // namespace

bool ParseBodyMapJSON(const std::string& text, const std::vector<std::string>& jointNames,
                      bool hasOrientation, BodyMap& map, std::string& error)
{
  json j;
  try
  {
    j = json::parse(text);
  }
  catch (const json::parse_error& e)
  {
    error = std::string("not valid JSON at byte ") + std::to_string(e.byte) + ": " + e.what();
    return false;
  }
  if (!j.is_object())
  {
    error = "a body map must be a JSON object";
    return false;
  }
  try
  {
    SensorRigOffsets rig;
    if (j.contains("sensorRig"))
    {
      const json& s = j["sensorRig"];
      if (!s.is_object())
      {
        error = "sensorRig: expected an object";
        return false;
      }
      const std::pair<const char*, Eigen::Vector3d*> fields[] = {
        { "shoulder", &rig.Shoulder }, { "hip", &rig.Hip },   { "hand", &rig.Hand },
        { "elbow", &rig.Elbow },       { "knee", &rig.Knee }, { "foot", &rig.Foot }
      };
      for (const auto& field : fields)
      {
        if (s.contains(field.first) &&
            !ReadVector(s[field.first], *field.second, error,
                        std::string("sensorRig.") + field.first))
        {
          return false;
        }
      }
    }
    map = BodyMap();
    if (j.contains("base"))
    {
      if (!j["base"].is_string())
      {
        error = "base: expected the name of a built-in map or \"auto\"";
        return false;
      }
      const std::string base = j["base"].get<std::string>();
      std::string why;
      if (base == "auto")
      {
        std::vector<Role> all;
        for (int r = 0; r < RoleCount; ++r)
        {
          if (static_cast<Role>(r) != Role::Head)
          {
            all.push_back(static_cast<Role>(r));
          }
        }
        if (!ChooseBuiltinMap(jointNames, hasOrientation, all, rig, MarkerSetSettings(), map, why))
        {
          // No built-in map gives anything: the file's roles must give every role.
          map = BodyMap();
        }
      }
      else
      {
        const auto names = BuiltinMapNames();
        if (std::find(names.begin(), names.end(), base) == names.end())
        {
          error = "base: no built-in body map is called \"" + base + "\"";
          return false;
        }
        MakeBuiltinMap(base, jointNames, hasOrientation, rig, MarkerSetSettings(), map, why);
      }
    }
    map.Name = j.value("name", map.Name.empty() ? std::string("user") : map.Name);
    if (j.contains("units"))
    {
      const std::string units = j["units"].is_string() ? j["units"].get<std::string>() : "";
      map.OffsetUnit = MetresPerUnit(units);
      if (!(map.OffsetUnit > 0.0))
      {
        error = "units: \"" + units + "\" is not a length unit (mm, cm, m, in, ft)";
        return false;
      }
    }
    if (j.contains("roles"))
    {
      const json& roles = j["roles"];
      if (!roles.is_object())
      {
        error = "roles: expected an object of role name -> entry";
        return false;
      }
      for (auto it = roles.begin(); it != roles.end(); ++it)
      {
        Role role;
        if (!RoleFromName(it.key(), role))
        {
          error = "roles: \"" + it.key() + "\" is not a role (Waist, Back, Head, " +
            "Right/Left Shoulder, Elbow, Hand, Hip, Knee, Foot)";
          return false;
        }
        if (!ReadRole(it.value(), role, map, error))
        {
          return false;
        }
      }
    }
  }
  catch (const json::exception& e)
  {
    error = std::string("body map: ") + e.what();
    return false;
  }
  return true;
}
} // namespace body
} // namespace mocap
