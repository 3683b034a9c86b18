#include "MocapSimilarity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace
{
// A smooth random walk of `length` samples x `rows` (angles in degrees).
std::vector<float> Walk(std::size_t length, std::size_t rows, unsigned seed)
{
  std::mt19937 random(seed);
  std::normal_distribution<float> step(0.0f, 2.0f);
  std::vector<float> v(length * rows);
  std::vector<float> velocity(rows, 0.0f), value(rows, 0.0f);
  for (std::size_t k = 0; k < length; ++k)
  {
    for (std::size_t r = 0; r < rows; ++r)
    {
      velocity[r] = 0.9f * velocity[r] + step(random);
      value[r] = std::max(-90.0f, std::min(90.0f, value[r] + velocity[r]));
      v[k * rows + r] = value[r];
    }
  }
  return v;
}
} // namespace

TEST(MocapSimilarity, DTWOfASeriesWithItselfIsZeroAndOfAShiftIsTheStepCosts)
{
  const float a[] = { 0, 1, 2, 3 };
  const float b[] = { 0, 1, 2, 4 };
  EXPECT_EQ(mocap::db::DTW(a, a, 4, 1, 1, std::numeric_limits<double>::infinity()), 0.0);
  // The best path is the diagonal: only the last step differs, by 1.
  EXPECT_EQ(mocap::db::DTW(a, b, 4, 1, 1, std::numeric_limits<double>::infinity()), 1.0);
  // Warping: {0,0,1,2} against {0,1,2,2} with a band of 1 costs 0 (repeat 0, then 2).
  const float c[] = { 0, 0, 1, 2 };
  const float d[] = { 0, 1, 2, 2 };
  EXPECT_EQ(mocap::db::DTW(c, d, 4, 1, 1, std::numeric_limits<double>::infinity()), 0.0);
  // Without warping room (band 0 is raised to 1 by the search, but DTW takes it as given)
  // the diagonal costs 1 + 1 + 0.
  EXPECT_EQ(mocap::db::DTW(c, d, 4, 1, 0, std::numeric_limits<double>::infinity()), 2.0);
}

TEST(MocapSimilarity, PrunedSearchEqualsBruteForceAndRanksTheSourceFirst)
{
  const std::size_t rows = 9;
  std::vector<std::vector<float>> takes;
  for (unsigned t = 0; t < 60; ++t)
  {
    takes.push_back(Walk(200 + 7 * t, rows, 100 + t));
  }
  std::vector<mocap::db::SeriesView> views;
  for (const auto& t : takes)
  {
    views.push_back({ t.data(), t.size() / rows });
  }
  // The clip: samples 50..109 of take 37.
  const std::size_t m = 60;
  std::vector<float> clip(takes[37].begin() + 50 * rows, takes[37].begin() + (50 + m) * rows);
  mocap::db::SearchOptions options;
  options.Results = 10;
  mocap::db::SearchStatistics fast, slow;
  const auto pruned = mocap::db::SearchSubsequences(clip.data(), m, rows, views, options, &fast);
  options.Prune = false;
  const auto brute = mocap::db::SearchSubsequences(clip.data(), m, rows, views, options, &slow);
  ASSERT_EQ(pruned.size(), 10u);
  ASSERT_EQ(brute.size(), 10u);
  for (std::size_t i = 0; i < pruned.size(); ++i)
  {
    EXPECT_EQ(pruned[i].Take, brute[i].Take) << i;
    EXPECT_EQ(pruned[i].Offset, brute[i].Offset) << i;
    EXPECT_EQ(pruned[i].Cost, brute[i].Cost) << i;
  }
  EXPECT_EQ(pruned[0].Take, 37u);
  EXPECT_EQ(pruned[0].Offset, 50u);
  EXPECT_EQ(pruned[0].Distance, 0.0);
  EXPECT_GT(pruned[1].Distance, 0.0);
  // The bounds do the work: most windows never reach DTW.
  EXPECT_EQ(fast.Windows, slow.Windows);
  EXPECT_EQ(slow.Computed, slow.Windows);
  EXPECT_LT(fast.Computed + fast.Abandoned, fast.Windows / 5);
}

TEST(MocapSimilarity, ShortTakesHaveNoWindowAndAllResultsCanBeAsked)
{
  const std::size_t rows = 2;
  const auto longer = Walk(100, rows, 1);
  const auto shorter = Walk(10, rows, 2);
  std::vector<mocap::db::SeriesView> views = { { shorter.data(), 10 }, { longer.data(), 100 } };
  mocap::db::SearchOptions options;
  options.Results = 0;
  const auto found =
    mocap::db::SearchSubsequences(longer.data() + 20 * rows, 30, rows, views, options);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].Take, 1u);
  EXPECT_EQ(found[0].Offset, 20u);
}
