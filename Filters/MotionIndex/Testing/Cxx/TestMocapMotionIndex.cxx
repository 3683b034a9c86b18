// vtkMocapMotionIndex on hand-built poses with known answers (issue 4), the colour rule, the
// strip output and the PNG path.
#include "MocapIndexTestTakes.h"
#include "MocapMotionIndexKernels.h"
#include "MocapTestSupport.h"
#include "vtkMocapBodyMap.h"
#include "vtkMocapIndexStrip.h"
#include "vtkMocapMotionIndex.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cmath>

using mocap::testing::SetPosition;
using mocap::testing::SetRotation;
using mocap::testing::StandingRig;

namespace
{
double AngleAt(vtkImageData* index, int row, int frame)
{
  int dims[3];
  index->GetDimensions(dims);
  return vtkDoubleArray::SafeDownCast(index->GetPointData()->GetArray("Angle"))
    ->GetValue(static_cast<vtkIdType>(row) * dims[0] + frame);
}

std::array<int, 3> ColourAt(vtkImageData* index, int row, int frame)
{
  int dims[3];
  index->GetDimensions(dims);
  auto* c = vtkUnsignedCharArray::SafeDownCast(index->GetPointData()->GetArray("Colour"));
  const vtkIdType i = static_cast<vtkIdType>(row) * dims[0] + frame;
  return { c->GetComponent(i, 0) > 0 ? static_cast<int>(c->GetComponent(i, 0)) : 0,
    static_cast<int>(c->GetComponent(i, 1)), static_cast<int>(c->GetComponent(i, 2)) };
}

// Rows in the paper's order.
enum
{
  RHand,
  LHand,
  RElbow,
  LElbow,
  Waist,
  RKnee,
  LKnee,
  RFoot,
  LFoot
};
} // namespace

TEST(MotionIndex, HandBuiltPosesGiveTheirKnownAngles)
{
  // Frame 0: standing, arms hanging. Frame 1: both arms straight out to the side. Frame 2: both
  // arms straight forward. Frame 3: trunk (waist sensor) bent 30 degrees forward. Frame 4:
  // left leg abducted 30 degrees, right leg 30 degrees forward (sagittal).
  auto take = StandingRig(5);
  SetPosition(take, 1, "LeftHand", 0.17 + 0.6, 1.45, 0.06);
  SetPosition(take, 1, "LeftElbow", 0.17 + 0.3, 1.45, 0.06);
  SetPosition(take, 1, "RightHand", -0.17 - 0.6, 1.45, 0.06);
  SetPosition(take, 1, "RightElbow", -0.17 - 0.3, 1.45, 0.06);
  SetPosition(take, 2, "LeftHand", 0.17, 1.45, 0.66);
  SetPosition(take, 2, "RightHand", -0.17, 1.45, 0.66);
  SetRotation(take, 3, "Waist", Eigen::Quaterniond(Eigen::AngleAxisd(
                                  30.0 * M_PI / 180.0, Eigen::Vector3d::UnitX())));
  const double s30 = 0.5, c30 = std::sqrt(3.0) / 2.0;
  // Hips at (+-0.09, 0.92, 0.10); knees 0.42 below them along the rotated leg.
  SetPosition(take, 4, "LeftKnee", 0.09 + 0.42 * s30, 0.92 - 0.42 * c30, 0.10);
  SetPosition(take, 4, "RightKnee", -0.09, 0.92 - 0.42 * c30, 0.10 + 0.42 * s30);

  vtkNew<vtkMocapMotionIndex> index;
  index->SetInputData(take);
  index->Update();
  vtkImageData* out = index->GetOutput();
  int dims[3];
  out->GetDimensions(dims);
  ASSERT_EQ(dims[0], 5);
  ASSERT_EQ(dims[1], 9);
  ASSERT_EQ(dims[2], 1);
  double spacing[3], origin[3];
  out->GetSpacing(spacing);
  out->GetOrigin(origin);
  EXPECT_DOUBLE_EQ(spacing[0], 0.01);
  EXPECT_DOUBLE_EQ(origin[0], 0.0);
  auto* names = vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("RowNames"));
  ASSERT_NE(names, nullptr);
  const char* expected[9] = { "RightHand", "LeftHand", "RightElbow", "LeftElbow", "Waist",
    "RightKnee", "LeftKnee", "RightFoot", "LeftFoot" };
  for (int r = 0; r < 9; ++r)
  {
    EXPECT_EQ(names->GetValue(r), expected[r]);
  }
  EXPECT_EQ(vtkMocapTake::GetFieldString(out->GetFieldData(), "BodyMap"), "sensor-rig");

  const double tol = 1e-9;
  for (int r = 0; r < 9; ++r)
  {
    EXPECT_NEAR(AngleAt(out, r, 0), 0.0, tol) << "standing, row " << expected[r];
  }
  // Out to the side: +90 on the left (x points to the subject's left), -90 on the right.
  EXPECT_NEAR(AngleAt(out, LHand, 1), 90.0, tol);
  EXPECT_NEAR(AngleAt(out, LElbow, 1), 90.0, tol);
  EXPECT_NEAR(AngleAt(out, RHand, 1), -90.0, tol);
  EXPECT_NEAR(AngleAt(out, RElbow, 1), -90.0, tol);
  // Forward: in the sagittal plane, so 0.
  EXPECT_NEAR(AngleAt(out, LHand, 2), 0.0, tol);
  EXPECT_NEAR(AngleAt(out, RHand, 2), 0.0, tol);
  // Trunk bent forward 30 degrees.
  EXPECT_NEAR(AngleAt(out, Waist, 3), -30.0, tol);
  // Bending the waist sensor tilts its yz-plane about x, which keeps the hanging legs in it.
  EXPECT_NEAR(AngleAt(out, LKnee, 3), 0.0, tol);
  EXPECT_NEAR(AngleAt(out, LKnee, 4), 30.0, tol);
  EXPECT_NEAR(AngleAt(out, RKnee, 4), 0.0, tol);

  EXPECT_EQ(ColourAt(out, LHand, 1), (std::array<int, 3>{ 255, 0, 0 }));
  EXPECT_EQ(ColourAt(out, RHand, 1), (std::array<int, 3>{ 0, 255, 0 }));
  EXPECT_EQ(ColourAt(out, RHand, 0), (std::array<int, 3>{ 255, 255, 0 }));
  // -30 degrees: R = 255 (1 - 30/90) = 170.
  EXPECT_EQ(ColourAt(out, Waist, 3), (std::array<int, 3>{ 170, 255, 0 }));
  // +30: G = 170.
  EXPECT_EQ(ColourAt(out, LKnee, 4), (std::array<int, 3>{ 255, 170, 0 }));
}

TEST(MotionIndex, PlaneNormalYGivesElevationAboveTheTransversePlane)
{
  auto take = StandingRig(3);
  SetPosition(take, 1, "LeftHand", 0.17 + 0.6, 1.45, 0.06); // out to the side: horizontal
  SetPosition(take, 2, "LeftHand", 0.17, 1.45 + 0.6, 0.06); // raised straight up
  vtkNew<vtkMocapMotionIndex> index;
  index->SetInputData(take);
  index->SetPlaneNormalToY();
  index->SetRows("LeftHand, Waist");
  index->Update();
  vtkImageData* out = index->GetOutput();
  int dims[3];
  out->GetDimensions(dims);
  ASSERT_EQ(dims[1], 2);
  EXPECT_NEAR(AngleAt(out, 0, 0), -90.0, 1e-9);
  EXPECT_NEAR(AngleAt(out, 0, 1), 0.0, 1e-9);
  EXPECT_NEAR(AngleAt(out, 0, 2), 90.0, 1e-9);
  // The waist row does not depend on PlaneNormal.
  EXPECT_NEAR(AngleAt(out, 1, 0), 0.0, 1e-9);
}

TEST(MotionIndex, SensorFramesTurnWithTheBody)
{
  // The whole body turned 90 degrees about the vertical (now facing +X): the left arm straight
  // out to the side points to -Z and still reads +90.
  auto take = StandingRig(1);
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitY()));
  for (const auto& s : mocap::testing::RigSensors())
  {
    SetRotation(take, 0, s, turn);
  }
  // Back at (0, 1.4, 0): the left shoulder is at turn * (0.17, 0.05, 0.06) + back.
  const Eigen::Vector3d shoulder =
    Eigen::Vector3d(0, 1.4, 0) + turn * Eigen::Vector3d(0.17, 0.05, 0.06);
  const Eigen::Vector3d hand = shoulder + turn * Eigen::Vector3d(0.6, 0, 0);
  SetPosition(take, 0, "LeftHand", hand.x(), hand.y(), hand.z());
  vtkNew<vtkMocapMotionIndex> index;
  index->SetInputData(take);
  index->Update();
  EXPECT_NEAR(AngleAt(index->GetOutput(), LHand, 0), 90.0, 1e-9);
  EXPECT_NEAR(AngleAt(index->GetOutput(), Waist, 0), 0.0, 1e-9);
}

TEST(MotionIndex, MissingInputGivesNaNAndGrey)
{
  auto take = StandingRig(3);
  const int J = 11;
  auto* valid = take->GetPointData()->GetArray(mocap::arrays::Valid);
  valid->SetTuple1(1 * J + mocap::testing::Sensor("RightHand"), mocap::Missing);
  const double nan = std::nan("");
  take->GetPoints()->SetPoint(1 * J + mocap::testing::Sensor("RightHand"), nan, nan, nan);
  // The back sensor missing at frame 2 takes out every arm row (shoulders and the frame).
  valid->SetTuple1(2 * J + mocap::testing::Sensor("Back"), mocap::Missing);
  take->GetPoints()->SetPoint(2 * J + mocap::testing::Sensor("Back"), nan, nan, nan);
  vtkNew<vtkMocapMotionIndex> index;
  index->SetInputData(take);
  index->Update();
  vtkImageData* out = index->GetOutput();
  EXPECT_TRUE(std::isnan(AngleAt(out, RHand, 1)));
  EXPECT_EQ(ColourAt(out, RHand, 1), (std::array<int, 3>{ 128, 128, 128 }));
  EXPECT_NEAR(AngleAt(out, LHand, 1), 0.0, 1e-9);
  for (int r : { RHand, LHand, RElbow, LElbow })
  {
    EXPECT_TRUE(std::isnan(AngleAt(out, r, 2)));
  }
  EXPECT_NEAR(AngleAt(out, Waist, 2), 0.0, 1e-9);
  EXPECT_NEAR(AngleAt(out, LFoot, 2), 0.0, 1e-9);
}

TEST(MotionIndex, ColourRuleAtTheFiveReferenceAngles)
{
  const struct
  {
    double Theta;
    int R, G;
  } cases[] = { { 90, 255, 0 }, { 45, 255, 128 }, { 0, 255, 255 }, { -45, 128, 255 },
    { -90, 0, 255 } };
  for (const auto& c : cases)
  {
    std::uint8_t rgb[3];
    mocap::index::AngleColour(c.Theta, rgb);
    EXPECT_EQ(rgb[0], c.R) << c.Theta;
    EXPECT_EQ(rgb[1], c.G) << c.Theta;
    EXPECT_EQ(rgb[2], 0) << c.Theta;
  }
  std::uint8_t rgb[3];
  mocap::index::AngleColour(std::nan(""), rgb);
  EXPECT_EQ(rgb[0], 128);
  EXPECT_EQ(rgb[1], 128);
  EXPECT_EQ(rgb[2], 128);
  // 30 degrees: 255 * 2/3 = 170 exactly; 10 degrees: 255 * 8/9 = 226.67 -> 227.
  mocap::index::AngleColour(10.0, rgb);
  EXPECT_EQ(rgb[1], 227);
  mocap::index::AngleColour(-10.0, rgb);
  EXPECT_EQ(rgb[0], 227);
}

TEST(MotionIndex, APartialBodyGivesItsRowsAndNamesTheOthersInOneWarning)
{
  // Hips, Spine and the two hip joints of a skeleton: the waist row only.
  auto take = vtkSmartPointer<vtkPolyData>::New();
  vtkMocapTake::Initialize(take, 2, 4, true);
  vtkMocapTake::SetJoint(take, 0, "Hips", -1);
  vtkMocapTake::SetJoint(take, 1, "Spine", 0);
  vtkMocapTake::SetJoint(take, 2, "LeftUpLeg", 0);
  vtkMocapTake::SetJoint(take, 3, "RightUpLeg", 0);
  for (vtkIdType f = 0; f < 2; ++f)
  {
    take->GetPoints()->SetPoint(f * 4 + 2, 0.1, 0.0, 0.0);
    take->GetPoints()->SetPoint(f * 4 + 3, -0.1, 0.0, 0.0);
  }
  vtkMocapTake::SetFrameRate(take, 30);
  vtkNew<vtkMocapMotionIndex> index;
  index->SetInputData(take);
  mocap::testing::ExpectVTKMessages expect;
  index->Update();
  ASSERT_EQ(expect.Messages().size(), 1u) << expect.Text();
  EXPECT_NE(expect.Text().find("rows RightHand, LeftHand, RightElbow, LeftElbow, RightKnee, "
                               "LeftKnee, RightFoot, LeftFoot are missing (grey)"),
    std::string::npos)
    << expect.Text();
  EXPECT_NE(expect.Text().find("RightShoulder: missing (no joint named rightarm)"),
    std::string::npos)
    << expect.Text();
  vtkImageData* out = index->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), 18);
  EXPECT_NEAR(AngleAt(out, Waist, 0), 0.0, 1e-9);
  EXPECT_TRUE(std::isnan(AngleAt(out, RHand, 0)));
  EXPECT_EQ(ColourAt(out, RKnee, 1), (std::array<int, 3>{ 128, 128, 128 }));
  EXPECT_EQ(vtkMocapTake::GetFieldString(out->GetFieldData(), "MissingRows"),
    "RightHand, LeftHand, RightElbow, LeftElbow, RightKnee, LeftKnee, RightFoot, LeftFoot");
}

TEST(MotionIndex, ATakeWithNoComputableRowIsAnError)
{
  auto take = vtkSmartPointer<vtkPolyData>::New();
  vtkMocapTake::Initialize(take, 2, 2, true);
  vtkMocapTake::SetJoint(take, 0, "Hips", -1);
  vtkMocapTake::SetJoint(take, 1, "Spine", 0);
  vtkMocapTake::SetFrameRate(take, 30);
  vtkNew<vtkMocapMotionIndex> index;
  index->SetInputData(take);
  index->SetRows("RightHand, left_knee");
  mocap::testing::ExpectVTKMessages expect;
  index->Update();
  EXPECT_EQ(index->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_NE(expect.Text().find("no row of the motion index can be computed"), std::string::npos)
    << expect.Text();
  EXPECT_NE(expect.Text().find("RightShoulder"), std::string::npos) << expect.Text();
}

TEST(MotionIndex, RejectsABadRowName)
{
  auto take = StandingRig(2);
  vtkNew<vtkMocapMotionIndex> index;
  index->SetInputData(take);
  index->SetRows("RightHand,Nose");
  mocap::testing::ExpectVTKMessages expect;
  index->Update();
  EXPECT_NE(expect.Text().find("\"Nose\" is not a row"), std::string::npos) << expect.Text();
}

TEST(MotionIndex, RejectsATakeWithoutFrameRate)
{
  auto take = StandingRig(2);
  vtkMocapTake::SetFrameRate(take, 0.0);
  vtkNew<vtkMocapMotionIndex> index;
  index->SetInputData(take);
  mocap::testing::ExpectVTKMessages expect;
  index->Update();
  EXPECT_NE(expect.Text().find("FrameRate is 0"), std::string::npos) << expect.Text();
}

TEST(MotionIndex, StripPutsTheFirstRowOnTopAndWritesAPNG)
{
  auto take = StandingRig(4);
  SetPosition(take, 1, "LeftHand", 0.77, 1.45, 0.06);  // +90: red
  SetPosition(take, 2, "RightHand", -0.77, 1.45, 0.06); // -90: green
  vtkNew<vtkMocapMotionIndex> index;
  index->SetInputData(take);
  vtkNew<vtkMocapIndexStrip> strip;
  strip->SetInputConnection(index->GetOutputPort());
  strip->SetRowHeight(3);
  const std::string path = mocap::testing::TemporaryFile("TestMocapMotionIndex_strip.png");
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(strip->GetOutputPort());
  writer->SetFileName(path.c_str());
  writer->Write();
  ASSERT_EQ(writer->GetErrorCode(), 0);

  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* png = reader->GetOutput();
  int dims[3];
  png->GetDimensions(dims);
  ASSERT_EQ(dims[0], 4);
  ASSERT_EQ(dims[1], 27);
  // VTK's y runs up: the picture's top pixel row is y = 26, the RightHand row (y 24..26).
  auto pixel = [&](int x, int y, int c) {
    return static_cast<int>(png->GetScalarComponentAsDouble(x, y, 0, c));
  };
  EXPECT_EQ(pixel(2, 26, 0), 0);   // right hand at frame 2: green
  EXPECT_EQ(pixel(2, 26, 1), 255);
  EXPECT_EQ(pixel(2, 24, 0), 0);
  EXPECT_EQ(pixel(1, 23, 0), 255); // left hand (y 21..23) at frame 1: red
  EXPECT_EQ(pixel(1, 21, 1), 0);
  EXPECT_EQ(pixel(0, 0, 0), 255);  // left foot at frame 0: yellow
  EXPECT_EQ(pixel(0, 0, 1), 255);
}

TEST(MotionIndex, EventsAreThinTicksOnTheirSidesRows)
{
  auto take = StandingRig(10);
  vtkNew<vtkDoubleArray> times;
  times->SetName("EventTimes");
  times->InsertNextValue(0.03); // frame 3 at 100 Hz
  times->InsertNextValue(0.07);
  vtkNew<vtkStringArray> labels;
  labels->SetName("EventLabels");
  labels->InsertNextValue("Foot Strike");
  labels->InsertNextValue("Event");
  vtkNew<vtkStringArray> contexts;
  contexts->SetName("EventContexts");
  contexts->InsertNextValue("Left");
  contexts->InsertNextValue("General");
  take->GetFieldData()->AddArray(times);
  take->GetFieldData()->AddArray(labels);
  take->GetFieldData()->AddArray(contexts);
  vtkNew<vtkMocapMotionIndex> index;
  index->SetInputData(take);
  vtkNew<vtkMocapIndexStrip> strip;
  strip->SetInputConnection(index->GetOutputPort());
  strip->SetRowHeight(8);
  strip->Update();
  vtkImageData* png = strip->GetOutput();
  auto pixel = [&](int x, int y, int c) {
    return static_cast<int>(png->GetScalarComponentAsDouble(x, y, 0, c));
  };
  // Row r's band is y in [(8 - r) 8, (9 - r) 8); a tick covers its top 2 pixels.
  const int lknee = 6, rknee = 5, waist = 4;
  auto top = [](int row) { return (9 - row) * 8 - 1; };
  EXPECT_EQ(pixel(3, top(lknee), 0) + pixel(3, top(lknee), 1), 0);     // black: left
  EXPECT_EQ(pixel(3, top(lknee) - 1, 1), 0);
  EXPECT_EQ(pixel(3, top(lknee) - 2, 1), 255);                          // below the tick
  EXPECT_EQ(pixel(3, top(rknee), 1), 255);                              // right row: none
  EXPECT_EQ(pixel(2, top(lknee), 1), 255);                              // one column only
  EXPECT_EQ(pixel(7, top(rknee), 0) + pixel(7, top(waist), 0), 0);      // General: every row
  vtkNew<vtkMocapIndexStrip> plain;
  plain->SetInputConnection(index->GetOutputPort());
  plain->EventTicksOff();
  plain->Update();
  EXPECT_EQ(plain->GetOutput()->GetScalarComponentAsDouble(3, 7, 0, 1), 255.0);
}

TEST(MotionIndex, BinningKeepsTheLargestMagnitude)
{
  // One row of 10 frames into 4 columns: bins [0,2) [2,5) [5,7) [7,10).
  const double values[10] = { 1, -3, 2, 80, 5, std::nan(""), std::nan(""), -7, -60, 10 };
  std::uint8_t rgb[30];
  mocap::index::AngleColours(values, 10, rgb);
  double binned[4];
  std::uint8_t binnedRgb[12];
  mocap::index::BinLargestMagnitude(values, rgb, 10, 1, 4, binned, binnedRgb);
  EXPECT_EQ(binned[0], -3);
  EXPECT_EQ(binned[1], 80);
  EXPECT_TRUE(std::isnan(binned[2]));
  EXPECT_EQ(binnedRgb[6], 128);
  EXPECT_EQ(binned[3], -60);
  std::uint8_t expected[3];
  mocap::index::AngleColour(80, expected);
  EXPECT_EQ(binnedRgb[3], expected[0]);
  EXPECT_EQ(binnedRgb[4], expected[1]);

  // Through the filter: a 1000-frame take into 100 columns keeps a single-frame event.
  auto take = StandingRig(1000);
  SetPosition(take, 537, "LeftHand", 0.77, 1.45, 0.06);
  vtkNew<vtkMocapMotionIndex> index;
  index->SetInputData(take);
  vtkNew<vtkMocapIndexStrip> strip;
  strip->SetInputConnection(index->GetOutputPort());
  strip->SetRowHeight(1);
  strip->SetTargetWidth(100);
  strip->Update();
  int dims[3];
  strip->GetOutput()->GetDimensions(dims);
  ASSERT_EQ(dims[0], 100);
  ASSERT_EQ(dims[1], 9);
  // LeftHand is the second row from the top: y = 7. Frame 537 is in column 53.
  EXPECT_EQ(strip->GetOutput()->GetScalarComponentAsDouble(53, 7, 0, 1), 0.0);
  EXPECT_EQ(strip->GetOutput()->GetScalarComponentAsDouble(52, 7, 0, 1), 255.0);
}
