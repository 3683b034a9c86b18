#include "MocapParallel.h"
#include "MocapTakeArrays.h"
#include "MocapTakeView.h"
#include "vtkMocapTake.h"

#include "vtkCellArray.h"
#include "vtkCleanPolyData.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
// Three frames of a chain root -> a -> b at 100 Hz.
vtkNew<vtkPolyData> MakeChain()
{
  vtkNew<vtkPolyData> take;
  EXPECT_TRUE(vtkMocapTake::Initialize(take, 3, 3, true));
  vtkMocapTake::SetJoint(take, 0, "root", -1);
  vtkMocapTake::SetJoint(take, 1, "a", 0);
  vtkMocapTake::SetJoint(take, 2, "b", 1);
  vtkMocapTake::SetFrameRate(take, 100.0);
  vtkMocapTake::SetStartTime(take, 0.5);
  for (vtkIdType i = 0; i < 9; ++i)
  {
    take->GetPoints()->SetPoint(i, i, 10.0 * i, 100.0 * i);
  }
  return take;
}
} // namespace

TEST(TakeView, BindsAndMapsTheTakeArrays)
{
  auto take = MakeChain();
  mocap::TakeView view;
  std::string error;
  ASSERT_TRUE(view.Bind(take, error)) << error;
  EXPECT_EQ(view.Frames(), 3);
  EXPECT_EQ(view.Joints(), 3);
  EXPECT_EQ(view.JointIndex("b"), 2);
  EXPECT_EQ(view.JointIndex("nope"), -1);
  EXPECT_EQ(view.Parents()[2], 1);
  EXPECT_DOUBLE_EQ(view.FrameTime(2), 0.52);
  // joint 1 at frame 2 is point 2*3+1 = 7
  EXPECT_DOUBLE_EQ(view.Position(2, 1).y(), 70.0);
  // the frame matrix is 3J x F: column 1 is frame 1, row 3*2+2 is joint 2's z
  EXPECT_DOUBLE_EQ(view.PositionsByFrame()(8, 1), 500.0);
  EXPECT_TRUE(view.HasOrientation());
  EXPECT_DOUBLE_EQ(view.Orientation(1, 1).w(), 1.0);
  // the view writes through to the take's array, in w, x, y, z order
  view.SetOrientation(1, 1, Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5));
  double wxyz[4];
  take->GetPointData()->GetArray(mocap::arrays::Orientation)->GetTuple(4, wxyz);
  EXPECT_DOUBLE_EQ(wxyz[0], 0.5);
  EXPECT_DOUBLE_EQ(wxyz[2], -0.5);
  EXPECT_EQ(vtkMocapTake::Validate(take), "");
  EXPECT_EQ(vtkMocapTake::GetNumberOfMissingSamples(take), 0);
}

TEST(TakeView, RejectsAPointCountThatIsNotFramesTimesJoints)
{
  auto take = MakeChain();
  take->GetPoints()->InsertNextPoint(0, 0, 0);
  take->GetPointData()->Initialize();
  EXPECT_EQ(vtkMocapTake::Validate(take),
    "take has 10 points, which is not frames x joints for 3 joints (a filter that rebuilds "
    "points, such as vtkCleanPolyData, breaks the frame-major layout)");
}

TEST(TakeView, RejectsACycleInTheHierarchy)
{
  auto take = MakeChain();
  vtkMocapTake::SetJoint(take, 0, "root", 2);
  EXPECT_EQ(vtkMocapTake::Validate(take),
    "joint 0 (root) is on a cycle of JointParents: the hierarchy must be a forest");
}

TEST(TakeView, RejectsAParentOutOfRange)
{
  auto take = MakeChain();
  vtkMocapTake::SetJoint(take, 1, "a", 7);
  EXPECT_EQ(vtkMocapTake::Validate(take),
    "joint 1 (a) has parent 7, which is not -1 or another joint in [0, 3)");
}

TEST(TakeView, RejectsAValidArrayOfTheWrongSize)
{
  auto take = MakeChain();
  auto* valid = vtkUnsignedCharArray::SafeDownCast(
    take->GetPointData()->GetAbstractArray(mocap::arrays::Valid));
  valid->SetNumberOfTuples(4);
  EXPECT_EQ(vtkMocapTake::Validate(take), "Valid array has 4 tuples, expected 9");
}

TEST(TakeView, RejectsAMissingFrameRate)
{
  vtkNew<vtkPolyData> take;
  ASSERT_TRUE(vtkMocapTake::Initialize(take, 2, 1, false));
  EXPECT_EQ(vtkMocapTake::Validate(take), "take FrameRate is 0; it must be a positive number");
  EXPECT_EQ(vtkMocapTake::Validate(nullptr), "no take (null vtkPolyData)");
}

TEST(TakeView, NoticesWhenACleanFilterBrokeTheLayout)
{
  // Points 0 and 1 coincide: vtkCleanPolyData merges them and the take no longer holds F*J points.
  vtkNew<vtkPolyData> take;
  ASSERT_TRUE(vtkMocapTake::Initialize(take, 2, 2, false));
  vtkMocapTake::SetFrameRate(take, 30.0);
  take->GetPoints()->SetPoint(2, 2, 2, 2);
  take->GetPoints()->SetPoint(3, 1, 1, 1);
  vtkNew<vtkCellArray> vertices; // cells keep vtkCleanPolyData from dropping unused points
  for (vtkIdType i = 0; i < 4; ++i)
  {
    vertices->InsertNextCell(1, &i);
  }
  take->SetVerts(vertices);
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputData(take);
  clean->PointMergingOn();
  clean->Update();
  EXPECT_NE(vtkMocapTake::Validate(clean->GetOutput()).find("not frames x joints"),
    std::string::npos);
}

TEST(TakeView, CountsMissingSamples)
{
  auto take = MakeChain();
  auto* valid = vtkUnsignedCharArray::SafeDownCast(
    take->GetPointData()->GetAbstractArray(mocap::arrays::Valid));
  valid->SetValue(4, mocap::Missing);
  valid->SetValue(5, mocap::Missing);
  valid->SetValue(6, mocap::Filled);
  EXPECT_EQ(vtkMocapTake::GetNumberOfMissingSamples(take), 2);
}

TEST(Take, LengthUnits)
{
  EXPECT_EQ(vtkMocapTake::MillimetresPerUnit("mm"), 1.0);
  EXPECT_EQ(vtkMocapTake::MillimetresPerUnit("cm"), 10.0);
  // case-exact: "CM", "M" and "Mm" (megametres) are not known
  EXPECT_EQ(vtkMocapTake::MillimetresPerUnit("CM"), 0.0);
  EXPECT_EQ(vtkMocapTake::MillimetresPerUnit("M"), 0.0);
  EXPECT_EQ(vtkMocapTake::MillimetresPerUnit("Mm"), 0.0);
  EXPECT_EQ(vtkMocapTake::MillimetresPerUnit("metres"), 1000.0);
  EXPECT_EQ(vtkMocapTake::MillimetresPerUnit("in"), 25.4);
  EXPECT_EQ(vtkMocapTake::MillimetresPerUnit("feet"), 304.8);
  EXPECT_EQ(vtkMocapTake::MillimetresPerUnit(""), 0.0);
  EXPECT_EQ(vtkMocapTake::MillimetresPerUnit("furlong"), 0.0);
}

TEST(Take, ConvertLengthUnits)
{
  auto take = MakeChain();
  vtkMocapTake::SetUnits(take, "cm");
  take->GetPoints()->SetPoint(1, 1.5, std::nan(""), -2.0);
  EXPECT_TRUE(vtkMocapTake::ConvertLengthUnits(take, "mm"));
  double p[3];
  take->GetPoints()->GetPoint(1, p);
  EXPECT_EQ(p[0], 15.0);
  EXPECT_TRUE(std::isnan(p[1]));
  EXPECT_EQ(p[2], -20.0);
  EXPECT_EQ(vtkMocapTake::GetUnits(take), "mm");
  vtkMocapTake::SetUnits(take, "");
  EXPECT_FALSE(vtkMocapTake::ConvertLengthUnits(take, "m")); // unknown source unit
  take->GetPoints()->GetPoint(1, p);
  EXPECT_EQ(p[0], 15.0);
}

TEST(Parallel, RangesCoverEveryItemOnce)
{
  for (const std::size_t count : { std::size_t(0), std::size_t(1), std::size_t(7),
         std::size_t(1000) })
  {
    for (const int threads : { 1, 2, 3, 16 })
    {
      std::vector<int> seen(count, 0);
      std::vector<int> ranges(16, 0);
      mocap::ParallelRanges(count, threads, [&](int range, std::size_t begin, std::size_t end) {
        ranges[range]++;
        for (std::size_t i = begin; i < end; ++i)
        {
          seen[i]++;
        }
      });
      EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), static_cast<long>(count));
      for (int r = 0; r < 16; ++r)
      {
        EXPECT_LE(ranges[r], 1); // each range index is used at most once
      }
    }
  }
  EXPECT_GE(mocap::DefaultThreads(), 1);
}
