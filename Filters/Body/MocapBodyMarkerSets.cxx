// Built-in body maps for marker sets: which anatomical landmark each marker name of a set
// stands for, and one rule for turning the landmarks a take has into joint centres and the
// pelvis and thorax frames (Documentation/BodyModel.md cites each choice).
#include "MocapBodyMaps.h"
#include "MocapBodyNames.h"

#include <algorithm>

namespace mocap
{
namespace body
{
using namespace names;

namespace
{
/// The landmarks the joint-centre rules use.
enum class Mark : int
{
  // sided
  ASIS = 0,
  PSIS,
  Shoulder, // acromion / shoulder marker
  SJC,
  ElbowLat,
  ElbowMed,
  EJC,
  WristRad,
  WristUln,
  Wrist, // one wrist marker
  WJC,
  Finger,
  HJC,
  Trochanter,
  KneeLat,
  KneeMed,
  KJC,
  AnkleLat,
  AnkleMed,
  AJC,
  Heel,
  // unsided
  Sacrum,
  MidPSIS,
  C7,
  T10, // T10 or T8
  Clav, // jugular notch / clavicle
  Strn, // xiphoid / sternum
  Head,
  Count
};
constexpr int SidedCount = static_cast<int>(Mark::Sacrum);

struct Spellings
{
  Mark Landmark;
  /// The set's own spellings; '%' stands for the side (L/R, also Left/Right).
  std::vector<const char*> Names;
};

struct MarkerSet
{
  const char* Name;
  std::vector<Spellings> Table;
};

// Joint centres that a model computed upstream (Plug-in-Gait, OpenSim, Visual3D outputs).
const std::vector<Spellings>& JointCentres()
{
  static const std::vector<Spellings> t = {
    // Codamotion's reference points (LeftHipJointCentre, ...) and Motion Analysis Cortex's
    // Helen Hayes virtual points (V_R.Hip_JC, ...): see Documentation/BodyModel.md.
    { Mark::HJC,
      { "%HJC", "%_HJC", "%HipJC", "%.HipJoint", "%HipJointCentre", "%.HipCentre",
        "V_%.Hip_JC" } },
    { Mark::KJC, { "%KJC", "%KneeJC", "%.KneeJoint", "%KneeCentre", "V_%.Knee_JC" } },
    { Mark::AJC, { "%AJC", "%AnkleJC", "%.AnkleJoint", "%AnkleCentre", "V_%.Ankle_JC" } },
    { Mark::SJC, { "%SJC", "%ShoulderJC" } },
    { Mark::EJC, { "%EJC", "%ElbowJC" } },
    { Mark::WJC, { "%WJC", "%WristJC" } },
  };
  return t;
}

// The sets, in the order Auto tries them; the sources are in Documentation/BodyModel.md.
const std::vector<MarkerSet>& MarkerSets()
{
  static const std::vector<MarkerSet> sets = {
    { "plug-in-gait",
      { { Mark::ASIS, { "%ASI", "%FWT" } }, { Mark::PSIS, { "%PSI", "%BWT" } },
        { Mark::Sacrum, { "SACR" } }, { Mark::C7, { "C7" } }, { Mark::T10, { "T10" } },
        { Mark::Clav, { "CLAV" } }, { Mark::Strn, { "STRN" } }, { Mark::Shoulder, { "%SHO" } },
        { Mark::ElbowLat, { "%ELB" } }, { Mark::WristRad, { "%WRA" } },
        { Mark::WristUln, { "%WRB" } }, { Mark::Finger, { "%FIN" } },
        { Mark::KneeLat, { "%KNE", "%LFC" } }, { Mark::KneeMed, { "%MFC", "%KNM" } },
        { Mark::AnkleLat, { "%ANK", "%LMAL" } }, { Mark::AnkleMed, { "%MMAL", "%MED" } },
        { Mark::Heel, { "%HEE", "%CAL" } },
        { Mark::Head, { "LFHD", "RFHD", "LBHD", "RBHD" } } } },
    { "helen-hayes",
      { { Mark::ASIS, { "%ASI" } }, { Mark::Sacrum, { "VSAC", "SACR" } },
        { Mark::Shoulder, { "%SHO" } }, { Mark::ElbowLat, { "%ELB" } },
        { Mark::Wrist, { "%WRI" } }, { Mark::KneeLat, { "%KNE" } },
        { Mark::AnkleLat, { "%ANK" } }, { Mark::Heel, { "%HEE" } },
        { Mark::Head, { "THEA", "FHEA", "RHEA" } } } },
    { "cleveland",
      { { Mark::ASIS, { "%.ASIS" } }, { Mark::PSIS, { "%.PSIS" } },
        { Mark::Sacrum, { "V.Sacral", "Sacral" } }, { Mark::Trochanter, { "%.GTR" } },
        { Mark::KneeLat, { "%.Knee", "%.Knee.Lateral" } },
        { Mark::KneeMed, { "%.Knee.Medial", "%.Med.Knee" } },
        { Mark::AnkleLat, { "%.Ankle", "%.Ankle.Lateral" } },
        { Mark::AnkleMed, { "%.Ankle.Medial", "%.Med.Ankle" } }, { Mark::Heel, { "%.Heel" } },
        { Mark::Shoulder, { "%.Shoulder" } }, { Mark::ElbowLat, { "%.Elbow" } },
        { Mark::Wrist, { "%.Wrist" } } } },
    { "cast",
      { { Mark::ASIS, { "%ASIS" } }, { Mark::PSIS, { "%PSIS" } },
        { Mark::Trochanter, { "%GT", "%GTR" } }, { Mark::KneeLat, { "%LE", "%FLE" } },
        { Mark::KneeMed, { "%ME", "%FME" } }, { Mark::AnkleLat, { "%LM", "%LMAL" } },
        { Mark::AnkleMed, { "%MM", "%MMAL" } }, { Mark::Heel, { "%CA", "%HEEL" } },
        { Mark::Shoulder, { "%AC", "%ACR" } }, { Mark::ElbowLat, { "%LHE" } },
        { Mark::ElbowMed, { "%MHE" } }, { Mark::WristRad, { "%RS" } },
        { Mark::WristUln, { "%US" } } } },
    { "codamotion",
      { { Mark::ASIS, { "%.ASIS", "%A.S.I.S." } }, { Mark::PSIS, { "%.PSIS" } },
        { Mark::Sacrum, { "Sacrum", "SACR", "Sac.Wand" } }, { Mark::Trochanter, { "%.Hip" } },
        { Mark::KneeLat, { "%.Knee", "%.Knee.Lat", "%LateralKnee", "%.LatKnee" } },
        { Mark::KneeMed, { "%.Knee.Med", "%MedialKnee", "%.MedKnee" } },
        { Mark::AnkleLat, { "%.Ankle", "%.Ankle.Lat", "%LateralAnkle", "%.LatAnkle" } },
        { Mark::AnkleMed, { "%.Ankle.Med", "%MedialAnkle", "%.MedAnkle" } },
        { Mark::Heel, { "%.Heel" } },
        { Mark::Shoulder, { "%.Shoulder" } }, { Mark::ElbowLat, { "%.Elbow" } },
        { Mark::Wrist, { "%.Wrist" } }, { Mark::C7, { "C7" } } } },
    { "bts",
      { { Mark::ASIS, { "% asis" } }, { Mark::PSIS, { "% psis" } },
        { Mark::Sacrum, { "sacrum" } }, { Mark::KneeLat, { "% knee 1", "% knee" } },
        { Mark::KneeMed, { "% knee m", "% knee 2", "% knee med" } },
        { Mark::AnkleLat, { "% mall", "% ankle" } },
        { Mark::AnkleMed, { "% mall m", "% mall med" } }, { Mark::Heel, { "% heel" } },
        { Mark::C7, { "c7" } }, { Mark::Shoulder, { "% should", "% shoulder", "% acromion" } },
        { Mark::ElbowLat, { "% elb", "% elbow", "% elbow 1" } },
        { Mark::Wrist, { "% wri", "% wrist" } } } },
    { "qualisys-isb",
      { { Mark::ASIS, { "%_IAS", "%_ASIS", "%ASIS", "ASIS%" } },
        { Mark::PSIS, { "%_IPS", "%_PSIS", "%PSIS", "PSIS%" } }, { Mark::Sacrum, { "SACR", "MIDPSIS" } },
        { Mark::C7, { "CV7", "C7" } }, { Mark::T10, { "TV8", "TV10", "T8" } },
        { Mark::Clav, { "SJN", "SNJ", "IJ", "STER" } },
        { Mark::Strn, { "SXS", "PX", "XPRO" } },
        { Mark::Shoulder, { "%_SAE", "%_SAJ", "%_SHO" } }, { Mark::ElbowLat, { "%_HLE" } },
        { Mark::ElbowMed, { "%_HME" } }, { Mark::WristRad, { "%_RSP" } },
        { Mark::WristUln, { "%_USP", "%_UHE" } }, { Mark::Finger, { "%_HM2", "%_HMC2", "%_HM5" } },
        { Mark::Trochanter, { "%_FTC" } }, { Mark::KneeLat, { "%_FLE", "%_KNEE" } },
        { Mark::KneeMed, { "%_FME" } }, { Mark::AnkleLat, { "%_FAL", "%_ANKLE" } },
        { Mark::AnkleMed, { "%_TAM" } }, { Mark::Heel, { "%_FCC" } },
        { Mark::Head, { "L_HDF", "R_HDF", "L_HDB", "R_HDB", "RTEMP", "LTEMP" } } } },
    { "opensim-gait2354",
      { { Mark::ASIS, { "%.ASIS" } }, { Mark::Sacrum, { "V.Sacral" } },
        { Mark::Clav, { "Sternum" } }, { Mark::Shoulder, { "%.Acromium" } },
        { Mark::ElbowLat, { "%.Elbow" } }, { Mark::WristRad, { "%.Wrist.Lat" } },
        { Mark::WristUln, { "%.Wrist.Med" } }, { Mark::KneeLat, { "%.Knee.Lat" } },
        { Mark::KneeMed, { "%.Knee.Med" } }, { Mark::AnkleLat, { "%.Ankle.Lat" } },
        { Mark::AnkleMed, { "%.Ankle.Med" } }, { Mark::Heel, { "%.Heel" } },
        { Mark::Head, { "Top.Head", "R.Temple", "L.Temple" } } } },
    { "opensim-rajagopal",
      { { Mark::ASIS, { "%ASI", "%.ASIS" } }, { Mark::PSIS, { "%PSI", "%.PSIS" } },
        { Mark::Sacrum, { "S2" } }, { Mark::MidPSIS, { "MidPSIS" } }, { Mark::C7, { "C7" } },
        { Mark::Clav, { "CLAV", "MidClavicle" } }, { Mark::Shoulder, { "%ACR", "%.Shoulder" } },
        { Mark::ElbowLat, { "%LEL", "%.Elbow" } }, { Mark::ElbowMed, { "%MEL", "%.MElbow" } },
        { Mark::WristRad, { "%FAradius" } }, { Mark::WristUln, { "%FAulna" } },
        { Mark::Wrist, { "%.Wrist" } }, { Mark::KneeLat, { "%LFC", "%.Knee" } },
        { Mark::KneeMed, { "%MFC", "%.MKnee" } }, { Mark::AnkleLat, { "%LMAL", "%.Ankle" } },
        { Mark::AnkleMed, { "%MMAL", "%.MAnkle" } }, { Mark::Heel, { "%CAL", "%.Heel" } },
        { Mark::Head, { "Head" } } } },
    { "opensim-hamner",
      { { Mark::ASIS, { "%.ASIS" } }, { Mark::Sacrum, { "V.Sacral" } },
        { Mark::C7, { "C7" } }, { Mark::T10, { "T10" } }, { Mark::Clav, { "Clavicle" } },
        { Mark::Strn, { "Sternum" } }, { Mark::Shoulder, { "%.Acromium" } },
        { Mark::ElbowLat, { "%.Elbow" } }, { Mark::ElbowMed, { "%MEL" } },
        { Mark::WristRad, { "%.Wrist.Lat", "%FAradius" } },
        { Mark::WristUln, { "%.Wrist.Med", "%FAulna" } }, { Mark::KneeLat, { "%.Knee.Lat" } },
        { Mark::KneeMed, { "%.Knee.Med" } }, { Mark::AnkleLat, { "%.Ankle.Lat" } },
        { Mark::AnkleMed, { "%.Ankle.Med" } }, { Mark::Heel, { "%.Heel" } } } },
    { "motek-hbm",
      { { Mark::ASIS, { "%ASIS", "%ASI" } }, { Mark::PSIS, { "%PSIS", "%PSI" } },
        { Mark::Trochanter, { "%GTRO" } }, { Mark::KneeLat, { "%LEK" } },
        { Mark::KneeMed, { "%MEK" } }, { Mark::AnkleLat, { "%LM" } },
        { Mark::AnkleMed, { "%MM" } }, { Mark::Heel, { "%HEE" } }, { Mark::C7, { "C7" } },
        { Mark::T10, { "T10" } }, { Mark::Clav, { "CLAV" } },
        { Mark::Strn, { "XYPH", "XIPH", "STRN" } }, { Mark::Sacrum, { "SACR" } },
        { Mark::Shoulder, { "%SHO", "%AC" } }, { Mark::ElbowLat, { "%LEE" } },
        { Mark::ElbowMed, { "%MEE" } }, { Mark::WristRad, { "%LW", "%RSP" } },
        { Mark::WristUln, { "%MW", "%USP" } },
        { Mark::Head, { "THEAD", "FHEAD", "RHEAD", "LHEAD" } } } },
    { "visual3d",
      { { Mark::ASIS, { "%ASI", "%ASIS" } }, { Mark::PSIS, { "%PSI", "%PSIS" } },
        { Mark::Trochanter, { "%GTR" } }, { Mark::KneeLat, { "%LK", "%LKN", "%KNL" } },
        { Mark::KneeMed, { "%MK", "%MKN", "%KNM" } },
        { Mark::AnkleLat, { "%LA", "%LAN", "%ANL" } },
        { Mark::AnkleMed, { "%MA", "%MAN", "%ANM" } }, { Mark::Heel, { "%HEE", "%HEEL" } },
        { Mark::Shoulder, { "%SHO", "%ACR" } }, { Mark::ElbowLat, { "%LEL" } },
        { Mark::ElbowMed, { "%MEL" } }, { Mark::WristRad, { "%RST", "%WRR" } },
        { Mark::WristUln, { "%UST", "%WRU" } } } },
  };
  return sets;
}

// The lookup keys of one spelling for one side ("" side for an unsided landmark).
std::vector<std::string> Keys(const char* spelling, bool right)
{
  const std::string s(spelling);
  const auto pos = s.find('%');
  if (pos == std::string::npos)
  {
    return { Normalise(s) };
  }
  std::vector<std::string> out;
  for (const char* side : right ? std::vector<const char*>{ "R", "Right" }
                                : std::vector<const char*>{ "L", "Left" })
  {
    out.push_back(Normalise(s.substr(0, pos) + side + s.substr(pos + 1)));
  }
  return out;
}

// Every key of a landmark in one table.
void AddKeys(const std::vector<Spellings>& table, Mark m, bool right, std::vector<std::string>& k)
{
  for (const auto& e : table)
  {
    if (e.Landmark == m)
    {
      for (const char* n : e.Names)
      {
        for (auto& key : Keys(n, right))
        {
          if (std::find(k.begin(), k.end(), key) == k.end())
          {
            k.push_back(key);
          }
        }
      }
    }
  }
}

// The lookup keys of one set, made once: they depend on the tables only, and choosing a body
// map builds every set's map for each take (normalising the spellings again each time was a
// quarter of the CPU of adding a BVH take to a database).
struct SetKeys
{
  /// Per landmark and side, the keys in the order they are tried: the set's own spellings
  /// first, then the joint centres', then every other set's (a lab that mixes two sets' names
  /// still gets its roles).
  std::vector<std::string> Landmark[static_cast<int>(Mark::Count)][2];
  /// The set's own keys, one per spelling and side (an unsided spelling once): its "vote".
  std::vector<std::string> Own;
};

SetKeys MakeSetKeys(const MarkerSet& set)
{
  SetKeys out;
  for (int m = 0; m < static_cast<int>(Mark::Count); ++m)
  {
    for (int side = 0; side < (m < SidedCount ? 2 : 1); ++side)
    {
      const bool right = side == 1;
      auto& keys = out.Landmark[m][side];
      AddKeys(set.Table, static_cast<Mark>(m), right, keys);
      AddKeys(JointCentres(), static_cast<Mark>(m), right, keys);
      for (const auto& other : MarkerSets())
      {
        AddKeys(other.Table, static_cast<Mark>(m), right, keys);
      }
    }
  }
  for (const auto& e : set.Table)
  {
    for (const char* spelling : e.Names)
    {
      for (bool right : { false, true })
      {
        for (auto& k : Keys(spelling, right))
        {
          out.Own.push_back(std::move(k));
        }
        if (std::string(spelling).find('%') == std::string::npos)
        {
          break;
        }
      }
    }
  }
  return out;
}

const SetKeys& KeysOf(const MarkerSet& set)
{
  static const std::vector<SetKeys> all = [] {
    std::vector<SetKeys> made;
    for (const auto& s : MarkerSets())
    {
      made.push_back(MakeSetKeys(s));
    }
    return made;
  }();
  return all[static_cast<std::size_t>(&set - MarkerSets().data())];
}

// The take's markers for every landmark, found by the set's keys (SetKeys says in which order).
class Landmarks
{
public:
  Landmarks(const Resolver& r, const MarkerSet& chosen)
  {
    const SetKeys& table = KeysOf(chosen);
    for (int m = 0; m < static_cast<int>(Mark::Count); ++m)
    {
      for (int side = 0; side < (m < SidedCount ? 2 : 1); ++side)
      {
        const std::vector<std::string>& keys = table.Landmark[m][side];
        if (static_cast<Mark>(m) == Mark::Head)
        {
          // Every head marker present, averaged.
          for (const auto& k : keys)
          {
            const std::string n = r.Find({ k });
            if (!n.empty() && std::find(this->HeadNames.begin(), this->HeadNames.end(), n) ==
                this->HeadNames.end())
            {
              this->HeadNames.push_back(n);
            }
          }
          continue;
        }
        this->Found[m][side] = r.Find(keys);
        this->Tried[m][side] = keys;
      }
    }
  }
  const std::string& Get(Mark m, bool right = false) const
  {
    return this->Found[static_cast<int>(m)][right && static_cast<int>(m) < SidedCount ? 1 : 0];
  }
  bool Has(Mark m, bool right = false) const { return !this->Get(m, right).empty(); }
  /// The first few keys tried, for a "missing" note.
  std::string TriedText(Mark m, bool right = false) const
  {
    const auto& t = this->Tried[static_cast<int>(m)][right ? 1 : 0];
    std::vector<std::string> first(t.begin(), t.begin() + std::min<std::size_t>(t.size(), 4));
    return JoinCandidates(first) + (t.size() > 4 ? "|..." : "");
  }
  std::vector<std::string> HeadNames;

private:
  std::string Found[static_cast<int>(Mark::Count)][2];
  std::vector<std::string> Tried[static_cast<int>(Mark::Count)][2];
};

// How many of a set's own spellings the take has (the set's "vote").
int CountOwnNames(const MarkerSet& set, const Resolver& r)
{
  const auto& own = KeysOf(set).Own;
  return static_cast<int>(
    std::count_if(own.begin(), own.end(), [&](const std::string& k) { return r.Has(k); }));
}

std::vector<std::string> Present(const Landmarks& lm, std::initializer_list<Mark> marks)
{
  std::vector<std::string> out;
  for (Mark m : marks)
  {
    if (lm.Has(m))
    {
      out.push_back(lm.Get(m));
    }
  }
  return out;
}

PositionSource Midpoint(const std::string& a, const std::string& b)
{
  return b.empty() ? PointsOf({ a }) : PointsOf({ a, b });
}
// One arm with unsided labels, as a shoulder study records it (ezc3d's Vicon.c3d, subject
// "Daphnee": ACRO_tip, EPICl / EPICm, STYLr / STYLu, with ASISr / ASISl on the pelvis): put on
// both sides, each marked UnsidedArm, when the take has no sided arm at all; the take's own
// geometry then keeps one side (ResolveUnsidedArms). Unsided ISB abbreviations too (SAE, HLE,
// HME, RSP, USP).
void AddUnsidedArm(const Resolver& r, const MarkerSetSettings& settings, bool thorax,
  BodyMap& map)
{
  for (Role role : { Role::RightShoulder, Role::LeftShoulder, Role::RightElbow,
         Role::LeftElbow, Role::RightHand, Role::LeftHand })
  {
    if (map.HasRole(role))
    {
      return;
    }
  }
  const std::string acro = r.Find({ "acrotip", "acro", "sae" });
  const std::string lat = r.Find({ "epicl", "epiclat", "hle" });
  const std::string med = r.Find({ "epicm", "epicmed", "hme" });
  const std::string rad = r.Find({ "stylr", "rsp" });
  const std::string uln = r.Find({ "stylu", "usp" });
  if (lat.empty() && med.empty())
  {
    return;
  }
  const char* why = " (an arm with unsided labels: on the side its markers are, from the take)";
  for (bool right : { true, false })
  {
    const int side = right ? -1 : 1;
    auto put = [&](Role left, PositionSource p, const std::string& text) {
      const Role role = right ? Mirror(left) : left;
      p.UnsidedArm = side;
      map.Positions[RoleIndex(role)] = p;
      map.Notes[RoleIndex(role)] = text + why;
    };
    if (!acro.empty() && thorax)
    {
      put(Role::LeftShoulder,
        PointsOf({ acro }, Eigen::Vector3d(0.0, -settings.ShoulderOffset, 0.0), "Back"),
        acro + " moved " + std::to_string(settings.ShoulderOffset).substr(0, 4) +
          " m down the thorax y axis");
    }
    const std::string one = lat.empty() ? med : lat;
    put(Role::LeftElbow, Midpoint(one, lat.empty() || med.empty() ? "" : med),
      lat.empty() || med.empty() ? one + " (one elbow landmark)"
                                 : "mid-point of " + lat + " and " + med);
    if (!rad.empty() || !uln.empty())
    {
      const std::string w = rad.empty() ? uln : rad;
      put(Role::LeftHand, Midpoint(w, rad.empty() || uln.empty() ? "" : uln),
        rad.empty() || uln.empty() ? w + " (one wrist landmark)"
                                   : "mid-point of " + rad + " and " + uln);
    }
  }
}

// One leg with unsided labels, as Codamotion's unilateral acquisition names it (CX1 User Guide
// p. 60: "ASIS", "PSIS", "Sac.Wand", "Knee", "Ankle", "Heel", optional "Hip"; "the direction of
// travel is used to determine the side"): when the take has no pelvis frame and no leg role,
// the pelvis is levelled forward from the PSIS (else the sacral wand) to the ASIS, and the
// leg is put on both sides, marked UnsidedArm; ResolveUnsidedArms keeps the side of the pelvis
// on which the knee marker is. No hip joint centre without the optional Hip (trochanter)
// marker: one ASIS gives no pelvis width.
void AddUnsidedLeg(const Resolver& r, BodyMap& map)
{
  if (map.Frames[0].Type != FrameSource::None)
  {
    return;
  }
  for (Role role : { Role::RightHip, Role::LeftHip, Role::RightKnee, Role::LeftKnee,
         Role::RightFoot, Role::LeftFoot })
  {
    if (map.HasRole(role))
    {
      return;
    }
  }
  const std::string asis = r.Find({ "asis" });
  const std::string back = r.Find({ "psis", "sacwand", "sacrum" });
  const std::string knee = r.Find({ "knee" });
  if (asis.empty() || back.empty() || knee.empty())
  {
    return;
  }
  const std::string hip = r.Find({ "hip" });
  const std::string ankle = r.Find({ "ankle" });
  const std::string heel = r.Find({ "heel" });
  FrameSource& waist = map.Frames[0];
  waist.Type = FrameSource::Points;
  waist.Primary = { 2, { back }, { asis } };
  waist.Secondary = { 1, {}, {} };
  waist.SecondaryIsUp = true;
  map.FrameNotes[0] = "z from " + back + " forward to " + asis + ", levelled (one side of the "
    "pelvis, unsided labels: the pelvis's tilt is unknown, Waist row missing)";
  // The origin the side is judged from: the sacrum (on the midline), else the PSIS.
  const std::string sacrum = r.Find({ "sacwand", "sacrum" });
  const std::string origin = sacrum.empty() ? back : sacrum;
  map.Positions[RoleIndex(Role::Waist)] = PointsOf({ origin });
  map.Notes[RoleIndex(Role::Waist)] =
    origin + (sacrum.empty() ? " (one side of the pelvis)" : " (the sacrum)");
  const char* why = " (a leg with unsided labels: on the side its knee marker is, from the take)";
  for (bool right : { true, false })
  {
    auto put = [&](Role left, const std::string& marker, const std::string& text) {
      const Role role = right ? Mirror(left) : left;
      PositionSource p = PointsOf({ marker });
      p.UnsidedArm = right ? -1 : 1;
      map.Positions[RoleIndex(role)] = p;
      map.Notes[RoleIndex(role)] = text + why;
    };
    if (!hip.empty())
    {
      put(Role::LeftHip, hip, hip + " (the greater trochanter: lateral to the joint centre)");
    }
    else
    {
      map.Notes[RoleIndex(right ? Role::RightHip : Role::LeftHip)] =
        "missing (a leg with unsided labels: no Hip (trochanter) marker, and one ASIS gives no "
        "pelvis width for a regression)";
    }
    // The knee role is a probe of the side even without a hip.
    put(Role::LeftKnee, knee, knee + " (a single knee marker)");
    if (!ankle.empty() || !heel.empty())
    {
      put(Role::LeftFoot, ankle.empty() ? heel : ankle,
        ankle.empty() ? heel + " (the heel: no ankle marker)" : ankle + " (a single ankle marker)");
    }
  }
}
} // namespace

FrameSource LevelFrame(const std::vector<std::string>& right, const std::vector<std::string>& left)
{
  FrameSource f;
  f.Type = FrameSource::Points;
  f.Primary = { 0, right, left };
  f.Secondary = { 1, {}, {} };
  f.SecondaryIsUp = true;
  return f;
}

FrameSource ShouldersOverPelvisFrame(const std::vector<std::string>& bottom,
  const std::vector<std::string>& top, const std::vector<std::string>& right,
  const std::vector<std::string>& left)
{
  FrameSource f;
  f.Type = FrameSource::Points;
  f.Primary = { 1, bottom, top };
  f.Secondary = { 0, right, left };
  return f;
}

std::vector<std::string> MarkerSetNames()
{
  std::vector<std::string> out;
  for (const auto& s : MarkerSets())
  {
    out.emplace_back(s.Name);
  }
  return out;
}

int MarkerSetVote(const std::string& name, const std::vector<std::string>& names)
{
  const Resolver r(names);
  for (const auto& s : MarkerSets())
  {
    if (name == s.Name)
    {
      return CountOwnNames(s, r);
    }
  }
  return 0;
}

bool MakeMarkerSetMap(const std::string& name, const std::vector<std::string>& names,
  const MarkerSetSettings& settings, BodyMap& map)
{
  const MarkerSet* set = nullptr;
  for (const auto& s : MarkerSets())
  {
    if (name == s.Name)
    {
      set = &s;
    }
  }
  if (!set)
  {
    return false;
  }
  map = BodyMap();
  map.Name = set->Name;
  const Resolver r(names);
  const Landmarks lm(r, *set);
  auto note = [&](Role role, const std::string& text) { map.Notes[RoleIndex(role)] = text; };

  // ----- pelvis (Waist) -----
  const std::string lasi = lm.Get(Mark::ASIS, false), rasi = lm.Get(Mark::ASIS, true);
  const std::string lpsi = lm.Get(Mark::PSIS, false), rpsi = lm.Get(Mark::PSIS, true);
  std::vector<std::string> posterior;
  if (!lpsi.empty() && !rpsi.empty())
  {
    posterior = { lpsi, rpsi };
  }
  else if (lm.Has(Mark::Sacrum) || lm.Has(Mark::MidPSIS))
  {
    posterior = { lm.Has(Mark::Sacrum) ? lm.Get(Mark::Sacrum) : lm.Get(Mark::MidPSIS) };
  }
  const std::string lhjc = lm.Get(Mark::HJC, false), rhjc = lm.Get(Mark::HJC, true);
  const std::string lgt = lm.Get(Mark::Trochanter, false), rgt = lm.Get(Mark::Trochanter, true);
  std::vector<std::string> pelvisPoints;
  FrameSource& waist = map.Frames[0];
  if (!lasi.empty() && !rasi.empty() && !posterior.empty())
  {
    // Plug-in-Gait / Davis et al. (1991): x RASI -> LASI, z posterior -> mid-ASIS.
    waist.Type = FrameSource::Points;
    waist.Primary = { 0, { rasi }, { lasi } };
    waist.Secondary = { 2, posterior, { lasi, rasi } };
    pelvisPoints = { lasi, rasi };
    pelvisPoints.insert(pelvisPoints.end(), posterior.begin(), posterior.end());
    map.FrameNotes[0] = "from " + rasi + " -> " + lasi + " and " + JoinNames(posterior) +
      " -> mid-ASIS (Davis et al. 1991)";
  }
  else if (!lasi.empty() && !rasi.empty())
  {
    waist = LevelFrame({ rasi }, { lasi });
    pelvisPoints = { lasi, rasi };
    map.FrameNotes[0] = "from " + rasi + " -> " + lasi +
      ", levelled (no PSIS or sacrum marker: the pelvis's tilt is unknown, Waist row missing)";
  }
  else if ((!lhjc.empty() && !rhjc.empty()) || (!lgt.empty() && !rgt.empty()))
  {
    const bool jc = !lhjc.empty() && !rhjc.empty();
    waist = LevelFrame({ jc ? rhjc : rgt }, { jc ? lhjc : lgt });
    pelvisPoints = { jc ? lhjc : lgt, jc ? rhjc : rgt };
    map.FrameNotes[0] = "from the " + std::string(jc ? "hip joint centres" : "trochanters") +
      ", levelled (no two ASIS markers: the pelvis's tilt is unknown, Waist row missing)";
  }
  else
  {
    map.FrameNotes[0] = "missing (needs two ASIS markers, tried " + lm.TriedText(Mark::ASIS) +
      ", or two hip joint centres or trochanters)";
  }
  if (!pelvisPoints.empty())
  {
    map.Positions[RoleIndex(Role::Waist)] = PointsOf(pelvisPoints);
    note(Role::Waist, "centroid of " + JoinNames(pelvisPoints));
  }
  else
  {
    note(Role::Waist, map.FrameNotes[0]);
  }

  // ----- hips -----
  for (bool right : { true, false })
  {
    const Role role = right ? Role::RightHip : Role::LeftHip;
    const std::string hjc = lm.Get(Mark::HJC, right);
    const std::string gt = lm.Get(Mark::Trochanter, right);
    if (!hjc.empty())
    {
      map.Positions[RoleIndex(role)] = PointsOf({ hjc });
      note(role, hjc + " (a joint centre computed upstream)");
    }
    else if (!lasi.empty() && !rasi.empty())
    {
      PositionSource p;
      p.Type = PositionSource::HipRegression;
      p.Names = { lasi, rasi };
      p.Offset = settings.HipRegression;
      p.Side = right ? -1 : 1;
      const std::string bell =
        "Bell, Brand & Pedersen (1989) regression from " + lasi + " and " + rasi;
      const std::vector<std::string> thigh = ThighCluster(names, right);
      if (pelvisPoints.size() >= 3 && !thigh.empty())
      {
        // A thigh cluster on a landmark pelvis: the hip from the motion (SCoRE of the thigh
        // cluster in the pelvis markers), Bell's regression where the motion leaves the centre
        // undetermined (the prior) and when the fit fails its test (the fallback).
        PositionSource f;
        f.Type = PositionSource::Functional;
        f.Names = pelvisPoints;
        f.Distal = thigh;
        f.Fallback = { p };
        map.Positions[RoleIndex(role)] = f;
        map.FallbackNotes[RoleIndex(role)] = bell;
        note(role, "functional centre (SCoRE) of the thigh cluster " + JoinNames(thigh) +
            " in the pelvis " + JoinNames(pelvisPoints) + ", else " + bell);
      }
      else
      {
        map.Positions[RoleIndex(role)] = p;
        note(role, bell);
      }
    }
    else if (!gt.empty())
    {
      map.Positions[RoleIndex(role)] = PointsOf({ gt });
      note(role, gt + " (the greater trochanter: lateral to the joint centre)");
    }
    else
    {
      note(role, "missing (no hip joint centre, no two ASIS, no trochanter: tried " +
          lm.TriedText(Mark::Trochanter, right) + ")");
    }
  }

  // ----- thorax (Back) -----
  const std::string c7 = lm.Get(Mark::C7), t10 = lm.Get(Mark::T10);
  const std::string clav = lm.Get(Mark::Clav), strn = lm.Get(Mark::Strn);
  const std::string lsho = lm.Get(Mark::Shoulder, false), rsho = lm.Get(Mark::Shoulder, true);
  FrameSource& back = map.Frames[1];
  std::vector<std::string> thoraxPoints;
  if (!c7.empty() && !t10.empty() && !clav.empty() && !strn.empty())
  {
    back.Type = FrameSource::Points;
    back.Primary = { 1, { t10, strn }, { c7, clav } };
    back.Secondary = { 2, { c7, t10 }, { clav, strn } };
    thoraxPoints = { c7, t10, clav, strn };
    map.FrameNotes[1] = "from " + JoinNames(thoraxPoints) + " (Plug-in-Gait thorax)";
  }
  else if (!clav.empty() && !strn.empty() && (!c7.empty() || !t10.empty()))
  {
    const std::vector<std::string> post = Present(lm, { Mark::C7, Mark::T10 });
    back.Type = FrameSource::Points;
    back.Primary = { 1, { strn }, { clav } };
    back.Secondary = { 2, post, { clav, strn } };
    thoraxPoints = { clav, strn };
    thoraxPoints.insert(thoraxPoints.end(), post.begin(), post.end());
    map.FrameNotes[1] = "y along the sternum " + strn + " -> " + clav + ", z from " +
      JoinNames(post) + " forward";
  }
  else if (!c7.empty() && !t10.empty() && (!clav.empty() || !strn.empty()))
  {
    const std::vector<std::string> ant = Present(lm, { Mark::Clav, Mark::Strn });
    back.Type = FrameSource::Points;
    back.Primary = { 1, { t10 }, { c7 } };
    back.Secondary = { 2, { c7, t10 }, ant };
    thoraxPoints = { c7, t10 };
    thoraxPoints.insert(thoraxPoints.end(), ant.begin(), ant.end());
    map.FrameNotes[1] =
      "y along the spine " + t10 + " -> " + c7 + ", z forward to " + JoinNames(ant);
  }
  else if (!lsho.empty() && !rsho.empty() && !pelvisPoints.empty())
  {
    back = ShouldersOverPelvisFrame(pelvisPoints, { lsho, rsho }, { rsho }, { lsho });
    thoraxPoints = { lsho, rsho };
    map.FrameNotes[1] = "from the shoulders over the pelvis (y mid-pelvis -> mid-" + lsho + "+" +
      rsho + ", x " + rsho + " -> " + lsho + "; no C7/T10/CLAV/STRN set)";
  }
  else if (!lsho.empty() && !rsho.empty())
  {
    back = LevelFrame({ rsho }, { lsho });
    thoraxPoints = { lsho, rsho };
    map.FrameNotes[1] = "from " + rsho + " -> " + lsho + ", levelled (no trunk markers)";
  }
  else
  {
    map.FrameNotes[1] = "missing (needs C7, T10, CLAV, STRN (tried " + lm.TriedText(Mark::C7) +
      ", ...) or two shoulder markers)";
  }
  if (!thoraxPoints.empty())
  {
    map.Positions[RoleIndex(Role::Back)] = PointsOf(thoraxPoints);
    note(Role::Back, "centroid of " + JoinNames(thoraxPoints));
  }
  else
  {
    note(Role::Back, map.FrameNotes[1]);
  }
  if (!lm.HeadNames.empty())
  {
    map.Positions[RoleIndex(Role::Head)] = PointsOf(lm.HeadNames);
    note(Role::Head, "centroid of " + JoinNames(lm.HeadNames));
  }
  else
  {
    note(Role::Head, "missing (no head marker)");
  }

  // ----- limbs -----
  for (bool right : { true, false })
  {
    auto role = [&](Role left) { return right ? Mirror(left) : left; };
    // Shoulder: a joint centre, else the acromion / shoulder marker moved down the thorax y.
    const std::string sjc = lm.Get(Mark::SJC, right);
    const std::string sho = right ? rsho : lsho;
    if (!sjc.empty())
    {
      map.Positions[RoleIndex(role(Role::LeftShoulder))] = PointsOf({ sjc });
      note(role(Role::LeftShoulder), sjc + " (a joint centre computed upstream)");
    }
    else if (!sho.empty() && back.Type != FrameSource::None)
    {
      map.Positions[RoleIndex(role(Role::LeftShoulder))] =
        PointsOf({ sho }, Eigen::Vector3d(0.0, -settings.ShoulderOffset, 0.0), "Back");
      note(role(Role::LeftShoulder),
        sho + " moved " + std::to_string(settings.ShoulderOffset).substr(0, 4) +
          " m down the thorax y axis");
    }
    else
    {
      note(role(Role::LeftShoulder),
        sho.empty() ? "missing (no shoulder marker: tried " +
            lm.TriedText(Mark::Shoulder, right) + ")"
                    : "missing (the thorax frame is missing, see Back)");
    }
    // Joints as the mid-point of two landmarks, or one of them, or a joint centre.
    auto joint = [&](Role left, Mark jc, Mark lat, Mark med, Mark single, const char* what)
    {
      const Role rr = role(left);
      const std::string c = lm.Get(jc, right);
      const std::string l = lm.Get(lat, right);
      const std::string m = lm.Get(med, right);
      const std::string s = single == Mark::Count ? std::string() : lm.Get(single, right);
      if (!c.empty())
      {
        map.Positions[RoleIndex(rr)] = PointsOf({ c });
        note(rr, c + " (a joint centre computed upstream)");
      }
      else if (!l.empty() && !m.empty())
      {
        map.Positions[RoleIndex(rr)] = Midpoint(l, m);
        note(rr, "mid-point of " + l + " and " + m);
      }
      else if (!l.empty() || !m.empty())
      {
        const std::string one = l.empty() ? m : l;
        map.Positions[RoleIndex(rr)] = PointsOf({ one });
        note(rr, one + " (one " + what + " landmark: biased by its distance from the joint)");
      }
      else if (!s.empty())
      {
        map.Positions[RoleIndex(rr)] = PointsOf({ s });
        note(rr, s + " (a single " + what + " marker)");
      }
      else
      {
        note(rr, std::string("missing (no ") + what + " marker: tried " +
            lm.TriedText(lat, right) + ")");
      }
    };
    joint(Role::LeftElbow, Mark::EJC, Mark::ElbowLat, Mark::ElbowMed, Mark::Count, "elbow");
    joint(Role::LeftHand, Mark::WJC, Mark::WristRad, Mark::WristUln, Mark::Wrist, "wrist");
    if (!map.HasRole(role(Role::LeftHand)) && lm.Has(Mark::Finger, right))
    {
      map.Positions[RoleIndex(role(Role::LeftHand))] = PointsOf({ lm.Get(Mark::Finger, right) });
      note(role(Role::LeftHand), lm.Get(Mark::Finger, right) + " (a hand marker)");
    }
    joint(Role::LeftKnee, Mark::KJC, Mark::KneeLat, Mark::KneeMed, Mark::Count, "knee");
    joint(Role::LeftFoot, Mark::AJC, Mark::AnkleLat, Mark::AnkleMed, Mark::Count, "ankle");
    if (!map.HasRole(role(Role::LeftFoot)) && lm.Has(Mark::Heel, right))
    {
      const std::string heel = lm.Get(Mark::Heel, right);
      map.Positions[RoleIndex(role(Role::LeftFoot))] = PointsOf({ heel });
      note(role(Role::LeftFoot), heel + " (the heel: no ankle marker; about 5 cm below and "
                                        "behind the ankle centre)");
    }
  }
  AddUnsidedArm(r, settings, back.Type != FrameSource::None, map);
  AddUnsidedLeg(r, map);
  return true;
}
} // namespace body
} // namespace mocap
