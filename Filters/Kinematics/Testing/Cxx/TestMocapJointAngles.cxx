// Joint angles: the Cardan decomposition, hand-built poses with known angles (kernel and a
// skeleton take through vtkMocapJointAngles), a real BVH take against its own local rotations,
// and Plug-in-Gait's own knee and hip angles stored in PlugInC3D.c3d.
#include "MocapJointAngles.h"
#include "MocapPoseTake.h"
#include "vtkMocapJointAngles.h"

#include "MocapQuaternion.h"
#include "MocapTakeArrays.h"
#include "MocapTakeView.h"
#include "MocapTestRead.h"
#include "MocapTestSupport.h"
#include "vtkMocapBVHReader.h"
#include "vtkMocapC3DReader.h"
#include "vtkMocapTake.h"

#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace k = mocap::kinematics;

namespace
{
constexpr double Deg = 3.14159265358979323846 / 180.0;

Eigen::Matrix3d About(const Eigen::Vector3d& axis, double degrees)
{
  return Eigen::AngleAxisd(degrees * Deg, axis.normalized()).toRotationMatrix();
}
} // namespace

TEST(MocapJointAngles, CardanRoundTrip)
{
  const double a = 0.7, b = -0.3, c = 1.1;
  double x, y, z;
  k::CardanZXY(k::FromCardanZXY(a, b, c), x, y, z);
  EXPECT_NEAR(x, a, 1e-12);
  EXPECT_NEAR(y, b, 1e-12);
  EXPECT_NEAR(z, c, 1e-12);
}

TEST(MocapJointAngles, HandBuiltPoses)
{
  // ISB axes as the world's: X anterior, Y up, Z right. Segments in neutral are the identity.
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(),
                        Z = Eigen::Vector3d::UnitZ();
  // Thigh swung forward 30 degrees about the right axis: hip flexion 30 on both sides.
  EXPECT_NEAR(k::JointAngles(k::Joint::RightHip, I, About(Z, 30)).Flexion, 30.0, 1e-9);
  EXPECT_NEAR(k::JointAngles(k::Joint::LeftHip, I, About(Z, 30)).Flexion, 30.0, 1e-9);
  // Shank swung back 40 degrees: knee flexion 40.
  EXPECT_NEAR(k::JointAngles(k::Joint::LeftKnee, I, About(Z, -40)).Flexion, 40.0, 1e-9);
  // Thigh's distal end moved to the subject's left by 10 degrees (about the anterior axis):
  // adduction of the right hip (abduction -10), abduction of the left hip (+10).
  EXPECT_NEAR(k::JointAngles(k::Joint::RightHip, I, About(X, 10)).Abduction, -10.0, 1e-9);
  EXPECT_NEAR(k::JointAngles(k::Joint::LeftHip, I, About(X, 10)).Abduction, 10.0, 1e-9);
  // Thigh turned so that its front faces left (about the long axis): internal rotation of the
  // right hip, external of the left.
  EXPECT_NEAR(k::JointAngles(k::Joint::RightHip, I, About(Y, 15)).Rotation, 15.0, 1e-9);
  EXPECT_NEAR(k::JointAngles(k::Joint::LeftHip, I, About(Y, 15)).Rotation, -15.0, 1e-9);
  // Forearm swung forward and up to the horizontal: elbow flexion 90.
  EXPECT_NEAR(k::JointAngles(k::Joint::RightElbow, I, About(Z, 90)).Flexion, 90.0, 1e-9);
  // Foot's toes raised 10 degrees: dorsiflexion 10.
  EXPECT_NEAR(k::JointAngles(k::Joint::LeftAnkle, I, About(Z, 10)).Flexion, 10.0, 1e-9);
  // The proximal segment's own pose does not matter: only the relative rotation.
  const Eigen::Matrix3d pelvis = About(Eigen::Vector3d(0.2, 1, 0.4), 70);
  const k::Angles a = k::JointAngles(k::Joint::RightHip, pelvis, pelvis * About(Z, 25));
  EXPECT_NEAR(a.Flexion, 25.0, 1e-9);
  EXPECT_NEAR(a.Abduction, 0.0, 1e-9);
  // A combined pose: flexion 50, abduction 20, internal rotation 10 builds and reads back.
  for (int j = 0; j < k::JointCount; ++j)
  {
    const auto joint = static_cast<k::Joint>(j);
    const k::Angles in{ 50, 20, 10 };
    const k::Angles out = k::JointAngles(joint, pelvis, pelvis * k::RelativeRotation(joint, in));
    EXPECT_NEAR(out.Flexion, 50, 1e-9) << j;
    EXPECT_NEAR(out.Abduction, 20, 1e-9) << j;
    EXPECT_NEAR(out.Rotation, 10, 1e-9) << j;
  }
}

TEST(vtkMocapJointAngles, SkeletonPose)
{
  auto take = mocap::testing::MakePoseTake({ {}, { { "LeftLeg", 30.0 }, { "RightArm", -45.0 } } });
  vtkNew<vtkMocapJointAngles> angles;
  angles->SetInputData(take);
  angles->Update();
  vtkTable* t = angles->GetOutput();
  ASSERT_EQ(t->GetNumberOfRows(), 2);
  ASSERT_EQ(t->GetNumberOfColumns(), 2 + 30);
  EXPECT_STREQ(t->GetColumn(2)->GetName(), "LeftHip.flexion");
  for (int c = 2; c < t->GetNumberOfColumns(); ++c)
  {
    EXPECT_NEAR(t->GetValue(0, c).ToDouble(), 0.0, 1e-9) << t->GetColumn(c)->GetName();
  }
  EXPECT_NEAR(t->GetValueByName(1, "LeftKnee.flexion").ToDouble(), 30.0, 1e-9);
  EXPECT_NEAR(t->GetValueByName(1, "LeftKnee.abduction").ToDouble(), 0.0, 1e-9);
  EXPECT_NEAR(t->GetValueByName(1, "RightKnee.flexion").ToDouble(), 0.0, 1e-9);
  EXPECT_NEAR(t->GetValueByName(1, "RightShoulder.flexion").ToDouble(), 45.0, 1e-9);
  EXPECT_NEAR(t->GetValueByName(1, "LeftHip.flexion").ToDouble(), 0.0, 1e-9);
  EXPECT_NEAR(t->GetValueByName(1, "time").ToDouble(), 0.01, 1e-12);
}

TEST(vtkMocapJointAngles, BVHKneeFollowsTheFilesLocalRotation)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, "assimp-BVH/01_01.bvh");
  mocap::testing::ReadTake<vtkMocapBVHReader> read(path);
  ASSERT_TRUE(read.Bind());
  vtkNew<vtkMocapJointAngles> angles;
  angles->SetInputData(read.Take);
  angles->Update();
  vtkTable* t = angles->GetOutput();
  const int thigh = read.View.JointIndex("LeftUpLeg"), shank = read.View.JointIndex("LeftLeg");
  ASSERT_GE(thigh, 0);
  std::vector<double> ours, file;
  double worst = 0;
  for (vtkIdType f = 0; f < read.View.Frames(); ++f)
  {
    // The knee's local rotation in the file (its parent's orientation removed): its angle is
    // the knee's bend, whatever the axes; flexion is that bend where the knee is a hinge.
    const Eigen::Quaterniond local =
      read.View.Orientation(f, thigh).conjugate() * read.View.Orientation(f, shank);
    const double bend = Eigen::AngleAxisd(local).angle() / Deg;
    const double flexion = t->GetValueByName(f, "LeftKnee.flexion").ToDouble();
    ours.push_back(flexion);
    file.push_back(bend);
    worst = std::max(worst, std::abs(std::abs(flexion) - bend));
  }
  EXPECT_GT(mocap::testing::Correlation(ours, file), 0.99);
  EXPECT_LT(worst, 10.0);
}

TEST(vtkMocapJointAngles, PlugInGaitFlexionAgreesWithVicon)
{
  // PlugInC3D.c3d holds Vicon Plug-in-Gait's own angles as points (x = flexion, degrees)
  // beside the markers they came from. Ours use the lateral markers as knee and ankle centres
  // and no static-trial offsets, so the shape must agree closely, with an offset.
  MOCAP_CORPUS_FILE_OR_SKIP(path, "c3d.org/sample_09/PlugInC3D.c3d");
  mocap::testing::ReadTake<vtkMocapC3DReader> read(path);
  ASSERT_TRUE(read.Bind());
  vtkNew<vtkMocapJointAngles> angles;
  angles->SetInputData(read.Take);
  angles->Update();
  vtkTable* t = angles->GetOutput();
  const char* pairs[4][2] = { { "LKneeAngles", "LeftKnee.flexion" },
                              { "RKneeAngles", "RightKnee.flexion" },
                              { "LHipAngles", "LeftHip.flexion" },
                              { "RHipAngles", "RightHip.flexion" } };
  const double minimum[4] = { 0.99, 0.99, 0.98, 0.98 };
  for (int p = 0; p < 4; ++p)
  {
    const int vicon = read.View.JointIndex(pairs[p][0]);
    ASSERT_GE(vicon, 0) << pairs[p][0];
    std::vector<double> ours, theirs;
    for (vtkIdType f = 0; f < read.View.Frames(); ++f)
    {
      const double v = t->GetValueByName(f, pairs[p][1]).ToDouble();
      if (read.View.Valid(f, vicon) && std::isfinite(v))
      {
        ours.push_back(v);
        theirs.push_back(read.View.Position(f, vicon).x());
      }
    }
    ASSERT_GT(ours.size(), 100u) << pairs[p][1];
    double offset = 0;
    for (std::size_t i = 0; i < ours.size(); ++i)
    {
      offset += (ours[i] - theirs[i]) / static_cast<double>(ours.size());
    }
    const double r = mocap::testing::Correlation(ours, theirs);
    std::cout << pairs[p][1] << " vs Vicon " << pairs[p][0] << ": r = " << r
              << ", mean offset (ours - Vicon) = " << offset << " deg over " << ours.size()
              << " frames\n";
    EXPECT_GT(r, minimum[p]) << pairs[p][1];
  }
}

TEST(vtkMocapJointAngles, SensorRigFromSensorOrientations)
{
  // Eleven sensors in the sensor-rig convention (x to the subject's left, y up, z forward in the
  // reference pose: standing, arms out). Frame 0 is that pose; in frame 1 the left thigh (knee
  // sensor) swings forward 30 degrees and the left shank (foot sensor) 40 back from it, and
  // the right forearm (hand sensor) swings forward in the horizontal plane to point ahead.
  const char* names[] = { "waist",     "back",      "head",     "LeftElbow", "RightElbow",
                          "LeftHand",  "RightHand", "LeftKnee", "RightKnee", "LeftFoot",
                          "RightFoot" };
  const int J = 11;
  vtkNew<vtkPolyData> take;
  ASSERT_TRUE(vtkMocapTake::Initialize(take, 2, J, true));
  for (int j = 0; j < J; ++j)
  {
    vtkMocapTake::SetJoint(take, j, names[j], -1);
  }
  vtkMocapTake::SetFrameRate(take, 100.0);
  vtkMocapTake::SetUnits(take, "m");
  mocap::TakeView view;
  std::string error;
  ASSERT_TRUE(view.Bind(take, error)) << error;
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY();
  for (vtkIdType f = 0; f < 2; ++f)
  {
    for (int j = 0; j < J; ++j)
    {
      view.Position(f, j) = Eigen::Vector3d(0.1 * j, 1.0, 0.0);
      view.SetOrientation(f, j, Eigen::Quaterniond::Identity());
    }
  }
  view.SetOrientation(1, 7, Eigen::Quaterniond(About(X, -30)));  // LeftKnee: thigh forward
  view.SetOrientation(1, 9, Eigen::Quaterniond(About(X, 10)));   // LeftFoot: -30 + 40
  view.SetOrientation(1, 6, Eigen::Quaterniond(About(Y, 90)));   // RightHand: forearm ahead
  vtkNew<vtkMocapJointAngles> angles;
  angles->SetInputData(take);
  angles->Update();
  vtkTable* t = angles->GetOutput();
  ASSERT_EQ(t->GetNumberOfRows(), 2);
  for (const char* column : { "LeftHip.flexion", "LeftKnee.flexion", "RightElbow.flexion",
                              "LeftElbow.flexion", "RightKnee.flexion" })
  {
    EXPECT_NEAR(t->GetValueByName(0, column).ToDouble(), 0.0, 1e-9) << column;
  }
  EXPECT_NEAR(t->GetValueByName(1, "LeftHip.flexion").ToDouble(), 30.0, 1e-9);
  EXPECT_NEAR(t->GetValueByName(1, "LeftHip.abduction").ToDouble(), 0.0, 1e-9);
  EXPECT_NEAR(t->GetValueByName(1, "LeftKnee.flexion").ToDouble(), 40.0, 1e-9);
  EXPECT_NEAR(t->GetValueByName(1, "RightElbow.flexion").ToDouble(), 90.0, 1e-9);
  EXPECT_NEAR(t->GetValueByName(1, "RightKnee.flexion").ToDouble(), 0.0, 1e-9);
  // The T-pose is 90 degrees of shoulder abduction; no sensor turns with the foot: no ankle.
  EXPECT_NEAR(std::abs(t->GetValueByName(0, "LeftShoulder.abduction").ToDouble()), 90.0, 1e-6);
  EXPECT_TRUE(std::isnan(t->GetValueByName(1, "LeftAnkle.flexion").ToDouble()));
}
