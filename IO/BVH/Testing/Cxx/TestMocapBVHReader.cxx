#include "MocapTakeArrays.h"
#include "MocapTakeView.h"
#include "MocapTestRead.h"
#include "MocapTestSupport.h"
#include "vtkMocapBVHReader.h"
#include "vtkMocapTake.h"

#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace
{
using mocap::testing::ExpectVTKMessages;
using mocap::testing::WriteTemporaryFile;

struct Read
{
  vtkNew<vtkMocapBVHReader> Reader;
  mocap::TakeView View;
  vtkPolyData* Take = nullptr;
};

// Reads `path` and binds a view, failing the test on any error.
void ReadOrFail(Read& r, const std::string& path)
{
  r.Reader->SetFileName(path.c_str());
  r.Reader->Update();
  r.Take = r.Reader->GetOutput();
  std::string error;
  ASSERT_TRUE(r.View.Bind(r.Take, error)) << error;
}

// Reads `path`, which must fail; returns the VTK messages.
std::string ReadMustFail(const std::string& path)
{
  return mocap::testing::ExpectRejected<vtkMocapBVHReader>(path).Messages;
}

Eigen::Matrix3d Rx(double d)
{
  return Eigen::AngleAxisd(d * M_PI / 180, Eigen::Vector3d::UnitX()).toRotationMatrix();
}
Eigen::Matrix3d Ry(double d)
{
  return Eigen::AngleAxisd(d * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
}
Eigen::Matrix3d Rz(double d)
{
  return Eigen::AngleAxisd(d * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// The local rotation of joint j: inverse(parent global) * global.
Eigen::Quaterniond Local(const mocap::TakeView& v, vtkIdType f, int j)
{
  const int p = v.Parents()[j];
  return p < 0 ? v.Orientation(f, j) : v.Orientation(f, p).conjugate() * v.Orientation(f, j);
}

void ExpectSameRotation(const Eigen::Quaterniond& q, double w, double x, double y, double z,
                        double tolerance)
{
  // q and -q are the same rotation
  const double sign = q.w() * w + q.x() * x + q.y() * y + q.z() * z < 0 ? -1.0 : 1.0;
  EXPECT_NEAR(sign * q.w(), w, tolerance);
  EXPECT_NEAR(sign * q.x(), x, tolerance);
  EXPECT_NEAR(sign * q.y(), y, tolerance);
  EXPECT_NEAR(sign * q.z(), z, tolerance);
}

const char* const TwoJoints = "HIERARCHY\n"
                              "ROOT Hip\n"
                              "{\n"
                              "  OFFSET 0 0 0\n"
                              "  CHANNELS 6 Xposition Yposition Zposition Yrotation Xrotation "
                              "Zrotation\n"
                              "  JOINT Knee\n"
                              "  {\n"
                              "    OFFSET 10 0 0\n"
                              "    CHANNELS 3 Xrotation Yrotation Zrotation\n"
                              "    End Site\n"
                              "    {\n"
                              "      OFFSET 0 -5 0\n"
                              "    }\n"
                              "  }\n"
                              "}\n"
                              "MOTION\n"
                              "Frames: 2\n"
                              "Frame Time: .0083333\n"
                              "1 2 3 90 0 0 0 0 0\n"
                              "1 2 3 90 0 0 0 0 90\n";
} // namespace

TEST(BVHReader, TwoJointsWorkedOutByHand)
{
  Read r;
  ReadOrFail(r, WriteTemporaryFile("two.bvh", TwoJoints));
  ASSERT_EQ(r.View.Joints(), 3);
  EXPECT_EQ(r.View.JointNames()[2], "Knee_End");
  EXPECT_EQ(r.View.Parents()[2], 1);
  EXPECT_EQ(r.View.Frames(), 2);
  EXPECT_DOUBLE_EQ(r.View.FrameRate(), 120.0); // ".0083333" is 1/120 to 7 decimals
  // Frame 0: the hip turned 90 degrees about y, so its +x offset of 10 points along -z.
  EXPECT_TRUE(r.View.Position(0, 0).isApprox(Eigen::Vector3d(1, 2, 3)));
  EXPECT_NEAR((r.View.Position(0, 1) - Eigen::Vector3d(1, 2, -7)).norm(), 0, 1e-12);
  // The End Site hangs 5 below the knee, and y is not turned by a y rotation.
  EXPECT_NEAR((r.View.Position(0, 2) - Eigen::Vector3d(1, -3, -7)).norm(), 0, 1e-12);
  // Frame 1: the knee also turns 90 about its z: (0,-5,0) -> Rz(90) -> (5,0,0) -> Ry(90) ->
  // (0,0,-5), so the end site is at (1, 2, -12).
  EXPECT_NEAR((r.View.Position(1, 2) - Eigen::Vector3d(1, 2, -12)).norm(), 0, 1e-12);
  // The End Site carries its parent's rotation.
  ExpectSameRotation(r.View.Orientation(1, 2), r.View.Orientation(1, 1).w(),
                     r.View.Orientation(1, 1).x(), r.View.Orientation(1, 1).y(),
                     r.View.Orientation(1, 1).z(), 1e-15);
  const Eigen::Quaterniond knee(Ry(90) * Rz(90));
  ExpectSameRotation(r.View.Orientation(1, 1), knee.w(), knee.x(), knee.y(), knee.z(), 1e-12);
}

TEST(BVHReader, ChannelOrderDiffersBetweenJoints)
{
  // Root ZYX, child XZY in one file, as CMU conversions do.
  const std::string text = "HIERARCHY\r\nROOT A\r\n{\r\n\tOFFSET 0 0 0\r\n"
                           "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation "
                           "Xrotation\r\n\tJOINT B\n\t{\n\t\tOFFSET 0 1 0\n"
                           "\t\tCHANNELS 3 Xrotation Zrotation Yrotation\n"
                           "\t\tJOINT C\n\t\t{\n\t\t\tOFFSET 0 1 0\n\t\t\tCHANNELS 0\n"
                           "\t\t}\n\t}\n}\n\nMOTION\nFrames:\t1\nFrame Time:\t0.01\n\n"
                           "0 0 0 10 20 30 40 50 60\n\n";
  Read r;
  ReadOrFail(r, WriteTemporaryFile("orders.bvh", text));
  const Eigen::Matrix3d a = Rz(10) * Ry(20) * Rx(30);
  const Eigen::Matrix3d b = a * Rx(40) * Rz(50) * Ry(60);
  const Eigen::Vector3d c = a * Eigen::Vector3d(0, 1, 0) + b * Eigen::Vector3d(0, 1, 0);
  EXPECT_NEAR((r.View.Position(0, 2) - c).norm(), 0, 1e-12);
  const Eigen::Quaterniond qb(b);
  ExpectSameRotation(r.View.Orientation(0, 1), qb.w(), qb.x(), qb.y(), qb.z(), 1e-12);
  EXPECT_DOUBLE_EQ(r.View.FrameRate(), 100.0);
}

TEST(BVHReader, SeveralRoots)
{
  const std::string text = "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition "
                           "Zposition\n}\nROOT B\n{\nOFFSET 5 0 0\nCHANNELS 3 Xposition "
                           "Yposition Zposition\n}\nMOTION\nFrames: 1\nFrame Time: 0.5\n"
                           "1 2 3 4 5 6\n";
  Read r;
  ReadOrFail(r, WriteTemporaryFile("roots.bvh", text));
  ASSERT_EQ(r.View.Joints(), 2);
  EXPECT_EQ(r.View.Parents()[1], -1);
  // B's position channels replace its OFFSET (5, 0, 0), as on every joint (TakeModel.md)
  EXPECT_TRUE(r.View.Position(0, 1).isApprox(Eigen::Vector3d(4, 5, 6)));
  EXPECT_DOUBLE_EQ(r.View.FrameRate(), 2.0);
}

TEST(BVHReader, FrameCountThatDisagreesIsAWarningAndTheRowsAreRead)
{
  std::string text = TwoJoints;
  text.replace(text.find("Frames: 2"), 9, "Frames: 99999999999");
  ExpectVTKMessages expect;
  Read r;
  ReadOrFail(r, WriteTemporaryFile("frames.bvh", text));
  EXPECT_EQ(r.View.Frames(), 2);
  EXPECT_NE(expect.Text().find("'Frames: 99999999999' but 2 motion rows follow"), std::string::npos)
    << expect.Text();
}

TEST(BVHReader, ConvertsUnits)
{
  Read r;
  r.Reader->SetFileUnits("cm");
  r.Reader->SetOutputUnits("mm");
  ReadOrFail(r, WriteTemporaryFile("units.bvh", TwoJoints));
  EXPECT_NEAR((r.View.Position(0, 1) - Eigen::Vector3d(10, 20, -70)).norm(), 0, 1e-12);
  EXPECT_EQ(vtkMocapTake::GetUnits(r.Take), "mm");

  vtkNew<vtkMocapBVHReader> unknown;
  unknown->SetOutputUnits("m");
  unknown->SetFileName(WriteTemporaryFile("units2.bvh", TwoJoints).c_str());
  ExpectVTKMessages expect;
  unknown->Update();
  EXPECT_NE(expect.Text().find("set FileUnits"), std::string::npos) << expect.Text();
}

TEST(BVHReader, BvhAnimTestSimple)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, "bvh_anim/test_simple.bvh");
  Read r;
  ReadOrFail(r, path);
  // bvh_anim: Base (6 channels ZXY), End (offset 0 0 15, 3 channels), End Site 0 0 30
  ASSERT_EQ(r.View.Joints(), 3);
  EXPECT_EQ(r.View.JointNames()[0], "Base");
  EXPECT_EQ(r.View.JointNames()[1], "End");
  EXPECT_EQ(r.View.JointNames()[2], "End_End");
  auto* channels =
    vtkStringArray::SafeDownCast(r.Take->GetFieldData()->GetAbstractArray("BVH:Channels"));
  EXPECT_EQ(channels->GetValue(0), "Xposition Yposition Zposition Zrotation Xrotation Yrotation");
  EXPECT_EQ(channels->GetValue(1), "Zrotation Xrotation Yrotation");
  auto* offsets = vtkDoubleArray::SafeDownCast(r.Take->GetFieldData()->GetArray("BVH:Offsets"));
  EXPECT_EQ(offsets->GetComponent(2, 2), 30.0);
  auto* motion = vtkDoubleArray::SafeDownCast(r.Take->GetFieldData()->GetArray("BVH:Motion"));
  ASSERT_EQ(motion->GetNumberOfTuples(), 2);
  for (int c = 0; c < 9; ++c)
  {
    EXPECT_EQ(motion->GetComponent(0, c), 0.0);
    EXPECT_EQ(motion->GetComponent(1, c), 1.0);
  }
  EXPECT_DOUBLE_EQ(r.View.FrameRate(), 30.0); // 0.033333333 is 1/30 to 9 decimals
  // Frame 0 is the rest pose: End at (0,0,15), its End Site at (0,0,45).
  EXPECT_TRUE(r.View.Position(0, 2).isApprox(Eigen::Vector3d(0, 0, 45)));
  // Frame 1, by hand: every rotation 1 degree in Z, X, Y order, root at (1,1,1).
  const Eigen::Matrix3d local = Rz(1) * Rx(1) * Ry(1);
  const Eigen::Vector3d end = Eigen::Vector3d(1, 1, 1) + local * Eigen::Vector3d(0, 0, 15);
  const Eigen::Vector3d site = end + local * local * Eigen::Vector3d(0, 0, 30);
  EXPECT_NEAR((r.View.Position(1, 1) - end).norm(), 0, 1e-12);
  EXPECT_NEAR((r.View.Position(1, 2) - site).norm(), 0, 1e-12);
}

TEST(BVHReader, BvhioExampleQuaternions)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, "bvhio/example.bvh");
  Read r;
  ReadOrFail(r, path);
  const char* order[] = { "Hips",        "Chest",       "Neck",      "Head",        "LeftCollar",
                          "LeftUpArm",   "LeftLowArm",  "LeftHand",  "RightCollar", "RightUpArm",
                          "RightLowArm", "RightHand",   "LeftUpLeg", "LeftLowLeg",  "LeftFoot",
                          "RightUpLeg",  "RightLowLeg", "RightFoot" };
  int k = 0;
  for (int j = 0; j < r.View.Joints(); ++j)
  {
    if (r.View.JointNames()[j].size() > 4 &&
        r.View.JointNames()[j].compare(r.View.JointNames()[j].size() - 4, 4, "_End") == 0)
    {
      continue;
    }
    ASSERT_LT(k, 18);
    EXPECT_EQ(r.View.JointNames()[j], order[k++]);
  }
  EXPECT_EQ(k, 18);
  EXPECT_EQ(r.View.Joints(), 23); // 18 joints and 5 End Sites
  EXPECT_EQ(r.View.Frames(), 2);
  EXPECT_DOUBLE_EQ(r.View.FrameRate(), 30.0);
  EXPECT_TRUE(r.View.Position(0, 0).isApprox(Eigen::Vector3d(8.03, 35.01, 88.36)));
  EXPECT_TRUE(r.View.Position(1, 0).isApprox(Eigen::Vector3d(7.81, 35.1, 86.47)));
  auto* offsets = vtkDoubleArray::SafeDownCast(r.Take->GetFieldData()->GetArray("BVH:Offsets"));
  const int leftCollar = r.View.JointIndex("LeftCollar");
  EXPECT_EQ(offsets->GetComponent(leftCollar, 0), 1.12);
  EXPECT_EQ(offsets->GetComponent(leftCollar, 1), 16.23);
  EXPECT_EQ(offsets->GetComponent(leftCollar, 2), 1.87);

  // bvhio's local keyframe rotations (w, x, y, z), tolerance 1e-5 as in its tests.
  struct Expected
  {
    const char* Joint;
    int Frame;
    double W, X, Y, Z;
  };
  const Expected table[] = {
    { "Hips", 0, 0.131166, -0.0117277, -0.982546, -0.131386 },
    { "Hips", 1, 0.108987, -0.0197806, -0.987099, -0.115613 },
    { "Chest", 0, 0.919631, 0.357174, -0.160325, 0.0316445 },
    { "Chest", 1, 0.916321, 0.373837, -0.140206, 0.0307345 },
    { "Neck", 0, 0.925643, 0.372106, 0.0256287, 0.0637533 },
    { "Head", 0, 0.933054, -0.351756, 0.0585907, -0.0473785 },
    { "LeftCollar", 0, 0.992182, -0.00781711, 0.0886372, 0.0875027 },
    { "LeftUpArm", 0, 0.639614, -0.120021, -0.165798, 0.740945 },
    { "LeftLowArm", 0, 0.694325, -0.714836, -0.0378194, -0.0741041 },
    { "RightUpArm", 0, 0.517563, -0.581909, -0.519682, -0.351341 },
    { "LeftUpLeg", 0, 0.971953, 0.202143, -0.024446, 0.117674 },
    { "RightLowLeg", 0, 0.883393, 0.4543, -0.109673, 0.0346498 },
  };
  for (const auto& e : table)
  {
    SCOPED_TRACE(std::string(e.Joint) + " frame " + std::to_string(e.Frame));
    const int j = r.View.JointIndex(e.Joint);
    ASSERT_GE(j, 0);
    ExpectSameRotation(Local(r.View, e.Frame, j), e.W, e.X, e.Y, e.Z, 1e-5);
  }
}

TEST(BVHReader, BvhPythonMocapBank)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, "bvh-python/test_mocapbank.bvh"); // CRLF
  Read r;
  ReadOrFail(r, path);
  EXPECT_EQ(r.View.Frames(), 455);
  EXPECT_NEAR(1.0 / r.View.FrameRate(), 0.033333, 1e-6);
  // bvh-python counts ROOT + 18 JOINTs; index 17 (ROOT = 0) is RightKnee.
  std::vector<std::string> joints;
  auto* endSite = vtkDataArray::SafeDownCast(r.Take->GetFieldData()->GetArray("BVH:EndSite"));
  for (int j = 0; j < r.View.Joints(); ++j)
  {
    if (endSite->GetTuple1(j) == 0)
    {
      joints.push_back(r.View.JointNames()[j]);
    }
  }
  ASSERT_EQ(joints.size(), 19u);
  EXPECT_EQ(joints[17], "RightKnee");
  EXPECT_EQ(r.View.Parents()[r.View.JointIndex("Chest")], r.View.JointIndex("Hips"));
  EXPECT_EQ(r.View.Parents()[r.View.JointIndex("LeftShoulder")], r.View.JointIndex("LeftCollar"));
  auto* offsets = vtkDoubleArray::SafeDownCast(r.Take->GetFieldData()->GetArray("BVH:Offsets"));
  const int elbow = r.View.JointIndex("RightElbow");
  EXPECT_EQ(offsets->GetComponent(elbow, 0), -2.6865);
  EXPECT_EQ(offsets->GetComponent(elbow, 1), -25.0857);
  EXPECT_EQ(offsets->GetComponent(elbow, 2), 1.2959);
  auto* channels =
    vtkStringArray::SafeDownCast(r.Take->GetFieldData()->GetAbstractArray("BVH:Channels"));
  EXPECT_EQ(channels->GetValue(r.View.JointIndex("LeftElbow")), "Zrotation Xrotation Yrotation");
  // Motion values: Hips channels are Xposition Yposition Zposition Zrotation Xrotation
  // Yrotation, so Hips Xrotation is column 4 and Xposition column 0.
  auto* motion = vtkDoubleArray::SafeDownCast(r.Take->GetFieldData()->GetArray("BVH:Motion"));
  EXPECT_NEAR(motion->GetComponent(22, 4), -20.98, 1e-9);
  double sum = 0;
  for (vtkIdType f = 0; f < 455; ++f)
  {
    sum += motion->GetComponent(f, 0);
  }
  EXPECT_NEAR(sum, -19735.902699999995, 1e-4);
  // The Hips position is the root's global position: OFFSET 0 plus the channels.
  EXPECT_DOUBLE_EQ(r.View.Position(22, 0).x(), motion->GetComponent(22, 0));
}

TEST(BVHReader, CmuAssimpTake)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, "assimp-BVH/01_01.bvh");
  Read r;
  ReadOrFail(r, path);
  EXPECT_EQ(r.View.Frames(), 2752);
  EXPECT_EQ(r.View.Joints(), 38); // 31 joints + 7 End Sites
  EXPECT_DOUBLE_EQ(r.View.FrameRate(), 120.0);
  EXPECT_TRUE(r.View.Position(0, 0).isApprox(Eigen::Vector3d(9.3722, 17.8693, -17.3198)));
  auto* motion = vtkDoubleArray::SafeDownCast(r.Take->GetFieldData()->GetArray("BVH:Motion"));
  EXPECT_EQ(motion->GetNumberOfComponents(), 96);
  // Zero-length offsets (LHipJoint) put a joint on its parent.
  const int lhip = r.View.JointIndex("LHipJoint");
  ASSERT_GE(lhip, 0);
  EXPECT_EQ(r.View.Parents()[lhip], r.View.JointIndex("Hips"));
  EXPECT_EQ(vtkMocapTake::GetUpAxis(r.Take), "Y");
}

TEST(BVHReaderBadInput, MissingFile)
{
  const std::string messages = ReadMustFail("/nonexistent/take.bvh");
  EXPECT_NE(messages.find("/nonexistent/take.bvh: no such file"), std::string::npos) << messages;
}

TEST(BVHReaderBadInput, Directory)
{
  const std::string dir = mocap::testing::TemporaryFile("folder.bvh");
  std::filesystem::create_directories(dir);
  const std::string messages = ReadMustFail(dir);
  EXPECT_NE(messages.find("is a directory"), std::string::npos) << messages;
}

TEST(BVHReaderBadInput, EmptyFile)
{
  const std::string messages = ReadMustFail(WriteTemporaryFile("empty.bvh", ""));
  EXPECT_NE(messages.find("empty.bvh: is empty"), std::string::npos) << messages;
}

TEST(BVHReaderBadInput, BinaryGarbage)
{
  std::string garbage;
  for (int i = 0; i < 4096; ++i)
  {
    garbage.push_back(static_cast<char>((i * 7919) % 251));
  }
  const std::string messages = ReadMustFail(WriteTemporaryFile("garbage.bvh", garbage));
  EXPECT_NE(messages.find("line 1: expected HIERARCHY"), std::string::npos) << messages;
}

TEST(BVHReaderBadInput, TruncatedInTheHierarchy)
{
  const std::string text =
    std::string(TwoJoints).substr(0, std::string(TwoJoints).find("  JOINT Knee"));
  const std::string messages = ReadMustFail(WriteTemporaryFile("cut.bvh", text));
  EXPECT_NE(messages.find("the file ends inside the hierarchy"), std::string::npos) << messages;
}

TEST(BVHReaderBadInput, TruncatedInAMotionRow)
{
  std::string text = TwoJoints;
  text.resize(text.size() - 6);
  const std::string messages = ReadMustFail(WriteTemporaryFile("cutrow.bvh", text));
  EXPECT_NE(messages.find("line 20: expected 9 numbers (one per channel), found 7"),
            std::string::npos)
    << messages;
}

TEST(BVHReaderBadInput, RowWithTooManyValues)
{
  std::string text = TwoJoints;
  text += "1 2 3 4 5 6 7 8 9 10 11\n";
  const std::string messages = ReadMustFail(WriteTemporaryFile("long.bvh", text));
  EXPECT_NE(messages.find("line 21: expected 9 numbers (one per channel), found 11"),
            std::string::npos)
    << messages;
}

TEST(BVHReaderBadInput, NanAndInfText)
{
  for (const char* bad : { "nan", "inf", "-INF", "1e999" })
  {
    std::string text = TwoJoints;
    text.replace(text.rfind("90"), 2, bad);
    const std::string messages = ReadMustFail(WriteTemporaryFile("nan.bvh", text));
    EXPECT_NE(messages.find(std::string("line 20: value 9 is '") + bad + "', not a finite number"),
              std::string::npos)
      << messages;
  }
}

TEST(BVHReaderBadInput, HugeDeclaredFrameCountAllocatesOnlyTheRows)
{
  std::string text = TwoJoints;
  text.replace(text.find("Frames: 2"), 9, "Frames: 9223372036854775807");
  text.resize(text.find("1 2 3 90"));
  const std::string messages = ReadMustFail(WriteTemporaryFile("huge.bvh", text));
  EXPECT_NE(messages.find("no motion rows follow the MOTION header"), std::string::npos)
    << messages;
}

TEST(BVHReaderBadInput, DeepNestingDoesNotOverflowTheStack)
{
  std::string text = "HIERARCHY\nROOT r\n{\n";
  for (int i = 0; i < 200000; ++i)
  {
    text += "JOINT j\n{\n";
  }
  const std::string messages = ReadMustFail(WriteTemporaryFile("deep.bvh", text));
  EXPECT_NE(messages.find("more than 100000 joints"), std::string::npos) << messages;
}

TEST(BVHReaderBadInput, UnknownChannelAndBadOffset)
{
  std::string text = TwoJoints;
  text.replace(text.find("Xrotation Yrotation Zrotation"), 9, "Wrotation");
  std::string messages = ReadMustFail(WriteTemporaryFile("channel.bvh", text));
  EXPECT_NE(messages.find("line 9: unknown channel 'Wrotation' on 'Knee'"), std::string::npos)
    << messages;
  text = TwoJoints;
  text.replace(text.find("OFFSET 10 0 0"), 13, "OFFSET 10 0");
  messages = ReadMustFail(WriteTemporaryFile("offset.bvh", text));
  EXPECT_NE(messages.find("line 9: OFFSET of 'Knee' needs 3 finite numbers, found 'CHANNELS'"),
            std::string::npos)
    << messages;
}

// ---- defects found on files from other tools (issues 8 and 9) ----

TEST(BVHReader, PositionChannelsOnEveryJointReplaceTheOffset)
{
  // A MotionBuilder-style file: six channels on every joint, whose position channels hold the
  // joint's whole local translation (equal to OFFSET in the rest pose). Hip at (1, 2, 3);
  // Knee's local translation (10, 0, 0) in the file's channels, not OFFSET + channels
  // (20, 0, 0); End Site 5 below the knee.
  const std::string text = "HIERARCHY\nROOT Hip\n{\n  OFFSET 0 0 0\n"
                           "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
                           "Yrotation\n  JOINT Knee\n  {\n    OFFSET 10 0 0\n"
                           "    CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
                           "Yrotation\n    End Site\n    {\n      OFFSET 0 -5 0\n    }\n  }\n}\n"
                           "MOTION\nFrames: 2\nFrame Time: 0.04\n"
                           "1 2 3 0 0 0 10 0 0 0 0 0\n"
                           "1 2 3 0 0 0 12 0 0 0 0 90\n";
  Read r;
  ReadOrFail(r, WriteTemporaryFile("six.bvh", text));
  ASSERT_EQ(r.View.Joints(), 3);
  EXPECT_NEAR((r.View.Position(0, 1) - Eigen::Vector3d(11, 2, 3)).norm(), 0, 1e-12);
  EXPECT_NEAR((r.View.Position(0, 2) - Eigen::Vector3d(11, -3, 3)).norm(), 0, 1e-12);
  // frame 1: the knee's channel says 12 along x, and it turns 90 degrees about y: the End
  // Site's (0, -5, 0) does not move under a turn about y
  EXPECT_NEAR((r.View.Position(1, 1) - Eigen::Vector3d(13, 2, 3)).norm(), 0, 1e-12);
  EXPECT_NEAR((r.View.Position(1, 2) - Eigen::Vector3d(13, -3, 3)).norm(), 0, 1e-12);
}

TEST(BVHReaderBadInput, EmptyFrameTimeIsAnErrorNotTheFirstValue)
{
  // Read as the frame time, the first motion value 0.5 would give 2 Hz and drop a row.
  std::string text = TwoJoints;
  text.replace(text.find("Frame Time: .0083333"), 20, "Frame Time:");
  text.replace(text.find("1 2 3 90 0 0 0 0 0"), 1, "0.5");
  const std::string messages = ReadMustFail(WriteTemporaryFile("notime.bvh", text));
  EXPECT_NE(messages.find("line 18: 'Frame Time:' has no value on its line"), std::string::npos)
    << messages;
  text = TwoJoints;
  text.replace(text.find("Frames: 2"), 9, "Frames:");
  EXPECT_NE(ReadMustFail(WriteTemporaryFile("noframes.bvh", text))
              .find("line 17: 'Frames:' has no value on its line"),
    std::string::npos);
}

TEST(BVHReader, HugeFrameCountIsQuotedAsWritten)
{
  std::string text = TwoJoints;
  text.replace(text.find("Frames: 2"), 9, "Frames: 2e19");
  ExpectVTKMessages expect;
  Read r;
  ReadOrFail(r, WriteTemporaryFile("2e19.bvh", text));
  EXPECT_EQ(r.View.Frames(), 2);
  EXPECT_NE(expect.Text().find("'Frames: 2e19' but 2 motion rows follow"), std::string::npos)
    << expect.Text();
  EXPECT_EQ(expect.Text().find("9000000000000000000"), std::string::npos) << expect.Text();
  // The information keys do not believe the header either.
  EXPECT_EQ(r.Reader->GetOutputInformation(0)->Get(vtkMocapTake::NUMBER_OF_FRAMES()), 2);
}

TEST(BVHReader, InformationWithoutReadingTheMotion)
{
  // A file larger than the header prefix, whose last row is damaged: UpdateInformation answers
  // from the hierarchy and the MOTION header alone, so it does not see the damage; Update does.
  std::string text = TwoJoints;
  const std::size_t rows = 200000; // 7 MB
  text.replace(text.find("Frames: 2"), 9, "Frames: " + std::to_string(rows + 2));
  std::string body;
  for (std::size_t i = 0; i < rows - 1; ++i)
  {
    body += "1.0 2.0 3.0 0.0 0.0 0.0 0.0 0.0 0.0\n";
  }
  body += "1.0 2.0 3.0 0.0 0.0 0.0 0.0 0.0 x\n";
  const std::string path = WriteTemporaryFile("info.bvh", text + body);
  vtkNew<vtkMocapBVHReader> reader;
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  EXPECT_EQ(reader->GetErrorCode(), vtkErrorCode::NoError);
  vtkIdType frames = 0;
  int joints = 0;
  double rate = 0.0, start = -1.0;
  ASSERT_TRUE(vtkMocapTake::GetTakeInformation(
    reader->GetOutputInformation(0), frames, joints, rate, start));
  EXPECT_EQ(frames, static_cast<vtkIdType>(rows + 2));
  EXPECT_EQ(joints, 3);
  EXPECT_DOUBLE_EQ(rate, 120.0);
  EXPECT_DOUBLE_EQ(start, 0.0);
  ExpectVTKMessages expect;
  reader->Update();
  EXPECT_EQ(reader->GetErrorCode(), vtkErrorCode::FileFormatError);
  EXPECT_NE(expect.Text().find("not a finite number"), std::string::npos) << expect.Text();
}
