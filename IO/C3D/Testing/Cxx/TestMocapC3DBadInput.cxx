// Bad input for vtkMocapC3DReader (foundation issue, item 8): each kind gives a clear error that
// names the file and the problem (or, for counts that disagree with the file, a warning and what
// is really there), an error code, no output, no crash and no allocation from a count.
#include "MocapC3DFile.h"
#include "MocapTestRead.h"
#include "MocapTestSupport.h"
#include "MocapTextLines.h"
#include "vtkMocapC3DReader.h"
#include "vtkMocapTake.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include <sys/stat.h>

namespace
{
using mocap::c3d::File;

// A small valid Intel float file: `points` markers, `frames` frames, 1 analog channel x 2.
std::vector<std::uint8_t> MakeFile(int points, int frames, void (*edit)(File&) = nullptr)
{
  File f;
  f.Ensure("POINT", "USED").SetInt16({ points });
  f.Ensure("POINT", "SCALE").SetFloat({ -0.1f });
  f.Ensure("POINT", "RATE").SetFloat({ 100.0f });
  f.Ensure("POINT", "FRAMES").SetInt16({ frames });
  std::vector<std::string> labels;
  for (int i = 0; i < points; ++i)
  {
    labels.push_back("M" + std::to_string(i));
  }
  f.Ensure("POINT", "LABELS").SetStrings(labels, 4);
  f.Ensure("ANALOG", "USED").SetInt16({ 1 });
  f.Ensure("ANALOG", "RATE").SetFloat({ 200.0f });
  f.Ensure("ANALOG", "LABELS").SetStrings({ "EMG" }, 3);
  f.Ensure("ANALOG", "GEN_SCALE").SetFloat({ 1.0f });
  f.Ensure("ANALOG", "SCALE").SetFloat({ 0.5f, 0.5f });
  f.Find("ANALOG", "SCALE")->SetFloat({ 0.5f });
  f.Find("ANALOG", "SCALE")->Dimensions = { 1 };
  f.Ensure("ANALOG", "OFFSET").SetInt16({ 0 });
  f.Find("ANALOG", "OFFSET")->Dimensions = { 1 };
  f.Head.PointCount = static_cast<std::uint16_t>(points);
  f.Head.AnalogPerFrame = 2;
  f.Head.AnalogSamplesPerFrame = 2;
  f.Head.FirstFrame = 1;
  f.Head.LastFrame = static_cast<std::uint16_t>(frames);
  f.Head.Scale = -0.1f;
  f.Head.FrameRate = 100.0f;
  if (edit)
  {
    edit(f);
  }
  std::vector<std::uint8_t> bytes;
  std::string error;
  EXPECT_TRUE(mocap::c3d::SerializeHeaderAndParameters(f, bytes, error)) << error;
  std::vector<double> xyz(3 * points, 1.0);
  std::vector<float> words(points, 2.0f);
  const float analog[2] = { 1.0f, 2.0f };
  std::vector<std::uint8_t> frame(16 * points + 8);
  mocap::c3d::EncodeFloatFrame(xyz.data(), words.data(), points, analog, 2, frame.data());
  for (int i = 0; i < frames; ++i)
  {
    bytes.insert(bytes.end(), frame.begin(), frame.end());
  }
  return bytes;
}

std::string Save(const std::string& name, const std::vector<std::uint8_t>& bytes)
{
  return mocap::testing::WriteTemporaryFile(name, std::string(bytes.begin(), bytes.end()));
}

// Reads `path`, expects failure with a message that names the file and contains `what`.
void ExpectError(const std::string& path, const std::string& what)
{
  mocap::testing::ExpectRejected<vtkMocapC3DReader>(path, what);
}

// Reads `path`, expects success with a warning containing `what`; returns the frame count.
vtkIdType ExpectWarning(const std::string& path, const std::string& what)
{
  vtkNew<vtkMocapC3DReader> reader;
  reader->SetFileName(path.c_str());
  mocap::testing::ExpectVTKMessages expect;
  reader->Update();
  EXPECT_EQ(expect.Text().find("ERROR"), std::string::npos) << expect.Text();
  EXPECT_NE(expect.Text().find(what), std::string::npos) << expect.Text();
  EXPECT_EQ(vtkMocapTake::Validate(reader->GetOutput()), "");
  return vtkMocapTake::GetNumberOfFrames(reader->GetOutput());
}

TEST(TestMocapC3DBadInput, ValidSyntheticFileReadsCleanly)
{
  const std::string path = Save("good.c3d", MakeFile(3, 10));
  vtkNew<vtkMocapC3DReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_EQ(vtkMocapTake::GetNumberOfFrames(reader->GetOutput()), 10);
  EXPECT_EQ(reader->GetAnalogOutput()->GetNumberOfRows(), 20);
  EXPECT_TRUE(vtkMocapC3DReader::CanReadFile(path.c_str()));
}

TEST(TestMocapC3DBadInput, MissingFile)
{
  ExpectError(mocap::testing::TemporaryFile("does-not-exist.c3d"), "no such file");
}

TEST(TestMocapC3DBadInput, Directory)
{
  const std::string dir = mocap::testing::TemporaryFile("a-directory.c3d");
  std::filesystem::create_directories(dir);
  ExpectError(dir, "directory");
  EXPECT_FALSE(vtkMocapC3DReader::CanReadFile(dir.c_str()));
}

TEST(TestMocapC3DBadInput, EmptyFile)
{
  ExpectError(mocap::testing::WriteTemporaryFile("empty.c3d", ""), "empty");
}

TEST(TestMocapC3DBadInput, TruncatedHeader)
{
  auto bytes = MakeFile(3, 10);
  bytes.resize(300);
  ExpectError(Save("short-header.c3d", bytes), "shorter than the 512-byte C3D header");
}

TEST(TestMocapC3DBadInput, TruncatedParameterSection)
{
  auto bytes = MakeFile(3, 10);
  bytes.resize(512 + 20);
  ExpectError(Save("short-parameters.c3d", bytes), "truncated");
}

TEST(TestMocapC3DBadInput, TruncatedData)
{
  auto bytes = MakeFile(3, 10);
  bytes.resize(bytes.size() - 3 * (16 * 3 + 8) - 5); // 6 whole frames and a bit
  EXPECT_EQ(ExpectWarning(Save("short-data.c3d", bytes), "only 6 complete frames"), 6);
}

TEST(TestMocapC3DBadInput, BinaryGarbage)
{
  std::mt19937 random(42);
  std::vector<std::uint8_t> bytes(8192);
  for (auto& b : bytes)
  {
    b = static_cast<std::uint8_t>(random());
  }
  bytes[1] = 0x13;
  ExpectError(Save("garbage.c3d", bytes), "not a C3D file");
  bytes[1] = 0x50;
  bytes[0] = 3;
  bytes[1024 + 3] = 0x99;
  ExpectError(Save("garbage2.c3d", bytes), "unknown processor type");
}

TEST(TestMocapC3DBadInput, TextFile)
{
  std::string text = "this is not a c3d file, nan inf -inf 1e999\n";
  while (text.size() < 2000)
  {
    text += text;
  }
  ExpectError(mocap::testing::WriteTemporaryFile("text.c3d", text), "not a C3D file");
}

TEST(TestMocapC3DBadInput, ParameterPointerPastEnd)
{
  auto bytes = MakeFile(3, 10);
  bytes[0] = 200;
  ExpectError(Save("pointer.c3d", bytes), "past the end of the file");
}

TEST(TestMocapC3DBadInput, HugeDeclaredFrameCount)
{
  // POINT:FRAMES as a float of 4e9 and a header range of 65535: read the 10 frames there are.
  const auto bytes = MakeFile(3, 10, [](File& f) {
    f.Ensure("POINT", "FRAMES").SetFloat({ 4.0e9f });
    f.Head.LastFrame = 65535;
  });
  EXPECT_EQ(ExpectWarning(Save("huge-frames.c3d", bytes), "declares 4000000000 frames"), 10);
}

TEST(TestMocapC3DBadInput, HugeDeclaredPointCount)
{
  // 65535 markers declared in a file of a few kB: no frame fits, nothing is allocated.
  const auto bytes = MakeFile(3, 10, [](File& f) { f.Ensure("POINT", "USED").SetInt16({ -1 }); });
  EXPECT_EQ(ExpectWarning(Save("huge-points.c3d", bytes), "POINT:USED says 65535"), 0);
}

TEST(TestMocapC3DBadInput, HugeParameterDimensions)
{
  // A parameter claiming 255 x 255 x 255 floats: refused before any allocation.
  const auto bytes = MakeFile(3, 10, [](File& f) {
    auto& r = f.Ensure("POINT", "BIG");
    r.SetFloat({ 1.0f });
  });
  auto patched = bytes;
  // Find the record "BIG" and overwrite its dimension bytes.
  const char* name = "BIG";
  auto it = std::search(patched.begin() + 512, patched.end(), name, name + 3);
  ASSERT_NE(it, patched.end());
  const std::size_t at = static_cast<std::size_t>(it - patched.begin()) + 3 + 2; // type byte
  patched[at + 1] = 3;                                                        // dimensions
  patched[at + 2] = patched[at + 3] = patched[at + 4] = 255;
  ExpectError(Save("huge-dims.c3d", patched), "more than the file holds");
}

TEST(TestMocapC3DBadInput, ChannelCountsDisagree)
{
  // The header says 5 analog values of 4 samples per frame; ANALOG:USED 1 at 200 Hz (2 per
  // frame) is what the data has.
  const auto bytes = MakeFile(3, 10, [](File& f) {
    f.Head.AnalogPerFrame = 5;
    f.Head.AnalogSamplesPerFrame = 4;
  });
  EXPECT_EQ(ExpectWarning(Save("analog-counts.c3d", bytes), "disagree with ANALOG:USED"), 10);
  // And a header point count that disagrees with POINT:USED.
  const auto more = MakeFile(3, 10, [](File& f) { f.Head.PointCount = 7; });
  EXPECT_EQ(ExpectWarning(Save("point-counts.c3d", more), "using POINT:USED"), 10);
}

TEST(TestMocapC3DBadInput, NanAndInfinity)
{
  ExpectError(Save("nan-rate.c3d", MakeFile(3, 10, [](File& f) {
    f.Ensure("POINT", "RATE").SetFloat({ std::nanf("") });
    f.Head.FrameRate = std::numeric_limits<float>::infinity();
  })),
    "no valid frame rate");
  ExpectError(Save("nan-scale.c3d", MakeFile(3, 10, [](File& f) {
    f.Ensure("POINT", "SCALE").SetFloat({ std::nanf("") });
  })),
    "POINT:SCALE is not a finite number");
  // Coordinates that are not finite with a valid residual: stored as missing, and said so.
  auto bytes = MakeFile(1, 2);
  const float inf = std::numeric_limits<float>::infinity();
  const std::size_t data = bytes.size() - 2 * 24;
  std::memcpy(bytes.data() + data, &inf, 4);
  vtkNew<vtkMocapC3DReader> reader;
  reader->SetFileName(Save("inf-point.c3d", bytes).c_str());
  mocap::testing::ExpectVTKMessages expect;
  reader->Update();
  EXPECT_NE(expect.Text().find("non-finite"), std::string::npos) << expect.Text();
  EXPECT_EQ(vtkMocapTake::GetNumberOfMissingSamples(reader->GetOutput()), 1);
}

TEST(TestMocapC3DBadInput, NoFileName)
{
  vtkNew<vtkMocapC3DReader> reader;
  mocap::testing::ExpectVTKMessages expect;
  reader->Update();
  EXPECT_NE(expect.Text().find("no FileName"), std::string::npos) << expect.Text();
  EXPECT_EQ(reader->GetErrorCode(), vtkErrorCode::NoFileNameError);
}

// The kernel on every prefix of a real-format file: never crashes, never reads out of bounds
// (run under the sanitizers in the fuzz preset), always either parses or says why.
TEST(TestMocapC3DBadInput, EveryTruncationOfASmallFile)
{
  const auto bytes = MakeFile(2, 3);
  for (std::size_t n = 0; n <= bytes.size(); n += 7)
  {
    mocap::c3d::Decoded d;
    std::string error;
    const bool ok = mocap::c3d::DecodeBuffer(bytes.data(), n, d, error);
    EXPECT_TRUE(ok || !error.empty()) << n;
  }
}
// ---- hostile files of the data-safety issue (8) and files from other vendors (9) ----

// Overwrite the Int16 value of scalar parameter `name` in serialised `bytes`.
void PatchInt16(std::vector<std::uint8_t>& bytes, const std::string& name, std::int16_t value)
{
  auto it = std::search(bytes.begin() + 512, bytes.end(), name.begin(), name.end());
  ASSERT_NE(it, bytes.end()) << name;
  // name, offset (2), type (1), dimension count (1), then the value
  const std::size_t at = static_cast<std::size_t>(it - bytes.begin()) + name.size() + 4;
  std::memcpy(bytes.data() + at, &value, 2);
}

TEST(TestMocapC3DBadInput, ScaleZeroInAFloatFileReadsTheFloats)
{
  // POINT:SCALE 0 (and the header's): read as an integer file, every coordinate was 0 and
  // marked valid. The data section holds the frames as floats, and the floats are 1.0.
  const std::string path = Save("scale0.c3d", MakeFile(3, 10, [](File& f) {
    f.Ensure("POINT", "SCALE").SetFloat({ 0.0f });
    f.Head.Scale = 0.0f;
  }));
  vtkNew<vtkMocapC3DReader> reader;
  reader->SetFileName(path.c_str());
  mocap::testing::ExpectVTKMessages expect;
  reader->Update();
  EXPECT_NE(expect.Text().find("POINT:SCALE is 0"), std::string::npos) << expect.Text();
  ASSERT_EQ(vtkMocapTake::GetNumberOfFrames(reader->GetOutput()), 10);
  EXPECT_DOUBLE_EQ(reader->GetOutput()->GetPoint(7)[1], 1.0);
  // Integer-sized data cannot be floats: then it is an error, not a take of zeros.
  auto bytes = MakeFile(3, 10, [](File& f) {
    f.Ensure("POINT", "SCALE").SetFloat({ 0.0f });
    f.Head.Scale = 0.0f;
  });
  bytes.resize(bytes.size() - 10 * (16 * 3 + 8) / 2 - 1);
  ExpectError(Save("scale0-int.c3d", bytes), "integer coordinates would all be 0");
}

TEST(TestMocapC3DBadInput, DataStartInsideTheParameters)
{
  auto bytes = MakeFile(3, 10);
  bytes[16] = 2; // header word 9: block 2, where the parameters are
  bytes[17] = 0;
  PatchInt16(bytes, "DATA_START", 2);
  ExpectError(Save("datastart.c3d", bytes), "inside the parameter section");
  // Only POINT:DATA_START wrong: the header's block is used, with a warning.
  auto one = MakeFile(3, 10);
  PatchInt16(one, "DATA_START", 2);
  EXPECT_EQ(ExpectWarning(Save("datastart2.c3d", one), "points into the parameter section"), 10);
}

TEST(TestMocapC3DBadInput, ImplausibleCoordinatesAreReported)
{
  auto bytes = MakeFile(1, 2);
  const float huge = 7e28f;
  std::memcpy(bytes.data() + bytes.size() - 24, &huge, 4); // frame 1, x
  EXPECT_EQ(ExpectWarning(Save("huge-values.c3d", bytes), "beyond 1e8"), 2);
}

TEST(TestMocapC3DBadInput, AnalogOnlyFileHasTheAnalogFrames)
{
  // No markers: 10 frames of 2 analog samples. The take had 0 frames and 0 duration.
  const std::string path = Save("analog-only.c3d", MakeFile(0, 10));
  vtkNew<vtkMocapC3DReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_EQ(reader->GetErrorCode(), vtkErrorCode::NoError);
  EXPECT_EQ(vtkMocapTake::GetNumberOfJoints(reader->GetOutput()), 0);
  EXPECT_EQ(vtkMocapTake::GetNumberOfFrames(reader->GetOutput()), 10);
  EXPECT_EQ(vtkMocapTake::Validate(reader->GetOutput()), "");
  EXPECT_EQ(reader->GetAnalogOutput()->GetNumberOfRows(), 20);
  EXPECT_EQ(reader->GetOutputInformation(0)->Get(vtkMocapTake::NUMBER_OF_FRAMES()), 10);
}

TEST(TestMocapC3DBadInput, ManyAnalogChannelsInATinyFile)
{
  // ANALOG:USED 65535 with equal labels in a file of a few kB: bounded work (this took
  // minutes when making the labels unique was quadratic), no frame fits, nothing allocated
  // from the count.
  const auto bytes = MakeFile(3, 10, [](File& f) {
    f.Ensure("ANALOG", "USED").SetInt16({ -1 });
    f.Head.AnalogPerFrame = 65535;
    f.Head.AnalogSamplesPerFrame = 1;
  });
  EXPECT_EQ(ExpectWarning(Save("many-analog.c3d", bytes), "complete frames are there"), 0);
  std::vector<std::string> labels(65535, "CH");
  labels = mocap::text::UniqueNames(labels);
  EXPECT_EQ(labels[0], "CH");
  EXPECT_EQ(labels[1], "CH_2");
  EXPECT_EQ(labels[65534], "CH_65535");
}

TEST(TestMocapC3DBadInput, TrialFieldWordsAreUnsigned)
{
  // TRIAL:ACTUAL_START_FIELD / END_FIELD hold two unsigned 16-bit words each in INT16 records:
  // a first frame of 40000 has a low word that reads as -25536 (found by fuzzing: converting
  // that negative number to an unsigned type was undefined behaviour).
  const std::string path = Save("trial-unsigned.c3d", MakeFile(3, 10, [](File& f) {
    f.Ensure("TRIAL", "ACTUAL_START_FIELD").SetInt16({ 40000 - 65536, 0 });
    f.Ensure("TRIAL", "ACTUAL_END_FIELD").SetInt16({ 40009 - 65536, 0 });
    f.Head.FirstFrame = 40000;
    f.Head.LastFrame = 40009;
  }));
  vtkNew<vtkMocapC3DReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  ASSERT_EQ(reader->GetErrorCode(), vtkErrorCode::NoError);
  EXPECT_EQ(vtkMocapTake::GetNumberOfFrames(reader->GetOutput()), 10);
  EXPECT_DOUBLE_EQ(vtkMocapTake::GetStartTime(reader->GetOutput()), 39999 / 100.0);
}

TEST(TestMocapC3DBadInput, NamedPipeIsRefused)
{
  const std::string fifo = mocap::testing::TemporaryFile("pipe.c3d");
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  ExpectError(fifo, "not a regular file");
}

TEST(TestMocapC3DBadInput, ResidualFollowsTheUnits)
{
  // Residual word 2.0 with POINT:SCALE -0.1: residual 0.2 mm, so 0.0002 m.
  const std::string path = Save("residual.c3d", MakeFile(1, 2, [](File& f) {
    f.Ensure("POINT", "UNITS").SetString("mm");
  }));
  vtkNew<vtkMocapC3DReader> reader;
  reader->SetFileName(path.c_str());
  reader->SetOutputUnits("m");
  reader->Update();
  auto* residual = reader->GetOutput()->GetPointData()->GetArray("Residual");
  ASSERT_NE(residual, nullptr);
  EXPECT_NEAR(residual->GetTuple1(0), 0.0002, 1e-10); // the scale is the float -0.1f
  EXPECT_DOUBLE_EQ(reader->GetOutput()->GetPoint(0)[0], 0.001);
  EXPECT_EQ(vtkMocapTake::GetUnits(reader->GetOutput()), "m");
  // "M" is not metres (nor "Mm" millimetres): refused, as by every reader.
  mocap::testing::ExpectRejected<vtkMocapC3DReader>(
    path, "unknown OutputUnits 'M'", [](vtkMocapC3DReader* r) { r->SetOutputUnits("M"); });
}

TEST(TestMocapC3DBadInput, EventsGroupOfBKIN)
{
  // BKIN Dexterit-E keeps its events in EVENTS (not EVENT), TIMES in seconds.
  const std::string path = Save("bkin.c3d", MakeFile(1, 10, [](File& f) {
    f.Ensure("EVENTS", "USED").SetInt16({ 2 });
    f.Ensure("EVENTS", "LABELS").SetStrings({ "TARGET_ON", "REACH" }, 9);
    f.Ensure("EVENTS", "DESCRIPTIONS").SetStrings({ "target shown", "hand left" }, 12);
    f.Ensure("EVENTS", "TIMES").SetFloat({ 0.02f, 0.07f });
  }));
  vtkNew<vtkMocapC3DReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkFieldData* fd = reader->GetOutput()->GetFieldData();
  auto* labels = vtkStringArray::SafeDownCast(fd->GetAbstractArray("EventLabels"));
  auto* descriptions = vtkStringArray::SafeDownCast(fd->GetAbstractArray("EventDescriptions"));
  auto* times = vtkDataArray::SafeDownCast(fd->GetAbstractArray("EventTimes"));
  ASSERT_TRUE(labels && descriptions && times);
  ASSERT_EQ(labels->GetNumberOfValues(), 2);
  EXPECT_EQ(labels->GetValue(1), "REACH");
  EXPECT_EQ(descriptions->GetValue(0), "target shown");
  EXPECT_NEAR(times->GetTuple1(1), 0.07, 1e-7);
}
} // namespace
