// The gap-filling kernel (VTK-free): finds the gaps of each joint of a take (runs of Valid 0),
// or a frame range named by the caller, and fills positions (Bezier, Linear, CubicSpline, PCHIP,
// Rigid, PCA, Auto), orientations (shortest-path slerp), restores segment lengths along the
// hierarchy and turns filled orientations onto the filled bones. Documentation/Interpolation.md
// derives the formulas and the boundary rules.
//
// Layout (as the take's): positions 3 doubles per sample, orientations 4 (w, x, y, z) per sample
// or null, valid 1 byte per sample, sample of joint j at frame f at index f*J + j.
#ifndef MocapGapFill_h
#define MocapGapFill_h

#include "MocapVTKFiltersInterpolationModule.h" // for export macro

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace mocap
{
namespace interp
{
enum class Method : int
{
  Auto = 0,
  Bezier,
  Linear,
  CubicSpline,
  Pchip,
  Rigid,
  Pca
};
constexpr int MethodCount = 7;

/// How the Bezier method sets alpha.
enum class AlphaMode : int
{
  Given = 0, ///< the value Settings::Alpha (the paper shows 5 and 10)
  Auto,      ///< one alpha per end: the data's velocity there (the spline's), see the docs
  Fit        ///< least squares over stretches of the take's own measured data, hidden
};

/// "auto", "bezier", "linear", "spline", "pchip", "rigid", "pca".
MOCAPVTKFILTERSINTERPOLATION_EXPORT const char* MethodName(Method method);
/// Parses the names MethodName gives (also "cubicspline"); false when unknown.
MOCAPVTKFILTERSINTERPOLATION_EXPORT bool MethodFromName(const std::string& name, Method& method);

struct Settings
{
  Method FillMethod = Method::Auto;
  AlphaMode Alpha = AlphaMode::Auto;
  double AlphaValue = 5.0;
  /// Gaps of more missing frames than this are skipped (reported); <= 0: no limit.
  long long MaxGap = 0;
  /// Restore segment lengths along `Parents` after filling positions.
  bool RestoreLengths = true;
  /// Turn filled orientations onto the filled bones (joints with one child whose bone axis is
  /// constant in the joint's frame over the measured frames).
  bool CorrectOrientations = true;
  /// Fill only frames [RangeFirst, RangeLast] of every joint (the editor's seams): every sample
  /// in the range is treated as missing, whatever its Valid, and filled from the frames around
  /// it; gaps outside the range are left alone. RangeFirst < 0: fill the take's own gaps.
  long long RangeFirst = -1;
  long long RangeLast = -1;
  /// PCA: the number of nearest measured neighbours used as predictors.
  int PcaNeighbours = 16;
  /// PCA: the fraction of variance the retained components explain.
  double PcaVariance = 0.999;
  /// Seed of the hidden-stretch trials (Auto, alpha = fit).
  unsigned Seed = 1;
  /// Threads (<= 0: all cores).
  int Threads = 0;
};

/// One line of the gap report.
struct GapRecord
{
  int Joint = -1;
  long long First = 0; ///< first missing frame
  long long Last = 0;  ///< last missing frame
  Method Used = Method::Linear;
  bool Filled = false;
  /// Why it was skipped, or a note on how it was filled (e.g. a fallback); "" otherwise.
  std::string Note;
};

struct Result
{
  std::vector<GapRecord> Gaps;
  long long FilledSamples = 0;
  long long SkippedSamples = 0;
  /// The alpha found by AlphaMode::Fit, per gap length that it was fitted for (0 unused).
  double FittedAlphaPerFrame = 0.0;
};

/// A bone that a joint's orientation knows: the joint's local axis `Axis` (a unit vector in
/// the joint's frame) lies along the bone From -> To (joint indices). A sensor rig's body map
/// gives them (mocap::body::BoneAxis: e.g. the left hand sensor's +x along elbow -> hand).
struct BoneAxisSpec
{
  int Joint = -1;
  int From = -1;
  int To = -1;
  Eigen::Vector3d Axis = Eigen::Vector3d::UnitX();
};

/// The arrays of a take, as the kernel sees them.
struct TakeArrays
{
  long long Frames = 0;
  int Joints = 0;
  double* Positions = nullptr;    ///< 3 per sample
  double* Orientations = nullptr; ///< 4 (w, x, y, z) per sample, or nullptr
  std::uint8_t* Valid = nullptr;  ///< 0 missing, 1 measured, 2 filled
  std::vector<int> Parents;       ///< J entries, -1 for roots (may be empty: no hierarchy)
  /// Segments (parent, child) whose lengths are restored when `Parents` has none (a sensor rig
  /// or a marker take: the body map's segments between roles that are one joint each).
  std::vector<std::pair<int, int>> Segments;
  /// When not empty, the orientation correction turns these joints' filled orientations so
  /// that their `Axis` lies along the filled bone, and no bone axis is learned from the take.
  std::vector<BoneAxisSpec> Bones;
};

/**
 * Fill the gaps of `take` in place as `settings` say. Measured samples (Valid 1) are never
 * changed, except inside a RangeFirst..RangeLast range when one is given. Filled samples get
 * Valid 2; skipped ones keep Valid 0. Returns false with `error` set on bad settings or arrays.
 */
MOCAPVTKFILTERSINTERPOLATION_EXPORT bool FillGaps(TakeArrays& take, const Settings& settings,
                                                  Result& result, std::string& error);

///@{
/**
 * The single-gap formulas, exposed for tests and benchmarks.
 * The cubic Bezier of the paper at t in [0, 1]: p1 = p0 + alpha (p0 - p0prev),
 * p2 = p3 + alpha (p3 - p3next).
 */
MOCAPVTKFILTERSINTERPOLATION_EXPORT Eigen::Vector3d BezierPoint(const Eigen::Vector3d& p0prev,
                                                                const Eigen::Vector3d& p0,
                                                                const Eigen::Vector3d& p3,
                                                                const Eigen::Vector3d& p3next,
                                                                double alpha, double t);
/// The same with one alpha per end: p1 = p0 + alpha0 (p0 - p0prev), p2 = p3 + alpha3 (p3 - p3next).
MOCAPVTKFILTERSINTERPOLATION_EXPORT Eigen::Vector3d BezierPoint(const Eigen::Vector3d& p0prev,
                                                                const Eigen::Vector3d& p0,
                                                                const Eigen::Vector3d& p3,
                                                                const Eigen::Vector3d& p3next,
                                                                double alpha0, double alpha3,
                                                                double t);
/// The alpha that makes the Bezier's velocity equal the one-frame differences p0 - p0' and
/// p3' - p3 at the ends of a gap bounded by frames s and e: (e - s) / 3.
inline double ContinuousAlpha(long long s, long long e)
{
  return static_cast<double>(e - s) / 3.0;
}
/**
 * The alpha of one end of a gap bounded by frames s and e (AlphaMode::Auto): the Bezier's
 * velocity there, 3 alpha d / (e - s) per frame, is the least-squares match to the data's
 * velocity `v` (per frame): alpha = (e - s) / 3 * (v . d) / (d . d), `d` the paper's tangent
 * direction (p0 - p0' at s, p3' - p3 at e). d = 0: (e - s) / 3 (alpha then does not matter).
 */
inline double ContinuousAlpha(const Eigen::Vector3d& d, const Eigen::Vector3d& v, long long s,
                              long long e)
{
  const double dd = d.squaredNorm();
  return ContinuousAlpha(s, e) * (dd > 0.0 ? v.dot(d) / dd : 1.0);
}
/// Shortest-path spherical linear interpolation; t = 0 gives q0, t = 1 gives q1 (or -q1).
MOCAPVTKFILTERSINTERPOLATION_EXPORT Eigen::Quaterniond Slerp(const Eigen::Quaterniond& q0,
                                                             const Eigen::Quaterniond& q1,
                                                             double t);
/// The smallest rotation that turns unit vector `from` onto unit vector `to`.
MOCAPVTKFILTERSINTERPOLATION_EXPORT Eigen::Quaterniond MinimalRotation(const Eigen::Vector3d& from,
                                                                       const Eigen::Vector3d& to);
///@}

/**
 * Interpolate one coordinate series `y` at `xs` by a not-a-knot cubic spline through the knots
 * (x, y) (x strictly increasing; 2 knots: a line, 3: the parabola); `slopes`, when given,
 * receives the spline's first derivatives at `xs`. Returns false when fewer than 2 knots are
 * given.
 */
MOCAPVTKFILTERSINTERPOLATION_EXPORT bool NotAKnotSpline(const std::vector<double>& x,
                                                        const Eigen::MatrixXd& y,
                                                        const std::vector<double>& xs,
                                                        Eigen::MatrixXd& out,
                                                        Eigen::MatrixXd* slopes = nullptr);
/// The same with Fritsch-Carlson monotone piecewise cubic Hermite (PCHIP, SciPy's end rule).
MOCAPVTKFILTERSINTERPOLATION_EXPORT bool Pchip(const std::vector<double>& x,
                                               const Eigen::MatrixXd& y,
                                               const std::vector<double>& xs, Eigen::MatrixXd& out);
} // namespace interp
} // namespace mocap

#endif
