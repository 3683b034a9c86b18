// vtkMocapTRCReader on every TRC in the shared corpus (values from MANIFEST.md: BTK's and
// OpenSim's tests and the files themselves), on each quirk of the format, and on bad input.
#include "MocapTRCFormat.h"
#include "MocapTakeArrays.h"
#include "MocapTakeView.h"
#include "MocapTestRead.h"
#include "MocapTestSupport.h"
#include "vtkMocapTRCReader.h"
#include "vtkMocapTake.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace
{
using Read = mocap::testing::ReadTake<vtkMocapTRCReader>;

// A file the reader must reject: an error naming the file and `where`, an error code, no take.
void ExpectRejected(const std::string& path, const std::string& where)
{
  mocap::testing::ExpectRejected<vtkMocapTRCReader>(path, where);
}

const char* const ExampleHeader = "PathFileType\t4\t(X/Y/Z)\tq.trc\n"
                                  "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\t"
                                  "OrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n";
} // namespace

TEST(TRCReader, BTKMotekTPose)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, "BTKData/TRCSamples/MOTEK/T.trc");
  Read r(path);
  ASSERT_TRUE(r.Bind());
  // BTK TRCFileReaderTest: 41 points, 89 frames, 30 Hz, mm; point 1 (LBHD) frame 3 x
  EXPECT_EQ(r.View.Joints(), 41);
  EXPECT_EQ(r.View.Frames(), 89);
  EXPECT_DOUBLE_EQ(r.View.FrameRate(), 30.0);
  EXPECT_EQ(vtkMocapTake::GetUnits(r.Take), "mm");
  EXPECT_EQ(r.View.JointNames()[0], "RFHD");
  EXPECT_EQ(r.View.JointNames()[1], "LBHD");
  EXPECT_NEAR(r.View.Position(3, 1).x(), -171.03949, 1e-6);
  EXPECT_DOUBLE_EQ(r.FieldValue("FrameTimes", 3), 0.1);
  EXPECT_DOUBLE_EQ(r.FieldValue("FrameNumbers", 3), 4.0);
  // the first value of the first row, read by hand
  EXPECT_DOUBLE_EQ(r.View.Position(0, 0).x(), -336.42437);
  EXPECT_EQ(vtkMocapTake::GetNumberOfMissingSamples(r.Take), 0);
  EXPECT_EQ(vtkMocapTake::GetFieldString(r.Take->GetFieldData(), "TRC:LineEnding"), "CRLF");
  EXPECT_EQ(vtkMocapTake::HasOrientation(r.Take), false);
  EXPECT_EQ(vtkMocapTake::Validate(r.Take), "");
}

TEST(TRCReader, OpenSimExampleFormatNaNAndBlanks)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, "opensim-core/OpenSim/Common/Test/exampleFormat.trc");
  Read r(path);
  ASSERT_TRUE(r.Bind());
  EXPECT_EQ(r.View.Joints(), 3);
  EXPECT_EQ(r.View.Frames(), 5);
  EXPECT_DOUBLE_EQ(r.View.FrameRate(), 100.0);
  EXPECT_DOUBLE_EQ(r.View.StartTime(), 0.01);
  EXPECT_EQ(vtkMocapTake::GetUnits(r.Take), "m");
  EXPECT_EQ(r.View.JointNames()[2], "marker3");
  // frame 1 (index 0): marker1 blank; frame 3 (index 2): marker2 "Nan nan NAN"
  EXPECT_EQ(r.View.Valid(0, 0), mocap::Missing);
  EXPECT_TRUE(std::isnan(r.View.Position(0, 0).x()));
  EXPECT_TRUE(std::isnan(r.View.Position(0, 0).z()));
  EXPECT_EQ(r.View.Valid(2, 1), mocap::Missing);
  EXPECT_TRUE(std::isnan(r.View.Position(2, 1).y()));
  EXPECT_EQ(vtkMocapTake::GetNumberOfMissingSamples(r.Take), 2);
  EXPECT_EQ(r.View.Valid(1, 0), mocap::Measured);
  EXPECT_DOUBLE_EQ(r.View.Position(1, 0).x(), -0.273);
  EXPECT_DOUBLE_EQ(r.View.Position(0, 1).z(), -1.71);
  // the last row has no newline
  EXPECT_DOUBLE_EQ(r.View.Position(4, 2).z(), -1.7);
  // the blank sample is remembered as blank (not NaN) for the writer
  EXPECT_EQ(r.FieldTuples("TRC:BlankSamples"), 1);
  EXPECT_EQ(r.FieldValue("TRC:BlankSamples", 0), 0.0);
}

TEST(TRCReader, OpenSimWalking2TimesAndNaNRows)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, "opensim-core/OpenSim/Common/Test/std_walking2_markers.trc");
  mocap::testing::ExpectVTKMessages expect;
  Read r(path);
  // rows are every 10th frame of a 250 Hz take: the reader says so
  EXPECT_NE(expect.Text().find("off the DataRate grid"), std::string::npos) << expect.Text();
  EXPECT_EQ(expect.Messages().size(), 1u) << expect.Text();
  ASSERT_TRUE(r.Bind());
  EXPECT_EQ(r.View.Joints(), 44);
  EXPECT_EQ(r.View.Frames(), 126);
  EXPECT_DOUBLE_EQ(r.View.FrameRate(), 250.0);
  EXPECT_EQ(vtkMocapTake::GetUnits(r.Take), "mm");
  EXPECT_EQ(r.View.JointNames()[0], "RTH1");
  EXPECT_EQ(r.View.JointNames()[1], "RFHD");
  EXPECT_DOUBLE_EQ(r.View.StartTime(), 0.0);
  // each row keeps its own time: 0, 0.04, ..., 4.96, then 4.992 (row 1248)
  EXPECT_DOUBLE_EQ(r.FieldValue("FrameTimes", 1), 0.04);
  EXPECT_DOUBLE_EQ(r.FieldValue("FrameTimes", 124), 4.96);
  EXPECT_DOUBLE_EQ(r.FieldValue("FrameTimes", 125), 4.992);
  EXPECT_DOUBLE_EQ(r.FieldValue("FrameNumbers", 125), 126.0);
  EXPECT_EQ(r.FieldTuples("FrameTimes"), 126);
  // the first 21 rows (0-0.8 s) and the last 3 are all NaN; the rows between are not
  auto allMissing = [&](vtkIdType f) {
    for (int j = 0; j < 44; ++j)
    {
      if (r.View.Valid(f, j) != mocap::Missing || !std::isnan(r.View.Position(f, j).x()))
      {
        return false;
      }
    }
    return true;
  };
  for (vtkIdType f = 0; f < 21; ++f)
  {
    EXPECT_TRUE(allMissing(f)) << "row " << f;
  }
  EXPECT_FALSE(allMissing(21));
  EXPECT_FALSE(allMissing(122));
  for (vtkIdType f = 123; f < 126; ++f)
  {
    EXPECT_TRUE(allMissing(f)) << "row " << f;
  }
  EXPECT_EQ(r.FieldTuples("TRC:BlankSamples"), 0);
}

TEST(TRCReader, Subject01PaddedCountsAndTrailingTabs)
{
  MOCAP_CORPUS_FILE_OR_SKIP(walk, "opensim-models/Pipelines/Gait2354_Simbody/subject01_walk1.trc");
  MOCAP_CORPUS_FILE_OR_SKIP(
    stat, "opensim-models/Pipelines/Gait2354_Simbody/subject01_static.trc");
  {
    Read r(walk); // "       151" and a tab at the end of every row: no warning
    ASSERT_TRUE(r.Bind());
    EXPECT_EQ(r.View.Joints(), 41);
    EXPECT_EQ(r.View.Frames(), 151);
    EXPECT_DOUBLE_EQ(r.View.FrameRate(), 60.0);
    EXPECT_EQ(vtkMocapTake::GetUnits(r.Take), "mm");
    EXPECT_EQ(r.View.JointNames()[0], "R.ASIS");
    EXPECT_EQ(r.View.JointNames()[2], "V.Sacral");
    // a trailing tab is not a 42nd marker nor a blank value: the last marker is measured
    EXPECT_EQ(r.View.Valid(0, 40), mocap::Measured);
  }
  {
    Read r(stat);
    ASSERT_TRUE(r.Bind());
    EXPECT_EQ(r.View.Joints(), 49);
    EXPECT_EQ(r.View.Frames(), 300);
    EXPECT_DOUBLE_EQ(r.View.FrameRate(), 60.0);
    EXPECT_DOUBLE_EQ(r.View.Position(0, 0).x(), 608.66431);
    EXPECT_DOUBLE_EQ(r.View.Position(1, 1).z(), -103.82729);
    EXPECT_DOUBLE_EQ(r.FieldValue("FrameTimes", 1), 0.017);
    EXPECT_EQ(r.View.Valid(299, 48), mocap::Measured);
  }
}

TEST(TRCReader, SpaceSeparatedHeaderWithRunsOfSpaces)
{
  const std::string path = mocap::testing::WriteTemporaryFile("spaces.trc",
    "PathFileType  4   (X/Y/Z)  spaces.trc\n"
    "DataRate   CameraRate NumFrames    NumMarkers Units\n"
    "120.0      120.0      2            2          mm\n"
    "Frame#  Time   A      B\n"
    "    X1 Y1 Z1    X2 Y2 Z2\n"
    "1  -0.5  1.5e2 2 3   4 5 6\n"
    "2  -0.491666667  1.5E+02 2 3   nan NaN NAN\n");
  Read r(path);
  ASSERT_TRUE(r.Bind());
  EXPECT_EQ(r.View.Joints(), 2);
  EXPECT_EQ(r.View.Frames(), 2);
  EXPECT_DOUBLE_EQ(r.View.FrameRate(), 120.0);
  EXPECT_DOUBLE_EQ(r.View.StartTime(), -0.5); // a negative start time
  EXPECT_DOUBLE_EQ(r.View.Position(0, 0).x(), 150.0);
  EXPECT_DOUBLE_EQ(r.View.Position(1, 0).x(), 150.0);
  EXPECT_DOUBLE_EQ(r.View.Position(0, 1).z(), 6.0);
  EXPECT_EQ(r.View.Valid(1, 1), mocap::Missing);
}

TEST(TRCReader, DoubledTabsCRLFAndNamesWithSpaces)
{
  const std::string path = mocap::testing::WriteTemporaryFile("tabs.trc",
    "PathFileType\t\t4\t(X/Y/Z)\ttabs.trc\r\n"
    "DataRate\t\tCameraRate\t\tNumFrames\t\tNumMarkers\t\tUnits\r\n"
    "50\t100\t3\t2\tm\r\n"
    "Frame#\tTime\tLeft Knee\t\t\tRight  Knee\t\t\r\n"
    "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\r\n"
    "\r\n"
    "1\t\t0\t\t+1.0\t\t2.0\t\t3.0\t\t4\t\t5\t\t6\r\n"
    "2\t0.02\t1E-3\t2e+0\t-3.5e-1\t\t\t\r\n"
    "3\t0.04\t-1.#IND\t-1.#IND\t-1.#IND\t7\t8\t9\r\n");
  Read r(path);
  ASSERT_TRUE(r.Bind());
  EXPECT_EQ(r.View.JointNames()[0], "Left Knee");
  EXPECT_EQ(r.View.JointNames()[1], "Right  Knee");
  EXPECT_EQ(r.View.Frames(), 3);
  EXPECT_DOUBLE_EQ(r.View.FrameRate(), 50.0);
  EXPECT_DOUBLE_EQ(r.FieldValue("CameraRate", 0), 100.0);
  EXPECT_EQ(vtkMocapTake::GetUnits(r.Take), "m");
  // row 1 has doubled tabs between every field
  EXPECT_DOUBLE_EQ(r.View.Position(0, 0).x(), 1.0);
  EXPECT_DOUBLE_EQ(r.View.Position(0, 1).z(), 6.0);
  EXPECT_DOUBLE_EQ(r.View.Position(1, 0).x(), 0.001);
  EXPECT_DOUBLE_EQ(r.View.Position(1, 0).z(), -0.35);
  EXPECT_EQ(r.View.Valid(1, 1), mocap::Missing); // blank fields
  EXPECT_EQ(r.View.Valid(2, 0), mocap::Missing); // MSVC's -1.#IND
  EXPECT_DOUBLE_EQ(r.View.Position(2, 1).y(), 8.0);
  EXPECT_EQ(vtkMocapTake::GetFieldString(r.Take->GetFieldData(), "TRC:LineEnding"), "CRLF");
}

TEST(TRCReader, CountsThatDisagreeWithTheRowsAreWarnedAbout)
{
  const std::string path = mocap::testing::WriteTemporaryFile("counts.trc",
    std::string(ExampleHeader) +
      "100\t100\t1000000000000\t3\tmm\t100\t1\t5\n"
      "Frame#\tTime\ta\t\t\tb\t\t\n"
      "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n"
      "1\t0\t1\t2\t3\t4\t5\t6\n"
      "2\t0.01\t1\t2\t3\n" // short: b missing
      "3\t0.02\t1\t2\t3\t4\t5\t6\t7\t8\t9\n"); // long: extra ignored
  mocap::testing::ExpectVTKMessages expect;
  Read r(path);
  ASSERT_TRUE(r.Bind());
  EXPECT_EQ(r.View.Frames(), 3);
  EXPECT_EQ(r.View.Joints(), 2);
  EXPECT_EQ(r.View.Valid(1, 1), mocap::Missing);
  EXPECT_TRUE(std::isnan(r.View.Position(1, 1).x()));
  EXPECT_DOUBLE_EQ(r.View.Position(2, 1).z(), 6.0);
  const std::string text = expect.Text();
  EXPECT_NE(text.find("NumFrames is 1000000000000 but the file has 3 data rows"),
    std::string::npos) << text;
  EXPECT_NE(text.find("NumMarkers is 3"), std::string::npos) << text;
  EXPECT_NE(text.find("fewer than"), std::string::npos) << text;
  EXPECT_NE(text.find("more than"), std::string::npos) << text;
  EXPECT_NE(text.find(path), std::string::npos) << text;
}

TEST(TRCReader, LoneCarriageReturnLineEnds)
{
  const std::string path = mocap::testing::WriteTemporaryFile("cr.trc",
    "PathFileType\t4\t(X/Y/Z)\tcr.trc\rDataRate\tNumFrames\tNumMarkers\tUnits\r"
    "10\t1\t1\tmm\rFrame#\tTime\tm\r\t\tX1\tY1\tZ1\r1\t0\t1\t2\t3\r");
  Read r(path);
  ASSERT_TRUE(r.Bind());
  EXPECT_EQ(r.View.Frames(), 1);
  EXPECT_DOUBLE_EQ(r.View.Position(0, 0).y(), 2.0);
}

TEST(TRCReader, OutputUnits)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, "BTKData/TRCSamples/MOTEK/T.trc");
  vtkNew<vtkMocapTRCReader> reader;
  reader->SetFileName(path.c_str());
  reader->SetOutputUnits("m");
  reader->Update();
  EXPECT_EQ(vtkMocapTake::GetUnits(reader->GetOutput()), "m");
  EXPECT_NEAR(reader->GetOutput()->GetPoint(3 * 41 + 1)[0], -0.17103949, 1e-12);
  reader->SetOutputUnits("furlong");
  mocap::testing::ExpectVTKMessages expect;
  reader->Update();
  EXPECT_NE(expect.Text().find("unknown OutputUnits 'furlong'"), std::string::npos)
    << expect.Text();
}

TEST(TRCReader, CanReadFile)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, "BTKData/TRCSamples/MOTEK/T.trc");
  EXPECT_EQ(vtkMocapTRCReader::CanReadFile(path.c_str()), 1);
  MOCAP_CORPUS_FILE_OR_SKIP(bvh, "bvh_anim/test_simple.bvh");
  EXPECT_EQ(vtkMocapTRCReader::CanReadFile(bvh.c_str()), 0);
  EXPECT_EQ(vtkMocapTRCReader::CanReadFile(mocap::testing::CorpusDir().c_str()), 0);
}

// ---- bad input: one test for each kind ----

TEST(TRCReaderBadInput, MissingFile)
{
  ExpectRejected(mocap::testing::TemporaryFile("no-such-file.trc"), "no such file");
}

TEST(TRCReaderBadInput, Directory)
{
  const std::string dir = mocap::testing::TemporaryFile("a-directory.trc");
  std::filesystem::create_directories(dir);
  ExpectRejected(dir, "is a directory");
}

TEST(TRCReaderBadInput, EmptyFile)
{
  ExpectRejected(mocap::testing::WriteTemporaryFile("empty.trc", ""), "empty");
}

TEST(TRCReaderBadInput, TruncatedInTheHeader)
{
  ExpectRejected(mocap::testing::WriteTemporaryFile("trunc1.trc",
                   "PathFileType\t4\t(X/Y/Z)\tq.trc\nDataRate\tCameraRate\tNumFr"),
    "line 3: the file ends inside the header");
  ExpectRejected(mocap::testing::WriteTemporaryFile(
                   "trunc2.trc", std::string(ExampleHeader) + "100\t100\t5\t1\tmm\t100\t1\t5\n"),
    "line 4");
  ExpectRejected(mocap::testing::WriteTemporaryFile("trunc3.trc",
                   std::string(ExampleHeader) + "100\t100\t5\t1\tmm\t100\t1\t5\n" +
                     "Frame#\tTime\tm\n\t\tX1\tY1\tZ1\n"),
    "header but no data rows");
}

TEST(TRCReaderBadInput, TruncatedInARowReadsWhatIsThere)
{
  const std::string path = mocap::testing::WriteTemporaryFile("trunc4.trc",
    std::string(ExampleHeader) + "100\t100\t2\t2\tmm\t100\t1\t2\n" +
      "Frame#\tTime\ta\t\t\tb\n\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n1\t0\t1\t2\t3\t4\t5\t6\n2\t0.01\t1\t2");
  mocap::testing::ExpectVTKMessages expect;
  Read r(path);
  ASSERT_TRUE(r.Bind());
  EXPECT_EQ(r.View.Frames(), 2);
  EXPECT_EQ(r.View.Valid(1, 0), mocap::Missing); // z is cut off: the sample is missing
  EXPECT_EQ(r.View.Valid(1, 1), mocap::Missing);
  EXPECT_NE(expect.Text().find("fewer than"), std::string::npos) << expect.Text();
}

TEST(TRCReaderBadInput, Garbage)
{
  std::string bytes;
  for (int i = 0; i < 4096; ++i)
  {
    bytes.push_back(static_cast<char>((i * 7919) % 251));
  }
  ExpectRejected(mocap::testing::WriteTemporaryFile("garbage.trc", bytes), "line 1");
  ExpectRejected(mocap::testing::WriteTemporaryFile("garbage2.trc",
                   std::string(ExampleHeader) + "100\t100\t2\t1\tmm\t100\t1\t2\n" +
                     "Frame#\tTime\tm\n\t\tX1\tY1\tZ1\n1\t0\t1\t2\t3\n2\t0.01\t1\tzz\t3\n"),
    "line 7, column 4");
}

TEST(TRCReaderBadInput, HugeDeclaredCounts)
{
  // NumFrames / NumMarkers far beyond the file: never used to allocate, only compared
  const std::string path = mocap::testing::WriteTemporaryFile("huge.trc",
    std::string(ExampleHeader) +
      "100\t100\t9223372036854775807\t2147483647\tmm\t100\t1\t1e300\n" +
      "Frame#\tTime\tm\n\t\tX1\tY1\tZ1\n1\t0\t1\t2\t3\n");
  mocap::testing::ExpectVTKMessages expect;
  Read r(path);
  ASSERT_TRUE(r.Bind());
  EXPECT_EQ(r.View.Frames(), 1);
  EXPECT_EQ(r.View.Joints(), 1);
  EXPECT_NE(expect.Text().find("NumFrames"), std::string::npos);
  EXPECT_NE(expect.Text().find("NumMarkers"), std::string::npos);

  // many markers and rows that all stop short: the padding is bounded by the file's size
  std::string names = "Frame#\tTime";
  for (int m = 0; m < 20000; ++m)
  {
    names += "\tm" + std::to_string(m) + "\t\t";
  }
  std::string rows;
  for (int f = 0; f < 20000; ++f)
  {
    rows += std::to_string(f + 1) + "\t" + std::to_string(f * 0.01) + "\n";
  }
  ExpectRejected(mocap::testing::WriteTemporaryFile("short-rows.trc",
                   std::string(ExampleHeader) + "100\t100\t1\t1\tmm\t100\t1\t1\n" + names +
                     "\n\n" + rows),
    "too many rows shorter");
}

TEST(TRCReaderBadInput, NaNAndInfText)
{
  const std::string head = std::string(ExampleHeader) + "100\t100\t1\t1\tmm\t100\t1\t1\n" +
    "Frame#\tTime\tm\n\t\tX1\tY1\tZ1\n";
  ExpectRejected(mocap::testing::WriteTemporaryFile("inf.trc", head + "1\t0\t1\tinf\t3\n"),
    "is infinite");
  ExpectRejected(
    mocap::testing::WriteTemporaryFile("big.trc", head + "1\t0\t1\t1e999\t3\n"), "is infinite");
  ExpectRejected(mocap::testing::WriteTemporaryFile("nantime.trc", head + "1\tNaN\t1\t2\t3\n"),
    "line 6: Time 'NaN'");
  ExpectRejected(mocap::testing::WriteTemporaryFile("nanrate.trc",
                   std::string(ExampleHeader) + "nan\t100\t1\t1\tmm\t100\t1\t1\n" +
                     "Frame#\tTime\tm\n\t\tX1\tY1\tZ1\n1\t0\t1\t2\t3\n"),
    "DataRate 'nan'");
  ExpectRejected(mocap::testing::WriteTemporaryFile("infrate.trc",
                   std::string(ExampleHeader) + "-inf\t100\t1\t1\tmm\t100\t1\t1\n" +
                     "Frame#\tTime\tm\n\t\tX1\tY1\tZ1\n1\t0\t1\t2\t3\n"),
    "DataRate '-inf'");
}

TEST(TRCFormat, ParseNumber)
{
  using mocap::trc::NumberKind;
  double v = 0.0;
  auto kind = [&](const std::string& s) { return mocap::trc::ParseNumber(s.data(), s.size(), v); };
  EXPECT_EQ(kind("-171.03949"), NumberKind::Value);
  EXPECT_DOUBLE_EQ(v, -171.03949);
  EXPECT_EQ(kind(" +1.5E-3\r"), NumberKind::Value);
  EXPECT_DOUBLE_EQ(v, 0.0015);
  EXPECT_EQ(kind(".5"), NumberKind::Value);
  EXPECT_EQ(kind("nAn"), NumberKind::NaN);
  EXPECT_EQ(kind("-nan"), NumberKind::NaN);
  EXPECT_EQ(kind("1.#QNAN"), NumberKind::NaN);
  EXPECT_EQ(kind("   "), NumberKind::Blank);
  EXPECT_EQ(kind("Infinity"), NumberKind::Infinite);
  EXPECT_EQ(kind("1e400"), NumberKind::Infinite);
  EXPECT_EQ(kind("1,5"), NumberKind::Bad);
  EXPECT_EQ(kind("0x10"), NumberKind::Bad);
  EXPECT_EQ(kind("+-1"), NumberKind::Bad);
  EXPECT_EQ(kind("1e-400"), NumberKind::Value);
}
TEST(TRCReader, ReparsesAChangedFile)
{
  auto file = [](const std::string& rows, int frames) {
    return "PathFileType\t4\t(X/Y/Z)\tc.trc\n"
           "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n"
           "100\t100\t" +
      std::to_string(frames) +
      "\t1\tmm\n"
      "Frame#\tTime\tM\t\t\n"
      "\t\tX1\tY1\tZ1\n" +
      rows;
  };
  const std::string path =
    mocap::testing::WriteTemporaryFile("changed.trc", file("1\t0\t1\t2\t3\n", 1));
  vtkNew<vtkMocapTRCReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_EQ(vtkMocapTake::GetNumberOfFrames(reader->GetOutput()), 1);

  // a longer file under the same name
  mocap::testing::WriteTemporaryFile(
    "changed.trc", file("1\t0\t1\t2\t3\n2\t0.01\t4\t5\t6\n", 2));
  reader->Modified();
  reader->Update();
  EXPECT_EQ(vtkMocapTake::GetNumberOfFrames(reader->GetOutput()), 2);

  // the same size, a later time
  mocap::testing::WriteTemporaryFile(
    "changed.trc", file("1\t0\t7\t8\t9\n2\t0.01\t4\t5\t6\n", 2));
  std::filesystem::last_write_time(
    path, std::filesystem::last_write_time(path) + std::chrono::seconds(2));
  reader->Modified();
  reader->Update();
  double p[3] = { 0.0, 0.0, 0.0 };
  reader->GetOutput()->GetPoint(0, p);
  EXPECT_DOUBLE_EQ(p[0], 7.0);
}

// ---- files from other tools and hostile files (issues 8 and 9) ----

TEST(TRCReader, FirstLineSeparatedBySpaces)
{
  // OpenSim's Rajagopal example: "PathFileType  4<TAB>(X/Y/Z)<TAB>..." (spaces after the key).
  const std::string path = mocap::testing::WriteTemporaryFile("spaces.trc",
    "PathFileType  4\t(X/Y/Z)\tmarkers.trc\n"
    "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n"
    "100\t100\t2\t1\tm\n"
    "Frame#\tTime\tRASI\t\t\n"
    "\t\tX1\tY1\tZ1\n"
    "1\t0\t1\t2\t3\n"
    "2\t0.01\t4\t5\t6\n");
  Read r(path);
  ASSERT_TRUE(r.Bind());
  EXPECT_EQ(r.View.Frames(), 2);
  EXPECT_EQ(r.View.JointNames()[0], "RASI");
  EXPECT_DOUBLE_EQ(r.View.Position(1, 0).z(), 6.0);
  EXPECT_EQ(r.Reader->GetErrorCode(), vtkErrorCode::NoError);
}

TEST(TRCReader, NoMarkersIsATakeOfFramesWithoutJoints)
{
  // NumMarkers 0 and only the Frame# and Time columns: BTK reads it as frames, no markers.
  const std::string path = mocap::testing::WriteTemporaryFile("nomarkers.trc",
    "PathFileType\t4\t(X/Y/Z)\tempty.trc\n"
    "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n"
    "50\t50\t3\t0\tmm\n"
    "Frame#\tTime\n"
    "\n"
    "1\t0.00\n2\t0.02\n3\t0.04\n");
  Read r(path);
  ASSERT_TRUE(r.Bind());
  EXPECT_EQ(r.View.Joints(), 0);
  EXPECT_EQ(r.View.Frames(), 3);
  EXPECT_EQ(vtkMocapTake::GetNumberOfFrames(r.Take), 3);
  EXPECT_DOUBLE_EQ(r.View.FrameRate(), 50.0);
}

TEST(TRCReader, InformationFromTheHeader)
{
  // A file larger than the header prefix, whose last row is damaged: UpdateInformation answers
  // from the header (NumFrames, DataRate, the names, the first Time) without reading the rows.
  std::string text = "PathFileType\t4\t(X/Y/Z)\tbig.trc\n"
                     "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n"
                     "200\t200\t60000\t1\tmm\n"
                     "Frame#\tTime\tM\t\t\n"
                     "\t\tX1\tY1\tZ1\n";
  for (int f = 0; f < 59999; ++f)
  {
    text += std::to_string(f + 1) + "\t" + std::to_string(0.25 + f / 200.0) +
      "\t1.000000\t2.000000\t3.000000\n";
  }
  text += "60000\t300.245\t1\tbad\t3\n";
  const std::string path = mocap::testing::WriteTemporaryFile("big.trc", text);
  vtkNew<vtkMocapTRCReader> reader;
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  EXPECT_EQ(reader->GetErrorCode(), vtkErrorCode::NoError);
  vtkIdType frames = 0;
  int joints = 0;
  double rate = 0.0, start = 0.0;
  ASSERT_TRUE(vtkMocapTake::GetTakeInformation(
    reader->GetOutputInformation(0), frames, joints, rate, start));
  EXPECT_EQ(frames, 60000);
  EXPECT_EQ(joints, 1);
  EXPECT_DOUBLE_EQ(rate, 200.0);
  EXPECT_DOUBLE_EQ(start, 0.25);
  mocap::testing::ExpectVTKMessages expect;
  reader->Update();
  EXPECT_EQ(reader->GetErrorCode(), vtkErrorCode::FileFormatError);
  EXPECT_NE(expect.Text().find("'bad' is not a number"), std::string::npos) << expect.Text();
}

TEST(TRCReader, LongBlankLineCostsNoMemoryBeyondItsBytes)
{
  // 64 MB of tabs on one line made one 16-byte field per tab (22x the line in memory, 2.2 GB
  // for 100 MB). Parsed in a child whose address space is capped at what it uses now plus
  // 256 MB, so that the old cost fails the test with bad_alloc.
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves the address space this test caps";
#else
  std::string text = "PathFileType\t4\t(X/Y/Z)\tblank.trc\n"
                     "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n"
                     "100\t100\t2\t1\tmm\n"
                     "Frame#\tTime\tM\t\t\n"
                     "\t\tX1\tY1\tZ1\n"
                     "1\t0\t1\t2\t3\n";
  text += std::string(64u << 20, '\t') + "\n";
  text += "2\t0.01\t4\t5\t6\n";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0)
  {
    long pages = 0;
    std::ifstream("/proc/self/statm") >> pages;
    const rlim_t cap = static_cast<rlim_t>(pages) * ::sysconf(_SC_PAGESIZE) + (256u << 20);
    const struct rlimit limit = { cap, cap };
    ::setrlimit(RLIMIT_AS, &limit);
    int status = 3;
    try
    {
      mocap::trc::Table table;
      std::string error;
      std::vector<std::string> warnings;
      const bool ok = mocap::trc::Parse(text.data(), text.size(), table, error, warnings);
      status = ok && table.Frames() == 2 ? 0 : 1;
    }
    catch (const std::bad_alloc&)
    {
      status = 2;
    }
    ::_exit(status);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: wrong result, 2: out of memory";
#endif
}
