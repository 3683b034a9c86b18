// The body model: built-in maps chosen from joint names, user maps from JSON, and the
// marker-based frames and joint centres, on hand-built takes with known answers.
#include "MocapBody.h"
#include "MocapTakeView.h"
#include "MocapTestSupport.h"
#include "vtkMocapBodyMap.h"
#include "vtkMocapTake.h"

#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <filesystem>

#include <cmath>

using namespace mocap::body;

namespace
{
std::vector<Role> IndexRoles()
{
  std::vector<Role> roles;
  for (int r = 0; r < RoleCount; ++r)
  {
    if (static_cast<Role>(r) != Role::Head)
    {
      roles.push_back(static_cast<Role>(r));
    }
  }
  return roles;
}

vtkSmartPointer<vtkPolyData> TakeOf(const std::vector<std::string>& names,
  const std::vector<Eigen::Vector3d>& positions, bool orientation, const std::string& units)
{
  auto take = vtkSmartPointer<vtkPolyData>::New();
  const int J = static_cast<int>(names.size());
  vtkMocapTake::Initialize(take, 1, J, orientation);
  for (int j = 0; j < J; ++j)
  {
    vtkMocapTake::SetJoint(take, j, names[j], -1);
    take->GetPoints()->SetPoint(j, positions[j].data());
  }
  vtkMocapTake::SetFrameRate(take, 100);
  vtkMocapTake::SetUnits(take, units);
  return take;
}

const std::vector<std::string> CMUJoints{ "Hips", "LHipJoint", "LeftUpLeg", "LeftLeg",
  "LeftFoot", "LeftToeBase", "RHipJoint", "RightUpLeg", "RightLeg", "RightFoot", "RightToeBase",
  "LowerBack", "Spine", "Spine1", "Neck", "Neck1", "Head", "LeftShoulder", "LeftArm",
  "LeftForeArm", "LeftHand", "RightShoulder", "RightArm", "RightForeArm", "RightHand" };
} // namespace

TEST(Body, RoleNamesRoundTrip)
{
  for (int r = 0; r < RoleCount; ++r)
  {
    Role back;
    ASSERT_TRUE(RoleFromName(RoleName(static_cast<Role>(r)), back));
    EXPECT_EQ(static_cast<int>(back), r);
  }
  Role role;
  EXPECT_TRUE(RoleFromName("rightknee", role));
  EXPECT_EQ(role, Role::RightKnee);
  EXPECT_FALSE(RoleFromName("Nose", role));
}

TEST(Body, ChoosesTheCMUMapFromJointNames)
{
  BodyMap map;
  std::string error;
  ASSERT_TRUE(ChooseBuiltinMap(CMUJoints, true, IndexRoles(), SensorRigOffsets(),
    MarkerSetSettings(), map, error))
    << error;
  EXPECT_EQ(map.Name, "cmu");
  EXPECT_EQ(map.Positions[static_cast<int>(Role::RightShoulder)].Names[0], "RightArm");
  EXPECT_EQ(map.Positions[static_cast<int>(Role::RightElbow)].Names[0], "RightForeArm");
  EXPECT_EQ(map.Positions[static_cast<int>(Role::LeftHip)].Names[0], "LeftUpLeg");
  EXPECT_EQ(map.Positions[static_cast<int>(Role::LeftKnee)].Names[0], "LeftLeg");
  EXPECT_EQ(map.Frames[1].Joint, "Spine1");
  EXPECT_EQ(map.Frames[0].AlignmentType, FrameSource::RestPose);
}

TEST(Body, ChoosesMixamoByItsPrefix)
{
  std::vector<std::string> names;
  for (const auto& n : CMUJoints)
  {
    names.push_back("mixamorig:" + n);
  }
  names.push_back("mixamorig:Spine2");
  BodyMap map;
  std::string error;
  ASSERT_TRUE(ChooseBuiltinMap(
    names, true, IndexRoles(), SensorRigOffsets(), MarkerSetSettings(), map, error))
    << error;
  EXPECT_EQ(map.Name, "mixamo");
  EXPECT_EQ(map.Frames[1].Joint, "mixamorig:Spine2");
  EXPECT_EQ(map.Positions[static_cast<int>(Role::LeftHand)].Names[0], "mixamorig:LeftHand");
}

TEST(Body, ChoosesTheBiovisionAndMocapBankMaps)
{
  // bvhio/example.bvh's joints.
  const std::vector<std::string> biovision{ "Hips", "Chest", "Neck", "Head", "LeftCollar",
    "LeftUpArm", "LeftLowArm", "LeftHand", "RightCollar", "RightUpArm", "RightLowArm",
    "RightHand", "LeftUpLeg", "LeftLowLeg", "LeftFoot", "RightUpLeg", "RightLowLeg",
    "RightFoot" };
  BodyMap map;
  std::string error;
  ASSERT_TRUE(ChooseBuiltinMap(
    biovision, true, IndexRoles(), SensorRigOffsets(), MarkerSetSettings(), map, error))
    << error;
  EXPECT_EQ(map.Name, "biovision");
  // bvh-python/test_mocapbank.bvh's joints.
  const std::vector<std::string> bank{ "Hips", "Chest", "Chest2", "LeftCollar", "LeftShoulder",
    "LeftElbow", "LeftWrist", "RightCollar", "RightShoulder", "RightElbow", "RightWrist", "Neck",
    "Head", "LeftHip", "LeftKnee", "LeftAnkle", "RightHip", "RightKnee", "RightAnkle" };
  ASSERT_TRUE(ChooseBuiltinMap(
    bank, true, IndexRoles(), SensorRigOffsets(), MarkerSetSettings(), map, error))
    << error;
  EXPECT_EQ(map.Name, "mocapbank");
  EXPECT_EQ(map.Frames[1].Joint, "Chest2");
  EXPECT_EQ(map.Positions[static_cast<int>(Role::RightHand)].Names[0], "RightWrist");
}

TEST(Body, SkeletonWithoutOrientationsFallsBackToFramesFromTheHipsAndShoulders)
{
  BodyMap map;
  std::string error;
  ASSERT_TRUE(ChooseBuiltinMap(
    CMUJoints, false, IndexRoles(), SensorRigOffsets(), MarkerSetSettings(), map, error))
    << error;
  EXPECT_EQ(map.Name, "cmu");
  EXPECT_EQ(map.Frames[0].Type, FrameSource::Points);
  EXPECT_TRUE(map.Frames[0].SecondaryIsUp);
  EXPECT_EQ(map.Frames[0].Primary.From[0], "RightUpLeg");
  EXPECT_EQ(map.Frames[1].Primary.To.size(), 2u);
  EXPECT_NE(map.FrameNotes[0].find("no joint orientations"), std::string::npos);
}

TEST(Body, APartialBodyIsMappedAndSaysWhatItLacks)
{
  std::vector<std::string> names(CMUJoints.begin(), CMUJoints.end());
  names.erase(std::find(names.begin(), names.end(), "RightHand"));
  names.erase(std::find(names.begin(), names.end(), "LeftFoot"));
  BodyMap map;
  std::string error;
  ASSERT_TRUE(ChooseBuiltinMap(
    names, true, IndexRoles(), SensorRigOffsets(), MarkerSetSettings(), map, error))
    << error;
  EXPECT_EQ(map.Name, "cmu");
  const auto missing = MissingRoles(map, IndexRoles());
  EXPECT_EQ(JoinRoleNames(missing), "RightHand, LeftFoot");
  EXPECT_EQ(map.Notes[static_cast<int>(Role::RightHand)], "missing (no joint named righthand)");
  // Nothing at all: an error naming the closest map.
  EXPECT_FALSE(ChooseBuiltinMap({ "a", "b" }, false, IndexRoles(), SensorRigOffsets(),
    MarkerSetSettings(), map, error));
  EXPECT_EQ(error.rfind("no body map matches: missing every role", 0), 0u) << error;
  EXPECT_NE(error.find("this take: a, b;"), std::string::npos) << error;
}

TEST(Body, SensorRigShouldersAndHipsAreOffsetsInTheTrunkSensorFrames)
{
  const std::vector<std::string> names{ "Waist", "Back", "Head", "RightHand", "LeftHand",
    "RightElbow", "LeftElbow", "RightKnee", "LeftKnee", "RightFoot", "LeftFoot" };
  std::vector<Eigen::Vector3d> pos(names.size(), Eigen::Vector3d::Zero());
  pos[0] = { 0, 100, 0 }; // cm
  pos[1] = { 0, 140, 0 };
  auto take = TakeOf(names, pos, true, "cm");
  // Turn the back sensor 90 degrees about y: its x (left) axis becomes world -z.
  double q[4] = { std::cos(M_PI / 4), 0, std::sin(M_PI / 4), 0 };
  take->GetPointData()->GetArray("Orientation")->SetTuple(1, q);
  vtkNew<vtkMocapBodyMap> bodyMap;
  BodyMap map;
  std::string error;
  ASSERT_TRUE(bodyMap->Resolve(take, IndexRoles(), map, error)) << error;
  EXPECT_EQ(map.Name, "sensor-rig");
  mocap::TakeView view;
  ASSERT_TRUE(view.Bind(take, error));
  BodyPose pose;
  ASSERT_TRUE(EvaluateBodyMap(view, map, MetresPerUnit("cm"), UpVector("Y"), pose, error))
    << error;
  // Left shoulder = back + R (17, 5, 6) cm; R maps x -> -z, z -> x.
  const double* ls = pose.Position(0, Role::LeftShoulder);
  EXPECT_NEAR(ls[0], 6.0, 1e-9);
  EXPECT_NEAR(ls[1], 145.0, 1e-9);
  EXPECT_NEAR(ls[2], -17.0, 1e-9);
  const double* rh = pose.Position(0, Role::RightHip); // waist frame is identity
  EXPECT_NEAR(rh[0], -9.0, 1e-9);
  EXPECT_NEAR(rh[1], 92.0, 1e-9);
  EXPECT_NEAR(rh[2], 10.0, 1e-9);
}

TEST(Body, PlugInGaitPelvisThoraxAndBellHipJointCentre)
{
  // A subject facing +Z, Y up, in mm: ASIS 240 mm apart.
  const std::vector<std::string> names{ "LASI", "RASI", "LPSI", "RPSI", "C7", "T10", "CLAV",
    "STRN", "LSHO", "RSHO", "LELB", "RELB", "LWRA", "LWRB", "RWRA", "RWRB", "LKNE", "RKNE",
    "LANK", "RANK", "LFHD", "RFHD", "LBHD", "RBHD" };
  const std::vector<Eigen::Vector3d> pos{ { 120, 1000, 60 }, { -120, 1000, 60 },
    { 50, 1020, -100 }, { -50, 1020, -100 }, { 0, 1450, -80 }, { 0, 1250, -120 },
    { 0, 1430, 60 }, { 0, 1280, 100 }, { 180, 1450, 0 }, { -180, 1450, 0 }, { 180, 1150, 0 },
    { -180, 1150, 0 }, { 200, 900, 20 }, { 160, 900, -20 }, { -200, 900, 20 },
    { -160, 900, -20 }, { 140, 550, 40 }, { -140, 550, 40 }, { 130, 100, 0 }, { -130, 100, 0 },
    { 70, 1650, 80 }, { -70, 1650, 80 }, { 70, 1650, -80 }, { -70, 1650, -80 } };
  auto take = TakeOf(names, pos, false, "mm");
  vtkNew<vtkMocapBodyMap> bodyMap;
  BodyMap map;
  std::string error;
  ASSERT_TRUE(bodyMap->Resolve(take, IndexRoles(), map, error)) << error;
  EXPECT_EQ(map.Name, "plug-in-gait");
  mocap::TakeView view;
  ASSERT_TRUE(view.Bind(take, error));
  BodyPose pose;
  ASSERT_TRUE(EvaluateBodyMap(view, map, MetresPerUnit("mm"), UpVector("Y"), pose, error))
    << error;
  // Pelvis: x from RASI to LASI = +X; z from mid-PSIS (0, 1020, -100) to mid-ASIS (0, 1000, 60)
  // orthogonalised: (0, -20, 160) normalised; y = z x x.
  const Eigen::Map<const Eigen::Matrix3d> pelvis(pose.Frame(0, 0));
  EXPECT_NEAR(pelvis(0, 0), 1.0, 1e-12);
  const Eigen::Vector3d z = Eigen::Vector3d(0, -20, 160).normalized();
  EXPECT_NEAR((pelvis.col(2) - z).norm(), 0.0, 1e-12);
  EXPECT_NEAR((pelvis.col(1) - z.cross(Eigen::Vector3d::UnitX())).norm(), 0.0, 1e-12);
  // Bell et al. 1989: mid-ASIS + 240 (0.36 x - 0.30 y - 0.22 z) for the left hip.
  const Eigen::Vector3d hjc = Eigen::Vector3d(0, 1000, 60) +
    240.0 * (0.36 * pelvis.col(0) - 0.30 * pelvis.col(1) - 0.22 * pelvis.col(2));
  const double* lh = pose.Position(0, Role::LeftHip);
  EXPECT_NEAR(lh[0], 86.4, 1e-9);
  EXPECT_NEAR((Eigen::Vector3d(lh[0], lh[1], lh[2]) - hjc).norm(), 0.0, 1e-9);
  EXPECT_NEAR(pose.Position(0, Role::RightHip)[0], -86.4, 1e-9);
  // Thorax: y from mid(T10, STRN) (0, 1265, -10) to mid(C7, CLAV) (0, 1440, -10) = +Y exactly.
  const Eigen::Map<const Eigen::Matrix3d> thorax(pose.Frame(0, 1));
  EXPECT_NEAR((thorax.col(1) - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((thorax.col(0) - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12);
  // Shoulder: LSHO 50 mm down the thorax y; hand: mid(LWRA, LWRB).
  EXPECT_NEAR(pose.Position(0, Role::LeftShoulder)[1], 1400.0, 1e-9);
  EXPECT_NEAR(pose.Position(0, Role::LeftHand)[0], 180.0, 1e-9);
  EXPECT_NEAR(pose.Position(0, Role::LeftHand)[2], 0.0, 1e-9);
}

TEST(Body, TRCWaistMarkerNamesAndVirtualJointCentresAreRecognised)
{
  // Motek's FiLMBOX export (BTKData T.trc) names the pelvis markers LFWT, RFWT, LBWT, RBWT.
  std::vector<std::string> names{ "LFWT", "RFWT", "LBWT", "RBWT", "C7", "T10", "CLAV", "STRN",
    "LSHO", "RSHO", "LELB", "RELB", "LWRA", "LWRB", "RWRA", "RWRB", "LKNE", "RKNE", "LANK",
    "RANK", "LFHD", "RFHD", "LBHD", "RBHD", "LHJC" };
  BodyMap map;
  std::string error;
  ASSERT_TRUE(ChooseBuiltinMap(
    names, false, IndexRoles(), SensorRigOffsets(), MarkerSetSettings(), map, error))
    << error;
  EXPECT_EQ(map.Name, "plug-in-gait");
  EXPECT_EQ(map.Positions[static_cast<int>(Role::LeftHip)].Type, PositionSource::Points);
  EXPECT_EQ(map.Positions[static_cast<int>(Role::LeftHip)].Names[0], "LHJC");
  EXPECT_EQ(map.Positions[static_cast<int>(Role::RightHip)].Type, PositionSource::HipRegression);
  // A Vicon subject prefix is ignored.
  for (auto& n : names)
  {
    n = "Daphnee:" + n;
  }
  ASSERT_TRUE(ChooseBuiltinMap(
    names, false, IndexRoles(), SensorRigOffsets(), MarkerSetSettings(), map, error))
    << error;
  EXPECT_EQ(map.Positions[static_cast<int>(Role::LeftKnee)].Names[0], "Daphnee:LKNE");
}

TEST(Body, UserMapFromJSON)
{
  const std::vector<std::string> names{ "pelvis_imu", "torso_imu", "hand_r", "hand_l",
    "elbow_r", "elbow_l", "knee_r", "knee_l", "foot_r", "foot_l" };
  const std::string text = R"({
    "name": "lab rig",
    "units": "cm",
    "roles": {
      "Waist": {"joint": "pelvis_imu", "frame": "orientation"},
      "Back": {"joint": "torso_imu", "frame": "orientation", "alignment": [1, 0, 0, 0]},
      "RightShoulder": {"joint": "torso_imu", "offset": [-18, 5, 0], "offsetFrame": "Back"},
      "LeftShoulder": {"joint": "torso_imu", "offset": [18, 5, 0], "offsetFrame": "Back"},
      "RightHip": {"joint": "pelvis_imu", "offset": [-9, -8, 10], "offsetFrame": "Waist"},
      "LeftHip": {"joint": "pelvis_imu", "offset": [9, -8, 10], "offsetFrame": "Waist"},
      "RightHand": {"joint": "hand_r"}, "LeftHand": {"joint": "hand_l"},
      "RightElbow": {"joint": "elbow_r"}, "LeftElbow": {"joint": "elbow_l"},
      "RightKnee": {"joint": "knee_r"}, "LeftKnee": {"joint": "knee_l"},
      "RightFoot": {"joints": ["foot_r"]}, "LeftFoot": {"markers": ["foot_l"]}
    }
  })";
  BodyMap map;
  std::string error;
  ASSERT_TRUE(ParseBodyMapJSON(text, names, true, map, error)) << error;
  EXPECT_EQ(map.Name, "lab rig");
  EXPECT_DOUBLE_EQ(map.OffsetUnit, 0.01);
  EXPECT_EQ(map.Frames[1].AlignmentType, FrameSource::Given);
  EXPECT_EQ(map.Positions[static_cast<int>(Role::LeftHip)].OffsetFrame, "Waist");

  std::vector<Eigen::Vector3d> pos(names.size(), Eigen::Vector3d(0, 1, 0));
  auto take = TakeOf(names, pos, true, "m");
  vtkNew<vtkMocapBodyMap> bodyMap;
  bodyMap->SetJSON(text.c_str());
  BodyMap resolved;
  ASSERT_TRUE(bodyMap->Resolve(take, IndexRoles(), resolved, error)) << error;
  mocap::TakeView view;
  ASSERT_TRUE(view.Bind(take, error));
  BodyPose pose;
  ASSERT_TRUE(EvaluateBodyMap(view, resolved, 1.0, UpVector("Y"), pose, error)) << error;
  EXPECT_NEAR(pose.Position(0, Role::LeftShoulder)[0], 0.18, 1e-12); // 18 cm in metres
}

TEST(Body, UserMapErrorsSayWhere)
{
  const std::vector<std::string> names{ "a" };
  BodyMap map;
  std::string error;
  EXPECT_FALSE(ParseBodyMapJSON("{\"roles\": {\"Nose\": {\"joint\": \"a\"}}}", names, false,
    map, error));
  EXPECT_NE(error.find("\"Nose\" is not a role"), std::string::npos) << error;
  EXPECT_FALSE(ParseBodyMapJSON("{\"roles\": {\"Waist\": {\"joint\": 3}}}", names, false, map,
    error));
  EXPECT_NE(error.find("roles.Waist.joint"), std::string::npos) << error;
  EXPECT_FALSE(ParseBodyMapJSON("{\"roles\": ", names, false, map, error));
  EXPECT_NE(error.find("not valid JSON at byte"), std::string::npos) << error;
  EXPECT_FALSE(ParseBodyMapJSON("[1, 2]", names, false, map, error));
  EXPECT_NE(error.find("must be a JSON object"), std::string::npos) << error;
  EXPECT_FALSE(ParseBodyMapJSON(
    "{\"roles\": {\"Waist\": {\"joint\": \"a\", \"offset\": [1, 2]}}}", names, false, map, error));
  EXPECT_NE(error.find("roles.Waist.offset: expected [x, y, z]"), std::string::npos) << error;
  EXPECT_FALSE(ParseBodyMapJSON(
    "{\"roles\": {\"Knee\": {\"joint\": \"a\"}}}", names, false, map, error));
  EXPECT_FALSE(ParseBodyMapJSON("{\"roles\": {\"RightKnee\": {\"joint\": \"a\", \"frame\": "
                                "\"orientation\"}}}",
    names, false, map, error));
  EXPECT_NE(error.find("only Waist and Back carry a frame"), std::string::npos) << error;

  // A name that is not in the take is reported when the map is evaluated.
  auto take = TakeOf({ "a" }, { Eigen::Vector3d::Zero() }, false, "m");
  ASSERT_TRUE(ParseBodyMapJSON(
    "{\"roles\": {\"Head\": {\"joint\": \"b\"}}}", { "a" }, false, map, error));
  mocap::TakeView view;
  ASSERT_TRUE(view.Bind(take, error));
  BodyPose pose;
  EXPECT_FALSE(EvaluateBodyMap(view, map, 1.0, UpVector("Y"), pose, error));
  EXPECT_EQ(error, "body map: Head refers to \"b\", which is not a joint or marker of the take");
}

TEST(Body, ReadJSONFileReportsBadFiles)
{
  vtkNew<vtkMocapBodyMap> bodyMap;
  {
    mocap::testing::ExpectVTKMessages expect;
    EXPECT_FALSE(bodyMap->ReadJSONFile("/nonexistent/map.json"));
    EXPECT_NE(expect.Text().find("does not exist"), std::string::npos) << expect.Text();
  }
  {
    const std::string folder = mocap::testing::TemporaryFile("folder.json");
    std::filesystem::create_directories(folder);
    mocap::testing::ExpectVTKMessages expect;
    EXPECT_FALSE(bodyMap->ReadJSONFile(folder.c_str()));
    EXPECT_NE(expect.Text().find("is not a regular file"), std::string::npos) << expect.Text();
  }
  {
    const std::string path =
      mocap::testing::WriteTemporaryFile("TestMocapBody_bad.json", "{\"roles\": [");
    mocap::testing::ExpectVTKMessages expect;
    EXPECT_FALSE(bodyMap->ReadJSONFile(path.c_str()));
    EXPECT_NE(expect.Text().find(path + ": not valid JSON at byte"), std::string::npos)
      << expect.Text();
  }
  {
    const std::string path = mocap::testing::WriteTemporaryFile(
      "TestMocapBody_good.json", "{\"base\": \"cmu\", \"roles\": {\"Head\": null}}");
    EXPECT_TRUE(bodyMap->ReadJSONFile(path.c_str()));
    EXPECT_TRUE(bodyMap->HasJSON());
  }
}

TEST(Body, UnitsAndUpAxis)
{
  EXPECT_DOUBLE_EQ(MetresPerUnit("mm"), 0.001);
  EXPECT_DOUBLE_EQ(MetresPerUnit("cm"), 0.01);
  EXPECT_DOUBLE_EQ(MetresPerUnit("m"), 1.0);
  EXPECT_DOUBLE_EQ(MetresPerUnit("in"), 0.0254);
  // A unit the one table does not know (or none) is refused, not taken as metres.
  EXPECT_EQ(MetresPerUnit(""), 0.0);
  EXPECT_EQ(MetresPerUnit("furlong"), 0.0);
  EXPECT_DOUBLE_EQ(MetresPerUnit("millimetres"), 0.001);
  EXPECT_EQ(UpVector("Z"), Eigen::Vector3d::UnitZ());
  EXPECT_EQ(UpVector("-Z"), -Eigen::Vector3d::UnitZ());
  EXPECT_EQ(UpVector(""), Eigen::Vector3d::UnitY());
}
