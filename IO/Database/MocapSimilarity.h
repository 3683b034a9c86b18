// Motion-similarity search over motion-index series: for a query clip, the window of every
// take whose index rows are closest under dynamic time warping. Subsequence search as in the
// UCR suite (Rakthanmanon et al. 2012): every take and every offset is a candidate window of
// the query's length; LB_Kim and LB_Keogh lower bounds discard most candidates without the
// full computation, and DTW itself stops as soon as it cannot beat the best so far. Pruning
// only ever discards a window whose distance is provably no better than one already found, so
// the result equals the brute-force search (Options.Prune = false) exactly.
#ifndef MocapSimilarity_h
#define MocapSimilarity_h

#include "MocapVTKIODatabaseModule.h" // for export macro

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mocap
{
namespace db
{
/// One series: `Length` samples of `Rows` values, frame-major (sample k, row r at k*Rows + r).
struct SeriesView
{
  const float* Values = nullptr;
  std::size_t Length = 0;
};

struct SearchOptions
{
  /// Sakoe-Chiba band as a fraction of the query length (at least one sample).
  double Band = 0.1;
  /// Ranked takes returned (each take's best window), 0 = all.
  std::size_t Results = 10;
  /// false: compute DTW at every offset of every take (the brute force the pruned search
  /// must agree with).
  bool Prune = true;
};

struct SearchStatistics
{
  std::uint64_t Windows = 0;        // candidate windows considered
  std::uint64_t PrunedByKim = 0;    // discarded by LB_Kim
  std::uint64_t PrunedByKeogh = 0;  // discarded by LB_Keogh
  std::uint64_t Abandoned = 0;      // DTW started and abandoned early
  std::uint64_t Computed = 0;       // DTW computed to the end
};

struct Match
{
  std::size_t Take = 0;   // index into the candidate list
  std::size_t Offset = 0; // first sample of the window
  std::size_t Length = 0; // samples in the window (the query's length)
  /// sqrt(DTW cost / query length): the RMS difference in the rows' unit (degrees) along
  /// the warping path.
  double Distance = 0;
  /// The DTW cost itself (sum of squared differences along the path).
  double Cost = 0;
};

/**
 * DTW between two series of `m` samples x `rows` values, squared Euclidean step cost, band of
 * `band` samples. Returns the total cost, or a value >= `abandonAbove` as soon as every cell of
 * a row of the cost matrix reaches it (pass infinity to compute it fully).
 */
MOCAPVTKIODATABASE_EXPORT double DTW(const float* a, const float* b, std::size_t m,
  std::size_t rows, std::size_t band, double abandonAbove);

/**
 * Each candidate's best window against `query` (`m` samples x `rows`), the candidates ranked
 * by distance (ties: earlier take, then earlier offset), at most Options.Results. Candidates
 * shorter than the query have no window and are left out.
 */
MOCAPVTKIODATABASE_EXPORT std::vector<Match> SearchSubsequences(const float* query,
  std::size_t m, std::size_t rows, const std::vector<SeriesView>& candidates,
  const SearchOptions& options, SearchStatistics* statistics = nullptr);
} // namespace db
} // namespace mocap

#endif
