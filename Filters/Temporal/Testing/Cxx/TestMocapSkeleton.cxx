// vtkMocapSkeleton: the take at a time, its TIME_STEPS, and vtkTemporalInterpolator over it.
#include "MocapSkeletonKernels.h"
#include "MocapTakeArrays.h"
#include "MocapTestSupport.h"
#include "vtkMocapSkeleton.h"
#include "vtkMocapTake.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkPassThrough.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTemporalInterpolator.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

namespace
{
// A chain root -> LeftKnee -> LeftFoot plus RightHand on the root, 10 frames at 10 Hz from
// t = 1 s. Joint j at frame f is at (f, j, 0), so every value below can be checked by hand.
vtkSmartPointer<vtkPolyData> ChainTake()
{
  auto take = vtkSmartPointer<vtkPolyData>::New();
  vtkMocapTake::Initialize(take, 10, 4, true);
  vtkMocapTake::SetJoint(take, 0, "Hips", -1);
  vtkMocapTake::SetJoint(take, 1, "LeftKnee", 0);
  vtkMocapTake::SetJoint(take, 2, "LeftFoot", 1);
  vtkMocapTake::SetJoint(take, 3, "RightHand", 0);
  vtkMocapTake::SetFrameRate(take, 10.0);
  vtkMocapTake::SetStartTime(take, 1.0);
  for (vtkIdType f = 0; f < 10; ++f)
  {
    for (int j = 0; j < 4; ++j)
    {
      take->GetPoints()->SetPoint(f * 4 + j, static_cast<double>(f), j, 0.0);
    }
  }
  return take;
}

// A source that publishes the take information keys and counts its executions.
class KeyedSource : public vtkPolyDataAlgorithm
{
public:
  static KeyedSource* New();
  vtkTypeMacro(KeyedSource, vtkPolyDataAlgorithm);
  int Runs = 0;

protected:
  KeyedSource() { this->SetNumberOfInputPorts(0); }
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    vtkMocapTake::SetTakeInformation(out->GetInformationObject(0), 10, 4, 10.0, 1.0);
    return 1;
  }
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    ++this->Runs;
    vtkPolyData::GetData(out)->ShallowCopy(ChainTake());
    return 1;
  }
};
vtkStandardNewMacro(KeyedSource);

int CountExecutions(vtkAlgorithm* algorithm, int* counter)
{
  vtkNew<vtkCallbackCommand> cb;
  cb->SetClientData(counter);
  cb->SetCallback([](vtkObject*, unsigned long, void* data, void*) { ++*static_cast<int*>(data); });
  return static_cast<int>(algorithm->AddObserver(vtkCommand::StartEvent, cb));
}
} // namespace

TEST(SkeletonKernels, FrameAtTimeRoundsAndClamps)
{
  EXPECT_EQ(mocap::skeleton::FrameAtTime(1.0, 1.0, 10.0, 10), 0);
  EXPECT_EQ(mocap::skeleton::FrameAtTime(1.34, 1.0, 10.0, 10), 3);
  EXPECT_EQ(mocap::skeleton::FrameAtTime(1.36, 1.0, 10.0, 10), 4);
  EXPECT_EQ(mocap::skeleton::FrameAtTime(-5.0, 1.0, 10.0, 10), 0);
  EXPECT_EQ(mocap::skeleton::FrameAtTime(99.0, 1.0, 10.0, 10), 9);
  EXPECT_EQ(mocap::skeleton::FrameAtTime(1.5, 1.0, 0.0, 10), 0);
  const double times[] = { 0.0, 0.04, 0.5, 0.54 };
  EXPECT_EQ(mocap::skeleton::FrameAtTime(-1.0, times, 4), 0);
  EXPECT_EQ(mocap::skeleton::FrameAtTime(0.02, times, 4), 0); // a tie: the earlier frame
  EXPECT_EQ(mocap::skeleton::FrameAtTime(0.3, times, 4), 2);
  EXPECT_EQ(mocap::skeleton::FrameAtTime(0.52, times, 4), 2);
  EXPECT_EQ(mocap::skeleton::FrameAtTime(9.0, times, 4), 3);
  EXPECT_TRUE(mocap::skeleton::AreFrameTimes(times, 4));
  const double repeated[] = { 0.0, 0.04, 0.04 };
  EXPECT_FALSE(mocap::skeleton::AreFrameTimes(repeated, 3));
}

TEST(SkeletonKernels, SidesFromTheCorpusNamingConventions)
{
  using mocap::skeleton::JointSide;
  // BVH (CMU, MocapBank), C3D/TRC marker names (Vicon, Motion Analysis, OpenSim), Blender.
  for (const char* left : { "LeftUpLeg", "LHipJoint", "LThumb", "LFHD", "L_IAS", "L.ASIS",
         "Daphnee:LASI", "l_foot", "thigh.L", "femur_l", "boite:gauche_ext" })
  {
    EXPECT_EQ(JointSide(left), mocap::skeleton::Left) << left;
  }
  for (const char* right : { "RightHand", "RHipJoint", "RFT1", "R_IPS", "R.ASIS", "r_knee",
         "calcn_r", "boite:droite_int" })
  {
    EXPECT_EQ(JointSide(right), mocap::skeleton::Right) << right;
  }
  for (const char* centre : { "Hips", "Spine", "LowerBack", "Head", "Root", "V.Sacral", "THEA",
         "Chest2", "Neck1", "" })
  {
    EXPECT_EQ(JointSide(centre), mocap::skeleton::Centre) << centre;
  }
  EXPECT_TRUE(mocap::skeleton::IsHeadName("Head"));
  EXPECT_TRUE(mocap::skeleton::IsHeadName("Daphnee:HEAD_TOP"));
  EXPECT_FALSE(mocap::skeleton::IsHeadName("Forehead"));
}

TEST(SkeletonKernels, BonesAndRuns)
{
  const int parents[] = { -1, 0, 1, 0, 4, 99 };
  const auto bones = mocap::skeleton::Bones(parents, 6);
  ASSERT_EQ(bones.size(), 3u);
  EXPECT_EQ(bones[0], std::make_pair(0, 1));
  EXPECT_EQ(bones[2], std::make_pair(0, 3));
  // Joint 1 of 2 (stride 2): present at frames 0-1, missing at 2-3, present at 4.
  const std::uint8_t valid[] = { 1, 1, 1, 2, 1, 0, 1, 0, 1, 1 };
  const auto runs = mocap::skeleton::PresentRuns(valid + 1, 2, 0, 5);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0], std::make_pair(0LL, 1LL));
  EXPECT_EQ(runs[1], std::make_pair(4LL, 4LL));
}

TEST(Skeleton, PublishesTheFrameTimes)
{
  vtkNew<vtkMocapSkeleton> skeleton;
  skeleton->SetInputData(ChainTake());
  skeleton->UpdateInformation();
  vtkInformation* info = skeleton->GetOutputInformation(0);
  using SDDP = vtkStreamingDemandDrivenPipeline;
  ASSERT_TRUE(info->Has(SDDP::TIME_STEPS()));
  ASSERT_EQ(info->Length(SDDP::TIME_STEPS()), 10);
  const double* steps = info->Get(SDDP::TIME_STEPS());
  EXPECT_DOUBLE_EQ(steps[0], 1.0);
  EXPECT_DOUBLE_EQ(steps[3], 1.3);
  EXPECT_DOUBLE_EQ(steps[9], 1.9);
  const double* range = info->Get(SDDP::TIME_RANGE());
  EXPECT_DOUBLE_EQ(range[0], 1.0);
  EXPECT_DOUBLE_EQ(range[1], 1.9);
}

TEST(Skeleton, TimeStepsReadTheSourceOnce)
{
  vtkNew<KeyedSource> source;
  vtkNew<vtkMocapSkeleton> skeleton;
  skeleton->SetInputConnection(source->GetOutputPort());
  skeleton->UpdateInformation();
  vtkInformation* info = skeleton->GetOutputInformation(0);
  ASSERT_EQ(info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()), 10);
  EXPECT_DOUBLE_EQ(info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS())[9], 1.9);
  // The take's own frame times are only in its data: read once, never again for a new time.
  EXPECT_EQ(source->Runs, 1);
  skeleton->UpdateTimeStep(1.3);
  skeleton->UpdateTimeStep(1.8);
  EXPECT_EQ(source->Runs, 1);
  EXPECT_EQ(skeleton->GetLastFrame(), 8);
}

TEST(Skeleton, IrregularFrameTimesAreTheTimeSteps)
{
  // Rows that keep their own times (as std_walking2_markers.trc does): not 1.0 + f / 10.
  auto take = ChainTake();
  const double own[10] = { 0.0, 0.04, 0.08, 0.5, 0.54, 1.0, 2.0, 2.04, 4.0, 4.992 };
  vtkNew<vtkDoubleArray> times;
  times->SetName(mocap::arrays::FrameTimes);
  for (double t : own)
  {
    times->InsertNextValue(t);
  }
  take->GetFieldData()->AddArray(times);
  vtkNew<vtkPassThrough> upstream;
  upstream->SetInputDataObject(take);
  vtkNew<vtkMocapSkeleton> skeleton;
  skeleton->SetInputConnection(upstream->GetOutputPort());
  skeleton->UpdateInformation();
  vtkInformation* info = skeleton->GetOutputInformation(0);
  using SDDP = vtkStreamingDemandDrivenPipeline;
  ASSERT_EQ(info->Length(SDDP::TIME_STEPS()), 10);
  for (int f = 0; f < 10; ++f)
  {
    EXPECT_DOUBLE_EQ(info->Get(SDDP::TIME_STEPS())[f], own[f]) << f;
  }
  EXPECT_DOUBLE_EQ(info->Get(SDDP::TIME_RANGE())[0], 0.0);
  EXPECT_DOUBLE_EQ(info->Get(SDDP::TIME_RANGE())[1], 4.992);
  skeleton->UpdateTimeStep(1.4); // nearest own time: 1.0 (frame 5), not 1.0 + 4 / 10
  EXPECT_EQ(skeleton->GetLastFrame(), 5);
  EXPECT_DOUBLE_EQ(skeleton->GetOutput()->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()),
    1.0);
  double p[3];
  skeleton->GetOutput()->GetPoint(0, p);
  EXPECT_DOUBLE_EQ(p[0], 5.0);
  skeleton->UpdateTimeStep(4.5); // between 4.0 and 4.992: 4.992 is nearer
  EXPECT_EQ(skeleton->GetLastFrame(), 9);
  // Times that are not increasing are not frame times: the rate's times are used.
  times->SetValue(4, 0.3);
  times->Modified();
  skeleton->UpdateInformation();
  EXPECT_DOUBLE_EQ(info->Get(SDDP::TIME_STEPS())[4], 1.4);
}

TEST(Skeleton, TheTakeAtTheRequestedTime)
{
  vtkNew<vtkMocapSkeleton> skeleton;
  skeleton->SetInputData(ChainTake());
  skeleton->PointNamesOn();
  skeleton->UpdateTimeStep(1.52); // nearest frame: 5
  vtkPolyData* out = skeleton->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), 4);
  EXPECT_EQ(skeleton->GetLastFrame(), 5);
  double p[3];
  out->GetPoint(2, p);
  EXPECT_DOUBLE_EQ(p[0], 5.0);
  EXPECT_DOUBLE_EQ(p[1], 2.0);
  EXPECT_DOUBLE_EQ(out->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()), 1.5);
  EXPECT_DOUBLE_EQ(vtkMocapTake::GetFieldDouble(out->GetFieldData(), "Time", -1), 1.5);
  // Bones: Hips-LeftKnee, LeftKnee-LeftFoot, Hips-RightHand.
  ASSERT_EQ(out->GetNumberOfLines(), 3);
  vtkNew<vtkIdList> ids;
  out->GetLines()->InitTraversal();
  out->GetLines()->GetNextCell(ids);
  out->GetLines()->GetNextCell(ids);
  EXPECT_EQ(ids->GetId(0), 1);
  EXPECT_EQ(ids->GetId(1), 2);
  auto* side = vtkUnsignedCharArray::SafeDownCast(out->GetPointData()->GetArray("Side"));
  ASSERT_NE(side, nullptr);
  EXPECT_EQ(side->GetValue(0), mocap::skeleton::Centre);
  EXPECT_EQ(side->GetValue(1), mocap::skeleton::Left);
  EXPECT_EQ(side->GetValue(3), mocap::skeleton::Right);
  auto* names = vtkStringArray::SafeDownCast(out->GetPointData()->GetAbstractArray("JointName"));
  ASSERT_NE(names, nullptr);
  EXPECT_EQ(names->GetValue(3), "RightHand");
  vtkDataArray* q = out->GetPointData()->GetArray(mocap::arrays::Orientation);
  ASSERT_NE(q, nullptr);
  EXPECT_EQ(q->GetNumberOfComponents(), 4);
  EXPECT_DOUBLE_EQ(q->GetComponent(2, 0), 1.0); // identity: w = 1
}

TEST(Skeleton, MissingJointsDropTheirBonesUnlessKept)
{
  auto take = ChainTake();
  auto* valid =
    vtkUnsignedCharArray::SafeDownCast(take->GetPointData()->GetArray(mocap::arrays::Valid));
  valid->SetValue(5 * 4 + 1, mocap::Missing); // LeftKnee at frame 5
  valid->SetValue(5 * 4 + 3, mocap::Filled);  // RightHand at frame 5
  vtkNew<vtkMocapSkeleton> skeleton;
  skeleton->SetInputData(take);
  skeleton->UpdateTimeStep(1.5);
  EXPECT_EQ(skeleton->GetOutput()->GetNumberOfLines(), 1);
  auto* out = vtkUnsignedCharArray::SafeDownCast(
    skeleton->GetOutput()->GetPointData()->GetArray(mocap::arrays::Valid));
  EXPECT_EQ(out->GetValue(1), mocap::Missing);
  EXPECT_EQ(out->GetValue(3), mocap::Filled);
  skeleton->KeepMissingBonesOn();
  skeleton->UpdateTimeStep(1.5);
  EXPECT_EQ(skeleton->GetOutput()->GetNumberOfLines(), 3);
}

TEST(Skeleton, OnlyTheSkeletonReExecutesWhenTimeChanges)
{
  vtkNew<vtkPassThrough> upstream;
  upstream->SetInputDataObject(ChainTake());
  vtkNew<vtkMocapSkeleton> skeleton;
  skeleton->SetInputConnection(upstream->GetOutputPort());
  int upstreamRuns = 0, skeletonRuns = 0;
  CountExecutions(upstream, &upstreamRuns);
  CountExecutions(skeleton, &skeletonRuns);
  skeleton->UpdateInformation();
  ASSERT_EQ(skeleton->GetOutputInformation(0)->Length(
              vtkStreamingDemandDrivenPipeline::TIME_STEPS()),
    10);
  for (double t : { 1.0, 1.2, 1.7, 1.9 })
  {
    skeleton->UpdateTimeStep(t);
  }
  EXPECT_EQ(upstreamRuns, 1);
  EXPECT_EQ(skeletonRuns, 4);
  double p[3];
  skeleton->GetOutput()->GetPoint(0, p);
  EXPECT_DOUBLE_EQ(p[0], 9.0);
}

TEST(Skeleton, TemporalInterpolatorBetweenFrames)
{
  vtkNew<vtkMocapSkeleton> skeleton;
  skeleton->SetInputData(ChainTake()); // default settings: no string array in point data
  vtkNew<vtkTemporalInterpolator> interpolator;
  interpolator->SetInputConnection(skeleton->GetOutputPort());
  interpolator->UpdateTimeStep(1.425); // a quarter of the way from frame 4 to frame 5
  auto* out = vtkPolyData::SafeDownCast(interpolator->GetOutputDataObject(0));
  ASSERT_NE(out, nullptr);
  ASSERT_EQ(out->GetNumberOfPoints(), 4);
  double p[3];
  out->GetPoint(1, p);
  EXPECT_NEAR(p[0], 4.25, 1e-9);
  EXPECT_NEAR(p[1], 1.0, 1e-12);
  EXPECT_EQ(out->GetNumberOfLines(), 3);
  // The names stay reachable: JointIndex (interpolated between equal values) indexes the
  // skeleton's field data JointNames (the interpolator's output has no field data).
  vtkDataArray* index = out->GetPointData()->GetArray("JointIndex");
  ASSERT_NE(index, nullptr);
  auto* names = vtkStringArray::SafeDownCast(
    skeleton->GetOutput()->GetFieldData()->GetAbstractArray(mocap::arrays::JointNames));
  ASSERT_NE(names, nullptr);
  EXPECT_EQ(names->GetValue(static_cast<vtkIdType>(index->GetComponent(3, 0))), "RightHand");
  EXPECT_EQ(out->GetPointData()->GetAbstractArray("JointName"), nullptr);
}

TEST(Skeleton, RejectsAnInputThatIsNotATake)
{
  vtkNew<vtkPolyData> notATake;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  notATake->SetPoints(points);
  vtkNew<vtkMocapSkeleton> skeleton;
  skeleton->SetInputData(notATake);
  mocap::testing::ExpectVTKMessages messages;
  skeleton->Update();
  EXPECT_EQ(skeleton->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_NE(messages.Text().find("input is not a take"), std::string::npos) << messages.Text();
}
