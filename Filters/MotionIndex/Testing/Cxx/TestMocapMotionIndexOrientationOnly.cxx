// Orientation-only takes (OpenSense IMUs, issue 9 item 3): the rows come from the segments'
// long axes, turned by each IMU's rotation since the first (calibration) frame, in OpenSense's
// Z-up world with the pelvis IMU's -z forward. Made rotations with angles worked out here, and
// OpenSim's own orientation_quats.sto.
#include "MocapQuaternion.h"
#include "MocapTestSupport.h"
#include "vtkMocapMotionIndex.h"
#include "vtkMocapTake.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#ifdef MOCAP_HAVE_STO_READER
#include "MocapTestRead.h"
#include "vtkMocapOpenSimSTOReader.h"
#endif

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{
using Q = Eigen::Quaterniond;
using Eigen::AngleAxisd;
using Eigen::Vector3d;

double Row(vtkImageData* index, int row, int frame)
{
  int dims[3];
  index->GetDimensions(dims);
  return vtkDoubleArray::SafeDownCast(index->GetPointData()->GetArray("Angle"))
    ->GetValue(static_cast<vtkIdType>(row) * dims[0] + frame);
}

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

TEST(MotionIndexOrientationOnly, LegRowsFollowTheThighAndShankIMUs)
{
  const std::vector<std::string> imus{ "pelvis_imu", "femur_r_imu", "tibia_r_imu",
    "femur_l_imu", "tibia_l_imu" };
  auto take = vtkSmartPointer<vtkPolyData>::New();
  const int J = static_cast<int>(imus.size());
  vtkMocapTake::Initialize(take, 3, J, true);
  for (int j = 0; j < J; ++j)
  {
    vtkMocapTake::SetJoint(take, j, imus[j], -1);
  }
  vtkMocapTake::SetFrameRate(take, 100);
  // No positions: an orientation-only take.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (vtkIdType i = 0; i < take->GetNumberOfPoints(); ++i)
  {
    take->GetPoints()->SetPoint(i, nan, nan, nan);
  }
  // Calibration (frame 0): every IMU turned -90 degrees about world Y, so the pelvis IMU's -z
  // points along world +X: the subject faces +X, its left is +Y (Z up).
  const Q mount(AngleAxisd(-M_PI / 2, Vector3d::UnitY()));
  // Frame 1: the right thigh abducted 20 degrees about the forward axis (world X), towards the
  // subject's right (-Y). Frame 2: the whole body turned 90 degrees about Z as well.
  const double a = 20.0 * M_PI / 180.0;
  const Q abduct(AngleAxisd(-a, Vector3d::UnitX()));
  const Q turn(AngleAxisd(M_PI / 2, Vector3d::UnitZ()));
  auto* orientation = take->GetPointData()->GetArray("Orientation");
  for (int f = 0; f < 3; ++f)
  {
    for (int j = 0; j < J; ++j)
    {
      Q q = mount;
      if (f >= 1 && j == 1)
      {
        q = abduct * q;
      }
      if (f == 2)
      {
        q = turn * q;
      }
      double wxyz[4];
      mocap::QuaternionToWXYZ(q, wxyz);
      orientation->SetTuple(f * J + j, wxyz);
    }
  }
  vtkNew<vtkMocapMotionIndex> index;
  index->SetInputData(take);
  mocap::testing::ExpectVTKMessages expect; // the arm rows are missing: one warning
  index->Update();
  vtkImageData* out = index->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), 27) << expect.Text();
  EXPECT_EQ(vtkMocapTake::GetFieldString(out->GetFieldData(), "BodyMap"), "opensense");
  EXPECT_EQ(expect.Messages().size(), 1u) << expect.Text();
  // Standing: every leg row 0; the waist row 0 (the pelvis frame is level by calibration).
  for (int r : { Waist, RKnee, LKnee, RFoot, LFoot })
  {
    EXPECT_NEAR(Row(out, r, 0), 0.0, 1e-9) << r;
  }
  // Right thigh out 20 degrees to the right: the hip -> knee vector leans -20 degrees from the
  // pelvis's sagittal plane (x points left). Hip -> foot: thigh 0.43 m abducted plus shank
  // 0.43 m straight down: atan(0.43 sin a / (0.43 cos a + 0.43)) = a / 2.
  for (int f : { 1, 2 })
  {
    EXPECT_NEAR(Row(out, RKnee, f), -20.0, 1e-9) << f;
    EXPECT_NEAR(Row(out, RFoot, f), -10.0, 1e-9) << f;
    EXPECT_NEAR(Row(out, LKnee, f), 0.0, 1e-9) << f;
    EXPECT_NEAR(Row(out, Waist, f), 0.0, 1e-9) << f;
    EXPECT_TRUE(std::isnan(Row(out, RHand, f)));
  }
}

#ifdef MOCAP_HAVE_STO_READER
TEST(MotionIndexOrientationOnly, OpenSensesOrientationQuatsGivesItsLegRows)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, "opensim-core/OpenSim/Tests/shared/orientation_quats.sto");
  mocap::testing::ReadTake<vtkMocapOpenSimSTOReader> read(path);
  ASSERT_TRUE(read.Bind());
  vtkNew<vtkMocapMotionIndex> index;
  index->SetInputData(read.Take);
  mocap::testing::ExpectVTKMessages expect;
  index->Update();
  vtkImageData* out = index->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), 6 * 9) << expect.Text();
  EXPECT_EQ(vtkMocapTake::GetFieldString(out->GetFieldData(), "MissingRows"),
    "RightHand, LeftHand, RightElbow, LeftElbow");
  // Frame 0 is the calibration pose: 0 by definition; 0.05 s later the legs have barely moved.
  for (int r : { Waist, RKnee, LKnee, RFoot, LFoot })
  {
    EXPECT_NEAR(Row(out, r, 0), 0.0, 1e-9) << r;
    EXPECT_TRUE(std::isfinite(Row(out, r, 5))) << r;
    EXPECT_LT(std::abs(Row(out, r, 5)), 2.0) << r;
  }
}
#endif
