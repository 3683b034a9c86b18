#include "MocapSimilarity.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mocap
{
namespace db
{
namespace
{
inline double StepCost(const float* a, const float* b, std::size_t rows)
{
  double sum = 0;
  for (std::size_t r = 0; r < rows; ++r)
  {
    const double d = static_cast<double>(a[r]) - static_cast<double>(b[r]);
    sum += d * d;
  }
  return sum;
}

struct Ranking
{
  std::size_t Wanted;
  std::vector<Match> Best; // sorted by (Distance, Take, Offset)

  static bool Before(const Match& a, const Match& b)
  {
    if (a.Cost != b.Cost)
    {
      return a.Cost < b.Cost;
    }
    if (a.Take != b.Take)
    {
      return a.Take < b.Take;
    }
    return a.Offset < b.Offset;
  }
  // Cost a new take must beat to enter the ranking.
  double Threshold() const
  {
    if (this->Wanted == 0 || this->Best.size() < this->Wanted)
    {
      return std::numeric_limits<double>::infinity();
    }
    return this->Best.back().Cost;
  }
  void Offer(const Match& m)
  {
    if (this->Wanted != 0 && this->Best.size() >= this->Wanted && !Before(m, this->Best.back()))
    {
      return;
    }
    this->Best.insert(
      std::upper_bound(this->Best.begin(), this->Best.end(), m, Before), m);
    if (this->Wanted != 0 && this->Best.size() > this->Wanted)
    {
      this->Best.pop_back();
    }
  }
};
} // namespace

double DTW(const float* a, const float* b, std::size_t m, std::size_t rows, std::size_t band,
  double abandonAbove)
{
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> previous(m, inf), current(m, inf);
  for (std::size_t i = 0; i < m; ++i)
  {
    const std::size_t lo = i > band ? i - band : 0;
    const std::size_t hi = std::min(m - 1, i + band);
    std::fill(current.begin() + (lo > 0 ? lo - 1 : 0), current.begin() + lo, inf);
    double rowMinimum = inf;
    for (std::size_t j = lo; j <= hi; ++j)
    {
      double best;
      if (i == 0 && j == 0)
      {
        best = 0;
      }
      else
      {
        best = inf;
        if (i > 0)
        {
          best = std::min(best, previous[j]);
          if (j > 0)
          {
            best = std::min(best, previous[j - 1]);
          }
        }
        if (j > lo)
        {
          best = std::min(best, current[j - 1]);
        }
      }
      current[j] = best + StepCost(a + i * rows, b + j * rows, rows);
      rowMinimum = std::min(rowMinimum, current[j]);
    }
    if (hi + 1 < m)
    {
      current[hi + 1] = inf;
    }
    if (rowMinimum >= abandonAbove)
    {
      return rowMinimum;
    }
    std::swap(previous, current);
  }
  return previous[m - 1];
}

std::vector<Match> SearchSubsequences(const float* query, std::size_t m, std::size_t rows,
  const std::vector<SeriesView>& candidates, const SearchOptions& options,
  SearchStatistics* statistics)
{
  SearchStatistics local;
  SearchStatistics& stats = statistics ? *statistics : local;
  Ranking ranking{ options.Results, {} };
  if (m == 0 || rows == 0)
  {
    return {};
  }
  const std::size_t band = std::max<std::size_t>(
    1, static_cast<std::size_t>(std::ceil(options.Band * static_cast<double>(m))));
  // The query's envelope for LB_Keogh: per sample and row, the extremes within the band.
  std::vector<float> upper(m * rows), lower(m * rows);
  for (std::size_t i = 0; i < m; ++i)
  {
    const std::size_t lo = i > band ? i - band : 0;
    const std::size_t hi = std::min(m - 1, i + band);
    for (std::size_t r = 0; r < rows; ++r)
    {
      float u = query[lo * rows + r], l = u;
      for (std::size_t j = lo + 1; j <= hi; ++j)
      {
        u = std::max(u, query[j * rows + r]);
        l = std::min(l, query[j * rows + r]);
      }
      upper[i * rows + r] = u;
      lower[i * rows + r] = l;
    }
  }
  const double scale = static_cast<double>(m);
  for (std::size_t t = 0; t < candidates.size(); ++t)
  {
    const SeriesView& c = candidates[t];
    if (c.Length < m || !c.Values)
    {
      continue;
    }
    double takeBest = std::numeric_limits<double>::infinity();
    std::size_t takeOffset = 0;
    for (std::size_t s = 0; s + m <= c.Length; ++s)
    {
      ++stats.Windows;
      const float* w = c.Values + s * rows;
      // A window must beat this take's best so far and the ranking's last entry.
      const double cut = std::min(takeBest, ranking.Threshold());
      if (options.Prune)
      {
        // LB_Kim: the path always joins the first samples and the last samples.
        double kim = StepCost(query, w, rows);
        if (m > 1)
        {
          kim += StepCost(query + (m - 1) * rows, w + (m - 1) * rows, rows);
        }
        if (kim >= cut)
        {
          ++stats.PrunedByKim;
          continue;
        }
        double keogh = 0;
        for (std::size_t i = 0; i < m && keogh < cut; ++i)
        {
          for (std::size_t r = 0; r < rows; ++r)
          {
            const double v = w[i * rows + r];
            const double u = upper[i * rows + r], l = lower[i * rows + r];
            if (v > u)
            {
              keogh += (v - u) * (v - u);
            }
            else if (v < l)
            {
              keogh += (l - v) * (l - v);
            }
          }
        }
        if (keogh >= cut)
        {
          ++stats.PrunedByKeogh;
          continue;
        }
      }
      const double cost = DTW(query, w, m, rows, band,
        options.Prune ? cut : std::numeric_limits<double>::infinity());
      if (options.Prune && cost >= cut)
      {
        ++stats.Abandoned;
        continue;
      }
      ++stats.Computed;
      if (cost < takeBest)
      {
        takeBest = cost;
        takeOffset = s;
      }
    }
    if (std::isfinite(takeBest))
    {
      ranking.Offer(Match{ t, takeOffset, m, std::sqrt(takeBest / scale), takeBest });
    }
  }
  return ranking.Best;
}
} // namespace db
} // namespace mocap
