// Functional joint centres (Filters/Body/MocapBodyFunctional.h): the kernels on made motions
// with known centres; the sensor rig made from the CMU 01_01 skeleton (the generator of
// Data/sensors-cmu-01_01.csv, over the whole take) against the skeleton's own rows; and the
// c3d.org cluster takes (Eb015pi.c3d, pc_real.c3d), whose joints exist only functionally.
#include "MocapBodyFunctional.h"
#include "MocapSensorExample.h"
#include "MocapTestRead.h"
#include "MocapTestSupport.h"
#include "vtkMocapBVHReader.h"
#include "vtkMocapBodyJoints.h"
#include "vtkMocapBodyMap.h"
#include "vtkMocapC3DReader.h"
#include "vtkMocapMotionIndex.h"
#include "vtkMocapSensorTableReader.h"
#include "vtkMocapTake.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>

namespace
{
using mocap::body::FunctionalFit;
using mocap::body::SegmentPose;

Eigen::Matrix3d Turn(double degrees, const Eigen::Vector3d& axis)
{
  return Eigen::AngleAxisd(degrees * M_PI / 180.0, axis.normalized()).toRotationMatrix();
}

// A proximal segment wandering about, and a distal one turning about a known centre of it.
void MadeJoint(bool hinge, const Eigen::Vector3d& c1, const Eigen::Vector3d& c2,
  std::vector<SegmentPose>& a, std::vector<SegmentPose>& b)
{
  for (int f = 0; f < 200; ++f)
  {
    const double t = f / 199.0;
    SegmentPose p, d;
    p.R = Turn(30.0 * std::sin(2 * M_PI * t), Eigen::Vector3d(0.2, 1.0, 0.1));
    p.T = Eigen::Vector3d(1000.0 * t, 20.0 * std::sin(5 * t), 900.0);
    const Eigen::Matrix3d relative = hinge
      ? Turn(60.0 * std::sin(3 * M_PI * t), Eigen::Vector3d::UnitX())
      : Turn(40.0 * std::sin(3 * M_PI * t), Eigen::Vector3d::UnitX()) *
        Turn(25.0 * std::cos(2 * M_PI * t), Eigen::Vector3d::UnitZ());
    d.R = p.R * relative;
    // The centre seen from both: p.R c1 + p.T = d.R c2 + d.T.
    d.T = p.R * c1 + p.T - d.R * c2;
    p.Valid = d.Valid = true;
    a.push_back(p);
    b.push_back(d);
  }
}

TEST(BodyFunctional, SCoREFindsABallJointCentre)
{
  const Eigen::Vector3d c1(80.0, -90.0, 40.0), c2(-10.0, 220.0, 5.0);
  std::vector<SegmentPose> a, b;
  MadeJoint(false, c1, c2, a, b);
  FunctionalFit fit;
  ASSERT_TRUE(mocap::body::FitSCoRE(a, b, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), fit));
  EXPECT_LT((fit.Proximal - c1).norm(), 1e-6);
  EXPECT_LT((fit.Distal - c2).norm(), 1e-6);
  EXPECT_LT(fit.Rms, 1e-6);
  EXPECT_EQ(fit.Hinge, 0);
  EXPECT_GT(fit.Range, 30.0);
  EXPECT_EQ(fit.Frames, 200);
}

TEST(BodyFunctional, SCoREOnAHingeTakesThePointOfTheAxisNearestThePrior)
{
  // Rotation about x only: every point of the x axis through the centre fits; the prior picks
  // the one level with it.
  const Eigen::Vector3d c1(80.0, -90.0, 40.0), c2(-10.0, 220.0, 5.0);
  std::vector<SegmentPose> a, b;
  MadeJoint(true, c1, c2, a, b);
  const Eigen::Vector3d along(30.0, 0.0, 0.0);
  const Eigen::Vector3d prior1 = c1 + along + Eigen::Vector3d(0.0, 7.0, -3.0);
  const Eigen::Vector3d prior2 = c2 + along;
  FunctionalFit fit;
  ASSERT_TRUE(mocap::body::FitSCoRE(a, b, prior1, prior2, fit));
  EXPECT_EQ(fit.Hinge, 1);
  EXPECT_LT(fit.Rms, 1e-6);
  // Off the axis by nothing; along it where the priors put it.
  EXPECT_NEAR(fit.Proximal.y(), c1.y(), 1e-6);
  EXPECT_NEAR(fit.Proximal.z(), c1.z(), 1e-6);
  EXPECT_NEAR(fit.Proximal.x() - c1.x(), 30.0, 1e-6);
}

TEST(BodyFunctional, SphereFitFindsTheCentreOfACap)
{
  const Eigen::Vector3d centre(0.3, 1.2, -0.4);
  std::vector<Eigen::Vector3d> points;
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0.0, 0.001);
  for (int i = 0; i < 400; ++i)
  {
    const double a = (i % 20) * 2.0 * M_PI / 20.0, e = (i / 20) * 40.0 / 19.0 * M_PI / 180.0;
    const Eigen::Vector3d d(std::sin(e) * std::cos(a), -std::cos(e), std::sin(e) * std::sin(a));
    points.push_back(centre + 0.45 * d + Eigen::Vector3d(noise(random), noise(random), 0.0));
  }
  points.push_back(Eigen::Vector3d::Constant(std::nan(""))); // skipped
  FunctionalFit fit;
  ASSERT_TRUE(mocap::body::FitSphere(points, fit));
  EXPECT_LT((fit.Proximal - centre).norm(), 0.005);
  EXPECT_NEAR(fit.Radius, 0.45, 0.005);
  EXPECT_NEAR(fit.Range, 40.0, 3.0);
  EXPECT_LT(fit.Rms, 0.002);
  // Points on a plane are no sphere.
  std::vector<Eigen::Vector3d> flat;
  for (int i = 0; i < 50; ++i)
  {
    flat.emplace_back(i, 2.0 * i * i, 0.0);
  }
  EXPECT_FALSE(mocap::body::FitSphere(flat, fit));
}

TEST(BodyFunctional, ClusterPoseWithAMissingMarker)
{
  const std::vector<Eigen::Vector3d> reference = { { 0, 0, 0 }, { 100, 0, 0 }, { 0, 80, 0 },
    { 30, 30, 60 } };
  const Eigen::Matrix3d r = Turn(70.0, Eigen::Vector3d(1, 2, 3));
  const Eigen::Vector3d t(5, -6, 7);
  std::vector<Eigen::Vector3d> now;
  for (const auto& p : reference)
  {
    now.push_back(r * p + t);
  }
  now[1] = Eigen::Vector3d::Constant(std::nan(""));
  SegmentPose pose;
  ASSERT_TRUE(mocap::body::FitClusterPose(reference, now, pose));
  EXPECT_LT((pose.R - r).norm(), 1e-9);
  EXPECT_LT((pose.T - t).norm(), 1e-9);
  now[2] = now[1];
  EXPECT_FALSE(mocap::body::FitClusterPose(reference, now, pose)); // two markers left
}

// The index of a take, rows by name.
std::map<std::string, std::vector<double>> IndexRows(vtkPolyData* take, vtkMocapBodyMap* map)
{
  vtkNew<vtkMocapMotionIndex> index;
  index->SetInputData(take);
  if (map)
  {
    index->SetBodyMap(map);
  }
  index->Update();
  vtkImageData* image = index->GetOutput();
  std::map<std::string, std::vector<double>> rows;
  int dims[3];
  image->GetDimensions(dims);
  auto* names = vtkStringArray::SafeDownCast(image->GetFieldData()->GetAbstractArray("RowNames"));
  auto* angle = vtkDoubleArray::SafeDownCast(image->GetPointData()->GetArray("Angle"));
  if (!names || !angle)
  {
    return rows;
  }
  for (int r = 0; r < dims[1]; ++r)
  {
    auto& row = rows[names->GetValue(r)];
    for (int f = 0; f < dims[0]; ++f)
    {
      row.push_back(angle->GetValue(r * dims[0] + f));
    }
  }
  return rows;
}

// The rig of the example sensor table over the whole of 01_01, with the generator's sensor
// offsets as the rig's calibration (left side; the map mirrors them).
vtkSmartPointer<vtkPolyData> SensorTake(std::string& error)
{
  mocap::sensors::Table table;
  if (!mocap::example::MakeSensorTable(
        mocap::testing::ProjectDataFile("01_01.bvh"), 0, 2752, table, error))
  {
    return nullptr;
  }
  mocap::sensors::FormatOptions options;
  const std::string text = mocap::sensors::FormatSensorTable(table, options, error);
  const std::string path = mocap::testing::WriteTemporaryFile("sensors-01_01-all.csv", text);
  vtkNew<vtkMocapSensorTableReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> take = reader->GetOutput();
  return take;
}

void SetPlacementOffsets(vtkMocapBodyMap* map)
{
  for (const auto& p : mocap::example::Placements())
  {
    const std::string s = p.Sensor;
    const double m[3] = { p.Offset[0] / 1000.0, p.Offset[1] / 1000.0, p.Offset[2] / 1000.0 };
    // The rig moves a sensor to its joint centre: the negated placement offset, in the
    // sensor's frame.
    const double back[3] = { -m[0], -m[1], -m[2] };
    if (s == "left_hand")
    {
      map->SetHandOffset(back);
    }
    else if (s == "left_elbow")
    {
      map->SetElbowOffset(back);
    }
    else if (s == "left_knee")
    {
      map->SetKneeOffset(back);
    }
    else if (s == "left_foot")
    {
      map->SetFootOffset(back);
    }
  }
}

// The largest difference per row between two indexes over the frames where both are drawn.
std::map<std::string, double> LargestDifference(
  const std::map<std::string, std::vector<double>>& a,
  const std::map<std::string, std::vector<double>>& b)
{
  std::map<std::string, double> out;
  for (const auto& row : a)
  {
    const auto it = b.find(row.first);
    double worst = 0.0;
    std::vector<double> all;
    for (std::size_t f = 0; it != b.end() && f < row.second.size() && f < it->second.size(); ++f)
    {
      if (std::isfinite(row.second[f]) && std::isfinite(it->second[f]))
      {
        worst = std::max(worst, std::abs(row.second[f] - it->second[f]));
        all.push_back(std::abs(row.second[f] - it->second[f]));
      }
    }
    if (!all.empty())
    {
      std::nth_element(all.begin(), all.begin() + all.size() / 2, all.end());
      std::printf("  %-10s median difference %.2f deg over %zu frames\n", row.first.c_str(),
        all[all.size() / 2], all.size());
    }
    out[row.first] = !all.empty() ? worst : std::nan("");
  }
  return out;
}

TEST(BodyFunctional, SensorRigOf0101AgreesWithItsSkeletonWithinTwoDegrees)
{
  std::string error;
  vtkSmartPointer<vtkPolyData> sensors = SensorTake(error);
  ASSERT_TRUE(sensors) << error;
  ASSERT_EQ(sensors->GetNumberOfPoints() > 0, true);
  vtkNew<vtkMocapBVHReader> bvh;
  bvh->SetFileName(mocap::testing::ProjectDataFile("01_01.bvh").c_str());
  bvh->Update();
  const auto skeleton = IndexRows(bvh->GetOutput(), nullptr);
  ASSERT_EQ(skeleton.size(), 9u);

  vtkNew<vtkMocapBodyMap> rig;
  rig->SetBuiltinName("sensor-rig");
  SetPlacementOffsets(rig);
  const std::string explained = rig->Describe(sensors);
  EXPECT_NE(explained.find("RightShoulder: functional centre: sphere fit"), std::string::npos)
    << explained;
  EXPECT_NE(explained.find("LeftHip: functional centre: sphere fit"), std::string::npos)
    << explained;
  const auto functional = LargestDifference(IndexRows(sensors, rig), skeleton);
  ASSERT_EQ(functional.size(), 9u);
  for (const auto& row : functional)
  {
    std::printf("functional centres: %-10s largest difference %.2f deg\n", row.first.c_str(),
      row.second);
    EXPECT_LE(row.second, 2.0) << row.first;
  }
  // The same rig with the default shoulder and hip offsets: the arm rows are off by more (the
  // functional centres are what brings them within 2 degrees).
  rig->FunctionalCentresOff();
  const auto offsets = LargestDifference(IndexRows(sensors, rig), skeleton);
  for (const auto& row : offsets)
  {
    std::printf("default offsets:    %-10s largest difference %.2f deg\n", row.first.c_str(),
      row.second);
  }
  EXPECT_GT(offsets.at("RightElbow"), 2.0);
  EXPECT_GT(offsets.at("LeftElbow"), 2.0);
  std::printf("%s", explained.c_str());
}

TEST(BodyFunctional, TheShippedTableAgreesWithItsSkeletonWithinTwoDegrees)
{
  // Data/sensors-cmu-01_01.csv holds frames 100-399 of 01_01 (standing, a crouch, one jump).
  mocap::testing::ReadTake<vtkMocapSensorTableReader> sensors(
    mocap::testing::ProjectDataFile("sensors-cmu-01_01.csv"));
  ASSERT_TRUE(sensors.Take);
  vtkNew<vtkMocapBodyMap> rig;
  rig->SetBuiltinName("sensor-rig");
  SetPlacementOffsets(rig);
  const std::string explained = rig->Describe(sensors.Take);
  std::printf("%s", explained.c_str());
  EXPECT_NE(explained.find("RightShoulder: functional centre: sphere fit of RightElbow in back "
                           "over 300 frames"),
    std::string::npos)
    << explained;
  EXPECT_NE(explained.find("LeftHip: functional centre: sphere fit"), std::string::npos)
    << explained;
  vtkNew<vtkMocapBVHReader> bvh;
  bvh->SetFileName(mocap::testing::ProjectDataFile("01_01.bvh").c_str());
  bvh->Update();
  auto skeleton = IndexRows(bvh->GetOutput(), nullptr);
  for (auto& row : skeleton)
  {
    row.second = std::vector<double>(row.second.begin() + 100, row.second.begin() + 400);
  }
  const auto d = LargestDifference(IndexRows(sensors.Take, rig), skeleton);
  for (const auto& row : d)
  {
    std::printf("shipped table:      %-10s largest difference %.2f deg\n", row.first.c_str(),
      row.second);
  }
  ASSERT_EQ(d.size(), 9u);
  for (const auto& row : d)
  {
    EXPECT_LE(row.second, 2.0) << row.first;
  }
  // Without the sensors' offsets (the rig's defaults) the shoulders and hips stay the offsets.
  vtkNew<vtkMocapBodyMap> defaults;
  defaults->SetBuiltinName("sensor-rig");
  const std::string plain = defaults->Describe(sensors.Take);
  EXPECT_NE(plain.find("RightHip: waist + the hip offset in the waist sensor's frame (no "
                       "functional centre: the knee offset is zero"),
    std::string::npos)
    << plain;
}
} // namespace

namespace
{
// A cluster take of the c3d.org samples: the map, the rows given, and the joint centres checked
// against what a body must satisfy (independent of how they were found).
void CheckClusterTake(const char* relative, const std::vector<std::string>& given)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, relative);
  mocap::testing::ReadTake<vtkMocapC3DReader> c3d(path);
  ASSERT_TRUE(c3d.Take);
  vtkNew<vtkMocapBodyMap> map;
  const std::string explained = map->Describe(c3d.Take);
  EXPECT_EQ(explained.rfind("body map: clusters\n", 0), 0u) << explained;
  // The index and the body joints warn once each about the missing rows / roles.
  mocap::testing::ExpectVTKMessages messages;
  const auto rows = IndexRows(c3d.Take, map);
  ASSERT_EQ(rows.size(), 9u) << explained;
  for (const auto& row : rows)
  {
    int finite = 0;
    for (double v : row.second)
    {
      finite += std::isfinite(v) ? 1 : 0;
    }
    const bool expected = std::find(given.begin(), given.end(), row.first) != given.end();
    if (expected)
    {
      EXPECT_GT(finite, static_cast<int>(row.second.size()) / 2) << row.first;
    }
    else
    {
      EXPECT_EQ(finite, 0) << row.first;
    }
  }
  // The body as a take: the femur keeps its length, the hips are a pelvis apart and the left
  // hip is on the left of the walking direction.
  vtkNew<vtkMocapBodyJoints> joints;
  joints->SetInputData(c3d.Take);
  joints->SetBodyMap(map);
  joints->Update();
  mocap::TakeView view;
  std::string error;
  ASSERT_TRUE(view.Bind(joints->GetOutput(), error)) << error;
  ASSERT_EQ(messages.Messages().size(), 2u) << messages.Text();
  EXPECT_NE(messages.Text().find("Waist row missing"), std::string::npos) << messages.Text();
  const int waist = view.JointIndex("Waist");
  const int rhip = view.JointIndex("RightHip"), lhip = view.JointIndex("LeftHip");
  const int rknee = view.JointIndex("RightKnee");
  ASSERT_GE(std::min({ waist, rhip, lhip, rknee }), 0);
  Eigen::Vector3d first = Eigen::Vector3d::Constant(std::nan("")), last = first;
  double sum = 0.0, sum2 = 0.0;
  int n = 0, checked = 0;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ(); // both files are Z up
  ASSERT_EQ(vtkMocapTake::GetUpAxis(c3d.Take), std::string("Z"));
  std::vector<Eigen::Vector3d> lateral;
  for (vtkIdType f = 0; f < view.Frames(); ++f)
  {
    const Eigen::Vector3d w = view.Position(f, waist);
    if (w.allFinite())
    {
      last = w;
      if (!first.allFinite())
      {
        first = w;
      }
    }
    const Eigen::Vector3d h = view.Position(f, rhip), l = view.Position(f, lhip);
    const Eigen::Vector3d k = view.Position(f, rknee);
    if (h.allFinite() && k.allFinite())
    {
      const double len = (k - h).norm();
      sum += len;
      sum2 += len * len;
      ++n;
    }
    if (h.allFinite() && l.allFinite())
    {
      lateral.push_back(l - h);
    }
    // The index row against its definition, computed here from the joints: the angle of
    // hip -> knee with the pelvis's yz-plane, x from the right hip to the left (levelled).
    if (checked < 3 && h.allFinite() && l.allFinite() && k.allFinite())
    {
      const Eigen::Vector3d x = (l - h).normalized();
      const double expected = std::asin((k - h).normalized().dot(x)) * 180.0 / M_PI;
      EXPECT_NEAR(rows.at("RightKnee")[f], expected, 1e-9) << "frame " << f;
      ++checked;
    }
  }
  ASSERT_GT(n, 20);
  const double mean = sum / n, sd = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  std::printf("%s: right femur %.1f mm, sd %.1f mm over %d frames\n", relative, mean, sd, n);
  EXPECT_GT(mean, 380.0);
  EXPECT_LT(mean, 470.0);
  EXPECT_LT(sd, 15.0);
  Eigen::Vector3d forward = last - first;
  forward -= forward.dot(up) * up;
  ASSERT_GT(forward.norm(), 500.0); // a walk of more than half a metre
  const Eigen::Vector3d left = up.cross(forward.normalized());
  int onLeft = 0;
  double width = 0.0;
  for (const auto& v : lateral)
  {
    onLeft += v.dot(left) > 0.0 ? 1 : 0;
    width += v.norm();
  }
  width /= static_cast<double>(lateral.size());
  std::printf("%s: hips %.1f mm apart, left hip on the left in %d of %zu frames\n", relative,
    width, onLeft, lateral.size());
  EXPECT_EQ(onLeft, static_cast<int>(lateral.size()));
  // Hara et al.'s width from the take's own leg length (Eb015pi 154.7 mm from LL 806 mm,
  // pc_real 166.9 mm from LL 877 mm; 251.9 and 299.2 mm before the rule).
  EXPECT_NE(explained.find("on the axis at the hip width"), std::string::npos) << explained;
  EXPECT_GT(width, 145.0);
  EXPECT_LT(width, 190.0);
}

// A made cluster walk, Z up, walking along +X, in mm: pelvis cluster PV1-4 behind the pelvis,
// thigh clusters RTH1-4 / LTH1-4 on wands 120 mm out from the hip line, shank and foot clusters;
// each hip a ball joint at (0, -+width/2, 0) of the pelvis, the knee `femur` below the hip and
// the ankle `shank` below the knee. The thigh flexes 25 deg each way, with `abduction` and
// `rotation` degrees of the other two motions; knees and ankles are hinges.
struct ClusterWalk
{
  vtkSmartPointer<vtkPolyData> Take;
  std::vector<Eigen::Vector3d> Hips[2]; // true centres per frame: right, left
};

ClusterWalk MakeClusterWalk(double width, double femur, double shank, double abduction,
  double rotation)
{
  const int frames = 400;
  const std::vector<Eigen::Vector3d> pelvisCluster = { { -130, -40, 60 }, { -130, 40, 60 },
    { -150, 0, 110 }, { -110, 0, 20 } };
  const std::vector<Eigen::Vector3d> thigh = { { 30, -120, -150 }, { -30, -125, -200 },
    { 20, -115, -280 }, { -10, -130, -330 } };
  const std::vector<Eigen::Vector3d> shankCluster = { { 30, -55, -100 }, { -30, -60, -150 },
    { 20, -50, -250 }, { -20, -45, -300 } };
  const std::vector<Eigen::Vector3d> foot = { { 60, -10, -40 }, { 120, 15, -50 },
    { 160, -25, -55 } };
  std::vector<std::string> names = { "PV1", "PV2", "PV3", "PV4" };
  for (const char* side : { "R", "L" })
  {
    for (const char* seg : { "TH", "SK", "FT" })
    {
      for (int i = 1; i <= (std::string(seg) == "FT" ? 3 : 4); ++i)
      {
        names.push_back(std::string(side) + seg + std::to_string(i));
      }
    }
  }
  const int J = static_cast<int>(names.size());
  ClusterWalk w;
  w.Take = vtkSmartPointer<vtkPolyData>::New();
  vtkMocapTake::Initialize(w.Take, frames, J, false);
  for (int j = 0; j < J; ++j)
  {
    vtkMocapTake::SetJoint(w.Take, j, names[j], -1);
  }
  vtkMocapTake::SetFrameRate(w.Take, 100.0);
  vtkMocapTake::SetUnits(w.Take, "mm");
  vtkMocapTake::SetUpAxis(w.Take, "Z");
  std::mt19937 random(11);
  std::normal_distribution<double> noise(0.0, 0.3);
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                        z = Eigen::Vector3d::UnitZ();
  for (int f = 0; f < frames; ++f)
  {
    const double phase = 2.0 * M_PI * f / 100.0; // a stride a second
    const Eigen::Matrix3d rp = Turn(5.0 * std::sin(phase), z) * Turn(3.0 * std::sin(phase), x);
    const Eigen::Vector3d tp(1.2 * f * 10.0, 0.0, 950.0);
    int j = 0;
    auto put = [&](const Eigen::Vector3d& p) {
      const Eigen::Vector3d q = p + Eigen::Vector3d(noise(random), noise(random), noise(random));
      w.Take->GetPoints()->SetPoint(static_cast<vtkIdType>(f) * J + j++, q.data());
    };
    for (const auto& m : pelvisCluster)
    {
      put(tp + rp * m);
    }
    for (int k = 0; k < 2; ++k)
    {
      const double s = k == 0 ? 1.0 : -1.0; // right: y negative
      const Eigen::Vector3d mirror(1.0, s, 1.0);
      const double ph = phase + (k == 0 ? 0.0 : M_PI);
      const Eigen::Matrix3d rt = rp * Turn(25.0 * std::sin(ph), y) *
        Turn(s * abduction * std::sin(ph + 0.5), x) * Turn(s * rotation * std::sin(2 * ph), z);
      const Eigen::Vector3d hip = tp + rp * Eigen::Vector3d(0.0, -s * width / 2.0, 0.0);
      w.Hips[k].push_back(hip);
      const Eigen::Matrix3d rs = rt * Turn(-30.0 * (1.0 - std::cos(ph)), y) *
        Turn(3.0 * std::sin(ph), z);
      const Eigen::Vector3d knee = hip + rt * Eigen::Vector3d(0.0, 0.0, -femur);
      const Eigen::Matrix3d rf =
        rs * Turn(25.0 * std::sin(ph), y) * Turn(s * 4.0 * std::sin(2 * ph), x);
      const Eigen::Vector3d ankle = knee + rs * Eigen::Vector3d(0.0, 0.0, -shank);
      for (const auto& m : thigh)
      {
        put(hip + rt * m.cwiseProduct(mirror));
      }
      for (const auto& m : shankCluster)
      {
        put(knee + rs * m.cwiseProduct(mirror));
      }
      for (const auto& m : foot)
      {
        put(ankle + rf * m.cwiseProduct(mirror));
      }
    }
  }
  return w;
}

// The mean distance (mm) of the body joints' hips from the made centres, and their mean width.
void HipErrors(const ClusterWalk& w, const std::string& expectedNote, double error[2],
  double& width)
{
  vtkNew<vtkMocapBodyMap> map;
  const std::string explained = map->Describe(w.Take);
  EXPECT_EQ(explained.rfind("body map: clusters\n", 0), 0u) << explained;
  if (expectedNote.empty())
  {
    EXPECT_EQ(explained.find("hip width"), std::string::npos) << explained;
  }
  else
  {
    EXPECT_NE(explained.find(expectedNote), std::string::npos) << explained;
  }
  vtkNew<vtkMocapBodyJoints> joints;
  joints->SetInputData(w.Take);
  joints->SetBodyMap(map);
  mocap::testing::ExpectVTKMessages messages; // the missing arm and trunk roles
  joints->Update();
  mocap::TakeView view;
  std::string bindError;
  ASSERT_TRUE(view.Bind(joints->GetOutput(), bindError)) << bindError;
  const int hips[2] = { view.JointIndex("RightHip"), view.JointIndex("LeftHip") };
  ASSERT_GE(std::min(hips[0], hips[1]), 0);
  width = 0.0;
  for (int k = 0; k < 2; ++k)
  {
    double sum = 0.0;
    for (vtkIdType f = 0; f < view.Frames(); ++f)
    {
      const Eigen::Vector3d p = view.Position(f, hips[k]);
      ASSERT_TRUE(p.allFinite()) << "frame " << f;
      sum += (p - w.Hips[k][f]).norm();
      if (k == 0)
      {
        width += (p - view.Position(f, hips[1])).norm();
      }
    }
    error[k] = sum / view.Frames();
  }
  width /= view.Frames();
}

TEST(BodyFunctional, ClusterHipsOnAHingeGetHaraWidthFromTheLegLength)
{
  // Mostly flexion (3 deg of ab/adduction and of rotation): each hip's centre is undetermined
  // along its flexion axis. Femur 420, shank 410: Hara's leg length (420 + 410 + 9) / 0.922 =
  // 910.0 mm, hip 8 + 0.086 * 910.0 = 86.26 mm from the middle; the made hips are that apart.
  const double width = 2.0 * mocap::body::HaraHipLateral(
                               mocap::body::LegLengthFromSegments(420.0, 410.0));
  EXPECT_NEAR(width, 172.5, 0.1);
  const ClusterWalk w = MakeClusterWalk(width, 420.0, 410.0, 3.0, 3.0);
  double error[2], found;
  HipErrors(w, "on the axis at the hip width", error, found);
  std::printf("made hinge: hips %.1f mm apart (made %.1f), off by %.1f / %.1f mm\n", found, width,
    error[0], error[1]);
  // The clusters' midpoints alone (the rule not applied: measured with the ankles moving too
  // little to be fitted) put them 222.3 mm apart, 25 mm off each; with it, 174.2 mm and 1.3 mm.
  EXPECT_NEAR(found, width, 5.0);
  EXPECT_LT(error[0], 6.0);
  EXPECT_LT(error[1], 6.0);
}

TEST(BodyFunctional, ClusterHipsTheMotionDeterminesKeepTheirFit)
{
  // 25 deg of ab/adduction and 20 of rotation: the motion fixes the centres, whatever Hara's
  // regression says (these hips are 230 mm apart, 57 mm more than it).
  const ClusterWalk w = MakeClusterWalk(230.0, 420.0, 410.0, 25.0, 20.0);
  double error[2], found;
  HipErrors(w, "", error, found);
  std::printf("made ball joints: hips %.1f mm apart (made 230.0), off by %.1f / %.1f mm\n",
    found, error[0], error[1]);
  EXPECT_NEAR(found, 230.0, 3.0);
  EXPECT_LT(error[0], 3.0);
  EXPECT_LT(error[1], 3.0);
}

TEST(BodyFunctional, PlaceHingedHipsKeepsTheMidPlaneAndTheWidth)
{
  // Two axes tilted as mirror images (20 deg down laterally), centres placed far out.
  FunctionalFit r, l;
  r.AxisProximal = Eigen::Vector3d(0.0, -std::cos(0.349), -std::sin(0.349));
  l.AxisProximal = Eigen::Vector3d(0.0, -std::cos(0.349), std::sin(0.349)); // pointing medially
  r.AxisDistal = Eigen::Vector3d(0.0, -1.0, 0.0);
  l.AxisDistal = Eigen::Vector3d(0.0, 1.0, 0.0);
  r.Proximal = Eigen::Vector3d(10.0, -150.0, -60.0);
  l.Proximal = Eigen::Vector3d(12.0, 140.0, -58.0);
  const FunctionalFit r0 = r, l0 = l;
  std::string why;
  ASSERT_TRUE(mocap::body::PlaceHingedHips(r, l, Eigen::Vector3d(0.0, 5.0, 0.0), 85.0, why));
  // The mid-plane's normal is y: right at y = 5 - 85, left at 5 + 85, each on its own axis.
  EXPECT_NEAR(r.Proximal.y(), -80.0, 1e-9);
  EXPECT_NEAR(l.Proximal.y(), 90.0, 1e-9);
  EXPECT_NEAR((r.Proximal - r0.Proximal).cross(r.AxisProximal).norm(), 0.0, 1e-9);
  EXPECT_NEAR((l.Proximal - l0.Proximal).cross(l.AxisProximal).norm(), 0.0, 1e-9);
  EXPECT_NEAR(r.Proximal.x(), 10.0, 1e-9);
  // A hip without an axis: nothing changes.
  FunctionalFit ball = r0;
  ball.AxisProximal.setZero();
  FunctionalFit other = l0;
  EXPECT_FALSE(mocap::body::PlaceHingedHips(ball, other, Eigen::Vector3d::Zero(), 85.0, why));
  EXPECT_EQ(other.Proximal, l0.Proximal);
}

TEST(BodyFunctional, ClusterTakeEb015GivesTheLegRows)
{
  CheckClusterTake("c3d.org/sample_01/Eb015pi.c3d",
    { "RightKnee", "LeftKnee", "RightFoot", "LeftFoot" });
}

TEST(BodyFunctional, ClusterTakePcRealGivesTheLegRows)
{
  // The left arm swings 18 degrees about the trunk cluster (under the 20 degree test): no left
  // shoulder, so no Back frame and no arm row.
  CheckClusterTake("c3d.org/sample_02/pc_real.c3d",
    { "RightKnee", "LeftKnee", "RightFoot", "LeftFoot" });
}
} // namespace

namespace
{
// walking2.c3d (OpenSim's Vicon Nexus walk: Plug-in-Gait pelvis LASI RASI LPSI RPSI, thigh
// clusters RTH1-3 and LTH1-3) with its upstream hip centres RHJC / LHJC renamed, so that the
// body map must find the hips itself: SCoRE of each thigh cluster in the pelvis markers, Bell
// et al.'s regression as the prior along the flexion axis and as the fallback.
struct Walking2
{
  vtkSmartPointer<vtkPolyData> Take;
  int Nexus[2] = { -1, -1 }; // the renamed RHJC, LHJC
};

bool ReadWalking2WithoutHipCentres(const std::string& path, Walking2& w)
{
  mocap::testing::ReadTake<vtkMocapC3DReader> c3d(path);
  if (!c3d.Take)
  {
    return false;
  }
  w.Take = c3d.Take;
  mocap::TakeView view;
  std::string error;
  if (!view.Bind(w.Take, error))
  {
    return false;
  }
  const char* names[2] = { "RHJC", "LHJC" };
  for (int k = 0; k < 2; ++k)
  {
    w.Nexus[k] = view.JointIndex(names[k]);
    if (w.Nexus[k] < 0)
    {
      return false;
    }
    vtkMocapTake::SetJoint(w.Take, w.Nexus[k], std::string("Nexus_") + names[k], -1);
  }
  return true;
}

// The mean distance (take units) between the body joints' hips and Nexus's hip centres.
std::array<double, 2> HipDistances(const Walking2& w, vtkMocapBodyMap* map)
{
  vtkNew<vtkMocapBodyJoints> joints;
  joints->SetInputData(w.Take);
  joints->SetBodyMap(map);
  mocap::testing::ExpectVTKMessages messages; // the missing arm roles, the inferred up
  joints->Update();
  mocap::TakeView body, take;
  std::string error;
  std::array<double, 2> out{ { NAN, NAN } };
  if (!body.Bind(joints->GetOutput(), error) || !take.Bind(w.Take, error))
  {
    return out;
  }
  const int hips[2] = { body.JointIndex("RightHip"), body.JointIndex("LeftHip") };
  for (int k = 0; k < 2; ++k)
  {
    double sum = 0.0;
    int n = 0;
    for (vtkIdType f = 0; f < body.Frames(); ++f)
    {
      const Eigen::Vector3d a = body.Position(f, hips[k]), b = take.Position(f, w.Nexus[k]);
      if (a.allFinite() && b.allFinite() && take.Valid(f, w.Nexus[k]) != 0)
      {
        sum += (a - b).norm();
        ++n;
      }
    }
    out[k] = n > 100 ? sum / n : NAN;
  }
  return out;
}

TEST(BodyFunctional, LandmarkPelvisWithThighClustersGetsFunctionalHips)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, "opensim-core/OpenSim/Tests/shared/walking2.c3d");
  Walking2 w;
  ASSERT_TRUE(ReadWalking2WithoutHipCentres(path, w));
  vtkNew<vtkMocapBodyMap> map;
  const std::string explained = map->Describe(w.Take);
  EXPECT_EQ(explained.rfind("body map: plug-in-gait\n", 0), 0u) << explained;
  for (const char* side : { "RightHip: functional centre: SCoRE of RTH",
         "LeftHip: functional centre: SCoRE of LTH" })
  {
    EXPECT_NE(explained.find(side), std::string::npos) << explained;
  }
  EXPECT_NE(explained.find("on the axis nearest the fallback); else Bell, Brand & Pedersen"),
    std::string::npos)
    << explained;
  const auto functional = HipDistances(w, map);
  vtkNew<vtkMocapBodyMap> bell;
  bell->FunctionalCentresOff();
  EXPECT_NE(bell->Describe(w.Take).find("RightHip: Bell, Brand & Pedersen (1989) regression"),
    std::string::npos);
  const auto regression = HipDistances(w, bell);
  std::printf("walking2: hips from Nexus's RHJC/LHJC: functional %.1f / %.1f mm, Bell %.1f / "
              "%.1f mm\n",
    functional[0], functional[1], regression[0], regression[1]);
  // Nexus's centres are a regression too (Plug-in-Gait's, after Davis et al. 1991), not the
  // truth; measured: functional 33.3 / 50.1 mm, Bell 56.0 / 58.7 mm. The functional hips lie
  // nearer them than Bell's on both sides, and within a few centimetres.
  for (int k = 0; k < 2; ++k)
  {
    EXPECT_LT(functional[k], regression[k]) << k;
    EXPECT_LT(functional[k], 55.0) << k;
    EXPECT_LT(regression[k], 65.0) << k;
  }
}
} // namespace
