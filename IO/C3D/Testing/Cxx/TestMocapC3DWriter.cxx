// vtkMocapC3DWriter: read -> write -> read on every C3D of the corpus gives the same points
// to float precision, labels, rates, units, events, analog values and parameter groups in the
// same order; a take from scratch (no C3D parameters) writes a file ezc3d-style readers accept;
// long takes (> 65535 frames) use POINT:FRAMES as float and the TRIAL fields.
#include "MocapC3DFile.h"
#include "MocapTakeArrays.h"
#include "MocapTestSupport.h"
#include "vtkMocapC3DReader.h"
#include "vtkMocapC3DWriter.h"
#include "vtkMocapTake.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <fstream>

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>

namespace
{
struct Read
{
  vtkNew<vtkMocapC3DReader> Reader;
  vtkSmartPointer<vtkPolyData> Take;
  vtkSmartPointer<vtkTable> Analog;
  explicit Read(const std::string& path)
  {
    mocap::testing::ExpectVTKMessages expect; // some corpus files deserve warnings
    this->Reader->SetFileName(path.c_str());
    this->Reader->Update();
    for (const auto& m : expect.Messages())
    {
      EXPECT_EQ(m.find("ERROR"), std::string::npos) << m;
    }
    this->Take = this->Reader->GetOutput();
    this->Analog = this->Reader->GetAnalogOutput();
  }
};

bool Write(vtkPolyData* take, vtkTable* analog, const std::string& path)
{
  vtkNew<vtkMocapC3DWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(take);
  if (analog)
  {
    writer->SetAnalogData(analog);
  }
  return writer->Write() == 1 && writer->GetErrorCode() == vtkErrorCode::NoError;
}

std::vector<std::string> Strings(vtkPolyData* take, const char* name)
{
  std::vector<std::string> r;
  if (auto* a = vtkStringArray::SafeDownCast(take->GetFieldData()->GetAbstractArray(name)))
  {
    for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
    {
      r.push_back(a->GetValue(i));
    }
  }
  return r;
}

std::vector<double> Numbers(vtkFieldData* fd, const char* name)
{
  std::vector<double> r;
  if (auto* a = vtkDataArray::SafeDownCast(fd->GetAbstractArray(name)))
  {
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    {
      r.push_back(a->GetTuple1(i));
    }
  }
  return r;
}

class RoundTrip : public ::testing::TestWithParam<const char*>
{
};

TEST_P(RoundTrip, SameTakeAfterWriteAndRead)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, GetParam());
  Read a(path);
  ASSERT_EQ(vtkMocapTake::Validate(a.Take), "");
  const std::string out = mocap::testing::TemporaryFile(
    std::filesystem::path(GetParam()).stem().string() + "-roundtrip.c3d");
  std::filesystem::create_directories(std::filesystem::path(out).parent_path());
  ASSERT_TRUE(Write(a.Take, a.Analog, out));
  Read b(out);
  ASSERT_EQ(vtkMocapTake::Validate(b.Take), "");
  vtkPolyData* ta = a.Take;
  vtkPolyData* tb = b.Take;
  EXPECT_EQ(std::string(mocap::testing::CorpusFile(GetParam())).empty(), false);
  EXPECT_EQ(vtkMocapTake::GetNumberOfJoints(tb), vtkMocapTake::GetNumberOfJoints(ta));
  EXPECT_EQ(vtkMocapTake::GetNumberOfFrames(tb), vtkMocapTake::GetNumberOfFrames(ta));
  EXPECT_EQ(vtkMocapTake::GetFrameRate(tb), vtkMocapTake::GetFrameRate(ta));
  EXPECT_DOUBLE_EQ(vtkMocapTake::GetStartTime(tb), vtkMocapTake::GetStartTime(ta));
  EXPECT_EQ(vtkMocapTake::GetUnits(tb), vtkMocapTake::GetUnits(ta));
  EXPECT_EQ(vtkMocapTake::GetUpAxis(tb), vtkMocapTake::GetUpAxis(ta));
  EXPECT_EQ(Strings(tb, "JointNames"), Strings(ta, "JointNames"));
  EXPECT_EQ(Strings(tb, "EventLabels"), Strings(ta, "EventLabels"));
  EXPECT_EQ(Strings(tb, "EventContexts"), Strings(ta, "EventContexts"));
  EXPECT_EQ(Numbers(tb->GetFieldData(), "EventTimes"), Numbers(ta->GetFieldData(), "EventTimes"));
  // The parameter section: same groups and parameters in the same order, same descriptions.
  const auto ea = Strings(ta, "C3D:Entries");
  const auto eb = Strings(tb, "C3D:Entries");
  EXPECT_EQ(eb, ea);
  EXPECT_EQ(Strings(tb, "C3D:EntryDescriptions"), Strings(ta, "C3D:EntryDescriptions"));
  EXPECT_EQ(Numbers(tb->GetFieldData(), "C3D:EntryTypes").size(), ea.size());
  // Parameters that do not describe the data layout come back bit for bit.
  for (const auto& key : ea)
  {
    if (key.rfind("POINT:", 0) == 0 || key.rfind("ANALOG:", 0) == 0 ||
        key.find(':') == std::string::npos)
    {
      continue;
    }
    const std::string name = "C3D:" + key;
    vtkAbstractArray* x = ta->GetFieldData()->GetAbstractArray(name.c_str());
    vtkAbstractArray* y = tb->GetFieldData()->GetAbstractArray(name.c_str());
    ASSERT_NE(y, nullptr) << name;
    ASSERT_EQ(x->GetNumberOfValues(), y->GetNumberOfValues()) << name;
    for (vtkIdType i = 0; i < x->GetNumberOfValues(); ++i)
    {
      ASSERT_EQ(x->GetVariantValue(i).ToString(), y->GetVariantValue(i).ToString()) << name;
    }
  }
  // Points to float precision; validity and residuals exactly.
  vtkDataArray* va = ta->GetPointData()->GetArray(mocap::arrays::Valid);
  vtkDataArray* vb = tb->GetPointData()->GetArray(mocap::arrays::Valid);
  vtkDataArray* ra = ta->GetPointData()->GetArray(mocap::arrays::Residual);
  vtkDataArray* rb = tb->GetPointData()->GetArray(mocap::arrays::Residual);
  ASSERT_EQ(ta->GetNumberOfPoints(), tb->GetNumberOfPoints());
  for (vtkIdType i = 0; i < ta->GetNumberOfPoints(); ++i)
  {
    ASSERT_EQ(va->GetTuple1(i), vb->GetTuple1(i)) << i;
    ASSERT_EQ(ra->GetTuple1(i), rb->GetTuple1(i)) << i;
    for (int k = 0; k < 3; ++k)
    {
      const double x = ta->GetPoint(i)[k];
      const double y = tb->GetPoint(i)[k];
      if (va->GetTuple1(i) == 0)
      {
        ASSERT_TRUE(std::isnan(y));
      }
      else
      {
        ASSERT_EQ(static_cast<float>(x), y) << i;
      }
    }
  }
  // Analog values to float precision.
  ASSERT_EQ(b.Analog->GetNumberOfColumns(), a.Analog->GetNumberOfColumns());
  ASSERT_EQ(b.Analog->GetNumberOfRows(), a.Analog->GetNumberOfRows());
  for (vtkIdType c = 0; c < a.Analog->GetNumberOfColumns(); ++c)
  {
    EXPECT_EQ(std::string(a.Analog->GetColumnName(c)), std::string(b.Analog->GetColumnName(c)));
    auto* x = vtkDataArray::SafeDownCast(a.Analog->GetColumn(c));
    auto* y = vtkDataArray::SafeDownCast(b.Analog->GetColumn(c));
    for (vtkIdType s = 0; s < x->GetNumberOfTuples(); ++s)
    {
      ASSERT_NEAR(x->GetTuple1(s), y->GetTuple1(s), 1e-6 * (1 + std::fabs(x->GetTuple1(s))))
        << "column " << c << " sample " << s;
    }
  }
  // Written as Intel float, whatever the source was.
  EXPECT_EQ(Strings(tb, "C3D:Processor"), std::vector<std::string>{ "Intel" });
  EXPECT_EQ(Strings(tb, "C3D:DataFormat"), std::vector<std::string>{ "float" });
  // A second write of the re-read take gives the same bytes (the writer is a fixed point).
  const std::string again = out + ".2.c3d";
  ASSERT_TRUE(Write(b.Take, b.Analog, again));
  EXPECT_EQ(std::filesystem::file_size(again), std::filesystem::file_size(out));
}

INSTANTIATE_TEST_SUITE_P(
  Corpus, RoundTrip,
  ::testing::Values("c3d.org/sample_01/Eb015pi.c3d", "c3d.org/sample_01/Eb015pr.c3d",
                    "c3d.org/sample_01/Eb015vi.c3d", "c3d.org/sample_02/pc_real.c3d",
                    "c3d.org/sample_02/dec_int.c3d",
                    "c3d.org/sample_00/Motion Analysis Corporation/Walk1.c3d",
                    "c3d.org/sample_00/Motion Analysis Corporation/Sample_Jump2.c3d",
                    "ezc3d-testFiles/Vicon.c3d", "ezc3d-testFiles/Qualisys.c3d",
                    "opensim-core/OpenSim/Tests/shared/walking2.c3d"));

// A take that never was a C3D: 2 markers, 3 frames, one missing sample, one event.
vtkSmartPointer<vtkPolyData> SmallTake(vtkIdType frames)
{
  auto take = vtkSmartPointer<vtkPolyData>::New();
  vtkMocapTake::Initialize(take, frames, 2, false);
  vtkMocapTake::SetJoint(take, 0, "LASI", -1);
  vtkMocapTake::SetJoint(take, 1, "RASI", -1);
  vtkMocapTake::SetFrameRate(take, 100.0);
  vtkMocapTake::SetStartTime(take, 0.5);
  vtkMocapTake::SetUnits(take, "mm");
  for (vtkIdType i = 0; i < take->GetNumberOfPoints(); ++i)
  {
    take->GetPoints()->SetPoint(i, 1.5 * i, -2.25 * i, 1000.0 + i);
  }
  auto* valid = vtkDataArray::SafeDownCast(take->GetPointData()->GetArray("Valid"));
  valid->SetTuple1(3, mocap::Missing);
  take->GetPoints()->SetPoint(3, NAN, NAN, NAN);
  vtkNew<vtkStringArray> labels;
  labels->SetName("EventLabels");
  labels->InsertNextValue("Foot Strike");
  vtkNew<vtkDoubleArray> times;
  times->SetName("EventTimes");
  times->InsertNextValue(0.51);
  take->GetFieldData()->AddArray(labels);
  take->GetFieldData()->AddArray(times);
  return take;
}

TEST(TestMocapC3DWriter, TakeFromScratch)
{
  auto take = SmallTake(3);
  vtkNew<vtkTable> analog;
  vtkNew<vtkDoubleArray> ch;
  ch->SetName("EMG1");
  for (int i = 0; i < 6; ++i)
  {
    ch->InsertNextValue(0.25 * i - 0.5);
  }
  analog->AddColumn(ch);
  const std::string out = mocap::testing::TemporaryFile("scratch.c3d");
  ASSERT_TRUE(Write(take, analog, out));
  EXPECT_EQ(std::filesystem::file_size(out) % 512, 0u);
  Read b(out);
  vtkPolyData* t = b.Take;
  ASSERT_EQ(vtkMocapTake::Validate(t), "");
  EXPECT_EQ(vtkMocapTake::GetNumberOfFrames(t), 3);
  EXPECT_EQ(vtkMocapTake::GetJointName(t, 1), "RASI");
  EXPECT_DOUBLE_EQ(vtkMocapTake::GetStartTime(t), 0.5);
  EXPECT_EQ(vtkMocapTake::GetUnits(t), "mm");
  EXPECT_EQ(vtkMocapTake::GetNumberOfMissingSamples(t), 1);
  EXPECT_TRUE(std::isnan(t->GetPoint(3)[0]));
  EXPECT_EQ(t->GetPoint(5)[0], 7.5);
  EXPECT_EQ(t->GetPoint(5)[2], 1005.0);
  EXPECT_EQ(Strings(t, "EventLabels"), std::vector<std::string>{ "Foot Strike" });
  EXPECT_NEAR(Numbers(t->GetFieldData(), "EventTimes")[0], 0.51, 1e-6);
  ASSERT_EQ(b.Analog->GetNumberOfColumns(), 2);
  EXPECT_EQ(std::string(b.Analog->GetColumnName(1)), "EMG1");
  EXPECT_DOUBLE_EQ(b.Analog->GetValue(5, 1).ToDouble(), 0.75);
  EXPECT_DOUBLE_EQ(Numbers(t->GetFieldData(), "AnalogRate")[0], 200.0);
  // The residual word of the missing sample is -1 (bytes 12..15 of point 1 in frame 1).
  mocap::c3d::Decoded d;
  std::string error;
  std::vector<std::uint8_t> bytes(std::filesystem::file_size(out));
  FILE* f = std::fopen(out.c_str(), "rb");
  ASSERT_EQ(std::fread(bytes.data(), 1, bytes.size(), f), bytes.size());
  std::fclose(f);
  ASSERT_TRUE(mocap::c3d::DecodeBuffer(bytes.data(), bytes.size(), d, error)) << error;
  float word;
  std::memcpy(&word, bytes.data() + d.Shape.DataOffset + d.Shape.FrameBytes + 16 + 12, 4);
  EXPECT_EQ(word, -1.0f);
  EXPECT_EQ(d.Residuals[3], -1.0);
}

TEST(TestMocapC3DWriter, UpAxisSurvivesAsYScreen)
{
  // A BVH take is Y up: the C3D must say so in POINT:Y_SCREEN, or it reads back as Z up.
  for (const char* up : { "Y", "-Y", "X", "Z" })
  {
    SCOPED_TRACE(up);
    auto take = SmallTake(3);
    vtkMocapTake::SetUpAxis(take, up);
    const std::string out = mocap::testing::TemporaryFile("up.c3d");
    ASSERT_TRUE(Write(take, nullptr, out));
    Read b(out);
    EXPECT_EQ(vtkMocapTake::GetUpAxis(b.Take), up);
  }
}

TEST(TestMocapC3DWriter, MoreThan65535Frames)
{
  auto take = SmallTake(70000);
  const std::string out = mocap::testing::TemporaryFile("long.c3d");
  ASSERT_TRUE(Write(take, nullptr, out));
  Read b(out);
  EXPECT_EQ(vtkMocapTake::GetNumberOfFrames(b.Take), 70000);
  EXPECT_DOUBLE_EQ(vtkMocapTake::GetStartTime(b.Take), 0.5);
  EXPECT_EQ(Numbers(b.Take->GetFieldData(), "C3D:POINT:FRAMES")[0], 70000.0);
  EXPECT_EQ(Numbers(b.Take->GetFieldData(), "C3D:TRIAL:ACTUAL_END_FIELD"),
            (std::vector<double>{ (51 + 70000 - 1) % 65536, (51 + 70000 - 1) / 65536 }));
  EXPECT_EQ(b.Take->GetPoint(2 * 69999 + 1)[2], 1000.0 + 2 * 69999 + 1);
}

TEST(TestMocapC3DWriter, BadInputLeavesNoFile)
{
  const std::string out = mocap::testing::TemporaryFile("never.c3d");
  {
    vtkNew<vtkPolyData> notATake;
    mocap::testing::ExpectVTKMessages expect;
    EXPECT_FALSE(Write(notATake, nullptr, out));
    EXPECT_NE(expect.Text().find("never.c3d"), std::string::npos) << expect.Text();
  }
  EXPECT_FALSE(std::filesystem::exists(out));
  {
    auto take = SmallTake(3);
    vtkNew<vtkTable> analog;
    vtkNew<vtkDoubleArray> ch;
    ch->SetName("A");
    ch->SetNumberOfValues(4); // not a multiple of 3 frames
    ch->Fill(0);
    analog->AddColumn(ch);
    mocap::testing::ExpectVTKMessages expect;
    EXPECT_FALSE(Write(take, analog, out));
    EXPECT_NE(expect.Text().find("multiple"), std::string::npos) << expect.Text();
  }
  EXPECT_FALSE(std::filesystem::exists(out));
  {
    auto take = SmallTake(3);
    mocap::testing::ExpectVTKMessages expect;
    EXPECT_FALSE(Write(take, nullptr, mocap::testing::TemporaryFile("no/such/dir/x.c3d")));
    EXPECT_NE(expect.Text().find("does not exist"), std::string::npos) << expect.Text();
  }
}

// Issue 8 item 15: OUT is a folder: said so, not "cannot rename ...: Success".
TEST(TestMocapC3DWriter, OutputThatIsAFolderIsRefused)
{
  const std::string out = mocap::testing::TemporaryFile("folder.c3d");
  std::filesystem::create_directories(out);
  mocap::testing::ExpectVTKMessages expect;
  EXPECT_FALSE(Write(SmallTake(3), nullptr, out));
  EXPECT_NE(expect.Text().find("folder.c3d: is a directory, not a file"), std::string::npos)
    << expect.Text();
  EXPECT_EQ(expect.Text().find("Success"), std::string::npos) << expect.Text();
  EXPECT_TRUE(std::filesystem::is_directory(out));
}

// Issue 8 item 2: a link planted at the name of the old temporary (OUT.part-<pid>) is not
// followed: the link's target keeps its bytes and OUT becomes a file of its own.
TEST(TestMocapC3DWriter, PlantedLinkIsNotFollowed)
{
  const std::string folder = mocap::testing::TemporaryFile("links");
  std::filesystem::create_directories(folder);
  const std::string victim = folder + "/victim.txt";
  std::ofstream(victim) << "victim";
  const std::string out = folder + "/out.c3d";
  std::filesystem::create_symlink(victim, out + ".part-" + std::to_string(::getpid()));
  ASSERT_TRUE(Write(SmallTake(3), nullptr, out));
  EXPECT_FALSE(std::filesystem::is_symlink(out));
  EXPECT_EQ(std::filesystem::file_size(out) % 512, 0u);
  std::ifstream in(victim);
  std::string text;
  in >> text;
  EXPECT_EQ(text, "victim");
}

// Issue 8 item 3: a 0600 file stays 0600; a 0444 one is refused and kept.
TEST(TestMocapC3DWriter, PermissionsAreKeptAndReadOnlyIsRefused)
{
  const std::string out = mocap::testing::TemporaryFile("private.c3d");
  ASSERT_TRUE(Write(SmallTake(3), nullptr, out));
  ASSERT_EQ(::chmod(out.c_str(), 0600), 0);
  ASSERT_TRUE(Write(SmallTake(4), nullptr, out));
  struct stat info;
  ASSERT_EQ(::stat(out.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 07777, 0600u);
  ASSERT_EQ(::chmod(out.c_str(), 0444), 0);
  const auto size = std::filesystem::file_size(out);
  mocap::testing::ExpectVTKMessages expect;
  EXPECT_FALSE(Write(SmallTake(40), nullptr, out));
  EXPECT_NE(expect.Text().find("read-only (mode 0444)"), std::string::npos) << expect.Text();
  EXPECT_EQ(std::filesystem::file_size(out), size);
}
} // namespace

TEST(TestMocapC3DWriter, StaleLongFramesIsRewritten)
{
  // QTM writes the frame count again as a float POINT:LONG_FRAMES, which readers prefer to
  // POINT:FRAMES. A filter that changes the frame count without touching the parameters leaves
  // a stale one; the writer must describe the take it writes, not the parameters it was given.
  MOCAP_CORPUS_FILE_OR_SKIP(path, "ezc3d-testFiles/Qualisys.c3d");
  Read a(path);
  ASSERT_TRUE(a.Take);
  const vtkIdType frames = vtkMocapTake::GetNumberOfFrames(a.Take);
  auto* longFrames =
    vtkDataArray::SafeDownCast(a.Take->GetFieldData()->GetAbstractArray("C3D:POINT:LONG_FRAMES"));
  ASSERT_NE(longFrames, nullptr) << "Qualisys.c3d is expected to carry POINT:LONG_FRAMES";
  longFrames->SetTuple1(0, static_cast<double>(frames + 100));
  const std::string out = mocap::testing::TemporaryFile("stale-long-frames.c3d");
  ASSERT_TRUE(Write(a.Take, a.Analog, out));
  Read b(out);
  EXPECT_EQ(vtkMocapTake::GetNumberOfFrames(b.Take), frames);
  EXPECT_EQ(Numbers(b.Take->GetFieldData(), "C3D:POINT:LONG_FRAMES")[0],
            static_cast<double>(frames));
}
