// vtkMocapSensorTableReader on tables written by hand for each rule of
// Documentation/SensorTable.md, on a table in vtkMocapCSVWriter's layout, and on bad input.
#include "MocapSensorTable.h"
#include "MocapTakeArrays.h"
#include "MocapTakeView.h"
#include "MocapTestRead.h"
#include "MocapTestSupport.h"
#include "vtkMocapSensorTableReader.h"
#include "vtkMocapTake.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace
{
using Read = mocap::testing::ReadTake<vtkMocapSensorTableReader>;

void ExpectRejected(const std::string& path, const std::string& where)
{
  mocap::testing::ExpectRejected<vtkMocapSensorTableReader>(path, where);
}

const std::string Header = "MocapSensorTable,1\nFrameRate,100\nUnits,mm\nUpAxis,Y\n"
                           "Orientation,quaternion\n";
} // namespace

TEST(SensorTableReader, QuaternionCSV)
{
  const std::string path = mocap::testing::WriteTemporaryFile("quat.csv",
    Header + "Subject,S01\n# a comment line\n"
             "frame,time,head.x,head.y,head.z,head.qw,head.qx,head.qy,head.qz,"
             "waist.qw,waist.qx,waist.qy,waist.qz,waist.x,waist.y,waist.z\n"
             "0,-0.02,1,2,3,1,0,0,0,0,0,0,2,10,20,30\n"
             "1,-0.01,1.5e1,2,3,0.70710678118654757,0.70710678118654757,0,0,,,,,NaN,nan,NAN\n"
             "2,0,4,5,6,1,0,0,0,1,0,0,0,,20,30\n");
  // the partial sample at frame 2 and the quaternion (0,0,0,2) are warned about
  mocap::testing::ExpectVTKMessages expect;
  Read r(path);
  ASSERT_TRUE(r.Bind());
  EXPECT_NE(expect.Text().find("1 samples have some but not all"), std::string::npos)
    << expect.Text();
  EXPECT_NE(expect.Text().find("1 quaternions are not of unit length"), std::string::npos)
    << expect.Text();
  EXPECT_EQ(expect.Messages().size(), 2u) << expect.Text();
  EXPECT_EQ(r.View.Joints(), 2);
  EXPECT_EQ(r.View.JointNames()[0], "head");
  EXPECT_EQ(r.View.JointNames()[1], "waist");
  EXPECT_EQ(r.View.Frames(), 3);
  EXPECT_DOUBLE_EQ(r.View.FrameRate(), 100.0);
  EXPECT_DOUBLE_EQ(r.View.StartTime(), -0.02);
  EXPECT_EQ(vtkMocapTake::GetUnits(r.Take), "mm");
  EXPECT_EQ(r.Field("MeasuredQuantities"), "Position,Orientation");
  EXPECT_EQ(r.Field("SensorTable:Subject"), "S01");
  EXPECT_DOUBLE_EQ(r.View.Position(1, 0).x(), 15.0);
  EXPECT_DOUBLE_EQ(r.View.Position(0, 1).z(), 30.0);
  // (0,0,0,2) is normalized to (0,0,0,1)
  EXPECT_DOUBLE_EQ(r.View.Orientation(0, 1).z(), 1.0);
  EXPECT_DOUBLE_EQ(r.View.Orientation(1, 0).x(), std::sqrt(0.5));
  // frame 1: waist blank orientation and NaN position -> missing, all NaN
  EXPECT_EQ(r.View.Valid(1, 1), mocap::Missing);
  EXPECT_TRUE(std::isnan(r.View.Position(1, 1).y()));
  EXPECT_TRUE(std::isnan(r.View.OrientationWXYZ()[4 * r.View.Index(1, 1)]));
  // frame 2: waist x blank only -> the whole sample missing
  EXPECT_EQ(r.View.Valid(2, 1), mocap::Missing);
  EXPECT_TRUE(std::isnan(r.View.Position(2, 1).y()));
  EXPECT_EQ(r.View.Valid(2, 0), mocap::Measured);
  EXPECT_EQ(vtkMocapTake::GetNumberOfMissingSamples(r.Take), 2);
}

TEST(SensorTableReader, EulerTSVIntrinsicAndExtrinsic)
{
  // rz = 90, rx = 90 (deg). Intrinsic ZXY: R = Rz Rx Ry takes +Y to +Z; extrinsic ZXY:
  // R = Ry Rx Rz takes +Y to -X.
  const std::string body = "frame\ttime\tknee.x\tknee.y\tknee.z\tknee.rx\tknee.ry\tknee.rz\n"
                           "0\t0\t0\t0\t0\t90\t0\t90\n";
  for (const char* kind : { "intrinsic", "extrinsic" })
  {
    SCOPED_TRACE(kind);
    const std::string path = mocap::testing::WriteTemporaryFile(std::string(kind) + ".tsv",
      std::string("MocapSensorTable\t1\nFrameRate\t60\nUnits\tm\nOrientation\teuler\tZXY\t") +
        kind + "\tdeg\n" + body);
    Read r(path);
    ASSERT_TRUE(r.Bind());
    const Eigen::Vector3d y = r.View.Orientation(0, 0) * Eigen::Vector3d::UnitY();
    const Eigen::Vector3d expected = std::string(kind) == "intrinsic"
      ? Eigen::Vector3d::UnitZ()
      : Eigen::Vector3d(-1.0, 0.0, 0.0);
    EXPECT_NEAR((y - expected).norm(), 0.0, 1e-12) << y.transpose();
    EXPECT_EQ(r.Field("OrientationConvention"), std::string("euler zxy ") + kind + " deg");
  }
  // radians: rz = pi/2 alone turns +X onto +Y
  const std::string path = mocap::testing::WriteTemporaryFile("rad.csv",
    "MocapSensorTable,1\nFrameRate,60\nUnits,m\nOrientation,euler,XYZ,intrinsic,rad\n"
    "time,a.rx,a.ry,a.rz,a.x,a.y,a.z\n0,0,0,1.5707963267948966,0,0,0\n");
  Read r(path);
  ASSERT_TRUE(r.Bind());
  EXPECT_NEAR(
    (r.View.Orientation(0, 0) * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(),
    0.0, 1e-12);
}

TEST(SensorTableReader, OrientationOnlyAndPositionOnly)
{
  const std::string only = mocap::testing::WriteTemporaryFile("orient.csv",
    "MocapSensorTable,1\nFrameRate,50\ntime,imu.qw,imu.qx,imu.qy,imu.qz\n0,1,0,0,0\n"
    "0.02,nan,nan,nan,nan\n");
  Read r(only);
  ASSERT_TRUE(r.Bind());
  EXPECT_EQ(r.Field("MeasuredQuantities"), "Orientation");
  EXPECT_TRUE(std::isnan(r.View.Position(0, 0).x()));
  EXPECT_EQ(r.View.Valid(0, 0), mocap::Measured);
  EXPECT_EQ(r.View.Valid(1, 0), mocap::Missing);

  const std::string positions = mocap::testing::WriteTemporaryFile("pos.csv",
    "MocapSensorTable,1\nFrameRate,50\nUnits,cm\ntime,m.x,m.y,m.z\n0,1,2,3\n0.02,4,5,6\n");
  Read p(positions);
  ASSERT_TRUE(p.Bind());
  EXPECT_FALSE(vtkMocapTake::HasOrientation(p.Take));
  EXPECT_EQ(p.Field("MeasuredQuantities"), "Position");
  EXPECT_DOUBLE_EQ(p.View.Position(1, 0).y(), 5.0);
}

TEST(SensorTableReader, ReadsTheCSVWriterLayout)
{
  // vtkMocapCSVWriter's layout: no header lines, positions of all joints then orientations,
  // missing samples as empty fields, quoted names
  const std::string path = mocap::testing::WriteTemporaryFile("csvwriter.csv",
    "frame,time,\"a,b.x\",\"a,b.y\",\"a,b.z\",c.x,c.y,c.z,\"a,b.qw\",\"a,b.qx\",\"a,b.qy\","
    "\"a,b.qz\",c.qw,c.qx,c.qy,c.qz\r\n"
    "0,0.5,1,2,3,,,,1,0,0,0,,,,\r\n"
    "1,0.625,4,5,6,7,8,9,1,0,0,0,0,1,0,0\r\n");
  mocap::testing::ExpectVTKMessages expect;
  Read r(path);
  ASSERT_TRUE(r.Bind());
  EXPECT_NE(expect.Text().find("no frame rate line; using 8 Hz"), std::string::npos)
    << expect.Text();
  EXPECT_NE(expect.Text().find("no Units line"), std::string::npos) << expect.Text();
  EXPECT_EQ(r.View.JointNames()[0], "a,b");
  EXPECT_DOUBLE_EQ(r.View.FrameRate(), 8.0);
  EXPECT_EQ(r.View.Valid(0, 1), mocap::Missing);
  EXPECT_DOUBLE_EQ(r.View.Position(1, 1).z(), 9.0);
  EXPECT_DOUBLE_EQ(r.View.Orientation(1, 1).x(), 1.0);
}

TEST(SensorTableReader, OutputUnits)
{
  const std::string path = mocap::testing::WriteTemporaryFile("units.csv",
    "MocapSensorTable,1\nFrameRate,50\nUnits,cm\ntime,m.x,m.y,m.z\n0,1,2,3\n");
  vtkNew<vtkMocapSensorTableReader> reader;
  reader->SetFileName(path.c_str());
  reader->SetOutputUnits("mm");
  reader->Update();
  EXPECT_EQ(vtkMocapTake::GetUnits(reader->GetOutput()), "mm");
  EXPECT_DOUBLE_EQ(reader->GetOutput()->GetPoint(0)[2], 30.0);
}

// UpAxis is an axis with an optional sign, any case: "-z" is the take's "-Z", "+x" its "X".
TEST(SensorTableReader, SignedUpAxis)
{
  for (const auto& [text, axis] : { std::make_pair("-z", "-Z"), std::make_pair("+x", "X"),
         std::make_pair("-Y", "-Y"), std::make_pair("Z", "Z") })
  {
    const std::string path = mocap::testing::WriteTemporaryFile("up.csv",
      "MocapSensorTable,1\nFrameRate,50\nUnits,m\nUpAxis," + std::string(text) +
        "\ntime,m.x,m.y,m.z\n0,1,2,3\n");
    vtkNew<vtkMocapSensorTableReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    ASSERT_EQ(reader->GetErrorCode(), 0) << text;
    EXPECT_EQ(vtkMocapTake::GetUpAxis(reader->GetOutput()), axis) << text;
  }
  for (const char* bad : { "--Z", "-", "+", "-W", "Z-", "-ZZ" })
  {
    ExpectRejected(mocap::testing::WriteTemporaryFile("badup.csv",
                     "MocapSensorTable,1\nFrameRate,50\nUpAxis," + std::string(bad) +
                       "\ntime,m.x,m.y,m.z\n0,1,2,3\n"),
      "line 3: UpAxis '" + std::string(bad) + "' is not X, Y or Z");
  }
}

TEST(SensorTableFormat, FormatReadsBackExactly)
{
  mocap::sensors::Table t;
  t.SensorNames = { "left hand", "a\"b" };
  t.HasPosition = t.HasOrientation = true;
  t.FrameRate = 120.0;
  t.Units = "mm";
  t.Times = { -0.5, -0.5 + 1.0 / 120.0 };
  t.Positions = { 0.1, 0.2, 0.3, 1e-9, -1e9, 3, 4, 5, 6, 7, 8, 9 };
  const double h = std::sqrt(0.5);
  t.Orientations = { 1, 0, 0, 0, h, h, 0, 0, h, 0, h, 0, 0, 0, 0, 1 };
  t.Valid = { 1, 1, 1, 1 };
  std::string error;
  const std::string text = mocap::sensors::FormatSensorTable(t, {}, error);
  ASSERT_FALSE(text.empty()) << error;
  mocap::sensors::Table back;
  std::vector<std::string> warnings;
  ASSERT_TRUE(mocap::sensors::ParseSensorTable(text.data(), text.size(), back, error, warnings))
    << error;
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(back.SensorNames, t.SensorNames);
  EXPECT_EQ(back.Positions, t.Positions);
  EXPECT_EQ(back.Times, t.Times);
  for (std::size_t i = 0; i < t.Orientations.size(); ++i)
  {
    EXPECT_NEAR(back.Orientations[i], t.Orientations[i], 1e-15);
  }
}

TEST(SensorTableFormat, NoHeaderLongerThanAReaderReads)
{
  // Found by fuzzing: a table parsed with 995 metadata lines was formatted with its 5 standard
  // header lines on top, and the result was refused ("no column row ... in the first 1000
  // header lines"). Formatting now refuses what cannot be read back; 1000 lines still work.
  mocap::sensors::Table t;
  t.SensorNames = { "s" };
  t.HasOrientation = true;
  t.FrameRate = 100.0;
  t.Times = { 0.0 };
  t.Orientations = { 1, 0, 0, 0 };
  t.Valid = { 1 };
  for (int k = 0; k < 997; ++k) // + MocapSensorTable, FrameRate, UpAxis, Orientation = 1001
  {
    t.Metadata.emplace_back("Key" + std::to_string(k), "v");
  }
  std::string error;
  EXPECT_TRUE(mocap::sensors::FormatSensorTable(t, {}, error).empty());
  EXPECT_EQ(error, "the table would have 1001 header lines; a sensor table has at most 1000");
  t.Metadata.pop_back(); // 1000 header lines
  const std::string text = mocap::sensors::FormatSensorTable(t, {}, error);
  ASSERT_FALSE(text.empty()) << error;
  mocap::sensors::Table back;
  std::vector<std::string> warnings;
  EXPECT_TRUE(mocap::sensors::ParseSensorTable(text.data(), text.size(), back, error, warnings))
    << error;
  EXPECT_EQ(back.Frames(), 1u);
}

// ---- bad input ----

TEST(SensorTableReaderBadInput, MissingFile)
{
  ExpectRejected(mocap::testing::TemporaryFile("no-such.csv"), "no such file");
}

TEST(SensorTableReaderBadInput, Directory)
{
  const std::string dir = mocap::testing::TemporaryFile("dir.csv");
  std::filesystem::create_directories(dir);
  ExpectRejected(dir, "is a directory");
}

TEST(SensorTableReaderBadInput, Empty)
{
  ExpectRejected(mocap::testing::WriteTemporaryFile("empty.csv", ""), "empty");
  ExpectRejected(mocap::testing::WriteTemporaryFile("blank.csv", "\n\n# only a comment\n"),
    "the file ends before the column row");
}

TEST(SensorTableReaderBadInput, Truncated)
{
  ExpectRejected(mocap::testing::WriteTemporaryFile("trunc1.csv", Header),
    "the file ends before the column row");
  ExpectRejected(mocap::testing::WriteTemporaryFile("trunc2.csv",
                   Header + "time,a.x,a.y,a.z,a.qw,a.qx,a.qy,a.qz\n"),
    "no data rows");
  // cut inside the last row: read what is there, warn, the cut sample is missing
  const std::string path = mocap::testing::WriteTemporaryFile("trunc3.csv",
    Header + "time,a.x,a.y,a.z,a.qw,a.qx,a.qy,a.qz\n0,1,2,3,1,0,0,0\n0.01,1,2,3,1,0");
  mocap::testing::ExpectVTKMessages expect;
  Read r(path);
  ASSERT_TRUE(r.Bind());
  EXPECT_EQ(r.View.Frames(), 2);
  EXPECT_EQ(r.View.Valid(1, 0), mocap::Missing);
  EXPECT_NE(expect.Text().find("fewer fields"), std::string::npos) << expect.Text();
}

TEST(SensorTableReaderBadInput, Garbage)
{
  std::string bytes;
  for (int i = 0; i < 2048; ++i)
  {
    bytes.push_back(static_cast<char>((i * 7919 + 13) % 256));
  }
  ExpectRejected(mocap::testing::WriteTemporaryFile("garbage.csv", bytes), "not a sensor table");
  ExpectRejected(
    mocap::testing::WriteTemporaryFile("badcol.csv", Header + "time,a.x,a.y,a.z,a.speed\n0,1"),
    "line 6, column 5: 'a.speed'");
  ExpectRejected(mocap::testing::WriteTemporaryFile("badval.csv",
                   Header + "time,a.x,a.y,a.z,a.qw,a.qx,a.qy,a.qz\n0,1,2,3,1,0,0,zero\n"),
    "line 7, column 8: 'zero' is not a number");
  ExpectRejected(mocap::testing::WriteTemporaryFile("quote.csv",
                   Header + "time,\"a.x,a.y,a.z,a.qw,a.qx,a.qy,a.qz\n"),
    "no closing quote");
  ExpectRejected(mocap::testing::WriteTemporaryFile(
                   "mixed.csv", Header + "time,a.x,a.y,a.z,b.x,b.y\n0,1,2,3,4,5\n"),
    "the same set");
  ExpectRejected(mocap::testing::WriteTemporaryFile("eulernospec.csv",
                   "FrameRate,10\nUnits,m\ntime,a.rx,a.ry,a.rz\n0,1,2,3\n"),
    "need an Orientation line");
  ExpectRejected(mocap::testing::WriteTemporaryFile("badseq.csv",
                   "FrameRate,10\nOrientation,euler,ZXZ,intrinsic,deg\ntime,a.rx,a.ry,a.rz\n"),
    "each of X, Y and Z once");
  ExpectRejected(mocap::testing::WriteTemporaryFile("zeroq.csv",
                   Header + "time,a.x,a.y,a.z,a.qw,a.qx,a.qy,a.qz\n0,1,2,3,0,0,0,0\n"),
    "no length");
}

TEST(SensorTableReaderBadInput, HugeCounts)
{
  // endless header lines are not a sensor table
  std::string lines = "MocapSensorTable,1\n";
  for (int i = 0; i < 1500; ++i)
  {
    lines += "Key" + std::to_string(i) + ",value\n";
  }
  ExpectRejected(mocap::testing::WriteTemporaryFile("longheader.csv", lines), "no column row");
  // many columns, rows that all stop short: padding bounded by the file's size
  std::string columns = "FrameRate,10\nOrientation,quaternion\ntime";
  for (int s = 0; s < 5000; ++s)
  {
    for (const char* c : { ".qw", ".qx", ".qy", ".qz" })
    {
      columns += ",s" + std::to_string(s) + c;
    }
  }
  std::string rows;
  for (int f = 0; f < 5000; ++f)
  {
    rows += std::to_string(f) + "\n";
  }
  ExpectRejected(mocap::testing::WriteTemporaryFile("short.csv", columns + "\n" + rows),
    "too many rows shorter");
}

TEST(SensorTableReaderBadInput, NaNAndInfText)
{
  const std::string cols = "time,a.x,a.y,a.z,a.qw,a.qx,a.qy,a.qz\n";
  ExpectRejected(
    mocap::testing::WriteTemporaryFile("inf.csv", Header + cols + "0,1,2,-inf,1,0,0,0\n"),
    "is infinite");
  ExpectRejected(
    mocap::testing::WriteTemporaryFile("nantime.csv", Header + cols + "nan,1,2,3,1,0,0,0\n"),
    "the time 'nan'");
  ExpectRejected(mocap::testing::WriteTemporaryFile(
                   "nanrate.csv", "FrameRate,NaN\nUnits,m\n" + cols + "0,1,2,3,1,0,0,0\n"),
    "FrameRate 'NaN'");
  ExpectRejected(mocap::testing::WriteTemporaryFile(
                   "infrate.csv", "FrameRate,inf\nUnits,m\n" + cols + "0,1,2,3,1,0,0,0\n"),
    "FrameRate 'inf'");
  ExpectRejected(mocap::testing::WriteTemporaryFile(
                   "norate.csv", "MocapSensorTable,1\nUnits,m\n" + cols + "0,1,2,3,1,0,0,0\n"),
    "no frame rate");
}
