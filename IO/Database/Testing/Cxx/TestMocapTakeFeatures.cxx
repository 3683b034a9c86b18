#include "MocapTakeFeatures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

TEST(MocapTakeFeatures, RowStatisticsByHand)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // Present: 10, 20, 30, 40, 50 (numpy: percentile([10..50], 5) = 12, 50 -> 30, 95 -> 48).
  const double v[] = { 30, nan, 10, 50, 20, 40, nan };
  const auto s = mocap::db::SummariseRow("RightKnee", v, 7);
  EXPECT_EQ(s.Samples, 5u);
  EXPECT_EQ(s.Min, 10);
  EXPECT_EQ(s.Max, 50);
  EXPECT_DOUBLE_EQ(s.Mean, 30);
  EXPECT_DOUBLE_EQ(s.P05, 12);
  EXPECT_DOUBLE_EQ(s.P50, 30);
  EXPECT_DOUBLE_EQ(s.P95, 48);
  const double none[] = { nan, nan };
  EXPECT_EQ(mocap::db::SummariseRow("x", none, 2).Samples, 0u);
}

TEST(MocapTakeFeatures, GapsAreRunsOfMissingFramesPerJoint)
{
  // 6 frames x 2 joints, frame-major. Joint 0: 1 0 0 1 0 1 (gaps of 2 and 1);
  // joint 1: 2 2 1 0 0 0 (one gap of 3 at the end, 2 filled samples).
  const std::uint8_t valid[] = { 1, 2, 0, 2, 0, 1, 1, 0, 0, 0, 1, 0 };
  const auto g = mocap::db::SummariseValid(valid, 6, 2);
  EXPECT_EQ(g.Samples, 12u);
  EXPECT_EQ(g.Missing, 6u);
  EXPECT_EQ(g.Filled, 2u);
  EXPECT_EQ(g.Gaps, 3u);
  EXPECT_EQ(g.LongestGap, 3u);
}

TEST(MocapTakeFeatures, ResamplingIsLinearAndFillsMissingFromTheNearestFrame)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // One row at 60 Hz: 0, 1, 2, ..., 6 (0.1 s) -> at 30 Hz: 0, 2, 4, 6.
  const double ramp[] = { 0, 1, 2, 3, 4, 5, 6 };
  std::vector<float> series;
  EXPECT_EQ(mocap::db::ResampleRows(ramp, 1, 7, 60.0, series), 4u);
  EXPECT_EQ(series, (std::vector<float>{ 0, 2, 4, 6 }));
  // At 45 Hz, sample 1 (1/30 s) is frame 1.5: 1.5.
  EXPECT_EQ(mocap::db::ResampleRows(ramp, 1, 7, 45.0, series), 5u);
  EXPECT_FLOAT_EQ(series[1], 1.5f);
  // Two rows at 30 Hz, missing values filled from the nearest present frame; an empty row 0.
  const double rows[] = { nan, 5, nan, 9, nan, nan, nan, nan };
  EXPECT_EQ(mocap::db::ResampleRows(rows, 2, 4, 30.0, series), 4u);
  EXPECT_EQ(series, (std::vector<float>{ 5, 0, 5, 0, 5, 0, 9, 0 }));
}
