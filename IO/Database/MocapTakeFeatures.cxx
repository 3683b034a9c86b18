#include "MocapTakeFeatures.h"

#include <algorithm>
#include <cmath>

namespace mocap
{
namespace db
{
namespace
{
double Percentile(const std::vector<double>& sorted, double p)
{
  const double position = p * static_cast<double>(sorted.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double t = position - static_cast<double>(below);
  return sorted[below] + t * (sorted[above] - sorted[below]);
}
} // namespace

RowStatistics SummariseRow(const std::string& name, const double* values, std::size_t n)
{
  RowStatistics s;
  s.Name = name;
  std::vector<double> present;
  present.reserve(n);
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!std::isnan(values[i]))
    {
      present.push_back(values[i]);
      sum += values[i];
    }
  }
  s.Samples = present.size();
  if (present.empty())
  {
    return s;
  }
  std::sort(present.begin(), present.end());
  s.Min = present.front();
  s.Max = present.back();
  s.Mean = sum / static_cast<double>(present.size());
  s.P05 = Percentile(present, 0.05);
  s.P50 = Percentile(present, 0.50);
  s.P95 = Percentile(present, 0.95);
  return s;
}

GapStatistics SummariseValid(const std::uint8_t* valid, std::size_t frames, std::size_t joints)
{
  GapStatistics g;
  g.Samples = static_cast<std::uint64_t>(frames) * joints;
  for (std::size_t j = 0; j < joints; ++j)
  {
    std::uint64_t run = 0;
    for (std::size_t f = 0; f <= frames; ++f)
    {
      const bool missing = f < frames && valid[f * joints + j] == 0;
      if (f < frames && valid[f * joints + j] == 2)
      {
        ++g.Filled;
      }
      if (missing)
      {
        ++g.Missing;
        ++run;
      }
      else if (run > 0)
      {
        ++g.Gaps;
        g.LongestGap = std::max(g.LongestGap, run);
        run = 0;
      }
    }
  }
  return g;
}

std::size_t ResampleRows(const double* angles, std::size_t rows, std::size_t frames,
  double rate, std::vector<float>& series)
{
  series.clear();
  if (frames == 0 || rows == 0 || !(rate > 0))
  {
    return 0;
  }
  // Fill missing values from the nearest present frame of the same row.
  std::vector<double> filled(angles, angles + rows * frames);
  for (std::size_t r = 0; r < rows; ++r)
  {
    double* row = filled.data() + r * frames;
    std::vector<long long> nearest(frames, -1);
    long long last = -1;
    for (std::size_t f = 0; f < frames; ++f)
    {
      if (!std::isnan(row[f]))
      {
        last = static_cast<long long>(f);
      }
      nearest[f] = last;
    }
    long long next = -1;
    for (std::size_t f = frames; f-- > 0;)
    {
      if (!std::isnan(row[f]))
      {
        next = static_cast<long long>(f);
        continue;
      }
      const long long before = nearest[f];
      long long pick = before;
      if (next >= 0 && (before < 0 || next - static_cast<long long>(f) <
                                        static_cast<long long>(f) - before))
      {
        pick = next;
      }
      row[f] = pick >= 0 ? row[pick] : 0.0;
    }
  }
  const double duration = static_cast<double>(frames - 1) / rate;
  const std::size_t samples = static_cast<std::size_t>(std::floor(duration * SeriesRate)) + 1;
  series.resize(samples * rows);
  for (std::size_t k = 0; k < samples; ++k)
  {
    const double position = static_cast<double>(k) / SeriesRate * rate;
    const std::size_t f0 = std::min(static_cast<std::size_t>(position), frames - 1);
    const std::size_t f1 = std::min(f0 + 1, frames - 1);
    const double t = position - static_cast<double>(f0);
    for (std::size_t r = 0; r < rows; ++r)
    {
      const double* row = filled.data() + r * frames;
      series[k * rows + r] = static_cast<float>(row[f0] + t * (row[f1] - row[f0]));
    }
  }
  return samples;
}
} // namespace db
} // namespace mocap
