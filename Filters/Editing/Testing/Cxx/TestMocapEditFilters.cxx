// The five edit filters in pipelines on corpus takes: their output, the information keys they
// publish before any data is read, their analog ports and their warnings.
#include "MocapTestSupport.h"
#include "vtkMocapBVHReader.h"
#include "vtkMocapC3DReader.h"
#include "vtkMocapConcatenateTakes.h"
#include "vtkMocapExtractFrames.h"
#include "vtkMocapInsertTake.h"
#include "vtkMocapRemoveFrames.h"
#include "vtkMocapResample.h"
#include "vtkMocapTake.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

namespace
{
// The take information keys of `a`'s output; false when its source does not publish them.
bool Keys(vtkAlgorithm* a, vtkIdType& frames, double& rate, double& start)
{
  a->UpdateInformation();
  int joints = 0;
  return vtkMocapTake::GetTakeInformation(a->GetOutputInformation(0), frames, joints, rate, start);
}

// A source of a synthetic take (F frames of 2 joints at 100 Hz from 0.5 s) that publishes the
// take keys in RequestInformation, as readers do: for the edit filters' information pass.
class KeyedSource : public vtkPolyDataAlgorithm
{
public:
  static KeyedSource* New();
  vtkTypeMacro(KeyedSource, vtkPolyDataAlgorithm);
  vtkIdType Frames = 300;
  int DataRequests = 0;

protected:
  KeyedSource() { this->SetNumberOfInputPorts(0); }
  int RequestInformation(vtkInformation*, vtkInformationVector**,
                         vtkInformationVector* out) override
  {
    vtkMocapTake::SetTakeInformation(out->GetInformationObject(0), this->Frames, 2, 100.0, 0.5);
    return 1;
  }
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    ++this->DataRequests;
    vtkPolyData* take = vtkPolyData::GetData(out);
    vtkMocapTake::Initialize(take, this->Frames, 2, true);
    vtkMocapTake::SetJoint(take, 0, "root", -1);
    vtkMocapTake::SetJoint(take, 1, "tip", 0);
    vtkMocapTake::SetFrameRate(take, 100.0);
    vtkMocapTake::SetStartTime(take, 0.5);
    for (vtkIdType f = 0; f < this->Frames; ++f)
    {
      take->GetPoints()->SetPoint(2 * f, 0.01 * f, 1.0, 0.0);
      take->GetPoints()->SetPoint(2 * f + 1, 0.01 * f, 2.0, 0.0);
    }
    return 1;
  }
};
vtkStandardNewMacro(KeyedSource);
} // namespace

TEST(MocapEditFilters, EachFilterPublishesItsFramesWithoutReadingTheSamples)
{
  vtkNew<KeyedSource> source;
  vtkNew<KeyedSource> clip;
  clip->Frames = 40;
  vtkIdType frames = 0;
  double rate = 0, start = 0;

  vtkNew<vtkMocapExtractFrames> extract;
  extract->SetInputConnection(source->GetOutputPort());
  extract->SetBegin(1.0);
  extract->SetEnd(2.0);
  extract->RangeInSecondsOn(); // 1 s..2 s of a take starting at 0.5 s: frames 50 to 150
  ASSERT_TRUE(Keys(extract, frames, rate, start));
  EXPECT_EQ(frames, 100);
  EXPECT_DOUBLE_EQ(start, 1.0);

  vtkNew<vtkMocapRemoveFrames> remove;
  remove->SetInputConnection(source->GetOutputPort());
  remove->SetBegin(0);
  remove->SetEnd(30);
  ASSERT_TRUE(Keys(remove, frames, rate, start));
  EXPECT_EQ(frames, 270);
  EXPECT_DOUBLE_EQ(start, 0.8); // the first frame kept keeps its time

  vtkNew<vtkMocapInsertTake> insert;
  insert->SetInputConnection(0, source->GetOutputPort());
  insert->SetClipConnection(clip->GetOutputPort());
  insert->SetAt(10);
  ASSERT_TRUE(Keys(insert, frames, rate, start));
  EXPECT_EQ(frames, 340);

  vtkNew<vtkMocapConcatenateTakes> join;
  join->SetInputConnection(0, source->GetOutputPort());
  join->SetSecondTakeConnection(clip->GetOutputPort());
  ASSERT_TRUE(Keys(join, frames, rate, start));
  EXPECT_EQ(frames, 340);

  vtkNew<vtkMocapResample> resample;
  resample->SetInputConnection(source->GetOutputPort());
  resample->SetFrameRate(250);
  ASSERT_TRUE(Keys(resample, frames, rate, start));
  EXPECT_EQ(frames, 299 * 5 / 2 + 1);
  EXPECT_EQ(rate, 250.0);
  EXPECT_EQ(source->DataRequests, 0);

  // And the data agree with the keys.
  resample->Update();
  EXPECT_EQ(vtkMocapTake::GetNumberOfFrames(resample->GetOutput()), 748);
  insert->Update();
  EXPECT_EQ(vtkMocapTake::GetNumberOfFrames(insert->GetOutput()), 340);
  remove->Update();
  EXPECT_DOUBLE_EQ(vtkMocapTake::GetStartTime(remove->GetOutput()), 0.8);
}

TEST(MocapEditFilters, RemoveThenResampleInAPipeline)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, "assimp-BVH/01_01.bvh");
  vtkNew<vtkMocapBVHReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkMocapRemoveFrames> cut;
  cut->SetInputConnection(reader->GetOutputPort());
  cut->SetBegin(1);
  cut->SetEnd(2); // seconds: frames 120 to 240
  cut->RangeInSecondsOn();
  vtkNew<vtkMocapResample> resample;
  resample->SetInputConnection(cut->GetOutputPort());
  resample->SetFrameRate(30);
  const vtkIdType frames = (2632 - 1) / 4 + 1;
  resample->Update();
  vtkPolyData* out = resample->GetOutput();
  EXPECT_EQ(vtkMocapTake::Validate(out), "");
  EXPECT_EQ(vtkMocapTake::GetNumberOfFrames(out), frames);
  EXPECT_EQ(vtkMocapTake::GetFrameRate(out), 30.0);
  auto* history = out->GetFieldData()->GetAbstractArray("History");
  ASSERT_TRUE(history);
  EXPECT_EQ(history->GetNumberOfValues(), 2);
}

TEST(MocapEditFilters, ExtractCarriesAnalogAndWarnsOfDroppedEvents)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, "c3d.org/sample_01/Eb015pr.c3d");
  vtkNew<vtkMocapC3DReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkMocapExtractFrames> extract;
  extract->SetInputConnection(0, reader->GetOutputPort(0));
  extract->SetAnalogInputConnection(reader->GetOutputPort(1));
  extract->SetBegin(5.0);
  extract->SetEnd(-1);
  extract->RangeInSecondsOn();
  {
    mocap::testing::ExpectVTKMessages expect;
    extract->Update();
    EXPECT_NE(expect.Text().find("RIC at 2.72"), std::string::npos) << expect.Text();
  }
  EXPECT_EQ(vtkMocapTake::GetNumberOfFrames(extract->GetOutput()), 200);
  EXPECT_EQ(extract->GetAnalogOutput()->GetNumberOfRows(), 800);
  EXPECT_DOUBLE_EQ(extract->GetAnalogOutput()->GetValue(0, 0).ToDouble(), 5.0);
  auto* events = vtkDataArray::SafeDownCast(
    extract->GetOutput()->GetFieldData()->GetAbstractArray("EventTimes"));
  ASSERT_TRUE(events);
  ASSERT_EQ(events->GetNumberOfTuples(), 2); // RHS 5.40 s and RTO 7.32 s stay
  EXPECT_NEAR(events->GetTuple1(0), 5.40, 1e-5);
}

TEST(MocapEditFilters, InsertAndConcatenate)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, "bvh-python/test_mocapbank.bvh");
  vtkNew<vtkMocapBVHReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkMocapExtractFrames> clip;
  clip->SetInputConnection(reader->GetOutputPort());
  clip->SetBegin(100);
  clip->SetEnd(160);
  vtkNew<vtkMocapInsertTake> insert;
  insert->SetInputConnection(0, reader->GetOutputPort());
  insert->SetClipConnection(clip->GetOutputPort());
  insert->SetAt(1.0);
  insert->AtInSecondsOn();
  insert->Update();
  EXPECT_EQ(vtkMocapTake::GetNumberOfFrames(insert->GetOutput()), 515);

  vtkNew<vtkMocapConcatenateTakes> join;
  join->SetInputConnection(0, reader->GetOutputPort());
  join->SetSecondTakeConnection(clip->GetOutputPort());
  join->AlignOff();
  join->SetBlendFrames(0);
  join->Update();
  vtkPolyData* out = join->GetOutput();
  ASSERT_EQ(vtkMocapTake::GetNumberOfFrames(out), 515);
  // Without alignment or blending the second take is appended as it is.
  double a[3], b[3];
  const int J = vtkMocapTake::GetNumberOfJoints(out);
  out->GetPoint(static_cast<vtkIdType>(455 + 7) * J + 3, a);
  reader->GetOutput()->GetPoint(static_cast<vtkIdType>(100 + 7) * J + 3, b);
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_EQ(a[k], b[k]);
  }

  // Different skeletons: an error naming joints, and no output.
  MOCAP_CORPUS_FILE_OR_SKIP(other, "bvhio/example.bvh");
  vtkNew<vtkMocapBVHReader> second;
  second->SetFileName(other.c_str());
  join->SetSecondTakeConnection(second->GetOutputPort());
  mocap::testing::ExpectVTKMessages expect;
  join->Update();
  EXPECT_NE(expect.Text().find("different joints"), std::string::npos) << expect.Text();
  EXPECT_EQ(join->GetOutput()->GetNumberOfPoints(), 0);
}
