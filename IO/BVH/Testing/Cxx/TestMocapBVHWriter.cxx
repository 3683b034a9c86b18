// vtkMocapBVHWriter: every corpus BVH read -> written -> read gives the same hierarchy, layout
// and joint angles to the precision written; edited takes are solved from their poses; the
// default layout for a take without one; the messages for what cannot be written.
#include "MocapTakeArrays.h"
#include "MocapTakeView.h"
#include "MocapTestSupport.h"
#include "vtkMocapBVHReader.h"
#include "vtkMocapBVHWriter.h"
#include "vtkMocapTake.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace
{
vtkSmartPointer<vtkPolyData> Read(const std::string& path)
{
  vtkNew<vtkMocapBVHReader> r;
  r->SetFileName(path.c_str());
  r->Update();
  auto t = vtkSmartPointer<vtkPolyData>::New();
  t->ShallowCopy(r->GetOutput());
  return t;
}

bool Write(vtkPolyData* take, const std::string& path)
{
  vtkNew<vtkMocapBVHWriter> w;
  w->SetFileName(path.c_str());
  w->SetInputData(take);
  return w->Write() == 1 && w->GetErrorCode() == vtkErrorCode::NoError;
}

double Angle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b)
{
  const Eigen::Quaterniond d = a.conjugate() * b;
  return 2.0 * std::atan2(d.vec().norm(), std::fabs(d.w()));
}

// Largest orientation angle (radians) and position distance between two takes' samples.
void Compare(vtkPolyData* a, vtkPolyData* b, double& angle, double& distance)
{
  mocap::TakeView x, y;
  std::string error;
  ASSERT_TRUE(x.Bind(a, error)) << error;
  ASSERT_TRUE(y.Bind(b, error)) << error;
  ASSERT_EQ(x.Frames(), y.Frames());
  ASSERT_EQ(x.Joints(), y.Joints());
  angle = distance = 0.0;
  for (vtkIdType f = 0; f < x.Frames(); ++f)
  {
    for (int j = 0; j < x.Joints(); ++j)
    {
      angle = std::max(angle, Angle(x.Orientation(f, j), y.Orientation(f, j)));
      distance = std::max(distance, (x.Position(f, j) - y.Position(f, j)).norm());
    }
  }
}

const char* CorpusBVH[] = { "assimp-BVH/01_01.bvh", "bvh-python/test_mocapbank.bvh",
                            "bvh_anim/test_simple.bvh", "bvhio/example.bvh" };
} // namespace

TEST(MocapBVHWriter, EveryCorpusFileReadsBackToTheSameAngles)
{
  for (const char* name : CorpusBVH)
  {
    MOCAP_CORPUS_FILE_OR_SKIP(path, name);
    auto in = Read(path);
    const std::string out = mocap::testing::TemporaryFile(
      std::string("written-") + std::filesystem::path(name).filename().string());
    ASSERT_TRUE(Write(in, out)) << name;
    auto back = Read(out);
    ASSERT_EQ(vtkMocapTake::GetNumberOfJoints(back), vtkMocapTake::GetNumberOfJoints(in));
    vtkFieldData* a = in->GetFieldData();
    vtkFieldData* b = back->GetFieldData();
    for (int j = 0; j < vtkMocapTake::GetNumberOfJoints(in); ++j)
    {
      EXPECT_EQ(vtkMocapTake::GetJointName(back, j), vtkMocapTake::GetJointName(in, j));
      EXPECT_EQ(vtkMocapTake::GetJointParent(back, j), vtkMocapTake::GetJointParent(in, j));
      auto* ca = vtkStringArray::SafeDownCast(a->GetAbstractArray("BVH:Channels"));
      auto* cb = vtkStringArray::SafeDownCast(b->GetAbstractArray("BVH:Channels"));
      EXPECT_EQ(cb->GetValue(j), ca->GetValue(j)) << name << " joint " << j;
      auto* oa = vtkDataArray::SafeDownCast(a->GetAbstractArray("BVH:Offsets"));
      auto* ob = vtkDataArray::SafeDownCast(b->GetAbstractArray("BVH:Offsets"));
      for (int k = 0; k < 3; ++k)
      {
        EXPECT_NEAR(ob->GetComponent(j, k), oa->GetComponent(j, k), 5e-7);
      }
    }
    EXPECT_EQ(vtkMocapTake::GetFieldString(b, "BVH:FrameTime"),
              vtkMocapTake::GetFieldString(a, "BVH:FrameTime"));
    // The motion rows: the same numbers to the 6 decimals written.
    auto* ma = vtkDataArray::SafeDownCast(a->GetAbstractArray("BVH:Motion"));
    auto* mb = vtkDataArray::SafeDownCast(b->GetAbstractArray("BVH:Motion"));
    ASSERT_EQ(ma->GetNumberOfTuples(), mb->GetNumberOfTuples()) << name;
    ASSERT_EQ(ma->GetNumberOfComponents(), mb->GetNumberOfComponents()) << name;
    double worst = 0.0;
    for (vtkIdType i = 0; i < ma->GetNumberOfValues(); ++i)
    {
      worst = std::max(
        worst,
        std::fabs(
          ma->GetComponent(i / ma->GetNumberOfComponents(), i % ma->GetNumberOfComponents()) -
          mb->GetComponent(i / mb->GetNumberOfComponents(), i % mb->GetNumberOfComponents())));
    }
    EXPECT_LE(worst, 5e-7) << name;
    double angle = 0, distance = 0;
    Compare(in, back, angle, distance);
    EXPECT_LT(angle, 1e-7) << name;
    EXPECT_LT(distance, 1e-4) << name;
  }
}

TEST(MocapBVHWriter, PositionChannelsOnEveryJointReadBackToTheSamePoses)
{
  // MotionBuilder and the Bandai Namco dataset put 6 channels on every joint, and the root has a
  // non-zero OFFSET: a position channel is the joint's whole local translation (it replaces
  // OFFSET, as the reader takes it), so the writer must not subtract OFFSET from it. Written
  // twice: with the original rows as hints, and solved from the poses alone.
  const std::string source = mocap::testing::WriteTemporaryFile("six-channels.bvh",
    "HIERARCHY\nROOT Hips\n{\n OFFSET 0 90 0\n"
    " CHANNELS 6 Xposition Yposition Zposition Yrotation Xrotation Zrotation\n"
    " JOINT Spine\n {\n  OFFSET 0 10 0\n"
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
    "  End Site\n  {\n   OFFSET 0 30 0\n  }\n }\n"
    " JOINT LeftUpLeg\n {\n  OFFSET 10 -5 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "  End Site\n  {\n   OFFSET 0 -40 0\n  }\n }\n}\n"
    "MOTION\nFrames: 2\nFrame Time: 0.0333333\n"
    "1 90 2 10 20 30 0 10 0 5 -5 15 45 10 -10\n"
    "2 91 3 11 21 31 0.5 10.5 0.25 6 -6 16 40 12 -11\n");
  auto in = Read(source);
  // Frame 0: the root at its channels (1, 90, 2), not OFFSET + channels (1, 180, 2).
  mocap::TakeView view;
  std::string error;
  ASSERT_TRUE(view.Bind(in, error)) << error;
  EXPECT_NEAR(view.Position(0, 0).y(), 90.0, 1e-12);
  for (const bool hints : { true, false })
  {
    auto take = Read(source);
    if (!hints)
    {
      take->GetFieldData()->RemoveArray("BVH:Motion");
    }
    const std::string out = mocap::testing::TemporaryFile(
      hints ? "six-channels-hinted.bvh" : "six-channels-solved.bvh");
    ASSERT_TRUE(Write(take, out));
    auto back = Read(out);
    double angle = 0, distance = 0;
    Compare(in, back, angle, distance);
    EXPECT_LT(angle, 1e-6) << (hints ? "hinted" : "solved");
    EXPECT_LT(distance, 1e-4) << (hints ? "hinted" : "solved");
  }
}

TEST(MocapBVHWriter, EditedPosesAreSolvedInEachJointsOwnOrder)
{
  // Poses that no original row gives: every joint turned a little about a skew axis, so the
  // writer must solve every channel (ZYX in 01_01, ZXY in test_mocapbank).
  for (const char* name : { "assimp-BVH/01_01.bvh", "bvh-python/test_mocapbank.bvh" })
  {
    MOCAP_CORPUS_FILE_OR_SKIP(path, name);
    auto in = Read(path);
    vtkNew<vtkPolyData> edited;
    edited->DeepCopy(in);
    mocap::TakeView v;
    std::string error;
    ASSERT_TRUE(v.Bind(edited, error));
    const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.05, Eigen::Vector3d(1, 2, 3).normalized()));
    for (vtkIdType f = 0; f < v.Frames(); ++f)
    {
      for (int j = 0; j < v.Joints(); ++j)
      {
        Eigen::Quaterniond q = (turn * v.Orientation(f, j)).normalized();
        v.SetOrientation(f, j, q);
        v.Position(f, j) = turn * Eigen::Vector3d(v.Position(f, j));
      }
    }
    const std::string out = mocap::testing::TemporaryFile("solved.bvh");
    ASSERT_TRUE(Write(edited, out));
    auto back = Read(out);
    double angle = 0, distance = 0;
    Compare(edited, back, angle, distance);
    EXPECT_LT(angle, 1e-6) << name; // 6 decimals of a degree are 1.7e-8 rad
    EXPECT_LT(distance, 1e-3) << name;
    // Angles follow the frame before: no channel jumps by a full turn between frames.
    auto* m = vtkDataArray::SafeDownCast(back->GetFieldData()->GetAbstractArray("BVH:Motion"));
    double step = 0.0;
    for (vtkIdType f = 1; f < m->GetNumberOfTuples(); ++f)
    {
      for (int c = 3; c < m->GetNumberOfComponents(); ++c)
      {
        step = std::max(step, std::fabs(m->GetComponent(f, c) - m->GetComponent(f - 1, c)));
      }
    }
    auto* original = vtkDataArray::SafeDownCast(in->GetFieldData()->GetAbstractArray("BVH:Motion"));
    double originalStep = 0.0;
    for (vtkIdType f = 1; f < original->GetNumberOfTuples(); ++f)
    {
      for (int c = 3; c < original->GetNumberOfComponents(); ++c)
      {
        originalStep = std::max(
          originalStep, std::fabs(original->GetComponent(f, c) - original->GetComponent(f - 1, c)));
      }
    }
    EXPECT_LT(step, originalStep + 20.0) << name;
  }
}

TEST(MocapBVHWriter, DefaultLayoutForATakeWithoutOne)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, "assimp-BVH/01_01.bvh");
  auto in = Read(path);
  vtkNew<vtkPolyData> plain;
  plain->DeepCopy(in);
  for (const char* name :
       { "BVH:Channels", "BVH:Offsets", "BVH:EndSite", "BVH:Motion", "BVH:FrameTime" })
  {
    plain->GetFieldData()->RemoveArray(name);
  }
  const std::string out = mocap::testing::TemporaryFile("default-layout.bvh");
  ASSERT_TRUE(Write(plain, out));
  auto back = Read(out);
  ASSERT_EQ(vtkMocapTake::GetNumberOfJoints(back), 38); // End Sites became leaf JOINTs
  auto* channels =
    vtkStringArray::SafeDownCast(back->GetFieldData()->GetAbstractArray("BVH:Channels"));
  EXPECT_EQ(channels->GetValue(0), "Xposition Yposition Zposition Zrotation Xrotation Yrotation");
  EXPECT_EQ(channels->GetValue(1), "Zrotation Xrotation Yrotation");
  EXPECT_EQ(vtkMocapTake::GetFrameRate(back), 120.0);
  double angle = 0, distance = 0;
  Compare(plain, back, angle, distance);
  EXPECT_LT(angle, 1e-6);
  EXPECT_LT(distance, 1e-4); // a BVH skeleton is rigid: frame 0's offsets hold everywhere
}

TEST(MocapBVHWriter, ZUpTakeIsTurnedToYUp)
{
  vtkNew<vtkPolyData> take;
  ASSERT_TRUE(vtkMocapTake::Initialize(take, 2, 2, true));
  vtkMocapTake::SetJoint(take, 0, "pelvis", -1);
  vtkMocapTake::SetJoint(take, 1, "head", 0);
  vtkMocapTake::SetFrameRate(take, 100);
  vtkMocapTake::SetUpAxis(take, "Z");
  for (vtkIdType f = 0; f < 2; ++f)
  {
    take->GetPoints()->SetPoint(2 * f, 1.0 + f, 2.0, 10.0);
    take->GetPoints()->SetPoint(2 * f + 1, 1.0 + f, 2.0, 15.0);
  }
  const std::string out = mocap::testing::TemporaryFile("z-up.bvh");
  ASSERT_TRUE(Write(take, out));
  auto back = Read(out);
  mocap::TakeView v;
  std::string error;
  ASSERT_TRUE(v.Bind(back, error)) << error;
  EXPECT_NEAR(v.Position(1, 0).x(), 2.0, 1e-9);
  EXPECT_NEAR(v.Position(1, 0).y(), 10.0, 1e-9); // height on Y
  EXPECT_NEAR(v.Position(1, 0).z(), -2.0, 1e-9);
  EXPECT_NEAR(v.Position(1, 1).y(), 15.0, 1e-9);
  EXPECT_EQ(vtkMocapTake::GetFrameRate(back), 100.0);
}

TEST(MocapBVHWriter, MarkerOnlyTakeIsRefusedAndNothingWritten)
{
  vtkNew<vtkPolyData> take;
  ASSERT_TRUE(vtkMocapTake::Initialize(take, 3, 2, false));
  vtkMocapTake::SetFrameRate(take, 100);
  const std::string out = mocap::testing::TemporaryFile("markers.bvh");
  std::filesystem::remove(out);
  mocap::testing::ExpectVTKMessages expect;
  vtkNew<vtkMocapBVHWriter> w;
  w->SetFileName(out.c_str());
  w->SetInputData(take);
  w->Write();
  EXPECT_NE(w->GetErrorCode(), vtkErrorCode::NoError);
  EXPECT_NE(expect.Text().find("no orientations"), std::string::npos) << expect.Text();
  EXPECT_NE(expect.Text().find(out), std::string::npos) << expect.Text();
  EXPECT_FALSE(std::filesystem::exists(out));
}
