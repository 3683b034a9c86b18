// The numerical kernels of editing, VTK-free: frame ranges from frames or seconds, cubic and
// slerp resampling of sample blocks, the heading of a root about the up axis, the seam blend,
// and the frame-to-frame jump measure the tests hold seams to. vtkMocap* edit filters and
// vtkMocapEditList adapt takes to them (MocapTakeSplice).
#ifndef MocapEditKernels_h
#define MocapEditKernels_h

#include "MocapVTKFiltersEditingModule.h" // for export macro

#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace mocap
{
namespace edit
{
/// A place in a take: a frame index, or a time in seconds (the take's own time, as events use).
struct FramePosition
{
  double Value = 0.0;
  bool Seconds = false;
};

/// [Begin, End): frames Begin up to, not including, End.
struct FrameRange
{
  long long Begin = 0;
  long long End = 0;
  long long Count() const { return this->End - this->Begin; }
};

/**
 * Parse "120", "2.5s" into a position; false (with `error`) for anything else. A negative
 * frame or time is refused here; a position past the end is refused when it is resolved.
 */
MOCAPVTKFILTERSEDITING_EXPORT bool ParsePosition(const std::string& text, FramePosition& position,
                                                 std::string& error);
/// Parse "A:B" (each part as ParsePosition).
MOCAPVTKFILTERSEDITING_EXPORT bool ParseRange(const std::string& text, FramePosition& begin,
                                              FramePosition& end, std::string& error);

/**
 * The frame index of `p` in a take of `frames` frames at `rate` Hz starting at `startTime`:
 * a frame as given, a time t as round((t - startTime) * rate). Not range-checked.
 */
MOCAPVTKFILTERSEDITING_EXPORT long long ResolveFrame(const FramePosition& p, double startTime,
                                                     double rate);
/// Text for a position as the user gave it ("120", "2.5s").
MOCAPVTKFILTERSEDITING_EXPORT std::string PositionText(const FramePosition& p);

/**
 * Resolve and check a range against a take of `frames` frames: 0 <= Begin < End <= frames.
 * On failure `error` says which bound is wrong ("range 500:600 starts beyond the take's 450
 * frames", "range 300:200 is reversed").
 */
MOCAPVTKFILTERSEDITING_EXPORT bool ResolveRange(const FramePosition& begin,
                                                const FramePosition& end, long long frames,
                                                double startTime, double rate, FrameRange& range,
                                                std::string& error);
/// Resolve and check an insertion point: 0 <= at <= frames.
MOCAPVTKFILTERSEDITING_EXPORT bool ResolveInsertion(const FramePosition& at, long long frames,
                                                    double startTime, double rate, long long& frame,
                                                    std::string& error);

/**
 * The number of frames of a take of `frames` frames at `fromRate` resampled to `toRate`, over
 * the same duration: floor((frames - 1) * toRate / fromRate + 1e-9) + 1 (0 stays 0).
 */
MOCAPVTKFILTERSEDITING_EXPORT long long ResampledCount(long long frames, double fromRate,
                                                       double toRate);

/**
 * Where output sample i (at time i / toRate) falls in the input: the index of the sample at or
 * before it and the fraction towards the next one, for i in [0, outCount).
 */
struct SamplePlace
{
  long long Index = 0;
  double Fraction = 0.0;
};
MOCAPVTKFILTERSEDITING_EXPORT std::vector<SamplePlace> ResamplePlaces(long long inCount,
                                                                      double fromRate,
                                                                      long long outCount,
                                                                      double toRate);

/**
 * Cubic (Catmull-Rom) interpolation of blocks of `width` doubles: `in` has inCount blocks,
 * `out` gets places.size() blocks. Block k is in[k*width .. (k+1)*width). The ends use the
 * nearest sample twice, so a sample that falls on an input sample reproduces it exactly.
 * `valid` (may be null) holds one flag per block at stride `validStride`; `outValid` (may be
 * null) gets the input flag for a sample that falls on an input sample, 2 for an interpolated
 * one, and 0 (with NaN values) between two blocks of which either is missing.
 */
MOCAPVTKFILTERSEDITING_EXPORT void ResampleCubic(const double* in, std::size_t width,
                                                 long long inCount,
                                                 const std::vector<SamplePlace>& places,
                                                 double* out, const std::uint8_t* valid = nullptr,
                                                 std::size_t validStride = 0,
                                                 std::uint8_t* outValid = nullptr);

/// Slerp between two unit quaternions (shortest path); t in [0, 1].
MOCAPVTKFILTERSEDITING_EXPORT Eigen::Quaterniond Slerp(const Eigen::Quaterniond& a,
                                                       const Eigen::Quaterniond& b, double t);

/// The unit up vector of an UpAxis value ("Y", "+Z", "-Y"); +Y for anything else.
MOCAPVTKFILTERSEDITING_EXPORT Eigen::Vector3d UpVector(const std::string& upAxis);

/**
 * The heading of orientation `q` about `up`, in radians: the angle about `up` of the image of
 * a horizontal reference axis, projected on the horizontal plane. Only differences of headings
 * are meaningful. Returns 0 when the image is (nearly) vertical.
 */
MOCAPVTKFILTERSEDITING_EXPORT double Heading(const Eigen::Quaterniond& q,
                                             const Eigen::Vector3d& up);

/**
 * A rigid move about the up axis: p' = Rotation * (p - Pivot) + Pivot + Translation, q' =
 * Rotation * q. Rotation turns about the up axis only, Translation is horizontal.
 */
struct HorizontalMove
{
  Eigen::Quaterniond Rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d Pivot = Eigen::Vector3d::Zero();
  Eigen::Vector3d Translation = Eigen::Vector3d::Zero();
  /// The angle of Rotation about the up axis (radians).
  double Turn = 0.0;
  bool IsIdentity() const
  {
    return this->Rotation.vec().norm() == 0.0 && this->Translation.norm() == 0.0;
  }
  Eigen::Vector3d Apply(const Eigen::Vector3d& p) const
  {
    return this->Rotation * (p - this->Pivot) + this->Pivot + this->Translation;
  }
};

/// The move that undoes `move`.
MOCAPVTKFILTERSEDITING_EXPORT HorizontalMove Inverse(const HorizontalMove& move);

/**
 * The move that brings a root at `from` with heading `fromHeading` onto a root at `to` with
 * heading `toHeading`, horizontally (the height of `from` is kept). `turn` false gives a
 * translation only.
 */
MOCAPVTKFILTERSEDITING_EXPORT HorizontalMove MatchRoot(const Eigen::Vector3d& from,
                                                       double fromHeading,
                                                       const Eigen::Vector3d& to, double toHeading,
                                                       const Eigen::Vector3d& up, bool turn);

/**
 * The blend window of a seam at frame `seam` (the first frame after the join) of a take of
 * `frames` frames: frames [seam - half, seam + half) clipped so that one frame on each side
 * stays outside it as an anchor. An empty range when no window fits.
 */
MOCAPVTKFILTERSEDITING_EXPORT FrameRange SeamWindow(long long seam, long long half,
                                                    long long frames);

/**
 * For every frame f >= 1, the largest displacement of any joint between frame f - 1 and f
 * (joints missing in either frame are skipped; 0 when none is present). `positions` is
 * frames x joints x 3, `valid` frames x joints (may be null). Result[0] is 0.
 */
MOCAPVTKFILTERSEDITING_EXPORT std::vector<double> FrameJumps(const double* positions,
                                                             const std::uint8_t* valid,
                                                             long long frames, int joints);

/// The p-th percentile (0..100, nearest rank) of `values`; 0 for none.
MOCAPVTKFILTERSEDITING_EXPORT double Percentile(std::vector<double> values, double p);
} // namespace edit
} // namespace mocap

#endif
