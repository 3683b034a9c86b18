// vtkMocapOpenSimSTOReader on OpenSim's orientation_quats.sto (OpenSense), on OpenSim's scalar
// .sto files (which it must refuse clearly), on Vec3 and NaN cells, and on bad input.
#include "MocapTakeArrays.h"
#include "MocapTakeView.h"
#include "MocapTestRead.h"
#include "MocapTestSupport.h"
#include "vtkMocapOpenSimSTOReader.h"
#include "vtkMocapTake.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace
{
using Read = mocap::testing::ReadTake<vtkMocapOpenSimSTOReader>;

void ExpectRejected(const std::string& path, const std::string& where)
{
  mocap::testing::ExpectRejected<vtkMocapOpenSimSTOReader>(path, where);
}

const std::string Header =
  "DataRate=50.000000\nDataType=Quaternion\nversion=3\nOpenSimVersion=4.2\nendheader\n";
} // namespace

TEST(OpenSimSTOReader, OrientationQuats)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, "opensim-core/OpenSim/Tests/shared/orientation_quats.sto");
  Read r(path);
  ASSERT_TRUE(r.Bind());
  EXPECT_EQ(vtkMocapTake::Validate(r.Take), "");
  // MANIFEST: 7 IMUs at 100 Hz, 6 rows, w,x,y,z per cell
  EXPECT_EQ(r.View.Joints(), 7);
  EXPECT_EQ(r.View.Frames(), 6);
  EXPECT_DOUBLE_EQ(r.View.FrameRate(), 100.0);
  EXPECT_DOUBLE_EQ(r.View.StartTime(), 0.0);
  EXPECT_EQ(r.View.JointNames()[0], "pelvis_imu");
  EXPECT_EQ(r.View.JointNames()[6], "calcn_r_imu");
  EXPECT_TRUE(r.View.HasOrientation());
  // the first cell, read by hand: 0.5064886386335554,0.4915562864138964,-0.5355653906346357,
  // 0.4636932052300068 (unit to 1e-15, so normalizing leaves it)
  const Eigen::Quaterniond q = r.View.Orientation(0, 0);
  EXPECT_NEAR(q.w(), 0.5064886386335554, 1e-12);
  EXPECT_NEAR(q.x(), 0.4915562864138964, 1e-12);
  EXPECT_NEAR(q.y(), -0.5355653906346357, 1e-12);
  EXPECT_NEAR(q.z(), 0.4636932052300068, 1e-12);
  // the last row's tibia_r_imu: 0.1234635174170719,-0.6533709295492557,...
  EXPECT_NEAR(r.View.Orientation(5, 1).w(), 0.1234635174170719, 1e-12);
  EXPECT_NEAR(r.View.Orientation(5, 1).x(), -0.6533709295492557, 1e-12);
  auto* times =
    vtkDataArray::SafeDownCast(r.Take->GetFieldData()->GetAbstractArray("FrameTimes"));
  ASSERT_NE(times, nullptr);
  EXPECT_DOUBLE_EQ(times->GetTuple1(5), 0.05);
  // orientation only: positions NaN, Valid 1 where the quaternion is there
  EXPECT_TRUE(std::isnan(r.View.Position(3, 2).x()));
  EXPECT_EQ(vtkMocapTake::GetNumberOfMissingSamples(r.Take), 0);
  EXPECT_EQ(vtkMocapTake::GetFieldString(r.Take->GetFieldData(), "MeasuredQuantities"),
    "Orientation");
  EXPECT_EQ(vtkMocapTake::GetFieldString(r.Take->GetFieldData(), "STO:OpenSimVersion"), "4.2");
  EXPECT_EQ(vtkMocapTake::GetFieldString(r.Take->GetFieldData(), "SourceFormat"), "OpenSimSTO");
}

TEST(OpenSimSTOReader, ScalarTablesAreRefused)
{
  // OpenSim's force and analog tables hold one number per cell: not orientations
  MOCAP_CORPUS_FILE_OR_SKIP(grfs, "opensim-core/OpenSim/Common/Test/std_walking2_grfs.sto");
  ExpectRejected(grfs, "not quaternions w,x,y,z nor 3-vectors");
  MOCAP_CORPUS_FILE_OR_SKIP(analog, "opensim-core/OpenSim/Common/Test/std_walking2_analog.sto");
  ExpectRejected(analog, "DataType 'double'");
}

TEST(OpenSimSTOReader, MissingCellsAndVec3)
{
  const std::string path = mocap::testing::WriteTemporaryFile("nan.sto",
    Header + "time\ta\tb\n0\t1,0,0,0\tnan\n0.02\tNaN,NaN,NaN,NaN\t0,0,0,1\n0.04\t\t0,0,1,0\n");
  Read r(path);
  ASSERT_TRUE(r.Bind());
  EXPECT_EQ(r.View.Frames(), 3);
  EXPECT_DOUBLE_EQ(r.View.FrameRate(), 50.0);
  EXPECT_EQ(r.View.Valid(0, 1), mocap::Missing);
  EXPECT_EQ(r.View.Valid(1, 0), mocap::Missing);
  EXPECT_EQ(r.View.Valid(2, 0), mocap::Missing);
  EXPECT_EQ(r.View.Valid(2, 1), mocap::Measured);
  EXPECT_TRUE(std::isnan(r.View.OrientationWXYZ()[4 * r.View.Index(1, 0)]));
  EXPECT_DOUBLE_EQ(r.View.Orientation(2, 1).y(), 1.0);

  const std::string vec3 = mocap::testing::WriteTemporaryFile("vec3.sto",
    "DataRate=10\nDataType=Vec3\nUnits=m\nendheader\ntime\tm1\n0\t1,2,3\n0.1\t4,5,6e-1\n");
  Read v(vec3);
  ASSERT_TRUE(v.Bind());
  EXPECT_FALSE(vtkMocapTake::HasOrientation(v.Take));
  EXPECT_EQ(vtkMocapTake::GetUnits(v.Take), "m");
  EXPECT_DOUBLE_EQ(v.View.Position(1, 0).z(), 0.6);
}

TEST(OpenSimSTOReader, NoDataRateAndNoDataType)
{
  const std::string path = mocap::testing::WriteTemporaryFile(
    "norate.sto", "version=1\nendheader\ntime\timu\n1\t1,0,0,0\n1.25\t0,1,0,0\n");
  mocap::testing::ExpectVTKMessages expect;
  Read r(path);
  ASSERT_TRUE(r.Bind());
  EXPECT_DOUBLE_EQ(r.View.FrameRate(), 4.0);
  EXPECT_DOUBLE_EQ(r.View.StartTime(), 1.0);
  EXPECT_NE(expect.Text().find("no frame rate"), std::string::npos) << expect.Text();
}

// ---- bad input ----

TEST(OpenSimSTOReaderBadInput, MissingFileAndDirectory)
{
  ExpectRejected(mocap::testing::TemporaryFile("no-such.sto"), "no such file");
  const std::string dir = mocap::testing::TemporaryFile("dir.sto");
  std::filesystem::create_directories(dir);
  ExpectRejected(dir, "is a directory");
}

TEST(OpenSimSTOReaderBadInput, EmptyAndTruncated)
{
  ExpectRejected(mocap::testing::WriteTemporaryFile("empty.sto", ""), "empty");
  ExpectRejected(mocap::testing::WriteTemporaryFile("noend.sto", "DataRate=100\nDataType=Quat"),
    "no endheader");
  ExpectRejected(mocap::testing::WriteTemporaryFile("nocols.sto", Header), "before the column row");
  ExpectRejected(mocap::testing::WriteTemporaryFile("norows.sto", Header + "time\ta\n"),
    "no data rows");
  ExpectRejected(mocap::testing::WriteTemporaryFile("cut.sto", Header + "time\ta\n0\t1,0,0"),
    "holds 3 numbers, not 4");
}

TEST(OpenSimSTOReaderBadInput, Garbage)
{
  std::string bytes;
  for (int i = 0; i < 4096; ++i)
  {
    bytes.push_back(static_cast<char>((i * 31 + 7) % 256));
  }
  ExpectRejected(mocap::testing::WriteTemporaryFile("garbage.sto", bytes), "not an OpenSim");
  ExpectRejected(mocap::testing::WriteTemporaryFile("badcell.sto",
                   Header + "time\ta\n0\t1,0,x,0\n"),
    "line 7, column 2: 'x'");
  ExpectRejected(
    mocap::testing::WriteTemporaryFile("five.sto", Header + "time\ta\n0\t1,0,0,0,0\n"),
    "more than 4 numbers");
  ExpectRejected(
    mocap::testing::WriteTemporaryFile("notime.sto", Header + "frame\ta\n0\t1,0,0,0\n"),
    "the first column is not 'time'");
  ExpectRejected(
    mocap::testing::WriteTemporaryFile("zero.sto", Header + "time\ta\n0\t0,0,0,0\n"),
    "no length");
}

TEST(OpenSimSTOReaderBadInput, HugeDeclaredCounts)
{
  const std::string path = mocap::testing::WriteTemporaryFile("huge.sto",
    "nRows=1000000000000000\nnColumns=99999999\n" + Header + "time\ta\n0\t1,0,0,0\n");
  mocap::testing::ExpectVTKMessages expect;
  Read r(path);
  ASSERT_TRUE(r.Bind());
  EXPECT_EQ(r.View.Frames(), 1);
  EXPECT_NE(expect.Text().find("declares 1000000000000000 rows"), std::string::npos)
    << expect.Text();
}

TEST(OpenSimSTOReaderBadInput, NaNAndInfText)
{
  ExpectRejected(
    mocap::testing::WriteTemporaryFile("inf.sto", Header + "time\ta\n0\t1,inf,0,0\n"),
    "is infinite");
  ExpectRejected(
    mocap::testing::WriteTemporaryFile("nantime.sto", Header + "time\ta\nNaN\t1,0,0,0\n"),
    "the time 'NaN'");
  ExpectRejected(mocap::testing::WriteTemporaryFile("nanrate.sto",
                   "DataRate=nan\nDataType=Quaternion\nendheader\ntime\ta\n0\t1,0,0,0\n"),
    "DataRate 'nan'");
}

TEST(OpenSimSTOReaderBadInput, UnitsFollowTheRuleOfEveryReader)
{
  // An .sto of no stated unit asked for metres was labelled metres (exit 0) where a .csv of
  // no stated unit was refused: one rule now, in vtkMocapTakeReader, for every reader.
  const std::string path = mocap::testing::WriteTemporaryFile(
    "nounits.sto", Header + "time\tpelvis_imu\n0\t1,0,0,0\n0.02\t1,0,0,0\n");
  mocap::testing::ExpectRejected<vtkMocapOpenSimSTOReader>(path, "cannot convert lengths from ''",
    [](vtkMocapOpenSimSTOReader* r) { r->SetOutputUnits("m"); });
  const std::string csv = mocap::testing::WriteTemporaryFile(
    "nounits.csv", "MocapSensorTable,1\nFrameRate,50\ntime,m.x,m.y,m.z\n0,1,2,3\n");
  mocap::testing::ExpectRejected<vtkMocapSensorTableReader>(csv, "cannot convert lengths from ''",
    [](vtkMocapSensorTableReader* r) { r->SetOutputUnits("m"); });
  // "Mm" is megametres, not millimetres: not a unit any reader knows.
  mocap::testing::ExpectRejected<vtkMocapSensorTableReader>(csv, "unknown OutputUnits 'Mm'",
    [](vtkMocapSensorTableReader* r) { r->SetOutputUnits("Mm"); });
}
