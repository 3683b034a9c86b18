#include "MocapBatchPlan.h"

#include <algorithm>
#include <numeric>

namespace mocap
{
namespace batch
{
std::vector<int> AssignBySize(const std::vector<std::uint64_t>& sizes, int ranks)
{
  ranks = std::max(1, ranks);
  std::vector<std::size_t> order(sizes.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
    [&](std::size_t a, std::size_t b) { return sizes[a] > sizes[b]; });
  std::vector<std::uint64_t> load(static_cast<std::size_t>(ranks), 0);
  std::vector<int> rank(sizes.size(), 0);
  for (std::size_t i : order)
  {
    const auto least = std::min_element(load.begin(), load.end());
    rank[i] = static_cast<int>(least - load.begin());
    *least += std::max<std::uint64_t>(sizes[i], 1);
  }
  return rank;
}

std::string SafeFileName(const std::string& name)
{
  std::string out;
  for (char c : name)
  {
    const bool keep = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') ||
      (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-';
    out += keep ? c : '_';
  }
  if (out.empty() || out[0] == '.')
  {
    out = "_" + out;
  }
  return out;
}
} // namespace batch
} // namespace mocap
