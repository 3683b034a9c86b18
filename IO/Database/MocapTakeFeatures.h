// The features the take database stores with every take, so that a query never reads the
// trajectories: duration, rate, the marker set the body map recognised, gap statistics from
// `Valid`, per-row statistics of the motion index and its key frames, and the index rows
// resampled on a fixed clock for the similarity search (MocapSimilarity.h). Plain buffers in,
// plain structs out: no VTK here (vtkMocapTakeFeatures computes the index and calls these).
#ifndef MocapTakeFeatures_h
#define MocapTakeFeatures_h

#include "MocapVTKIODatabaseModule.h" // for export macro

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace mocap
{
namespace db
{
/// Rate of the resampled index rows the similarity search compares (samples per second).
constexpr double SeriesRate = 30.0;

/// Summary of one motion-index row over the take, NaN (missing) values left out.
struct RowStatistics
{
  std::string Name;
  std::uint64_t Samples = 0; // values that are not NaN
  double Min = 0, Max = 0, Mean = 0;
  double P05 = 0, P50 = 0, P95 = 0; // percentiles, linear between closest ranks (as numpy)
};

/// Where samples are missing: counted over every joint's frames from `Valid` (0 missing,
/// 1 measured, 2 filled). A gap is a run of consecutive missing frames of one joint.
struct GapStatistics
{
  std::uint64_t Samples = 0;
  std::uint64_t Missing = 0;
  std::uint64_t Filled = 0;
  std::uint64_t Gaps = 0;
  std::uint64_t LongestGap = 0; // frames
};

struct TakeFeatures
{
  std::int64_t Frames = 0;
  std::int64_t Joints = 0;
  double FrameRate = 0;
  double StartTime = 0;
  double Duration = 0; // Frames / FrameRate
  std::string MarkerSet; // the body map recognised ("" when none fits: no index features)
  GapStatistics Gaps;
  std::vector<RowStatistics> Rows;
  std::vector<std::int64_t> KeyFrames;
};

/// Statistics of `n` values (NaN skipped; with none, Samples = 0 and the rest 0).
MOCAPVTKIODATABASE_EXPORT RowStatistics SummariseRow(
  const std::string& name, const double* values, std::size_t n);

/// Gap statistics of a frame-major F x J `valid` array.
MOCAPVTKIODATABASE_EXPORT GapStatistics SummariseValid(
  const std::uint8_t* valid, std::size_t frames, std::size_t joints);

/**
 * Resample R rows of F angles (row-major, row r frame f at r*F + f, taken at `rate` Hz) at
 * SeriesRate, linearly between frames, into a frame-major series (sample k, row r at k*R + r).
 * A missing value takes the nearest present value of its row (0 for a row with none), so that
 * distances stay finite. Returns the number of samples (at least 1 when F >= 1).
 */
MOCAPVTKIODATABASE_EXPORT std::size_t ResampleRows(const double* angles, std::size_t rows,
  std::size_t frames, double rate, std::vector<float>& series);
} // namespace db
} // namespace mocap

#endif
