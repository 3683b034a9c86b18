// Tests of the gap-filling kernel and vtkMocapGapFill: the paper's Bezier against hand-computed
// points, alpha = auto, the spline and PCHIP on polynomials, slerp, the minimal rotation, the
// boundary rules, the frame-range mode, rigid and PCA fills, and real takes with hidden gaps.
#include "MocapGapFill.h"
#include "vtkMocapGapFill.h"

#include "MocapQuaternion.h"
#include "MocapTakeArrays.h"
#include "MocapTakeView.h"
#include "MocapTestRead.h"
#include "MocapTestSupport.h"
#include "vtkMocapBVHReader.h"
#include "vtkMocapC3DReader.h"
#include "vtkMocapTake.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <iostream>
#include <vector>

using mocap::interp::Method;

namespace
{
constexpr double Pi = 3.14159265358979323846;

// A 1-joint take of `frames` frames whose x follows `x(f)`.
struct Track
{
  std::vector<double> Positions;
  std::vector<std::uint8_t> Valid;
  mocap::interp::TakeArrays Take;

  template <class Fn>
  Track(long long frames, int joints, Fn position)
    : Positions(3 * frames * joints)
    , Valid(frames * joints, 1)
  {
    for (long long f = 0; f < frames; ++f)
    {
      for (int j = 0; j < joints; ++j)
      {
        const Eigen::Vector3d p = position(f, j);
        for (int d = 0; d < 3; ++d)
        {
          this->Positions[3 * (f * joints + j) + d] = p(d);
        }
      }
    }
    this->Take.Frames = frames;
    this->Take.Joints = joints;
    this->Take.Positions = this->Positions.data();
    this->Take.Valid = this->Valid.data();
  }
  Eigen::Vector3d P(long long f, int j) const
  {
    return Eigen::Vector3d(this->Positions.data() + 3 * (f * this->Take.Joints + j));
  }
  void Hide(int j, long long first, long long last)
  {
    for (long long f = first; f <= last; ++f)
    {
      this->Valid[f * this->Take.Joints + j] = 0;
    }
  }
};

mocap::interp::Result Fill(Track& track, Method method,
                           mocap::interp::AlphaMode alpha = mocap::interp::AlphaMode::Auto,
                           double alphaValue = 5.0)
{
  mocap::interp::Settings s;
  s.FillMethod = method;
  s.Alpha = alpha;
  s.AlphaValue = alphaValue;
  mocap::interp::Result r;
  std::string error;
  EXPECT_TRUE(mocap::interp::FillGaps(track.Take, s, r, error)) << error;
  return r;
}
} // namespace

TEST(MocapGapFill, BezierMatchesHandComputedPoints)
{
  // p0' = 0, p0 = 1, p3 = 2, p3' = 3 along x. alpha 5: p1 = 6, p2 = -3; alpha 10: p1 = 11,
  // p2 = -8; b(t) = (1-t)^3 p0 + 3(1-t)^2 t p1 + 3(1-t) t^2 p2 + t^3 p3, worked by hand.
  const Eigen::Vector3d a(0, 0, 0), p0(1, 0, 0), p3(2, 0, 0), b(3, 0, 0);
  const double t[5] = { 0.0, 0.25, 0.5, 0.75, 1.0 };
  const double alpha5[5] = { 1.0, 2.5625, 1.5, 0.4375, 2.0 };
  const double alpha10[5] = { 1.0, 3.96875, 1.5, -0.96875, 2.0 };
  for (int i = 0; i < 5; ++i)
  {
    EXPECT_NEAR(mocap::interp::BezierPoint(a, p0, p3, b, 5.0, t[i]).x(), alpha5[i], 1e-12);
    EXPECT_NEAR(mocap::interp::BezierPoint(a, p0, p3, b, 10.0, t[i]).x(), alpha10[i], 1e-12);
  }
}

TEST(MocapGapFill, BezierGivenAlphaInTheTake)
{
  // The same numbers through FillGaps: frames 0..1 before, a 3-frame gap (t = .25, .5, .75),
  // frames 5..6 after. Frames 0, 1, 5, 6 carry p0', p0, p3, p3'.
  const double xs[7] = { 0, 1, 0, 0, 0, 2, 3 };
  Track track(7, 1, [&](long long f, int) { return Eigen::Vector3d(xs[f], 0, 0); });
  track.Hide(0, 2, 4);
  Fill(track, Method::Bezier, mocap::interp::AlphaMode::Given, 10.0);
  EXPECT_NEAR(track.P(2, 0).x(), 3.96875, 1e-12);
  EXPECT_NEAR(track.P(3, 0).x(), 1.5, 1e-12);
  EXPECT_NEAR(track.P(4, 0).x(), -0.96875, 1e-12);
  EXPECT_EQ(track.Valid[3], mocap::Filled);
}

TEST(MocapGapFill, AutoAlphaKeepsConstantVelocity)
{
  // On a straight line at constant speed the data's velocity is the one-frame difference, so
  // alpha = auto is (e - s)/3 at both ends and the line comes back exactly; alpha = 5
  // overshoots.
  auto line = [](long long f, int)
  {
    return Eigen::Vector3d(2.0 * f + 1, -f, 0.5 * f);
  };
  Track track(30, 1, line);
  track.Hide(0, 10, 17);
  Fill(track, Method::Bezier);
  for (long long f = 10; f <= 17; ++f)
  {
    EXPECT_LT((track.P(f, 0) - line(f, 0)).norm(), 1e-12) << f;
  }
  EXPECT_NEAR(mocap::interp::ContinuousAlpha(9, 18), 3.0, 1e-15);
  Track fixed(30, 1, line);
  fixed.Hide(0, 10, 17);
  Fill(fixed, Method::Bezier, mocap::interp::AlphaMode::Given, 5.0);
  EXPECT_GT((fixed.P(12, 0) - line(12, 0)).norm(), 1.0);
}

TEST(MocapGapFill, AutoAlphaPerEndFromTheDataVelocity)
{
  // x(f) = f^2, gap 11..13 bounded by s = 10, e = 14 (e - s = 4). The spline through the
  // measured samples is the parabola itself, so the data's velocities are 2s = 20 and 2e = 28
  // per frame; the one-frame differences are d0 = 100 - 81 = 19 and d3 = 225 - 196 = 29.
  // alpha0 = 4/3 * 20/19 = 80/57, alpha3 = 4/3 * 28/29 = 112/87: p1 = 100 + 80/3, p2 = 196 -
  // 112/3, the Bezier's end velocities 3 (p1 - p0) / 4 = 20 and 3 (p3 - p2) / 4 = 28, and the
  // cubic with these ends is the parabola: 121, 144, 169 come back. One alpha (e - s)/3 = 4/3
  // for both ends gives p1 = 100 + 76/3, p2 = 196 - 116/3 and b(1/2) = (100 + 3 p1 + 3 p2 +
  // 196) / 8 = 143 at frame 12.
  auto parabola = [](long long f, int) { return Eigen::Vector3d(double(f * f), 0, 0); };
  Track track(30, 1, parabola);
  track.Hide(0, 11, 13);
  Fill(track, Method::Bezier);
  EXPECT_NEAR(track.P(11, 0).x(), 121.0, 1e-9);
  EXPECT_NEAR(track.P(12, 0).x(), 144.0, 1e-9);
  EXPECT_NEAR(track.P(13, 0).x(), 169.0, 1e-9);
  const Eigen::Vector3d x(1, 0, 0);
  EXPECT_NEAR(mocap::interp::ContinuousAlpha(19 * x, 20 * x, 10, 14), 80.0 / 57.0, 1e-14);
  EXPECT_NEAR(mocap::interp::ContinuousAlpha(29 * x, 28 * x, 10, 14), 112.0 / 87.0, 1e-14);
  const Eigen::Vector3d p0(100, 0, 0), p3(196, 0, 0), p0prev(81, 0, 0), p3next(225, 0, 0);
  EXPECT_NEAR(mocap::interp::BezierPoint(p0prev, p0, p3, p3next, 4.0 / 3.0, 0.5).x(), 143.0,
              1e-12);

  // In the plane, (f, f^2 / 20): at s = 10 the velocity is (1, 1) but d0 = p(10) - p(9) =
  // (1, 0.95); the Bezier can only scale d0, and the least-squares scale of its velocity is
  // alpha0 = 4/3 * (v . d0) / (d0 . d0) = 4/3 * 1.95 / 1.9025. At e = 14: v = (1, 1.4), d3 =
  // p(15) - p(14) = (1, 1.45), alpha3 = 4/3 * 3.03 / 3.1025. The fill is the paper's Bezier
  // with these two alphas, and nearer the curve than with (e - s)/3 at both ends.
  auto curve = [](long long f, int) { return Eigen::Vector3d(double(f), f * f / 20.0, 0); };
  Track plane(30, 1, curve);
  plane.Hide(0, 11, 13);
  Fill(plane, Method::Bezier);
  const double a0 = 4.0 / 3.0 * 1.95 / 1.9025, a3 = 4.0 / 3.0 * 3.03 / 3.1025;
  double perEnd = 0.0, single = 0.0;
  for (long long k = 11; k <= 13; ++k)
  {
    const double t = (k - 10) / 4.0;
    const Eigen::Vector3d expected =
      mocap::interp::BezierPoint(curve(9, 0), curve(10, 0), curve(14, 0), curve(15, 0), a0, a3, t);
    EXPECT_LT((plane.P(k, 0) - expected).norm(), 1e-9) << k;
    perEnd += (plane.P(k, 0) - curve(k, 0)).squaredNorm();
    single += (mocap::interp::BezierPoint(curve(9, 0), curve(10, 0), curve(14, 0), curve(15, 0),
                                          4.0 / 3.0, t) -
               curve(k, 0))
                .squaredNorm();
  }
  EXPECT_LT(perEnd, 0.5 * single);
}

TEST(MocapGapFill, SplineSlopes)
{
  // The not-a-knot spline reproduces a cubic, so its slopes are the cubic's: 3x^2 - 2.
  std::vector<double> x = { 0, 1, 2, 4, 5, 7 };
  Eigen::MatrixXd y(6, 1);
  for (int i = 0; i < 6; ++i)
  {
    y(i, 0) = x[i] * x[i] * x[i] - 2.0 * x[i];
  }
  const std::vector<double> at = { 0.0, 1.5, 4.0, 6.0, 7.0 };
  Eigen::MatrixXd values, slopes;
  ASSERT_TRUE(mocap::interp::NotAKnotSpline(x, y, at, values, &slopes));
  for (std::size_t i = 0; i < at.size(); ++i)
  {
    EXPECT_NEAR(values(i, 0), at[i] * at[i] * at[i] - 2.0 * at[i], 1e-9) << at[i];
    EXPECT_NEAR(slopes(i, 0), 3.0 * at[i] * at[i] - 2.0, 1e-9) << at[i];
  }
}

TEST(MocapGapFill, SplineReproducesCubicsAndPchipLines)
{
  auto cubic = [](long long f, int)
  {
    const double x = 0.1 * f;
    return Eigen::Vector3d(x * x * x - 2 * x, 3 * x * x, 1.0);
  };
  Track track(60, 1, cubic);
  track.Hide(0, 20, 35);
  track.Hide(0, 40, 41);
  Fill(track, Method::CubicSpline);
  for (long long f = 20; f <= 41; ++f)
  {
    EXPECT_LT((track.P(f, 0) - cubic(f, 0)).norm(), 1e-9) << f;
  }
  auto line = [](long long f, int)
  {
    return Eigen::Vector3d(f, 2.0 * f, -3.0 * f);
  };
  Track lin(40, 1, line);
  lin.Hide(0, 5, 30);
  Fill(lin, Method::Pchip);
  EXPECT_LT((lin.P(17, 0) - line(17, 0)).norm(), 1e-9);
}

TEST(MocapGapFill, SplineMatchesANotAKnotSplineThroughAllSamples)
{
  // Not-a-knot at x = 1 and x = 4 makes the spline one cubic on [0, 2] through (0,0), (1,1),
  // (2,0) and one on [2, 5] through (2,0), (4,2), (5,1), joined C2 at 2: eight linear
  // equations, solved in exact fractions, give the value 11/14 at x = 3.
  const std::vector<double> x = { 0, 1, 2, 4, 5 };
  Eigen::MatrixXd y(5, 1);
  y << 0, 1, 0, 2, 1;
  Eigen::MatrixXd out;
  ASSERT_TRUE(mocap::interp::NotAKnotSpline(x, y, { 3.0 }, out));
  EXPECT_NEAR(out(0, 0), 11.0 / 14.0, 1e-12);
}

TEST(MocapGapFill, SlerpKnownRotationsAndSignFlip)
{
  const Eigen::Quaterniond q0 = Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond q1(Eigen::AngleAxisd(Pi / 2, Eigen::Vector3d::UnitZ()));
  const Eigen::Quaterniond half(Eigen::AngleAxisd(Pi / 4, Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(mocap::interp::Slerp(q0, q1, 0.5).angularDistance(half), 0.0, 1e-12);
  Eigen::Quaterniond flipped = q1;
  flipped.coeffs() = -flipped.coeffs(); // the same rotation, the other hemisphere
  const Eigen::Quaterniond s = mocap::interp::Slerp(q0, flipped, 0.5);
  EXPECT_NEAR(s.angularDistance(half), 0.0, 1e-12); // shortest path: 45 degrees, not 135
  EXPECT_NEAR(
    mocap::interp::Slerp(q0, q1, 0.25)
      .angularDistance(Eigen::Quaterniond(Eigen::AngleAxisd(Pi / 8, Eigen::Vector3d::UnitZ()))),
    0.0, 1e-12);
  EXPECT_NEAR(mocap::interp::Slerp(q0, q1, 1.0).angularDistance(q1), 0.0, 1e-12);
}

TEST(MocapGapFill, MinimalRotation)
{
  const Eigen::Vector3d from(1, 0, 0), to = Eigen::Vector3d(1, 1, 0).normalized();
  const Eigen::Quaterniond q = mocap::interp::MinimalRotation(from, to);
  EXPECT_LT((q * from - to).norm(), 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(q).angle(), Pi / 4, 1e-12); // the angle between them, no more
  EXPECT_LT((Eigen::AngleAxisd(q).axis() - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
}

TEST(MocapGapFill, BoundaryRules)
{
  auto line = [](long long f, int)
  {
    return Eigen::Vector3d(f, 0, 0);
  };
  Track track(100, 1, line);
  track.Hide(0, 0, 4);   // at the start: skipped
  track.Hide(0, 20, 59); // 40 frames: longer than MaxGap 30, skipped
  track.Hide(0, 61, 61); // bounded by 60 and 62, but 59 before 60 is missing: linear
  track.Hide(0, 64, 66); // two measured frames each side: the spline
  track.Hide(0, 95, 99); // at the end: skipped
  mocap::interp::Settings s;
  s.FillMethod = Method::CubicSpline;
  s.MaxGap = 30;
  mocap::interp::Result r;
  std::string error;
  ASSERT_TRUE(mocap::interp::FillGaps(track.Take, s, r, error)) << error;
  ASSERT_EQ(r.Gaps.size(), 5u);
  EXPECT_FALSE(r.Gaps[0].Filled);
  EXPECT_NE(r.Gaps[0].Note.find("start"), std::string::npos);
  EXPECT_FALSE(r.Gaps[1].Filled);
  EXPECT_NE(r.Gaps[1].Note.find("maximum"), std::string::npos);
  EXPECT_TRUE(r.Gaps[2].Filled);
  EXPECT_EQ(r.Gaps[2].Used, Method::Linear);
  EXPECT_NE(r.Gaps[2].Note.find("fewer than two"), std::string::npos);
  EXPECT_TRUE(r.Gaps[3].Filled);
  EXPECT_EQ(r.Gaps[3].Used, Method::CubicSpline);
  EXPECT_FALSE(r.Gaps[4].Filled);
  EXPECT_NE(r.Gaps[4].Note.find("end"), std::string::npos);
  EXPECT_EQ(track.Valid[0], mocap::Missing);
  EXPECT_EQ(track.Valid[30], mocap::Missing);
  EXPECT_EQ(track.Valid[61], mocap::Filled);
  EXPECT_EQ(track.Valid[65], mocap::Filled);
  EXPECT_EQ(track.Valid[99], mocap::Missing);
  EXPECT_NEAR(track.P(61, 0).x(), 61.0, 1e-12);
  EXPECT_NEAR(track.P(65, 0).x(), 65.0, 1e-9);
  EXPECT_EQ(r.SkippedSamples, 5 + 40 + 5);
  EXPECT_EQ(r.FilledSamples, 1 + 3);
}

TEST(MocapGapFill, FrameRangeFillsEveryJoint)
{
  auto circle = [](long long f, int j)
  {
    return Eigen::Vector3d(std::cos(0.05 * f) + j, std::sin(0.05 * f), 0.0);
  };
  Track track(80, 3, circle);
  track.Hide(1, 5, 8); // a gap outside the range: left alone
  mocap::interp::Settings s;
  s.FillMethod = Method::CubicSpline;
  s.RangeFirst = 30;
  s.RangeLast = 39;
  // The range's samples are overwritten whatever they held.
  for (long long f = 30; f <= 39; ++f)
  {
    track.Positions[3 * (f * 3 + 2)] = 1e6;
  }
  mocap::interp::Result r;
  std::string error;
  ASSERT_TRUE(mocap::interp::FillGaps(track.Take, s, r, error)) << error;
  ASSERT_EQ(r.Gaps.size(), 3u);
  for (int j = 0; j < 3; ++j)
  {
    for (long long f = 30; f <= 39; ++f)
    {
      EXPECT_EQ(track.Valid[f * 3 + j], mocap::Filled);
      // A spline through a unit circle sampled every 0.05 rad fills 10 frames within 3e-4.
      EXPECT_LT((track.P(f, j) - circle(f, j)).norm(), 1e-3);
    }
  }
  EXPECT_EQ(track.Valid[6 * 3 + 1], mocap::Missing);
}

TEST(MocapGapFill, RigidFollowsARigidBody)
{
  // Five markers on a body that turns and translates; the fifth is hidden for 40 frames.
  const Eigen::Vector3d local[5] = {
    { 0, 0, 0 }, { 100, 0, 0 }, { 0, 80, 0 }, { 0, 0, 60 }, { 40, 30, 20 }
  };
  auto body = [&](long long f, int j)
  {
    const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(0.03 * f, Eigen::Vector3d(0.3, 1, 0.2).normalized())).toRotationMatrix();
    return Eigen::Vector3d(R * local[j] + Eigen::Vector3d(2.0 * f, 0.01 * f * f, 0));
  };
  Track track(120, 5, body);
  track.Hide(4, 40, 79);
  const auto r = Fill(track, Method::Rigid);
  ASSERT_EQ(r.Gaps.size(), 1u);
  EXPECT_EQ(r.Gaps[0].Used, Method::Rigid) << r.Gaps[0].Note;
  for (long long f = 40; f <= 79; ++f)
  {
    EXPECT_LT((track.P(f, 4) - body(f, 4)).norm(), 1e-8) << f;
  }
}

TEST(MocapGapFill, PcaReconstructsCorrelatedTrajectories)
{
  // Six markers that are linear combinations of two hidden motions: rank 2 after centring, so
  // PCA recovers a hidden marker from the others; a spline through an 80-frame gap cannot.
  auto take = [](long long f, int j)
  {
    const double a = std::sin(0.11 * f), b = std::cos(0.047 * f);
    return Eigen::Vector3d((j + 1) * a + b, j * b - a, 0.5 * j * a * 1.0 + 2 * b);
  };
  Track pca(400, 6, take), spline(400, 6, take);
  pca.Hide(2, 150, 229);
  spline.Hide(2, 150, 229);
  const auto r = Fill(pca, Method::Pca);
  Fill(spline, Method::CubicSpline);
  ASSERT_EQ(r.Gaps[0].Used, Method::Pca) << r.Gaps[0].Note;
  double ePca = 0, eSpline = 0;
  for (long long f = 150; f <= 229; ++f)
  {
    ePca = std::max(ePca, (pca.P(f, 2) - take(f, 2)).norm());
    eSpline = std::max(eSpline, (spline.P(f, 2) - take(f, 2)).norm());
  }
  EXPECT_LT(ePca, 1e-6);
  EXPECT_GT(eSpline, 0.5);
}

TEST(MocapGapFill, SkeletonJointCarriedByItsParentsFrame)
{
  // A root (0) with three children (1, 2, 3) and a grandchild (4) of child 1, global
  // orientations: every joint turns, so no joint keeps its distance to the world. The grandchild
  // is hidden for 60 frames, then the root for 60: Rigid and Auto carry them by the parent's
  // frame and by the root's children, exactly; the spline cannot.
  const Eigen::Vector3d offset[5] = {
    { 0, 0, 0 }, { 0, 10, 0 }, { 8, -2, 0 }, { -8, -2, 1 }, { 0, 30, 4 }
  };
  const int parents[5] = { -1, 0, 0, 0, 1 };
  auto rotation = [](long long f, int j)
  {
    return Eigen::Quaterniond(
      Eigen::AngleAxisd(0.02 * f * (j + 1), Eigen::Vector3d(0.2 * j, 1, 0.3).normalized()));
  };
  auto position = [&](long long f, int j) -> Eigen::Vector3d
  {
    if (parents[j] < 0)
    {
      return Eigen::Vector3d(1.5 * f, 0.002 * f * f, 3 * std::sin(0.05 * f));
    }
    // A child sits at its parent's position plus the parent's orientation times its offset.
    Eigen::Vector3d p(1.5 * f, 0.002 * f * f, 3 * std::sin(0.05 * f));
    if (parents[j] == 1)
    {
      p += rotation(f, 0) * offset[1];
    }
    return Eigen::Vector3d(p + rotation(f, parents[j]) * offset[j]);
  };
  for (const Method method : { Method::Rigid, Method::Auto, Method::CubicSpline })
  {
    for (const int hidden : { 4, 0 })
    {
      Track track(200, 5, position);
      std::vector<double> q(4 * 200 * 5);
      for (long long f = 0; f < 200; ++f)
      {
        for (int j = 0; j < 5; ++j)
        {
          mocap::QuaternionToWXYZ(rotation(f, j), q.data() + 4 * (f * 5 + j));
        }
      }
      track.Take.Orientations = q.data();
      track.Take.Parents.assign(parents, parents + 5);
      track.Hide(hidden, 70, 129);
      const auto r = Fill(track, method);
      ASSERT_EQ(r.Gaps.size(), 1u);
      double worst = 0.0;
      for (long long f = 70; f <= 129; ++f)
      {
        worst = std::max(worst, (track.P(f, hidden) - position(f, hidden)).norm());
      }
      if (method == Method::CubicSpline)
      {
        EXPECT_GT(worst, 0.1) << hidden; // not a cubic over 60 frames (0.58, 0.92 measured)
      }
      else
      {
        EXPECT_EQ(r.Gaps[0].Used, Method::Rigid) << hidden << " " << r.Gaps[0].Note;
        EXPECT_LT(worst, 1e-9) << MethodName(method) << " joint " << hidden;
      }
    }
  }
}

namespace
{
// Hide frames first..last of joint `name` in a copy of `take`, fill with `method`, return the
// RMS error against the hidden truth; checks measured samples are unchanged bit for bit.
double HideAndFill(vtkPolyData* take, const std::string& name, vtkIdType first, vtkIdType last,
                   int method, vtkMocapGapFill* filter)
{
  vtkNew<vtkPolyData> holed;
  holed->DeepCopy(take);
  mocap::TakeView truth, view;
  std::string error;
  EXPECT_TRUE(truth.Bind(take, error)) << error;
  EXPECT_TRUE(view.Bind(holed, error)) << error;
  const int j = view.JointIndex(name);
  EXPECT_GE(j, 0) << name;
  for (vtkIdType f = first; f <= last; ++f)
  {
    view.Valid()[view.Index(f, j)] = mocap::Missing;
  }
  filter->SetInputData(holed);
  filter->SetMethod(method);
  filter->Update();
  mocap::TakeView out;
  EXPECT_TRUE(out.Bind(filter->GetOutput(), error)) << error;
  double sum = 0.0;
  for (vtkIdType f = first; f <= last; ++f)
  {
    EXPECT_EQ(out.Valid(f, j), mocap::Filled);
    sum += (out.Position(f, j) - truth.Position(f, j)).squaredNorm();
  }
  // Measured samples bit for bit; the input's own arrays untouched.
  for (vtkIdType s = 0; s < out.Samples(); ++s)
  {
    if (view.Valid()[s] == mocap::Measured)
    {
      EXPECT_EQ(0,
                std::memcmp(out.Positions().data() + 3 * s, truth.Positions().data() + 3 * s,
                            3 * sizeof(double)));
      if (out.HasOrientation())
      {
        EXPECT_EQ(0,
                  std::memcmp(out.OrientationWXYZ() + 4 * s, truth.OrientationWXYZ() + 4 * s,
                              4 * sizeof(double)));
      }
    }
  }
  EXPECT_EQ(view.Valid(first, j), mocap::Missing);
  return std::sqrt(sum / static_cast<double>(last - first + 1));
}
} // namespace

TEST(vtkMocapGapFill, RealBVHTakeHiddenGap)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, "assimp-BVH/01_01.bvh");
  mocap::testing::ReadTake<vtkMocapBVHReader> read(path);
  ASSERT_TRUE(read.Bind());
  vtkNew<vtkMocapGapFill> filter;
  // 20 frames (1/6 s) of the left wrist during the hops, in the file's units (CMU's,
  // 1/0.45 inch = 56.4 mm).
  const double spline =
    HideAndFill(read.Take, "LeftHand", 1000, 1019, vtkMocapGapFill::CubicSpline, filter);
  EXPECT_LT(spline, 0.1); // 5.6 mm
  const double autoFill =
    HideAndFill(read.Take, "LeftHand", 1000, 1019, vtkMocapGapFill::Auto, filter);
  EXPECT_LT(autoFill, 0.1);
  std::cout << "01_01 LeftHand, 20 frames hidden: RMSE spline " << spline << ", auto " << autoFill
            << " (file units)\n";
  vtkTable* report = filter->GetReport();
  ASSERT_EQ(report->GetNumberOfRows(), 1);
  EXPECT_EQ(report->GetValueByName(0, "Joint").ToString(), "LeftHand");
  EXPECT_EQ(report->GetValueByName(0, "Filled").ToInt(), 1);

  // Segment length restored exactly: LeftHand's distance to LeftForeArm equals the median.
  mocap::TakeView out;
  std::string error;
  ASSERT_TRUE(out.Bind(filter->GetOutput(), error));
  const int hand = out.JointIndex("LeftHand");
  const int parent = out.Parents()[hand];
  const double length = (out.Position(0, hand) - out.Position(0, parent)).norm();
  for (vtkIdType f = 1000; f <= 1019; ++f)
  {
    const double l = (out.Position(f, hand) - out.Position(f, parent)).norm();
    EXPECT_NEAR(l, length, 1e-9 * length) << f;
  }
}

TEST(vtkMocapGapFill, RealMarkerTakeHiddenGap)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, "opensim-core/OpenSim/Tests/shared/walking2.c3d");
  mocap::testing::ReadTake<vtkMocapC3DReader> read(path);
  ASSERT_TRUE(read.Bind());
  vtkNew<vtkMocapGapFill> filter;
  // 40 frames (0.16 s) of a thigh marker during walking, in mm.
  const double spline =
    HideAndFill(read.Take, "RTH1", 600, 639, vtkMocapGapFill::CubicSpline, filter);
  const double autoFill = HideAndFill(read.Take, "RTH1", 600, 639, vtkMocapGapFill::Auto, filter);
  std::cout << "walking2 RTH1, 40 frames hidden: RMSE spline " << spline << " mm, auto " << autoFill
            << " mm\n";
  EXPECT_LT(spline, 4.0);
  EXPECT_LT(autoFill, 4.0);
}

TEST(vtkMocapGapFill, SensorRigBonesFromTheBodyMap)
{
  // A sensor rig without JointParents: waist, back, left elbow and left hand sensors. The
  // forearm (elbow -> hand, 0.25 m) swings about the fixed elbow; the hand sensor's +x lies
  // along it (mocap::body::BoneAxis) and it turns about that axis as well. 20 frames of the
  // hand are hidden: the spline cuts the circle's chord, the body map's segment puts the hand
  // back at the forearm's length and BoneAxis turns its slerped orientation onto the forearm.
  const vtkIdType frames = 100;
  vtkNew<vtkPolyData> take;
  ASSERT_TRUE(vtkMocapTake::Initialize(take, frames, 4, true));
  const char* names[] = { "waist", "back", "LeftElbow", "LeftHand" };
  for (int j = 0; j < 4; ++j)
  {
    vtkMocapTake::SetJoint(take, j, names[j], -1);
  }
  vtkMocapTake::SetFrameRate(take, 100.0);
  vtkMocapTake::SetUnits(take, "m");
  mocap::TakeView view;
  std::string error;
  ASSERT_TRUE(view.Bind(take, error)) << error;
  const Eigen::Vector3d elbow(0.3, 1.3, 0.0);
  auto swing = [](vtkIdType f) { return 0.03 * static_cast<double>(f); }; // radians
  for (vtkIdType f = 0; f < frames; ++f)
  {
    const double a = swing(f);
    const Eigen::Vector3d bone(std::cos(a), -std::sin(a), 0.0); // in the x-y plane
    view.Position(f, 0) = Eigen::Vector3d(0.0, 1.0, 0.0);
    view.Position(f, 1) = Eigen::Vector3d(0.0, 1.4, 0.0);
    view.Position(f, 2) = elbow;
    view.Position(f, 3) = elbow + 0.25 * bone;
    const Eigen::Quaterniond twist(
      Eigen::AngleAxisd(0.02 * static_cast<double>(f), Eigen::Vector3d::UnitX()));
    const Eigen::Quaterniond q =
      Eigen::Quaterniond(Eigen::AngleAxisd(-a, Eigen::Vector3d::UnitZ())) * twist;
    for (int j = 0; j < 4; ++j)
    {
      view.SetOrientation(f, j, j == 3 ? q : Eigen::Quaterniond::Identity());
    }
  }
  for (vtkIdType f = 40; f < 60; ++f)
  {
    view.Valid()[f * 4 + 3] = 0;
  }
  vtkNew<vtkMocapGapFill> filter;
  filter->SetMethod(vtkMocapGapFill::CubicSpline);
  filter->SetInputData(take);
  filter->Update();
  mocap::TakeView out;
  ASSERT_TRUE(out.Bind(filter->GetOutput(), error)) << error;
  double worstAxis = 0.0, worstLength = 0.0;
  for (vtkIdType f = 40; f < 60; ++f)
  {
    ASSERT_EQ(out.Valid(f, 3), 2);
    const Eigen::Vector3d bone = out.Position(f, 3) - out.Position(f, 2);
    worstLength = std::max(worstLength, std::abs(bone.norm() - 0.25));
    const Eigen::Vector3d x = out.Orientation(f, 3) * Eigen::Vector3d::UnitX();
    worstAxis = std::max(worstAxis, std::acos(std::min(1.0, x.dot(bone.normalized()))));
  }
  EXPECT_LT(worstLength, 1e-9);
  EXPECT_LT(worstAxis, 1e-7);
  // Without the body map the rig has no segments: the spline's chord stays (shorter bone).
  filter->UseBodyMapOff();
  filter->Update();
  ASSERT_TRUE(out.Bind(filter->GetOutput(), error)) << error;
  EXPECT_GT(std::abs((out.Position(50, 3) - out.Position(50, 2)).norm() - 0.25), 1e-4);
}
