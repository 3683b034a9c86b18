// vtkMocapTrajectories: paths of chosen joints in a window, split at gaps.
#include "MocapTakeArrays.h"
#include "MocapTestSupport.h"
#include "vtkMocapTake.h"
#include "vtkMocapTrajectories.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

namespace
{
// Two joints, 20 frames at 10 Hz from t = 0; joint j at frame f is at (f, j, 0). Joint 1
// ("LeftHand") is missing at frames 5-7 and 12.
vtkSmartPointer<vtkPolyData> GappyTake()
{
  auto take = vtkSmartPointer<vtkPolyData>::New();
  vtkMocapTake::Initialize(take, 20, 2, false);
  vtkMocapTake::SetJoint(take, 0, "Hips", -1);
  vtkMocapTake::SetJoint(take, 1, "LeftHand", 0);
  vtkMocapTake::SetFrameRate(take, 10.0);
  auto* valid =
    vtkUnsignedCharArray::SafeDownCast(take->GetPointData()->GetArray(mocap::arrays::Valid));
  for (vtkIdType f = 0; f < 20; ++f)
  {
    for (int j = 0; j < 2; ++j)
    {
      take->GetPoints()->SetPoint(f * 2 + j, static_cast<double>(f), j, 0.0);
    }
  }
  for (vtkIdType f : { 5, 6, 7, 12 })
  {
    valid->SetValue(f * 2 + 1, mocap::Missing);
  }
  return take;
}
} // namespace

TEST(Trajectories, SplitAtGaps)
{
  vtkNew<vtkMocapTrajectories> paths;
  paths->SetInputData(GappyTake());
  paths->SetJoints("LeftHand");
  paths->Update();
  vtkPolyData* out = paths->GetOutput();
  // Runs 0-4, 8-11, 13-19: 5 + 4 + 7 points in three polylines.
  EXPECT_EQ(out->GetNumberOfPoints(), 16);
  ASSERT_EQ(out->GetNumberOfLines(), 3);
  vtkNew<vtkIdList> ids;
  out->GetLines()->InitTraversal();
  out->GetLines()->GetNextCell(ids);
  EXPECT_EQ(ids->GetNumberOfIds(), 5);
  out->GetLines()->GetNextCell(ids);
  EXPECT_EQ(ids->GetNumberOfIds(), 4);
  double p[3];
  out->GetPoint(ids->GetId(0), p);
  EXPECT_DOUBLE_EQ(p[0], 8.0);
  EXPECT_DOUBLE_EQ(p[1], 1.0);
  EXPECT_DOUBLE_EQ(out->GetPointData()->GetArray("Time")->GetTuple1(ids->GetId(0)), 0.8);
  auto* names = vtkStringArray::SafeDownCast(out->GetCellData()->GetAbstractArray("JointName"));
  ASSERT_NE(names, nullptr);
  EXPECT_EQ(names->GetValue(2), "LeftHand");
}

TEST(Trajectories, TimeWindowAndAllJoints)
{
  vtkNew<vtkMocapTrajectories> paths;
  paths->SetInputData(GappyTake());
  paths->SetStartTime(0.3);
  paths->SetEndTime(0.6); // frames 3-6
  paths->Update();
  vtkPolyData* out = paths->GetOutput();
  // Hips: 3-6 (4 points); LeftHand: 3-4 (2 points); frames 5-6 missing.
  EXPECT_EQ(out->GetNumberOfPoints(), 6);
  EXPECT_EQ(out->GetNumberOfLines(), 2);
  EXPECT_EQ(out->GetCellData()->GetArray("JointIndex")->GetTuple1(1), 1);
}

TEST(Trajectories, AnIsolatedFrameIsAVertex)
{
  vtkNew<vtkMocapTrajectories> paths;
  paths->SetInputData(GappyTake());
  paths->SetJoints("LeftHand");
  paths->SetStartTime(1.1);
  paths->SetEndTime(1.2); // frame 11 present, 12 missing
  paths->Update();
  EXPECT_EQ(paths->GetOutput()->GetNumberOfVerts(), 1);
  EXPECT_EQ(paths->GetOutput()->GetNumberOfLines(), 0);
}

TEST(Trajectories, UnknownJointIsAnError)
{
  vtkNew<vtkMocapTrajectories> paths;
  paths->SetInputData(GappyTake());
  paths->SetJoints("Hips,Tail");
  mocap::testing::ExpectVTKMessages messages;
  paths->Update();
  EXPECT_EQ(paths->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_NE(messages.Text().find("no joint named 'Tail'"), std::string::npos) << messages.Text();
}
