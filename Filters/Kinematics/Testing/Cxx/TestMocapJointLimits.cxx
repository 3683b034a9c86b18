// Range-of-motion limits: an elbow bent backwards comes back to its limit by one rotation of the
// forearm and hand about the elbow, lengths kept; a pose inside the range is untouched bit for
// bit; the default table's sources and JSON overrides.
#include "MocapJointLimits.h"
#include "MocapPoseTake.h"
#include "vtkMocapJointAngles.h"
#include "vtkMocapJointLimits.h"

#include "MocapTakeArrays.h"
#include "MocapTakeView.h"
#include "MocapTestSupport.h"

#include "vtkFieldData.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <cstring>

namespace k = mocap::kinematics;

TEST(vtkMocapJointLimits, HyperextendedElbowComesBackToItsLimit)
{
  // Frame 0 rest; frame 1 inside every range (left knee 30, right shoulder 45 forward);
  // frame 2 the left elbow bent 20 degrees backwards (forearm swung back: flexion -20).
  auto take = mocap::testing::MakePoseTake(
    { {}, { { "LeftLeg", 30.0 }, { "RightArm", -45.0 } }, { { "LeftForeArm", 20.0 } } });
  vtkNew<vtkMocapJointLimits> limits;
  limits->SetInputData(take);
  limits->Update();
  vtkTable* report = limits->GetReport();
  ASSERT_EQ(report->GetNumberOfRows(), 1);
  EXPECT_EQ(report->GetValueByName(0, "frame").ToInt(), 2);
  EXPECT_EQ(report->GetValueByName(0, "joint").ToString(), "LeftElbow");
  EXPECT_EQ(report->GetValueByName(0, "angle").ToString(), "flexion");
  EXPECT_NEAR(report->GetValueByName(0, "value").ToDouble(), -20.0, 1e-9);
  EXPECT_NEAR(report->GetValueByName(0, "limit").ToDouble(), 0.0, 1e-12);
  EXPECT_NEAR(report->GetValueByName(0, "rotation").ToDouble(), 20.0, 1e-9);

  mocap::TakeView in, out;
  std::string error;
  ASSERT_TRUE(in.Bind(take, error));
  ASSERT_TRUE(out.Bind(limits->GetOutput(), error));
  // Frames 0 and 1: untouched, bit for bit.
  for (vtkIdType f = 0; f < 2; ++f)
  {
    for (int j = 0; j < in.Joints(); ++j)
    {
      EXPECT_EQ(0, std::memcmp(in.Position(f, j).data(), out.Position(f, j).data(), 24));
      EXPECT_EQ(out.Valid(f, j), mocap::Measured);
    }
  }
  // Frame 2: the straight arm of the rest pose again; the forearm's length kept.
  const int elbow = out.JointIndex("LeftForeArm"), hand = out.JointIndex("LeftHand");
  EXPECT_LT((out.Position(2, hand) - out.Position(0, hand)).norm(), 1e-9);
  EXPECT_NEAR((out.Position(2, hand) - out.Position(2, elbow)).norm(), 25.0, 1e-9);
  EXPECT_EQ(out.Valid(2, hand), mocap::Filled);
  EXPECT_EQ(out.Valid(2, elbow), mocap::Filled);
  EXPECT_EQ(out.Valid(2, out.JointIndex("LeftArm")), mocap::Measured);
  EXPECT_EQ(vtkMocapTake::GetFieldDouble(limits->GetOutput()->GetFieldData(), "ClampedSamples", -1),
            2);
  // Its angles now read the limit.
  vtkNew<vtkMocapJointAngles> angles;
  angles->SetInputConnection(limits->GetOutputPort());
  angles->Update();
  EXPECT_NEAR(angles->GetOutput()->GetValueByName(2, "LeftElbow.flexion").ToDouble(), 0.0, 1e-9);
  EXPECT_NEAR(angles->GetOutput()->GetValueByName(1, "LeftKnee.flexion").ToDouble(), 30.0, 1e-9);
}

TEST(MocapJointLimits, DefaultTableAndOverrides)
{
  k::LimitTable t = k::DefaultLimits();
  const auto& knee = t.Joints[static_cast<int>(k::Joint::RightKnee)];
  EXPECT_EQ(knee.Limits[0][1], 135.0); // AAOS knee flexion
  EXPECT_EQ(knee.Source[0], "AAOS");
  EXPECT_EQ(t.Joints[static_cast<int>(k::Joint::LeftHip)].Limits[0][1], 120.0);
  std::string error;
  ASSERT_TRUE(
    k::ApplyLimitOverrides(R"({"Knee.flexion": [-5, 140], "LeftElbow.rotation": null})", t, error))
    << error;
  EXPECT_EQ(t.Joints[static_cast<int>(k::Joint::LeftKnee)].Limits[0][0], -5.0);
  EXPECT_EQ(t.Joints[static_cast<int>(k::Joint::RightKnee)].Limits[0][1], 140.0);
  EXPECT_GT(t.Joints[static_cast<int>(k::Joint::LeftElbow)].Limits[2][0],
            t.Joints[static_cast<int>(k::Joint::LeftElbow)].Limits[2][1]); // no limit
  EXPECT_FALSE(k::ApplyLimitOverrides(R"({"Nose.flexion": [0, 1]})", t, error));
  EXPECT_NE(error.find("Nose.flexion"), std::string::npos);
  EXPECT_FALSE(k::ApplyLimitOverrides(R"({"Knee.flexion": [10, 1]})", t, error));
  EXPECT_FALSE(k::ApplyLimitOverrides("{", t, error));
}
