// vtkMocapBodyJoints: the body as a take, on made takes with known answers.
#include "MocapBody.h"
#include "MocapTestSupport.h"
#include "vtkMocapBodyJoints.h"
#include "vtkMocapTake.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <cmath>

using namespace mocap::body;

namespace
{
vtkSmartPointer<vtkPolyData> MarkerTake(const std::vector<std::string>& names,
  const std::vector<Eigen::Vector3d>& positions, vtkIdType frames)
{
  auto take = vtkSmartPointer<vtkPolyData>::New();
  const int J = static_cast<int>(names.size());
  vtkMocapTake::Initialize(take, frames, J, false);
  for (int j = 0; j < J; ++j)
  {
    vtkMocapTake::SetJoint(take, j, names[j], -1);
    for (vtkIdType f = 0; f < frames; ++f)
    {
      // The subject walks 10 mm along +Z per frame.
      const Eigen::Vector3d p = positions[j] + Eigen::Vector3d(0, 0, 10.0 * f);
      take->GetPoints()->SetPoint(f * J + j, p.data());
    }
  }
  vtkMocapTake::SetFrameRate(take, 100);
  vtkMocapTake::SetUnits(take, "mm");
  vtkMocapTake::SetUpAxis(take, "Y");
  return take;
}

Eigen::Vector3d At(vtkPolyData* take, vtkIdType f, Role r)
{
  Eigen::Vector3d p;
  take->GetPoints()->GetPoint(f * RoleCount + static_cast<int>(r), p.data());
  return p;
}

int ValidAt(vtkPolyData* take, vtkIdType f, Role r)
{
  return static_cast<int>(
    take->GetPointData()->GetArray("Valid")->GetTuple1(f * RoleCount + static_cast<int>(r)));
}
} // namespace

TEST(BodyJoints, LowerBodyMarkersGiveTheirJointCentresAndParentsRootedAtTheWaist)
{
  // Plug-in-Gait lower body, mm, facing +Z: ASIS 240 mm apart, sacrum behind.
  const std::vector<std::string> names{ "LASI", "RASI", "SACR", "LKNE", "RKNE", "LANK", "RANK" };
  const std::vector<Eigen::Vector3d> pos{ { 120, 1000, 60 }, { -120, 1000, 60 },
    { 0, 1000, -100 }, { 140, 550, 40 }, { -140, 550, 40 }, { 130, 100, 0 }, { -130, 100, 0 } };
  auto take = MarkerTake(names, pos, 3);
  vtkNew<vtkMocapBodyJoints> joints;
  joints->SetInputData(take);
  mocap::testing::ExpectVTKMessages expect;
  joints->Update();
  vtkPolyData* out = joints->GetOutput();
  ASSERT_EQ(vtkMocapTake::Validate(out), "") << expect.Text();
  EXPECT_EQ(vtkMocapTake::GetNumberOfJoints(out), RoleCount);
  EXPECT_EQ(vtkMocapTake::GetNumberOfFrames(out), 3);
  EXPECT_EQ(vtkMocapTake::GetFrameRate(out), 100.0);
  EXPECT_EQ(vtkMocapTake::GetUnits(out), "mm");
  EXPECT_EQ(vtkMocapTake::GetJointName(out, 0), "Waist");
  EXPECT_EQ(vtkMocapTake::GetJointParent(out, 0), -1);
  EXPECT_EQ(vtkMocapTake::GetJointName(out, static_cast<int>(Role::LeftFoot)), "LeftFoot");
  EXPECT_EQ(vtkMocapTake::GetJointParent(out, static_cast<int>(Role::LeftFoot)),
    static_cast<int>(Role::LeftKnee));
  EXPECT_EQ(vtkMocapTake::GetJointParent(out, static_cast<int>(Role::LeftKnee)),
    static_cast<int>(Role::LeftHip));
  EXPECT_EQ(vtkMocapTake::GetJointParent(out, static_cast<int>(Role::LeftHip)), 0);
  EXPECT_EQ(vtkMocapTake::GetJointParent(out, static_cast<int>(Role::RightShoulder)),
    static_cast<int>(Role::Back));
  // The pelvis is level here (sacrum at ASIS height): Bell et al. 1989 gives the left hip at
  // mid-ASIS + 240 (0.36 x - 0.30 y - 0.22 z) = (86.4, 928, 7.2) at frame 0.
  for (vtkIdType f = 0; f < 3; ++f)
  {
    EXPECT_NEAR((At(out, f, Role::LeftHip) - Eigen::Vector3d(86.4, 928, 7.2 + 10.0 * f)).norm(),
      0.0, 1e-9);
    EXPECT_NEAR(At(out, f, Role::RightHip).x(), -86.4, 1e-9);
    EXPECT_EQ(ValidAt(out, f, Role::LeftHip), 2);  // computed
    EXPECT_EQ(ValidAt(out, f, Role::LeftKnee), 1); // the LKNE marker as it is
    EXPECT_EQ(ValidAt(out, f, Role::RightHand), 0);
    EXPECT_TRUE(std::isnan(At(out, f, Role::RightHand).x()));
  }
  // The waist frame is the pelvis frame: x to the left, z forward; Orientation is w, x, y, z.
  double q[4];
  out->GetPointData()->GetArray("Orientation")->GetTuple(0, q);
  EXPECT_NEAR(std::abs(q[0]), 1.0, 1e-12);
  out->GetPointData()->GetArray("Orientation")->GetTuple(static_cast<int>(Role::LeftKnee), q);
  EXPECT_TRUE(std::isnan(q[0]));
  // One warning names the roles the take lacks.
  ASSERT_EQ(expect.Messages().size(), 1u) << expect.Text();
  EXPECT_NE(expect.Text().find("roles Back, Head, RightShoulder, LeftShoulder, RightElbow, "
                               "LeftElbow, RightHand, LeftHand cannot be computed"),
    std::string::npos)
    << expect.Text();
  EXPECT_EQ(vtkMocapTake::GetFieldString(out->GetFieldData(), "BodyMap"), "plug-in-gait");
}

TEST(BodyJoints, ASkeletonsJointsAreCopiedWithTheirOrientations)
{
  const std::vector<std::string> names{ "Hips", "Spine1", "Head", "LeftArm", "RightArm",
    "LeftForeArm", "RightForeArm", "LeftHand", "RightHand", "LeftUpLeg", "RightUpLeg", "LeftLeg",
    "RightLeg", "LeftFoot", "RightFoot" };
  auto take = vtkSmartPointer<vtkPolyData>::New();
  vtkMocapTake::Initialize(take, 2, static_cast<int>(names.size()), true);
  for (int j = 0; j < static_cast<int>(names.size()); ++j)
  {
    vtkMocapTake::SetJoint(take, j, names[j], j == 0 ? -1 : 0);
    for (vtkIdType f = 0; f < 2; ++f)
    {
      const double side = names[j].rfind("Left", 0) == 0 ? 1 : (names[j].rfind("Right", 0) == 0 ? -1 : 0);
      take->GetPoints()->SetPoint(f * names.size() + j, 0.2 * side, 1.0 - 0.05 * j, 0.0);
    }
  }
  // The left knee (LeftLeg) turned 90 degrees about x at frame 1.
  const double q[4] = { std::cos(M_PI / 4), std::sin(M_PI / 4), 0, 0 };
  take->GetPointData()->GetArray("Orientation")->SetTuple(names.size() + 11, q);
  vtkMocapTake::SetFrameRate(take, 30);
  vtkNew<vtkMocapBodyJoints> joints;
  joints->SetInputData(take);
  joints->Update();
  vtkPolyData* out = joints->GetOutput();
  ASSERT_EQ(vtkMocapTake::Validate(out), "");
  EXPECT_EQ(vtkMocapTake::GetFieldString(out->GetFieldData(), "BodyMap"), "cmu");
  EXPECT_EQ(ValidAt(out, 1, Role::LeftKnee), 1);
  EXPECT_NEAR(At(out, 1, Role::LeftKnee).y(), 1.0 - 0.05 * 11, 1e-12);
  double r[4];
  out->GetPointData()->GetArray("Orientation")->GetTuple(
    RoleCount + static_cast<int>(Role::LeftKnee), r);
  for (int i = 0; i < 4; ++i)
  {
    EXPECT_NEAR(r[i], q[i], 1e-12);
  }
  // Every role is present: no warning, Valid 1 everywhere (single joints, no offsets).
  for (int role = 0; role < RoleCount; ++role)
  {
    EXPECT_EQ(ValidAt(out, 0, static_cast<Role>(role)), 1) << role;
  }
}

TEST(BodyJoints, BoneAxesFollowTheSensorConvention)
{
  int axis = -1, sign = 0;
  ASSERT_TRUE(BoneAxis(Role::LeftHand, axis, sign));
  EXPECT_EQ(axis, 0);
  EXPECT_EQ(sign, 1);
  ASSERT_TRUE(BoneAxis(Role::RightElbow, axis, sign));
  EXPECT_EQ(sign, -1);
  ASSERT_TRUE(BoneAxis(Role::RightKnee, axis, sign));
  EXPECT_EQ(axis, 1);
  EXPECT_EQ(sign, -1);
  EXPECT_FALSE(BoneAxis(Role::LeftHip, axis, sign));
  EXPECT_EQ(RoleParent(Role::Waist), -1);
  EXPECT_EQ(RoleParent(Role::RightHand), static_cast<int>(Role::RightElbow));
}

TEST(BodyJoints, ATakeWithNoRoleIsAnError)
{
  auto take = MarkerTake({ "PV1", "RTH1" }, { { 0, 0, 0 }, { 1, 0, 0 } }, 2);
  vtkNew<vtkMocapBodyJoints> joints;
  joints->SetInputData(take);
  mocap::testing::ExpectVTKMessages expect;
  joints->Update();
  EXPECT_EQ(joints->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_NE(expect.Text().find("no body map matches"), std::string::npos) << expect.Text();
}
