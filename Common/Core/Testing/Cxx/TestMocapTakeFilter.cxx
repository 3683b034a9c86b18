#include "MocapTakeArrays.h"
#include "MocapTakeView.h"
#include "MocapTestSupport.h"
#include "vtkMocapTake.h"
#include "vtkMocapTakeFilter.h"

#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
// A source that publishes the take keys in RequestInformation and counts how often it made
// data: 4 frames of 2 joints at 50 Hz from 1.5 s, joint 1 missing at frame 2.
class TakeSource : public vtkPolyDataAlgorithm
{
public:
  static TakeSource* New();
  vtkTypeMacro(TakeSource, vtkPolyDataAlgorithm);
  int DataRequests = 0;

protected:
  TakeSource() { this->SetNumberOfInputPorts(0); }
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    vtkMocapTake::SetTakeInformation(out->GetInformationObject(0), 4, 2, 50.0, 1.5);
    return 1;
  }
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    ++this->DataRequests;
    vtkPolyData* take = vtkPolyData::GetData(out, 0);
    vtkMocapTake::Initialize(take, 4, 2, true);
    vtkMocapTake::SetJoint(take, 0, "root", -1);
    vtkMocapTake::SetJoint(take, 1, "child", 0);
    vtkMocapTake::SetFrameRate(take, 50.0);
    vtkMocapTake::SetStartTime(take, 1.5);
    for (vtkIdType i = 0; i < 8; ++i)
    {
      take->GetPoints()->SetPoint(i, i, 2.0 * i, 3.0 * i);
    }
    const double nan = std::nan("");
    take->GetPoints()->SetPoint(2 * 2 + 1, nan, nan, nan);
    auto* valid = vtkUnsignedCharArray::SafeDownCast(
      take->GetPointData()->GetArray(mocap::arrays::Valid));
    valid->SetValue(2 * 2 + 1, mocap::Missing);
    return 1;
  }
};
vtkStandardNewMacro(TakeSource);

// The smallest take filter: every missing sample is put at its previous frame's position and
// marked filled.
class HoldLastSample : public vtkMocapTakeFilter
{
public:
  static HoldLastSample* New();
  vtkTypeMacro(HoldLastSample, vtkMocapTakeFilter);

protected:
  int RequestTake(vtkPolyData* input, const mocap::TakeView&, vtkPolyData* output,
    vtkInformationVector**, vtkInformationVector*) override
  {
    vtkMocapTakeFilter::CopyForWriting(input, output);
    mocap::TakeView view;
    std::string error;
    if (!view.Bind(output, error))
    {
      vtkErrorMacro(<< error);
      return 0;
    }
    for (vtkIdType f = 1; f < view.Frames(); ++f)
    {
      for (int j = 0; j < view.Joints(); ++j)
      {
        if (view.Valid(f, j) == mocap::Missing)
        {
          view.Position(f, j) = view.Position(f - 1, j);
          view.Valid()[view.Index(f, j)] = mocap::Filled;
        }
      }
    }
    return 1;
  }
};
vtkStandardNewMacro(HoldLastSample);
} // namespace

TEST(TakeFilter, PassesTheTakeInformationOnWithoutReadingTheSamples)
{
  vtkNew<TakeSource> source;
  vtkNew<HoldLastSample> filter;
  filter->SetInputConnection(source->GetOutputPort());
  filter->UpdateInformation();
  EXPECT_EQ(source->DataRequests, 0);
  vtkIdType frames = 0;
  int joints = 0;
  double rate = 0.0;
  double start = 0.0;
  ASSERT_TRUE(vtkMocapTake::GetTakeInformation(
    filter->GetOutputInformation(0), frames, joints, rate, start));
  EXPECT_EQ(frames, 4);
  EXPECT_EQ(joints, 2);
  EXPECT_DOUBLE_EQ(rate, 50.0);
  EXPECT_DOUBLE_EQ(start, 1.5);
}

TEST(TakeFilter, WritesItsOwnCopyAndMarksWhatItMade)
{
  vtkNew<TakeSource> source;
  vtkNew<HoldLastSample> filter;
  filter->SetInputConnection(source->GetOutputPort());
  filter->Update();
  vtkPolyData* input = source->GetOutput();
  vtkPolyData* output = filter->GetOutput();
  ASSERT_EQ(vtkMocapTake::Validate(output), "");
  // joint 1 at frame 2 (point 5) now holds frame 1's position (point 3) and says it was filled
  double p[3];
  output->GetPoints()->GetPoint(5, p);
  EXPECT_DOUBLE_EQ(p[0], 3.0);
  EXPECT_DOUBLE_EQ(p[2], 9.0);
  EXPECT_EQ(output->GetPointData()->GetArray(mocap::arrays::Valid)->GetTuple1(5), 2.0);
  // the input is unchanged
  input->GetPoints()->GetPoint(5, p);
  EXPECT_TRUE(std::isnan(p[0]));
  EXPECT_EQ(input->GetPointData()->GetArray(mocap::arrays::Valid)->GetTuple1(5), 0.0);
  // what the filter did not write is shared, not copied
  EXPECT_EQ(output->GetFieldData()->GetAbstractArray(mocap::arrays::JointNames),
    input->GetFieldData()->GetAbstractArray(mocap::arrays::JointNames));
  EXPECT_NE(output->GetPointData()->GetArray(mocap::arrays::Orientation),
    input->GetPointData()->GetArray(mocap::arrays::Orientation));
}

TEST(TakeFilter, RefusesAnInputThatIsNotATake)
{
  vtkNew<vtkPolyData> notATake;
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(3);
  notATake->SetPoints(points);
  vtkNew<HoldLastSample> filter;
  filter->SetInputData(notATake);
  mocap::testing::ExpectVTKMessages messages;
  filter->Update();
  EXPECT_NE(messages.Text().find("input is not a take"), std::string::npos) << messages.Text();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
}
