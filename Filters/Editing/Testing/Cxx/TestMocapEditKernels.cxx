// The editing kernels on values worked out by hand.
#include "MocapEditKernels.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace mocap::edit;

TEST(MocapEditKernels, RangesInFramesAndSeconds)
{
  FramePosition a, b;
  std::string error;
  ASSERT_TRUE(ParseRange("120:240", a, b, error)) << error;
  EXPECT_EQ(a.Value, 120);
  EXPECT_FALSE(a.Seconds);
  ASSERT_TRUE(ParseRange("1s:2.5s", a, b, error)) << error;
  EXPECT_TRUE(a.Seconds && b.Seconds);
  FrameRange r;
  // 50 Hz, starting at 0.5 s: 1 s is frame 25, 2.5 s frame 100.
  ASSERT_TRUE(ResolveRange(a, b, 450, 0.5, 50.0, r, error)) << error;
  EXPECT_EQ(r.Begin, 25);
  EXPECT_EQ(r.End, 100);

  EXPECT_FALSE(ParseRange("12", a, b, error));
  EXPECT_FALSE(ParseRange("1.5:3", a, b, error)); // a fractional frame
  EXPECT_NE(error.find("whole frame"), std::string::npos) << error;
  ASSERT_TRUE(ParseRange("300:200", a, b, error));
  EXPECT_FALSE(ResolveRange(a, b, 450, 0, 50, r, error));
  EXPECT_NE(error.find("reversed"), std::string::npos) << error;
  // A frame and a time mixed, on a take whose clock starts at 3.52 s (QTM's first frame 705 at
  // 200 Hz): 1 s is frame -504, so "0:1s" is reversed, and the message says why.
  ASSERT_TRUE(ParseRange("0:1s", a, b, error));
  EXPECT_FALSE(ResolveRange(a, b, 340, 3.52, 200, r, error));
  EXPECT_NE(error.find("frames 0 to -504"), std::string::npos) << error;
  EXPECT_NE(error.find("0 is a frame number"), std::string::npos) << error;
  EXPECT_NE(error.find("runs from 3.52s"), std::string::npos) << error;
  ASSERT_TRUE(ParseRange("400:500", a, b, error));
  EXPECT_FALSE(ResolveRange(a, b, 450, 0, 50, r, error));
  EXPECT_NE(error.find("beyond the take's 450 frames"), std::string::npos) << error;
  long long at = 0;
  ASSERT_TRUE(ParsePosition("9s", a, error));
  EXPECT_TRUE(ResolveInsertion(a, 450, 0, 50, at, error)); // 9 s is frame 450: append
  EXPECT_EQ(at, 450);
  ASSERT_TRUE(ParsePosition("9.1s", a, error));
  EXPECT_FALSE(ResolveInsertion(a, 450, 0, 50, at, error));
}

TEST(MocapEditKernels, ResampleCounts)
{
  EXPECT_EQ(ResampledCount(450, 50, 100), 899);  // 8.98 s at 100 Hz: 899 frames
  EXPECT_EQ(ResampledCount(2752, 120, 30), 688); // 2751/4 = 687.75 -> 687 + 1
  EXPECT_EQ(ResampledCount(1, 120, 30), 1);
  EXPECT_EQ(ResampledCount(0, 120, 30), 0);
}

TEST(MocapEditKernels, CubicResamplingKeepsSamplesAndQuadratics)
{
  // f(k) = k^2 sampled at 10 Hz, resampled at 40 Hz: Catmull-Rom reproduces a quadratic
  // between interior samples, and samples that coincide are copied exactly.
  const long long n = 10;
  std::vector<double> in(n);
  for (long long k = 0; k < n; ++k)
  {
    in[k] = static_cast<double>(k * k) + 0.1;
  }
  const long long m = ResampledCount(n, 10, 40);
  ASSERT_EQ(m, 37);
  const auto places = ResamplePlaces(n, 10, m, 40);
  std::vector<double> out(m);
  std::vector<std::uint8_t> valid(n, 1), outValid(m);
  ResampleCubic(in.data(), 1, n, places, out.data(), valid.data(), 1, outValid.data());
  for (long long i = 0; i < m; ++i)
  {
    const double x = i / 4.0;
    if (i % 4 == 0)
    {
      EXPECT_EQ(out[i], in[i / 4]); // bit for bit
      EXPECT_EQ(outValid[i], 1);
    }
    else if (x > 1 && x < n - 2)
    {
      EXPECT_NEAR(out[i], x * x + 0.1, 1e-12) << i;
      EXPECT_EQ(outValid[i], 2);
    }
  }
  // A missing sample: the samples around it are missing too.
  valid[5] = 0;
  ResampleCubic(in.data(), 1, n, places, out.data(), valid.data(), 1, outValid.data());
  EXPECT_EQ(outValid[18], 0); // between 4 and 5
  EXPECT_TRUE(std::isnan(out[18]));
  EXPECT_EQ(outValid[20], 0); // on 5 itself: its own flag
  EXPECT_EQ(outValid[24], 1);
}

TEST(MocapEditKernels, HeadingAndRootMatch)
{
  const Eigen::Vector3d up = UpVector("Y");
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.7, up));
  EXPECT_NEAR(Heading(turn, up) - Heading(Eigen::Quaterniond::Identity(), up), 0.7, 1e-12);
  // A pitched orientation keeps its heading.
  const Eigen::Quaterniond pitched =
    turn * Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(Heading(pitched, up), Heading(turn, up), 1e-12);
  EXPECT_EQ(UpVector("-Z"), -Eigen::Vector3d::UnitZ());

  const Eigen::Vector3d from(1, 2, 3), to(5, 9, -1);
  const HorizontalMove m = MatchRoot(from, 0.2, to, 1.0, up, true);
  const Eigen::Vector3d moved = m.Apply(from);
  EXPECT_NEAR(moved.x(), 5, 1e-12);
  EXPECT_NEAR(moved.y(), 2, 1e-12); // height kept
  EXPECT_NEAR(moved.z(), -1, 1e-12);
  // A point one unit ahead of the root turns by 0.8 rad about up.
  const Eigen::Vector3d ahead = m.Apply(from + Eigen::Vector3d::UnitX()) - moved;
  EXPECT_NEAR(ahead.x(), std::cos(0.8), 1e-12);
  EXPECT_NEAR(ahead.z(), -std::sin(0.8), 1e-12);
}

TEST(MocapEditKernels, SeamWindowAndJumps)
{
  FrameRange w = SeamWindow(100, 5, 450);
  EXPECT_EQ(w.Begin, 95);
  EXPECT_EQ(w.End, 105);
  w = SeamWindow(2, 5, 450); // clipped so frame 0 stays an anchor
  EXPECT_EQ(w.Begin, 1);
  EXPECT_EQ(w.End, 7);
  w = SeamWindow(448, 5, 450);
  EXPECT_EQ(w.End, 449);

  // Two joints moving 1 and 2 units a frame, with a 30-unit jump at frame 5.
  const long long F = 10;
  std::vector<double> p(F * 2 * 3, 0.0);
  std::vector<std::uint8_t> v(F * 2, 1);
  for (long long f = 0; f < F; ++f)
  {
    p[6 * f] = static_cast<double>(f);
    p[6 * f + 3] = 2.0 * f + (f >= 5 ? 30.0 : 0.0);
  }
  auto jumps = FrameJumps(p.data(), v.data(), F, 2);
  EXPECT_EQ(jumps[0], 0.0);
  EXPECT_DOUBLE_EQ(jumps[4], 2.0);
  EXPECT_DOUBLE_EQ(jumps[5], 32.0);
  EXPECT_DOUBLE_EQ(Percentile(jumps, 50), 2.0);

}
