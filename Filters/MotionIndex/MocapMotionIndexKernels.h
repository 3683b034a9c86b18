// The numerical kernels of the motion index (Documentation/MotionIndex.md): feature angles,
// the colour rule, the paper's differentiated index, physical derivatives, binning for strips,
// and key frames. They work on plain buffers and know nothing of VTK's pipeline.
//
// Layout of every row buffer: R rows of F values, row-major (row r, frame f at r*F + f), which
// is also the point order of the F x R x 1 index image. Colours: 3 bytes per value, same order.
#ifndef MocapMotionIndexKernels_h
#define MocapMotionIndexKernels_h

#include "MocapVTKFiltersMotionIndexModule.h" // for export macro

#include "MocapBody.h"

#include <cstdint>
#include <string>
#include <vector>

namespace mocap
{
namespace index
{
/// The nine features in the paper's order.
enum class Feature : int
{
  RightHand = 0,
  LeftHand,
  RightElbow,
  LeftElbow,
  Waist,
  RightKnee,
  LeftKnee,
  RightFoot,
  LeftFoot,
};
constexpr int FeatureCount = 9;

/// The colour given to a missing value.
constexpr std::uint8_t MissingGrey = 128;

MOCAPVTKFILTERSMOTIONINDEX_EXPORT const char* FeatureName(Feature f);
/// The feature called `name`, ignoring case, spaces and punctuation ("right_hand", "RightHand").
MOCAPVTKFILTERSMOTIONINDEX_EXPORT bool FeatureFromName(const std::string& name, Feature& f);
/// The nine features in the paper's order.
MOCAPVTKFILTERSMOTIONINDEX_EXPORT std::vector<Feature> AllFeatures();
/// The body roles the features need (with the Waist / Back frames where they are needed).
MOCAPVTKFILTERSMOTIONINDEX_EXPORT std::vector<body::Role> RequiredRoles(
  const std::vector<Feature>& features);

/**
 * Whether `map` gives feature `f`: every role it needs, with the frame it is measured in; the
 * Waist row also needs a pelvis frame that is not levelled (a frame from two points and the up
 * direction has no tilt). Otherwise false and `why` says what is missing, e.g. "RightShoulder:
 * missing (no shoulder marker: tried rsho|...)".
 */
MOCAPVTKFILTERSMOTIONINDEX_EXPORT bool RowIsComputable(
  const body::BodyMap& map, Feature f, std::string& why);

/**
 * Feature angles in degrees, R x F, NaN where an input is missing. For a limb feature,
 * theta = asin(v.n / |v|) with v from the shoulder (arms) or hip joint (legs) to the hand,
 * elbow, knee or foot, and n the `planeNormalAxis` (0 = x, 1 = y, 2 = z) of the back (arms) or
 * waist (legs) frame. Waist: theta = asin(z.up), z the waist frame's forward axis; NaN when the
 * pose's waist frame is levelled (BodyPose::FrameLevelled: its tilt is not measured).
 */
MOCAPVTKFILTERSMOTIONINDEX_EXPORT void FeatureAngles(const body::BodyPose& pose,
                                                     const std::vector<Feature>& features,
                                                     int planeNormalAxis, const double up[3],
                                                     double* angles, long long rowStride = -1);

/**
 * The paper's colour rule: theta >= 0 -> R = 255, G = 255 (1 - theta/90); theta < 0 -> G = 255,
 * R = 255 (1 + theta/90); B = 0; rounded to nearest (halves up); theta clamped to [-90, 90].
 * NaN -> grey (128, 128, 128).
 */
MOCAPVTKFILTERSMOTIONINDEX_EXPORT void AngleColour(double theta, std::uint8_t rgb[3]);
/// AngleColour over n values.
MOCAPVTKFILTERSMOTIONINDEX_EXPORT void AngleColours(const double* theta, std::size_t n,
                                                    std::uint8_t* rgb);

/**
 * The paper's differentiated index on R rows of F colours (`rgb`; `values` are the input's
 * values, NaN marking a missing input, may be null): per row D(t) = dr - dg with dr = R(t) -
 * R(t-1), dg = G(t) - G(t-1); D(0) = 0; D is NaN where frame t or t-1 is missing. Then stretched
 * with the row's extremes: D 510/Dmax for D >= 0, D 510/|Dmin| for D < 0 (a side with no values
 * stays 0). Writes the stretched D to `d` and the colours (D >= 0 -> R = 255, G = 255 - D/2; D < 0
 * -> G = 255, R = 255 + D/2; rounded to nearest; grey for NaN) to `out`.
 */
MOCAPVTKFILTERSMOTIONINDEX_EXPORT void PaperDerivative(const std::uint8_t* rgb,
                                                       const double* values, long long frames,
                                                       int rows, double* d, std::uint8_t* out);

/// The colour of a stretched paper D (see PaperDerivative); grey for NaN.
MOCAPVTKFILTERSMOTIONINDEX_EXPORT void PaperDColour(double d, std::uint8_t rgb[3]);

/**
 * Savitzky-Golay derivative of order `order` (1 or 2) of R rows of F angles sampled at `rate`
 * Hz, with a quadratic fit over 2 `halfWidth` + 1 frames. Near an end or a missing value the
 * window shrinks symmetrically; where no window of at least 3 frames fits, the result is NaN.
 * Units: degrees/s (order 1) or degrees/s^2 (order 2).
 */
MOCAPVTKFILTERSMOTIONINDEX_EXPORT void SavitzkyGolayDerivative(const double* values,
                                                               long long frames, int rows,
                                                               double rate, int order,
                                                               int halfWidth, double* out);

/**
 * Colour a physical value on an explicit scale: the angle colour rule applied to
 * 90 * clamp(value / scale, -1, 1), grey for NaN.
 */
MOCAPVTKFILTERSMOTIONINDEX_EXPORT void ScaledColours(const double* values, std::size_t n,
                                                     double scale, std::uint8_t* rgb);

/**
 * Bin R rows of F values into `width` columns (width <= F): column c holds frames
 * [floor(c F / width), floor((c + 1) F / width)); the column takes the colour and value of the
 * frame of largest |value| in its bin (the first such frame on ties; NaN values are skipped;
 * an all-missing bin is grey and NaN).
 */
MOCAPVTKFILTERSMOTIONINDEX_EXPORT void BinLargestMagnitude(const double* values,
                                                           const std::uint8_t* rgb,
                                                           long long frames, int rows,
                                                           long long width, double* binnedValues,
                                                           std::uint8_t* binnedRgb);

/// The key frames found by KeyFrames.
struct KeyFrame
{
  long long Frame = 0;
  double Score = 0.0;
};

/**
 * Key frames: the score of frame f is the sum over rows of |a_r(f)| / s_r, a_r the angular
 * acceleration of row r (SavitzkyGolayDerivative order 2) and s_r the row's median |a_r| over
 * the take (the mean when the median is 0; a row that never moves adds nothing), so every row
 * counts alike and a few violent frames do not flatten the rest. Candidates are the local
 * maxima of the score at least `halfWidth` frames from either end; they are picked greedily by
 * decreasing score, at least `minimumSpacing` frames apart, while the score is at least
 * `threshold` times the largest candidate's, at most `maximum` (0 = no limit). Returned in time
 * order; `scores` (F values) receives the score curve.
 */
MOCAPVTKFILTERSMOTIONINDEX_EXPORT std::vector<KeyFrame> KeyFrames(
  const double* angles, long long frames, int rows, double rate, int halfWidth,
  long long minimumSpacing, double threshold, int maximum, std::vector<double>* scores);
} // namespace index
} // namespace mocap

#endif
