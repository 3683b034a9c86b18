// Joint angles through the body model (MocapBodySegmentFrames): a hand-built body with known
// hip and knee flexion; a marker set the Plug-in-Gait marker route does not know (Helen Hayes,
// Walk1.c3d) getting its leg angles from vtkMocapJointAngles; and the body-model route on
// PlugInC3D.c3d against Vicon's own Plug-in-Gait knee and hip angles stored in the same file.
#include "MocapBody.h"
#include "MocapBodySegmentFrames.h"
#include "MocapJointAngles.h"
#include "MocapTakeView.h"
#include "MocapTestRead.h"
#include "MocapTestSupport.h"
#include "vtkMocapBodyJoints.h"
#include "vtkMocapC3DReader.h"
#include "vtkMocapJointAngles.h"
#include "vtkMocapTake.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <cmath>

namespace k = mocap::kinematics;
using mocap::body::Role;

namespace
{
constexpr double Deg = 3.14159265358979323846 / 180.0;

// One frame of the body's 15 roles: waist and back frames level (sensor x = world +X = the
// subject's left, y = +Y up, z = +Z forward), the right thigh flexed `hip` degrees forward and
// the right shank `knee` degrees behind it, both in the sagittal plane; the arms hang down.
vtkSmartPointer<vtkPolyData> BodyTake(double hip, double knee)
{
  auto take = vtkSmartPointer<vtkPolyData>::New();
  vtkMocapTake::Initialize(take, 1, mocap::body::RoleCount, true);
  vtkMocapTake::SetFrameRate(take, 100.0);
  for (int r = 0; r < mocap::body::RoleCount; ++r)
  {
    vtkMocapTake::SetJoint(take, r, mocap::body::RoleName(static_cast<Role>(r)),
                           mocap::body::RoleParent(static_cast<Role>(r)));
  }
  mocap::TakeView view;
  std::string error;
  EXPECT_TRUE(view.Bind(take, error)) << error;
  auto put = [&](Role r, const Eigen::Vector3d& p)
  {
    view.Position(0, static_cast<int>(r)) = p;
    view.Valid()[static_cast<int>(r)] = 1;
  };
  const Eigen::Vector3d rightHip(-0.1, 1.0, 0.0), leftHip(0.1, 1.0, 0.0);
  const Eigen::Vector3d thigh(0.0, -std::cos(hip * Deg), std::sin(hip * Deg));
  const double shankAngle = (hip - knee) * Deg;
  const Eigen::Vector3d shank(0.0, -std::cos(shankAngle), std::sin(shankAngle));
  put(Role::Waist, { 0.0, 1.05, 0.0 });
  put(Role::Back, { 0.0, 1.4, 0.0 });
  put(Role::Head, { 0.0, 1.7, 0.0 });
  put(Role::RightHip, rightHip);
  put(Role::LeftHip, leftHip);
  put(Role::RightKnee, rightHip + 0.4 * thigh);
  put(Role::RightFoot, rightHip + 0.4 * thigh + 0.4 * shank);
  put(Role::LeftKnee, leftHip + Eigen::Vector3d(0, -0.4, 0));
  put(Role::LeftFoot, leftHip + Eigen::Vector3d(0, -0.8, 0));
  put(Role::RightShoulder, { -0.2, 1.5, 0.0 });
  put(Role::LeftShoulder, { 0.2, 1.5, 0.0 });
  put(Role::RightElbow, { -0.2, 1.2, 0.0 });
  put(Role::LeftElbow, { 0.2, 1.2, 0.0 });
  put(Role::RightHand, { -0.2, 0.95, 0.0 });
  put(Role::LeftHand, { 0.2, 0.95, 0.0 });
  const double nan = std::nan("");
  for (int r = 0; r < mocap::body::RoleCount; ++r)
  {
    const bool framed = r == static_cast<int>(Role::Waist) || r == static_cast<int>(Role::Back);
    view.SetOrientation(0, r,
                        framed ? Eigen::Quaterniond::Identity()
                               : Eigen::Quaterniond(nan, nan, nan, nan));
  }
  return take;
}

k::Angles At(const std::vector<k::Angles>& angles, k::Joint joint)
{
  return angles[static_cast<std::size_t>(joint)];
}
} // namespace

TEST(MocapBodySegmentFrames, HandBuiltLegGivesItsFlexionAndNoRotation)
{
  for (const auto& pose : { std::pair<double, double>{ 30.0, 45.0 }, { -10.0, 5.0 }, { 0, 0 } })
  {
    auto take = BodyTake(pose.first, pose.second);
    mocap::TakeView view;
    std::string error;
    ASSERT_TRUE(view.Bind(take, error)) << error;
    k::SegmentFrames frames;
    k::SwingOnlySegments swingOnly;
    ASSERT_TRUE(k::BodySegmentFrames(view, frames, swingOnly, error)) << error;
    std::vector<k::Angles> angles = k::ComputeAngles(frames);
    k::ClearUndefinedRotations(swingOnly, frames.Frames, angles);
    EXPECT_NEAR(At(angles, k::Joint::RightHip).Flexion, pose.first, 1e-9);
    EXPECT_NEAR(At(angles, k::Joint::RightHip).Abduction, 0.0, 1e-9);
    EXPECT_NEAR(At(angles, k::Joint::RightKnee).Flexion, pose.second, 1e-9);
    EXPECT_NEAR(At(angles, k::Joint::LeftHip).Flexion, 0.0, 1e-9);
    EXPECT_NEAR(At(angles, k::Joint::LeftKnee).Flexion, 0.0, 1e-9);
    EXPECT_NEAR(At(angles, k::Joint::LeftElbow).Flexion, 0.0, 1e-9);
    EXPECT_TRUE(std::isnan(At(angles, k::Joint::RightKnee).Rotation));
    EXPECT_TRUE(std::isnan(At(angles, k::Joint::RightHip).Rotation));
    EXPECT_TRUE(std::isnan(At(angles, k::Joint::RightAnkle).Flexion)); // no foot segment
  }
}

TEST(MocapBodySegmentFrames, NotABodyTakeIsRefused)
{
  auto take = vtkSmartPointer<vtkPolyData>::New();
  vtkMocapTake::Initialize(take, 2, 3, true);
  vtkMocapTake::SetFrameRate(take, 100.0);
  mocap::TakeView view;
  std::string error;
  ASSERT_TRUE(view.Bind(take, error)) << error;
  k::SegmentFrames frames;
  k::SwingOnlySegments swingOnly;
  EXPECT_FALSE(k::BodySegmentFrames(view, frames, swingOnly, error));
  EXPECT_NE(error.find("body model"), std::string::npos) << error;
}

TEST(MocapBodySegmentFrames, HelenHayesWalkGetsLegAnglesOfAWalk)
{
  // Walk1.c3d (Motion Analysis, Helen Hayes markers: no PSIS, a sacrum marker V.SACRAL) is not
  // a set the Plug-in-Gait marker route reads: its angles come through the body model.
  MOCAP_CORPUS_FILE_OR_SKIP(path, "c3d.org/sample_00/Motion Analysis Corporation/Walk1.c3d");
  mocap::testing::ReadTake<vtkMocapC3DReader> read(path);
  ASSERT_TRUE(read.Bind());
  vtkNew<vtkMocapJointAngles> angles;
  angles->SetInputData(read.Take);
  angles->Update();
  vtkTable* t = angles->GetOutput();
  ASSERT_EQ(t->GetNumberOfRows(), read.View.Frames());
  for (const char* side : { "Left", "Right" })
  {
    double lo = 1e9, hi = -1e9;
    for (vtkIdType f = 0; f < t->GetNumberOfRows(); ++f)
    {
      const double v = t->GetValueByName(f, (std::string(side) + "Knee.flexion").c_str()).ToDouble();
      ASSERT_TRUE(std::isfinite(v)) << side << " knee, frame " << f;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      EXPECT_TRUE(std::isnan(
        t->GetValueByName(f, (std::string(side) + "Knee.rotation").c_str()).ToDouble()));
    }
    // A walk: the knee nearly straight at heel strike, 55-75 degrees in swing (Perry 1992).
    EXPECT_LT(lo, 10.0) << side;
    EXPECT_GT(hi, 55.0) << side;
    EXPECT_LT(hi, 80.0) << side;
  }
}

TEST(MocapBodySegmentFrames, PlugInGaitBodyRouteAgreesWithVicon)
{
  // The body-model route on PlugInC3D.c3d (its 18 markers; the file also holds Vicon's own
  // Plug-in-Gait angles as points, x = flexion): knee and hip flexion follow Vicon's in shape.
  MOCAP_CORPUS_FILE_OR_SKIP(path, "c3d.org/sample_09/PlugInC3D.c3d");
  mocap::testing::ReadTake<vtkMocapC3DReader> read(path);
  ASSERT_TRUE(read.Bind());
  vtkNew<vtkMocapBodyJoints> joints;
  joints->SetInputData(read.Take);
  {
    mocap::testing::ExpectVTKMessages expect; // the arm roles are missing: a warning says so
    joints->Update();
  }
  mocap::TakeView body;
  std::string error;
  ASSERT_TRUE(body.Bind(joints->GetOutput(), error)) << error;
  k::SegmentFrames frames;
  k::SwingOnlySegments swingOnly;
  ASSERT_TRUE(k::BodySegmentFrames(body, frames, swingOnly, error)) << error;
  const std::vector<k::Angles> angles = k::ComputeAngles(frames);
  const std::pair<const char*, k::Joint> pairs[] = { { "LKneeAngles", k::Joint::LeftKnee },
                                                    { "RKneeAngles", k::Joint::RightKnee },
                                                    { "LHipAngles", k::Joint::LeftHip },
                                                    { "RHipAngles", k::Joint::RightHip } };
  for (const auto& p : pairs)
  {
    const int vicon = read.View.JointIndex(p.first);
    ASSERT_GE(vicon, 0) << p.first;
    std::vector<double> ours, theirs;
    for (vtkIdType f = 0; f < read.View.Frames(); ++f)
    {
      const double v = angles[static_cast<std::size_t>(f * k::JointCount +
                                                       static_cast<int>(p.second))]
                         .Flexion;
      if (read.View.Valid(f, vicon) && std::isfinite(v))
      {
        ours.push_back(v);
        theirs.push_back(read.View.Position(f, vicon).x());
      }
    }
    ASSERT_GT(ours.size(), 100u) << p.first;
    double offset = 0;
    for (std::size_t i = 0; i < ours.size(); ++i)
    {
      offset += (ours[i] - theirs[i]) / static_cast<double>(ours.size());
    }
    const double r = mocap::testing::Correlation(ours, theirs);
    std::cout << k::JointName(p.second) << ".flexion (body model) vs Vicon " << p.first
              << ": r = " << r << ", mean offset " << offset << " deg over " << ours.size()
              << " frames\n";
    EXPECT_GT(r, 0.95) << p.first;
  }
}
