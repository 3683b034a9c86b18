#include "MocapGapFill.h"

#include "MocapParallel.h"
#include "MocapQuaternion.h"
#include "MocapTakeArrays.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numeric>
#include <random>

namespace mocap
{
namespace interp
{
namespace
{
using Vec3 = Eigen::Vector3d;

// Knots a not-a-knot spline takes on each side of a gap. The influence of a knot on a cubic
// spline decays by about 2 - sqrt(3) = 0.268 per knot, so 40 knots away it is 1e-23 of the
// value: the windowed spline equals the spline through all measured samples to rounding.
constexpr int SplineKnotsPerSide = 40;
// Hidden-stretch trials per gap for Method::Auto.
constexpr int AutoTrials = 12;
// Auto's candidates, blended with weights fitted on the trials.
constexpr int AutoCandidates = 5;
// The fourth: PCA with its residuals interpolated by the spline (PcaApply); the fifth: PCA on
// the nearer half of the predictors (more training frames where markers come and go, and
// less to fit).
const Method AutoMethods[AutoCandidates] = { Method::CubicSpline, Method::Pca, Method::Rigid,
                                             Method::Pca, Method::Pca };
const char* const AutoNames[AutoCandidates] = { "spline", "pca", "rigid", "pca+spline",
                                                "pca-near" };
// The fifth candidate needs at least this many predictors in the full model.
constexpr std::size_t PcaNearMinimum = 6;
// PCA with a residual spline: measured frames each side through which the residuals go.
constexpr int PcaResidualKnots = 20;
// ... tried by Auto on gaps of up to this many frames only: across longer gaps the spline of
// the residuals can swing far from the data (one 40-frame gap of the benchmark: 20 times the
// spline's error) while looking good on the trials.
constexpr long long PcaResidualSplineGap = 20;
// The blend's weights minimise w' (G + r diag(G)) w over the trials' error products G: the
// ridge r keeps a few trials from over-fitting them.
constexpr double AutoBlendRidge = 0.1;
// PCA: at most this many training frames (evenly strided over the window around the gap).
constexpr std::size_t PcaTrainingCap = 800;
// Gaps up to this many frames are left to the spline by Auto without trials (the benchmark
// shows every method within a few per cent of it there).
constexpr long long AutoShortGap = 4;
// Auto takes the skeleton's Rigid (the parent's frame; a root's children) without trials when
// the offset (distances) departs by at most this fraction near the gap (BVH: about 1e-6, the
// rounding of the file's channels).
constexpr double AutoExactSkeleton = 1e-4;

const char* const MethodNames[MethodCount] = { "auto",  "bezier", "linear", "spline",
                                               "pchip", "rigid",  "pca" };

/// A stretch of one joint that reads as missing (a trial of Auto or alpha = fit).
struct Hidden
{
  int Joint = -1;
  long long First = 0;
  long long Last = -1;
};

/// The neighbours that carry a marker rigidly (Method::Rigid).
struct RigidModel
{
  std::vector<int> Neighbours;
  /// A skeleton joint carried by its parent's frame (Neighbours holds the parent): its offset
  /// in the parent's frame is constant, as a BVH's is.
  bool ParentFrame = false;
  /// Made from the skeleton (the parent's frame, or a root's children).
  bool Skeleton = false;
  /// Skeleton: the largest departure of the offset from its mean near the gap, relative to
  /// the offset's length.
  double Spread = 0.0;
};

/// A PCA reconstruction of one joint from its predictors (Method::Pca).
struct PcaModel
{
  std::vector<int> Predictors;
  /// The target relative to the predictors' centroid c is Offset + Gain (p - c), p the
  /// predictors' stacked coordinates (Gain 3 x 3np: the components' fit, unscaled).
  Eigen::Vector3d Offset;
  Eigen::Matrix<double, 3, Eigen::Dynamic> Gain;
  /// The same map on the predictors' coordinates themselves, the centroid folded in: the
  /// target is Offset + Direct p (Direct_i = Gain_i + (I - sum_k Gain_k) / np).
  Eigen::Matrix<double, 3, Eigen::Dynamic> Direct;
  /// The number of frames it was trained on.
  std::size_t TrainingFrames = 0;
};

class Filler
{
public:
  Filler(const TakeArrays& take, const std::vector<std::uint8_t>& known, const Settings& s)
    : T(take)
    , KnownMask(known)
    , S(s)
  {
  }

  bool Known(long long f, int j, const Hidden& h) const
  {
    if (f < 0 || f >= this->T.Frames)
    {
      return false;
    }
    if (j == h.Joint && f >= h.First && f <= h.Last)
    {
      return false;
    }
    return this->KnownMask[f * this->T.Joints + j] != 0;
  }
  Vec3 P(long long f, int j) const
  {
    return Eigen::Map<const Vec3>(this->T.Positions + 3 * (f * this->T.Joints + j));
  }

  /// Fill frames first..last of joint j (bounded by known frames first-1 and last+1) with
  /// `method` into `out` (3 x L). Sets `used` to the method actually used and `note` to a
  /// fallback reason. `alpha` < 0 means: as the settings say.
  void Fill(Method method, int j, long long first, long long last, const Hidden& h,
            Eigen::Matrix3Xd& out, Method& used, std::string& note) const;

  /// The alpha of AlphaMode::Fit for gaps of `length` frames (least squares over hidden
  /// stretches of the take's measured data); ContinuousAlpha when no stretch can be hidden.
  double FitAlpha(long long length) const;

  std::map<long long, double> FittedAlpha;

private:
  bool TwoFramesContext(int j, long long first, long long last, const Hidden& h) const
  {
    return this->Known(first - 2, j, h) && this->Known(last + 2, j, h);
  }
  void Linear(int j, long long first, long long last, Eigen::Matrix3Xd& out) const;
  void Bezier(int j, long long first, long long last, double alpha, Eigen::Matrix3Xd& out) const;
  void Bezier(int j, long long first, long long last, double alpha0, double alpha3,
              Eigen::Matrix3Xd& out) const;
  /// The measured samples of joint j nearest the gap first..last, up to `perSide` each side.
  void SplineKnots(int j, long long first, long long last, const Hidden& h, int perSide,
                   std::vector<double>& x, Eigen::MatrixXd& y) const;
  /// The velocities (per frame) of the data at the bounds s = first - 1 and e = last + 1: the
  /// slopes there of the not-a-knot spline through the measured samples (Bezier alpha = auto).
  void EndVelocities(int j, long long first, long long last, const Hidden& h, Vec3& v0,
                     Vec3& v3) const;
  void Spline(int j, long long first, long long last, const Hidden& h, bool pchip,
              Eigen::Matrix3Xd& out) const;
  bool Rigid(int j, long long first, long long last, const Hidden& h, Eigen::Matrix3Xd& out,
             std::string& note) const;
  bool Pca(int j, long long first, long long last, const Hidden& h, Eigen::Matrix3Xd& out,
           std::string& note) const;
  /// Rigid: the neighbours for a gap bounded by frames s and e.
  bool RigidNeighbours(int j, long long s, long long e, const Hidden& h, RigidModel& model,
                       std::string& note) const;
  void RigidApply(const RigidModel& model, int j, long long first, long long last,
                  Eigen::Matrix3Xd& out) const;
  /// Rigid on a skeleton: the joint carried by its parent's frame (ParentFrameRigid) or, for a
  /// root, by three or more of its children (constant distances to it near the gap).
  bool SkeletonRigid(int j, long long s, long long e, const Hidden& h, RigidModel& model) const;
  /// Rigid on a skeleton: joint j has a parent measured (with its orientation) from s to e and
  /// a constant offset in the parent's frame near the gap.
  bool ParentFrameRigid(int j, long long s, long long e, const Hidden& h, double& spread) const;
  /// Joint j's position at frame f in the frame of joint p (p's orientation and position).
  Vec3 ParentOffset(long long f, int j, int p) const;
  /// PCA: the predictors for a gap bounded by frames s and e, then the model trained on frames
  /// near it (none inside `exclude`).
  bool PcaPredictors(int j, long long s, long long e, const Hidden& h, PcaModel& model,
                     std::string& note) const;
  /// (`minFrames`: widen the window until the model has at least that many training frames.)
  bool PcaTrain(int j, long long s, long long e, const Hidden& h,
                const std::vector<Hidden>& exclude, PcaModel& model, std::string& note,
                std::size_t minFrames = 0) const;
  Vec3 PcaReconstruct(const PcaModel& model, int j, long long f) const;
  /// The reconstruction through the gap with its residuals at the ends blended out linearly,
  /// or (residualSpline) the residuals around the gap interpolated by the spline.
  void PcaApply(const PcaModel& model, int j, long long first, long long last, const Hidden& h,
                bool residualSpline, Eigen::Matrix3Xd& out) const;
  /// The method for a gap; when it is one that was already run on the gap (PCA, Rigid), its
  /// fill is left in `out` and `filled` set.
  Method ChooseAuto(int j, long long first, long long last, std::string& note,
                    Eigen::Matrix3Xd& out, bool& filled) const;
  /// Joints other than j known on every frame of [a, b].
  std::vector<int> KnownThroughout(int j, long long a, long long b) const;

  const TakeArrays& T;
  const std::vector<std::uint8_t>& KnownMask;
  const Settings& S;
};

double T01(long long k, long long s, long long e)
{
  return static_cast<double>(k - s) / static_cast<double>(e - s);
}

void Filler::Linear(int j, long long first, long long last, Eigen::Matrix3Xd& out) const
{
  const long long s = first - 1, e = last + 1;
  const Vec3 p0 = this->P(s, j), p3 = this->P(e, j);
  for (long long k = first; k <= last; ++k)
  {
    const double t = T01(k, s, e);
    out.col(k - first) = (1.0 - t) * p0 + t * p3;
  }
}

void Filler::Bezier(int j, long long first, long long last, double alpha,
                    Eigen::Matrix3Xd& out) const
{
  this->Bezier(j, first, last, alpha, alpha, out);
}

void Filler::Bezier(int j, long long first, long long last, double alpha0, double alpha3,
                    Eigen::Matrix3Xd& out) const
{
  const long long s = first - 1, e = last + 1;
  for (long long k = first; k <= last; ++k)
  {
    out.col(k - first) = BezierPoint(this->P(s - 1, j), this->P(s, j), this->P(e, j),
                                     this->P(e + 1, j), alpha0, alpha3, T01(k, s, e));
  }
}

void Filler::SplineKnots(int j, long long first, long long last, const Hidden& h, int perSide,
                         std::vector<double>& x, Eigen::MatrixXd& y) const
{
  std::vector<long long> before, after;
  for (long long f = first - 1; f >= 0 && static_cast<int>(before.size()) < perSide; --f)
  {
    if (this->Known(f, j, h))
    {
      before.push_back(f);
    }
  }
  for (long long f = last + 1; f < this->T.Frames && static_cast<int>(after.size()) < perSide; ++f)
  {
    if (this->Known(f, j, h))
    {
      after.push_back(f);
    }
  }
  x.clear();
  x.reserve(before.size() + after.size());
  for (auto it = before.rbegin(); it != before.rend(); ++it)
  {
    x.push_back(static_cast<double>(*it));
  }
  for (long long f : after)
  {
    x.push_back(static_cast<double>(f));
  }
  y.resize(static_cast<Eigen::Index>(x.size()), 3);
  for (std::size_t i = 0; i < x.size(); ++i)
  {
    y.row(static_cast<Eigen::Index>(i)) = this->P(static_cast<long long>(x[i]), j).transpose();
  }
}

void Filler::Spline(int j, long long first, long long last, const Hidden& h, bool pchip,
                    Eigen::Matrix3Xd& out) const
{
  std::vector<double> x;
  Eigen::MatrixXd y;
  this->SplineKnots(j, first, last, h, pchip ? 2 : SplineKnotsPerSide, x, y);
  std::vector<double> xs;
  for (long long k = first; k <= last; ++k)
  {
    xs.push_back(static_cast<double>(k));
  }
  Eigen::MatrixXd values;
  if (pchip)
  {
    mocap::interp::Pchip(x, y, xs, values);
  }
  else
  {
    NotAKnotSpline(x, y, xs, values);
  }
  out = values.transpose();
}

void Filler::EndVelocities(int j, long long first, long long last, const Hidden& h, Vec3& v0,
                           Vec3& v3) const
{
  std::vector<double> x;
  Eigen::MatrixXd y;
  this->SplineKnots(j, first, last, h, SplineKnotsPerSide, x, y);
  const std::vector<double> ends = { static_cast<double>(first - 1),
                                     static_cast<double>(last + 1) };
  Eigen::MatrixXd values, slopes;
  NotAKnotSpline(x, y, ends, values, &slopes);
  v0 = slopes.row(0).transpose();
  v3 = slopes.row(1).transpose();
}

std::vector<int> Filler::KnownThroughout(int j, long long a, long long b) const
{
  std::vector<int> result;
  const Hidden none;
  for (int i = 0; i < this->T.Joints; ++i)
  {
    if (i == j)
    {
      continue;
    }
    bool all = true;
    for (long long f = a; f <= b && all; ++f)
    {
      all = this->Known(f, i, none);
    }
    if (all)
    {
      result.push_back(i);
    }
  }
  return result;
}

// PCA: the frames within this many of a gap bounded by s and e train its model.
long long PcaWindow(long long s, long long e)
{
  return std::max<long long>(300, 6 * (e - s));
}

// Frames near the gap [s, e] (within `window`) where joint j and every joint of `others` are
// known, at most `cap` of them, evenly strided.
std::vector<long long> TrainingFrames(const Filler& filler, long long frames, int j,
                                      const std::vector<int>& others, long long s, long long e,
                                      long long window, std::size_t cap, const Hidden& h)
{
  std::vector<long long> all;
  const long long a = std::max<long long>(0, s - window);
  const long long b = std::min<long long>(frames - 1, e + window);
  for (long long f = a; f <= b; ++f)
  {
    bool ok = filler.Known(f, j, h);
    for (std::size_t i = 0; ok && i < others.size(); ++i)
    {
      ok = filler.Known(f, others[i], h);
    }
    if (ok)
    {
      all.push_back(f);
    }
  }
  if (all.size() <= cap)
  {
    return all;
  }
  std::vector<long long> picked;
  const double step = static_cast<double>(all.size()) / static_cast<double>(cap);
  for (std::size_t i = 0; i < cap; ++i)
  {
    picked.push_back(all[static_cast<std::size_t>(i * step)]);
  }
  return picked;
}

bool Filler::RigidNeighbours(int j, long long s, long long e, const Hidden& h, RigidModel& model,
                             std::string& note) const
{
  if (this->SkeletonRigid(j, s, e, h, model))
  {
    return true;
  }
  model.Neighbours.clear();
  const std::vector<int> candidates = this->KnownThroughout(j, s, e);
  if (candidates.size() < 3)
  {
    note = "fewer than 3 neighbours measured through the gap";
    return false;
  }
  // Rigidity: the spread of each candidate's distance to j over frames near the gap.
  struct Score
  {
    int Joint;
    double Spread;
  };
  std::vector<Score> scores;
  const long long window = std::max<long long>(120, 4 * (e - s));
  // Up to 120 frames near the gap where j is measured (one list for all candidates), each
  // candidate's spread taken over those where it is measured too.
  const auto frames = TrainingFrames(*this, this->T.Frames, j, {}, s, e, window, 120, h);
  for (int i : candidates)
  {
    double sum = 0.0, sum2 = 0.0;
    int count = 0;
    for (long long f : frames)
    {
      if (this->Known(f, i, h))
      {
        const double d = (this->P(f, i) - this->P(f, j)).norm();
        sum += d;
        sum2 += d * d;
        ++count;
      }
    }
    if (count < 3)
    {
      continue;
    }
    const double n = static_cast<double>(count);
    const double mean = sum / n;
    const double var = std::max(0.0, sum2 / n - mean * mean);
    scores.push_back({ i, std::sqrt(var) + 1e-6 * mean });
  }
  std::sort(scores.begin(), scores.end(),
            [](const Score& a, const Score& b) { return a.Spread < b.Spread; });
  // Take the most rigid neighbours, skipping any nearly collinear with those taken.
  std::vector<int>& chosen = model.Neighbours;
  for (const auto& sc : scores)
  {
    if (chosen.size() == 4)
    {
      break;
    }
    if (chosen.size() == 2)
    {
      const Vec3 a = this->P(s, chosen[0]), b = this->P(s, chosen[1]), c = this->P(s, sc.Joint);
      const double area = (b - a).cross(c - a).norm();
      const double scale = std::max((b - a).squaredNorm(), (c - a).squaredNorm());
      if (area < 0.05 * scale)
      {
        continue;
      }
    }
    chosen.push_back(sc.Joint);
  }
  if (chosen.size() < 3)
  {
    note = "no 3 non-collinear neighbours keep their distances";
    chosen.clear();
    return false;
  }
  return true;
}

bool Filler::SkeletonRigid(int j, long long s, long long e, const Hidden& h,
                           RigidModel& model) const
{
  model.Neighbours.clear();
  model.ParentFrame = false;
  model.Skeleton = false;
  model.Spread = 0.0;
  if (this->T.Parents.empty())
  {
    return false;
  }
  const int p = this->T.Parents[static_cast<std::size_t>(j)];
  if (p >= 0)
  {
    if (this->ParentFrameRigid(j, s, e, h, model.Spread))
    {
      model.Neighbours.push_back(p);
      model.ParentFrame = true;
      model.Skeleton = true;
      return true;
    }
    return false;
  }
  // A root: its children lie on its own segment (their offsets are constant in its frame), so
  // three or more of them, not collinear and measured through the gap, carry it rigidly.
  std::vector<int> children;
  for (int c = 0; c < this->T.Joints; ++c)
  {
    bool known = this->T.Parents[static_cast<std::size_t>(c)] == j;
    for (long long f = s; f <= e && known; ++f)
    {
      known = this->Known(f, c, h);
    }
    if (known)
    {
      children.push_back(c);
    }
  }
  if (children.size() < 3)
  {
    return false;
  }
  // Not collinear: some three children span a triangle.
  bool spans = false;
  const Vec3 a = this->P(s, children[0]);
  for (std::size_t b = 1; b < children.size() && !spans; ++b)
  {
    for (std::size_t c = b + 1; c < children.size() && !spans; ++c)
    {
      const Vec3 u = this->P(s, children[b]) - a, v = this->P(s, children[c]) - a;
      spans = u.cross(v).norm() >= 0.05 * std::max(u.squaredNorm(), v.squaredNorm()) &&
        u.squaredNorm() > 0.0 && v.squaredNorm() > 0.0;
    }
  }
  if (!spans)
  {
    return false;
  }
  // Rigid to 1 % of the distances over frames near the gap.
  const long long window = std::max<long long>(120, 4 * (e - s));
  double worst = 0.0;
  for (int c : children)
  {
    const auto frames = TrainingFrames(*this, this->T.Frames, j, { c }, s, e, window, 120, h);
    if (frames.size() < 3)
    {
      return false;
    }
    double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
    for (long long f : frames)
    {
      const double d = (this->P(f, c) - this->P(f, j)).norm();
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    worst = std::max(worst, (hi - lo) / std::max(hi, 1e-300));
  }
  if (worst > 0.01)
  {
    return false;
  }
  model.Neighbours = children;
  model.Spread = worst;
  model.Skeleton = true;
  return true;
}

bool Filler::ParentFrameRigid(int j, long long s, long long e, const Hidden& h,
                              double& relativeSpread) const
{
  if (!this->T.Orientations || this->T.Parents.empty())
  {
    return false;
  }
  const int p = this->T.Parents[static_cast<std::size_t>(j)];
  if (p < 0)
  {
    return false;
  }
  for (long long f = s; f <= e; ++f)
  {
    if (!this->Known(f, p, h))
    {
      return false;
    }
  }
  // The joint's offset in the parent's frame over frames near the gap must be constant (to 1 %
  // of its length, or 1e-9 of the scene for a joint on its parent).
  const long long window = std::max<long long>(120, 4 * (e - s));
  const auto frames = TrainingFrames(*this, this->T.Frames, j, { p }, s, e, window, 120, h);
  if (frames.size() < 3)
  {
    return false;
  }
  std::vector<Vec3> offsets;
  Vec3 mean = Vec3::Zero();
  double scene = 0.0;
  for (long long f : frames)
  {
    offsets.push_back(this->ParentOffset(f, j, p));
    mean += offsets.back();
    scene = std::max(scene, this->P(f, p).norm());
  }
  mean /= static_cast<double>(offsets.size());
  double spread = 0.0;
  for (const Vec3& o : offsets)
  {
    spread = std::max(spread, (o - mean).norm());
  }
  const double tiny = 1e-9 * std::max(1.0, scene);
  relativeSpread = spread / std::max(mean.norm(), tiny);
  return spread <= 0.01 * mean.norm() + tiny;
}

Vec3 Filler::ParentOffset(long long f, int j, int p) const
{
  const Eigen::Quaterniond q =
    mocap::QuaternionFromWXYZ(this->T.Orientations + 4 * (f * this->T.Joints + p));
  return q.conjugate() * (this->P(f, j) - this->P(f, p));
}

// Rigid: joint j carried through first..last by the rigid motion of `neighbours` (measured
// from s = first - 1 to e = last + 1). The marker at e is carried into frame s's placement of
// the neighbours: then one transform per gap frame (s -> k) carries both ends (for a rigid body
// exactly as e -> k would).
template <class Cloud>
void RigidCarry(const Filler& filler, const std::vector<int>& neighbours, int j, long long first,
                long long last, Eigen::Matrix3Xd& out)
{
  const long long s = first - 1, e = last + 1;
  const auto n = static_cast<Eigen::Index>(neighbours.size());
  auto cloud = [&](long long f)
  {
    Cloud m(3, n);
    for (Eigen::Index i = 0; i < n; ++i)
    {
      m.col(i) = filler.P(f, neighbours[static_cast<std::size_t>(i)]);
    }
    return m;
  };
  const Cloud atS = cloud(s), atE = cloud(e);
  const Eigen::Matrix4d eToS = Eigen::umeyama(atE, atS, false);
  const Vec3 xs = filler.P(s, j);
  const Vec3 xe = eToS.topLeftCorner<3, 3>() * filler.P(e, j) + eToS.topRightCorner<3, 1>();
  out.resize(3, last - first + 1);
  for (long long k = first; k <= last; ++k)
  {
    const Eigen::Matrix4d fromS = Eigen::umeyama(atS, cloud(k), false);
    const double t = T01(k, s, e);
    const Vec3 x = (1.0 - t) * xs + t * xe;
    out.col(k - first) = fromS.topLeftCorner<3, 3>() * x + fromS.topRightCorner<3, 1>();
  }
}

void Filler::RigidApply(const RigidModel& model, int j, long long first, long long last,
                        Eigen::Matrix3Xd& out) const
{
  const long long s = first - 1, e = last + 1;
  if (model.ParentFrame)
  {
    // The offsets in the parent's frame at both ends, blended across the gap and carried by
    // the parent's measured position and orientation: exact for a skeleton, meets both ends.
    const int p = model.Neighbours.front();
    const Vec3 os = this->ParentOffset(s, j, p), oe = this->ParentOffset(e, j, p);
    out.resize(3, last - first + 1);
    for (long long k = first; k <= last; ++k)
    {
      const double t = T01(k, s, e);
      const Eigen::Quaterniond q =
        mocap::QuaternionFromWXYZ(this->T.Orientations + 4 * (k * this->T.Joints + p));
      out.col(k - first) = this->P(k, p) + q * ((1.0 - t) * os + t * oe);
    }
    return;
  }
  if (model.Neighbours.size() <= 4)
  {
    // Markers' neighbours (at most four, RigidNeighbours): fixed-capacity clouds, no heap
    // allocation per frame.
    RigidCarry<Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 4>>(*this, model.Neighbours, j,
                                                                   first, last, out);
  }
  else
  {
    RigidCarry<Eigen::Matrix3Xd>(*this, model.Neighbours, j, first, last, out);
  }
}

bool Filler::Rigid(int j, long long first, long long last, const Hidden& h, Eigen::Matrix3Xd& out,
                   std::string& note) const
{
  RigidModel model;
  if (!this->RigidNeighbours(j, first - 1, last + 1, h, model, note))
  {
    return false;
  }
  this->RigidApply(model, j, first, last, out);
  return true;
}

bool Filler::PcaPredictors(int j, long long s, long long e, const Hidden& h, PcaModel& model,
                           std::string& note) const
{
  model.Predictors.clear();
  const std::vector<int> candidates = this->KnownThroughout(j, s, e);
  if (candidates.size() < 2)
  {
    note = "fewer than 2 other trajectories measured through the gap";
    return false;
  }
  const long long window = PcaWindow(s, e);
  // The nearest neighbours (mean distance over frames near the gap) predict the target. The
  // frames: up to 60 near the gap where the target is measured (one list for all candidates),
  // each candidate's mean taken over those where it is measured too.
  const auto frames = TrainingFrames(*this, this->T.Frames, j, {}, s, e, window, 60, h);
  std::vector<std::pair<double, int>> near;
  for (int i : candidates)
  {
    double d = 0.0;
    int n = 0;
    for (long long f : frames)
    {
      if (this->Known(f, i, h))
      {
        d += (this->P(f, i) - this->P(f, j)).norm();
        ++n;
      }
    }
    if (n >= 3)
    {
      near.emplace_back(d / n, i);
    }
  }
  std::sort(near.begin(), near.end());
  for (std::size_t i = 0; i < near.size() &&
       model.Predictors.size() < static_cast<std::size_t>(std::max(2, this->S.PcaNeighbours));
       ++i)
  {
    model.Predictors.push_back(near[i].second);
  }
  if (model.Predictors.size() < 2)
  {
    note = "fewer than 2 other trajectories measured near the gap";
    return false;
  }
  return true;
}

bool Filler::PcaTrain(int j, long long s, long long e, const Hidden& h,
                      const std::vector<Hidden>& exclude, PcaModel& m, std::string& note,
                      std::size_t minFrames) const
{
  const long long window = PcaWindow(s, e);
  auto excluded = [&](long long f)
  {
    for (const auto& x : exclude)
    {
      if (f >= x.First && f <= x.Last)
      {
        return true;
      }
    }
    return false;
  };
  auto frames = [&](long long w)
  {
    std::vector<long long> t =
      TrainingFrames(*this, this->T.Frames, j, m.Predictors, s, e, w, PcaTrainingCap, h);
    if (!exclude.empty())
    {
      t.erase(std::remove_if(t.begin(), t.end(), excluded), t.end());
    }
    return t;
  };
  std::vector<long long> train;
  while (m.Predictors.size() >= 2)
  {
    train = frames(window);
    if (train.size() >= 3 * m.Predictors.size() + 3 || train.size() >= 40)
    {
      break;
    }
    // Widen to the whole take before dropping the farthest predictor.
    train = frames(this->T.Frames);
    if (train.size() >= 10)
    {
      break;
    }
    m.Predictors.pop_back();
  }
  // Asked for more frames (a model that must not have fewer than another): widen the window.
  for (long long w = 2 * window; train.size() < minFrames && m.Predictors.size() >= 2; w *= 2)
  {
    train = frames(std::min(w, this->T.Frames));
    if (w >= this->T.Frames)
    {
      break;
    }
  }
  if (m.Predictors.size() < 2 || train.size() < 5)
  {
    note = "too few frames where the target and its neighbours are all measured";
    return false;
  }
  m.TrainingFrames = train.size();
  const auto np = static_cast<Eigen::Index>(m.Predictors.size());
  const Eigen::Index dims = 3 * (np + 1);
  const auto n = static_cast<Eigen::Index>(train.size());
  // The rows, written in place: the predictors and the target relative to the predictors'
  // centroid.
  Eigen::MatrixXd X(n, dims);
  for (Eigen::Index r = 0; r < n; ++r)
  {
    const long long f = train[static_cast<std::size_t>(r)];
    Vec3 c = Vec3::Zero();
    for (int i : m.Predictors)
    {
      c += this->P(f, i);
    }
    c /= static_cast<double>(np);
    for (Eigen::Index i = 0; i < np; ++i)
    {
      X.block<1, 3>(r, 3 * i) =
        (this->P(f, m.Predictors[static_cast<std::size_t>(i)]) - c).transpose();
    }
    X.block<1, 3>(r, 3 * np) = (this->P(f, j) - c).transpose();
  }
  const Eigen::RowVectorXd mean = X.colwise().mean();
  X.rowwise() -= mean;
  Eigen::RowVectorXd scale = (X.colwise().squaredNorm() / static_cast<double>(n)).cwiseSqrt();
  const double floor = 1e-6 * std::max(1e-300, scale.maxCoeff());
  for (Eigen::Index i = 0; i < dims; ++i)
  {
    scale(i) = std::max(scale(i), floor);
  }
  X = X.array().rowwise() / scale.array();
  Eigen::MatrixXd cov(dims, dims);
  cov.setZero();
  cov.selfadjointView<Eigen::Lower>().rankUpdate(X.transpose(), 1.0 / static_cast<double>(n));
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(cov);
  if (eig.info() != Eigen::Success)
  {
    note = "the eigen decomposition failed";
    return false;
  }
  // Eigenvalues ascending: keep the largest until the variance fraction is reached, and fewer
  // components than predictor coordinates so that the predictors determine them.
  const Eigen::VectorXd values = eig.eigenvalues();
  const double total = std::max(1e-300, values.sum());
  Eigen::Index k = 0;
  double acc = 0.0;
  while (k < dims && acc / total < this->S.PcaVariance)
  {
    acc += values(dims - 1 - k);
    ++k;
  }
  k =
    std::max<Eigen::Index>(1, std::min<Eigen::Index>(k, std::min<Eigen::Index>(3 * np - 1, n - 1)));
  const Eigen::MatrixXd V = eig.eigenvectors().rightCols(k);
  const Eigen::MatrixXd Vp = V.topRows(3 * np);
  const Eigen::MatrixXd Vt = V.bottomRows(3);
  // The component weights from the (centred, scaled) predictors x: a = (Vp' Vp)^-1 Vp' x, and
  // the target's (centred, scaled) coordinates Vt a: one 3 x 3np matrix W. Undoing the centring
  // and scaling: target = mean_t + scale_t (W ((p - mean_p) / scale_p)) = Offset + Gain p.
  const Eigen::LDLT<Eigen::MatrixXd> normal(Vp.transpose() * Vp);
  const Eigen::MatrixXd W = Vt * normal.solve(Vp.transpose());
  m.Gain.resize(3, 3 * np);
  for (Eigen::Index c = 0; c < 3 * np; ++c)
  {
    for (int d = 0; d < 3; ++d)
    {
      m.Gain(d, c) = scale(3 * np + d) * W(d, c) / scale(c);
    }
  }
  m.Offset = mean.tail<3>().transpose() - m.Gain * mean.head(3 * np).transpose();
  Eigen::Matrix3d rest = Eigen::Matrix3d::Identity();
  for (Eigen::Index i = 0; i < np; ++i)
  {
    rest -= m.Gain.middleCols<3>(3 * i);
  }
  rest /= static_cast<double>(np);
  m.Direct.resize(3, 3 * np);
  for (Eigen::Index i = 0; i < np; ++i)
  {
    m.Direct.middleCols<3>(3 * i) = m.Gain.middleCols<3>(3 * i) + rest;
  }
  return true;
}

Vec3 Filler::PcaReconstruct(const PcaModel& m, int, long long f) const
{
  // Offset + Gain (p - centroid) + centroid, with the centroid folded into Direct.
  Vec3 p = m.Offset;
  for (std::size_t i = 0; i < m.Predictors.size(); ++i)
  {
    p += m.Direct.middleCols<3>(3 * static_cast<Eigen::Index>(i)) * this->P(f, m.Predictors[i]);
  }
  return p;
}

void Filler::PcaApply(const PcaModel& m, int j, long long first, long long last, const Hidden& h,
                      bool residualSpline, Eigen::Matrix3Xd& out) const
{
  const long long s = first - 1, e = last + 1;
  out.resize(3, last - first + 1);
  if (residualSpline)
  {
    // The residuals of the reconstruction at measured frames around the gap (the target and
    // every predictor measured), interpolated through the gap by the not-a-knot spline.
    std::vector<long long> before, after;
    auto usable = [&](long long f)
    {
      if (!this->Known(f, j, h))
      {
        return false;
      }
      for (int i : m.Predictors)
      {
        if (!this->Known(f, i, Hidden()))
        {
          return false;
        }
      }
      return true;
    };
    for (long long f = s; f >= 0 && f > s - 4 * PcaResidualKnots &&
         static_cast<int>(before.size()) < PcaResidualKnots;
         --f)
    {
      if (usable(f))
      {
        before.push_back(f);
      }
    }
    for (long long f = e; f < this->T.Frames && f < e + 4 * PcaResidualKnots &&
         static_cast<int>(after.size()) < PcaResidualKnots;
         ++f)
    {
      if (usable(f))
      {
        after.push_back(f);
      }
    }
    std::vector<double> x;
    for (auto it = before.rbegin(); it != before.rend(); ++it)
    {
      x.push_back(static_cast<double>(*it));
    }
    for (long long f : after)
    {
      x.push_back(static_cast<double>(f));
    }
    Eigen::MatrixXd y(static_cast<Eigen::Index>(x.size()), 3);
    for (std::size_t i = 0; i < x.size(); ++i)
    {
      const auto f = static_cast<long long>(x[i]);
      y.row(static_cast<Eigen::Index>(i)) =
        (this->P(f, j) - this->PcaReconstruct(m, j, f)).transpose();
    }
    std::vector<double> xs;
    for (long long k = first; k <= last; ++k)
    {
      xs.push_back(static_cast<double>(k));
    }
    Eigen::MatrixXd r;
    if (!before.empty() && !after.empty() && before.front() == s && after.front() == e &&
        NotAKnotSpline(x, y, xs, r))
    {
      for (long long k = first; k <= last; ++k)
      {
        out.col(k - first) = this->PcaReconstruct(m, j, k) + r.row(k - first).transpose();
      }
      return;
    }
  }
  // The residuals at the gap's bounds are blended out so that the fill meets the measured data.
  const Vec3 rs = this->P(s, j) - this->PcaReconstruct(m, j, s);
  const Vec3 re = this->P(e, j) - this->PcaReconstruct(m, j, e);
  for (long long f = first; f <= last; ++f)
  {
    const double t = T01(f, s, e);
    out.col(f - first) = this->PcaReconstruct(m, j, f) + (1.0 - t) * rs + t * re;
  }
}

bool Filler::Pca(int j, long long first, long long last, const Hidden& h, Eigen::Matrix3Xd& out,
                 std::string& note) const
{
  PcaModel m;
  if (!this->PcaPredictors(j, first - 1, last + 1, h, m, note) ||
      !this->PcaTrain(j, first - 1, last + 1, h, {}, m, note))
  {
    return false;
  }
  this->PcaApply(m, j, first, last, h, false, out);
  return true;
}
double Filler::FitAlpha(long long length) const
{
  // b(t) = base(t) + alpha g(t): the error is quadratic in alpha, so the least-squares alpha
  // over all hidden stretches is sum(g . r) / sum(g . g) with r = truth - base.
  std::mt19937_64 rng(this->S.Seed * 7919ULL + static_cast<unsigned long long>(length));
  double num = 0.0, den = 0.0;
  int stretches = 0;
  const long long F = this->T.Frames;
  if (F < length + 4)
  {
    return ContinuousAlpha(0, length + 1);
  }
  std::uniform_int_distribution<long long> pickFrame(2, F - length - 3);
  std::uniform_int_distribution<int> pickJoint(0, this->T.Joints - 1);
  const Hidden none;
  for (int attempt = 0; attempt < 400 && stretches < 40; ++attempt)
  {
    const int j = pickJoint(rng);
    const long long a = pickFrame(rng), b = a + length - 1;
    bool ok = true;
    for (long long f = a - 2; f <= b + 2 && ok; ++f)
    {
      ok = this->Known(f, j, none);
    }
    if (!ok)
    {
      continue;
    }
    const long long s = a - 1, e = b + 1;
    const Vec3 p0 = this->P(s, j), p3 = this->P(e, j);
    const Vec3 d0 = p0 - this->P(s - 1, j), d3 = p3 - this->P(e + 1, j);
    for (long long k = a; k <= b; ++k)
    {
      const double t = T01(k, s, e), u = 1.0 - t;
      const Vec3 base = (u * u * u + 3 * u * u * t) * p0 + (3 * u * t * t + t * t * t) * p3;
      const Vec3 g = 3 * u * u * t * d0 + 3 * u * t * t * d3;
      num += g.dot(this->P(k, j) - base);
      den += g.dot(g);
    }
    ++stretches;
  }
  if (stretches == 0 || !(den > 0.0))
  {
    return ContinuousAlpha(0, length + 1);
  }
  return num / den;
}

Method Filler::ChooseAuto(int j, long long first, long long last, std::string& note,
                          Eigen::Matrix3Xd& out, bool& filled) const
{
  filled = false;
  const long long length = last - first + 1;
  const long long s = first - 1, e = last + 1;
  const Hidden none;
  {
    // A skeleton joint whose offset in its measured parent's frame is constant (a BVH's is, to
    // the file's rounding), or a root with three measured children: carried exactly, at any
    // length; nothing to try.
    RigidModel exact;
    if (this->SkeletonRigid(j, s, e, none, exact) && exact.Spread <= AutoExactSkeleton)
    {
      this->RigidApply(exact, j, first, last, out);
      filled = true;
      note = exact.ParentFrame ? "carried by the parent's frame" : "carried by its children";
      return Method::Rigid;
    }
  }
  if (length <= AutoShortGap || !this->TwoFramesContext(j, first, last, Hidden()))
  {
    return Method::CubicSpline;
  }
  // The models are made once per gap from the real gap's neighbours, and tried on stretches
  // of the same joint hidden where those neighbours are measured too.
  RigidModel rigid;
  PcaModel pca;
  std::string why;
  bool usable[AutoCandidates] = { true, false, this->RigidNeighbours(j, s, e, none, rigid, why),
                                  false, false };
  usable[1] = this->PcaPredictors(j, s, e, none, pca, why);
  auto knownOver = [&](const std::vector<int>& joints, long long a, long long b)
  {
    for (int i : joints)
    {
      for (long long f = a; f <= b; ++f)
      {
        if (!this->Known(f, i, none))
        {
          return false;
        }
      }
    }
    return true;
  };
  std::mt19937_64 rng((this->S.Seed * 1000003ULL) ^ (static_cast<unsigned long long>(j) << 40) ^
                      static_cast<unsigned long long>(first));
  const long long F = this->T.Frames;
  std::vector<Hidden> trials;
  // Trials of the gap's length; where the take has no room for half of them (a long gap in a
  // short take), shorter ones (half, a quarter of the gap) make up the number.
  const long long shortest = std::max<long long>(AutoShortGap + 1, length / 4);
  for (long long len = length; len >= shortest && static_cast<int>(trials.size()) < AutoTrials;
       len = len == shortest ? 0 : std::max(shortest, len / 2))
  {
    if (F < len + 6 || (len < length && static_cast<int>(trials.size()) >= AutoTrials / 2))
    {
      if (len < length)
      {
        break;
      }
      continue;
    }
    // Most trials near the gap (the motion there is most like the gap's), some anywhere.
    std::uniform_int_distribution<long long> pick(2, F - len - 3);
    const long long window = std::max<long long>(250, 10 * length);
    std::uniform_int_distribution<long long> nearby(
      std::max<long long>(2, first - window), std::min<long long>(F - len - 3, last + window));
    for (int attempt = 0; attempt < 20 * AutoTrials && static_cast<int>(trials.size()) < AutoTrials;
         ++attempt)
    {
      const long long a = attempt % 3 != 2 ? nearby(rng) : pick(rng), b = a + len - 1;
      if (b >= first - 2 && a <= last + 2)
      {
        continue; // must not overlap the gap or its context
      }
      bool ok = true;
      for (long long f = a - 2; f <= b + 2 && ok; ++f)
      {
        ok = this->Known(f, j, none);
      }
      for (const auto& t : trials)
      {
        ok = ok && (b + 2 < t.First - 2 || a - 2 > t.Last + 2);
      }
      ok = ok && (!usable[1] || knownOver(pca.Predictors, a - 1, b + 1));
      ok = ok && (!usable[2] || knownOver(rigid.Neighbours, a - 1, b + 1));
      if (ok)
      {
        trials.push_back({ j, a, b });
      }
    }
  }
  long long fullLength = 0;
  for (const auto& t : trials)
  {
    fullLength += t.Last - t.First + 1 == length;
  }
  // The spline's error grows faster with the length than PCA's or Rigid's: trials shorter than
  // a long gap would favour it, so without enough trials of the gap's length it is left out.
  if (fullLength < AutoTrials / 2 && length > PcaResidualSplineGap && (usable[1] || usable[2]))
  {
    usable[0] = false;
  }
  const std::vector<int> pcaPredictors = pca.Predictors;
  PcaModel sharedTrial, nearPca;
  bool sharedOk = false;
  // The trials must judge a PCA as good as the one that fills the gap. One model, trained on
  // frames outside all the trials with its window widened until it has at least 90 % of the
  // frames the gap's window holds, fills the gap and the trials (one training per gap). Where the
  // take is too short for that (without its trials a short take has far fewer frames), the gap's
  // model is trained on every measured frame near it and each trial gets its own, trained
  // without that trial only.
  if (usable[1])
  {
    const std::size_t full =
      TrainingFrames(*this, F, j, pca.Predictors, s, e, PcaWindow(s, e), PcaTrainingCap, none)
        .size();
    sharedTrial.Predictors = pcaPredictors;
    std::string ignored;
    sharedOk = !trials.empty() &&
      this->PcaTrain(j, s, e, none, trials, sharedTrial, ignored, full * 9 / 10) &&
      sharedTrial.TrainingFrames >= full * 9 / 10;
    if (sharedOk)
    {
      pca = sharedTrial;
    }
    else
    {
      usable[1] = this->PcaTrain(j, s, e, none, {}, pca, why);
    }
    usable[3] = usable[1] && length <= PcaResidualSplineGap;
    // The nearer half of the predictors, trained as the full model is (shared or per trial).
    if (usable[1] && pcaPredictors.size() >= PcaNearMinimum)
    {
      nearPca.Predictors.assign(pcaPredictors.begin(),
                                pcaPredictors.begin() + pcaPredictors.size() / 2);
      usable[4] = sharedOk
        ? this->PcaTrain(j, s, e, none, trials, nearPca, ignored, full * 9 / 10)
        : this->PcaTrain(j, s, e, none, {}, nearPca, ignored);
    }
  }
  Eigen::Matrix3Xd real[AutoCandidates];
  if (usable[1])
  {
    this->PcaApply(pca, j, first, last, none, false, real[1]);
    if (usable[3])
    {
      this->PcaApply(pca, j, first, last, none, true, real[3]);
    }
  }
  if (usable[2])
  {
    this->RigidApply(rigid, j, first, last, real[2]);
  }
  if (usable[4])
  {
    this->PcaApply(nearPca, j, first, last, none, false, real[4]);
  }
  if (trials.empty())
  {
    note = "no stretch of this joint to try methods on; chosen by gap length";
    if (usable[2] && rigid.Skeleton)
    {
      out = real[2];
      filled = true;
      return Method::Rigid;
    }
    if (length > 10 && usable[1])
    {
      out = real[1];
      filled = true;
      return Method::Pca;
    }
    return Method::CubicSpline;
  }
  // G(c, d): the sum over the trials of the products of candidate c's and d's errors. A blend
  // with weights w (summing to 1) has the squared error w' G w on the trials.
  using CandidateMatrix = Eigen::Matrix<double, AutoCandidates, AutoCandidates>;
  using CandidateVector = Eigen::Matrix<double, AutoCandidates, 1>;
  CandidateMatrix G = CandidateMatrix::Zero();
  Eigen::Matrix3Xd est[AutoCandidates];
  for (const auto& t : trials)
  {
    Eigen::Matrix3Xd truth(3, t.Last - t.First + 1);
    for (long long k = t.First; k <= t.Last; ++k)
    {
      truth.col(k - t.First) = this->P(k, j);
    }
    this->Spline(j, t.First, t.Last, t, false, est[0]);
    if (usable[1])
    {
      PcaModel own;
      own.Predictors = pcaPredictors;
      std::string ignored;
      const PcaModel* model = sharedOk ? &sharedTrial : &own;
      if (sharedOk || this->PcaTrain(j, s, e, none, { t }, own, ignored))
      {
        this->PcaApply(*model, j, t.First, t.Last, t, false, est[1]);
        if (usable[3])
        {
          this->PcaApply(*model, j, t.First, t.Last, t, true, est[3]);
        }
      }
      else
      {
        usable[1] = usable[3] = false; // no honest trial of it
      }
    }
    if (usable[2])
    {
      this->RigidApply(rigid, j, t.First, t.Last, est[2]);
    }
    if (usable[4])
    {
      PcaModel own;
      own.Predictors = nearPca.Predictors;
      std::string ignored;
      if (sharedOk || this->PcaTrain(j, s, e, none, { t }, own, ignored))
      {
        this->PcaApply(sharedOk ? nearPca : own, j, t.First, t.Last, t, false, est[4]);
      }
      else
      {
        usable[4] = false; // no honest trial of it
      }
    }
    for (int c = 0; c < AutoCandidates; ++c)
    {
      if (!usable[c])
      {
        continue;
      }
      est[c] -= truth;
    }
    for (int c = 0; c < AutoCandidates; ++c)
    {
      for (int d = 0; d <= c && usable[c]; ++d)
      {
        if (usable[d])
        {
          G(c, d) += (est[c].array() * est[d].array()).sum();
          G(d, c) = G(c, d);
        }
      }
    }
  }
  // The best blend over every subset of the usable candidates (weights >= 0, summing to 1),
  // the diagonal inflated a little so that a handful of trials does not over-fit the weights.
  CandidateMatrix Gr = G;
  Gr.diagonal() *= 1.0 + AutoBlendRidge;
  CandidateVector best = CandidateVector::Zero();
  double bestError = std::numeric_limits<double>::infinity();
  for (int subset = 1; subset < (1 << AutoCandidates); ++subset)
  {
    std::vector<int> members;
    for (int c = 0; c < AutoCandidates; ++c)
    {
      if (subset & (1 << c))
      {
        members.push_back(c);
      }
    }
    bool ok = true;
    for (int c : members)
    {
      ok = ok && usable[c];
    }
    if (!ok)
    {
      continue;
    }
    const auto m = static_cast<Eigen::Index>(members.size());
    Eigen::MatrixXd g(m, m);
    for (Eigen::Index a = 0; a < m; ++a)
    {
      for (Eigen::Index b = 0; b < m; ++b)
      {
        g(a, b) = Gr(members[a], members[b]);
      }
    }
    Eigen::VectorXd w = g.ldlt().solve(Eigen::VectorXd::Ones(m));
    const double sum = w.sum();
    if (!(sum > 0.0) || !w.allFinite())
    {
      continue;
    }
    w /= sum;
    if (w.minCoeff() < 0.0)
    {
      continue;
    }
    CandidateVector full = CandidateVector::Zero();
    for (Eigen::Index a = 0; a < m; ++a)
    {
      full(members[a]) = w(a);
    }
    const double error = full.dot(Gr * full);
    if (error < bestError)
    {
      bestError = error;
      best = full;
    }
  }
  if (!std::isfinite(bestError))
  {
    return Method::CubicSpline;
  }
  int major = 0;
  for (int c = 1; c < AutoCandidates; ++c)
  {
    major = best(c) > best(major) ? c : major;
  }
  if (best(major) > 1.0 - 1e-12)
  {
    if (major == 0)
    {
      return Method::CubicSpline;
    }
    out = real[major];
    filled = true;
    if (major == 3)
    {
      note = "residuals by spline";
    }
    return AutoMethods[major];
  }
  if (best(0) > 0.0)
  {
    this->Spline(j, first, last, none, false, real[0]);
  }
  out = Eigen::Matrix3Xd::Zero(3, length);
  std::string blend = "blend";
  for (int c = 0; c < AutoCandidates; ++c)
  {
    if (best(c) > 0.0)
    {
      out += best(c) * real[c];
      char buffer[48];
      std::snprintf(buffer, sizeof buffer, " %s %.2f", AutoNames[c], best(c));
      blend += buffer;
    }
  }
  note = blend;
  filled = true;
  return AutoMethods[major];
}

void Filler::Fill(Method method, int j, long long first, long long last, const Hidden& h,
                  Eigen::Matrix3Xd& out, Method& used, std::string& note) const
{
  out.resize(3, last - first + 1);
  if (method == Method::Auto)
  {
    bool filled = false;
    method = this->ChooseAuto(j, first, last, note, out, filled);
    if (filled)
    {
      used = method;
      return;
    }
  }
  const bool context2 = this->TwoFramesContext(j, first, last, h);
  if (!context2 && method != Method::Linear)
  {
    note = "fewer than two measured frames on a side: linear";
    method = Method::Linear;
  }
  used = method;
  switch (method)
  {
    case Method::Linear:
      this->Linear(j, first, last, out);
      return;
    case Method::Bezier:
    {
      double alpha = this->S.AlphaValue;
      const long long s = first - 1, e = last + 1;
      if (this->S.Alpha == AlphaMode::Auto)
      {
        // One alpha per end: the velocity of the data at s (at e) projected on the paper's
        // tangent direction p0 - p0' (p3' - p3), see ContinuousAlpha.
        Vec3 v0, v3;
        this->EndVelocities(j, first, last, h, v0, v3);
        const double a0 = ContinuousAlpha(this->P(s, j) - this->P(s - 1, j), v0, s, e);
        const double a3 = ContinuousAlpha(this->P(e + 1, j) - this->P(e, j), v3, s, e);
        this->Bezier(j, first, last, a0, a3, out);
        return;
      }
      else if (this->S.Alpha == AlphaMode::Fit)
      {
        auto it = this->FittedAlpha.find(last - first + 1);
        alpha = it != this->FittedAlpha.end() ? it->second : ContinuousAlpha(s, e);
      }
      this->Bezier(j, first, last, alpha, out);
      return;
    }
    case Method::Pchip:
      this->Spline(j, first, last, h, true, out);
      return;
    case Method::Rigid:
    case Method::Pca:
    {
      std::string why;
      const bool ok = method == Method::Rigid ? this->Rigid(j, first, last, h, out, why)
                                              : this->Pca(j, first, last, h, out, why);
      if (ok)
      {
        return;
      }
      note = why + ": spline";
      used = Method::CubicSpline;
      break;
    }
    default:
      break;
  }
  this->Spline(j, first, last, h, false, out);
}

// Parents before children (the order of a walk from the roots).
std::vector<int> RootFirstOrder(const std::vector<int>& parents)
{
  const int J = static_cast<int>(parents.size());
  std::vector<std::vector<int>> children(J);
  std::vector<int> order;
  for (int j = 0; j < J; ++j)
  {
    if (parents[j] < 0 || parents[j] >= J)
    {
      order.push_back(j);
    }
    else
    {
      children[parents[j]].push_back(j);
    }
  }
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    for (int c : children[order[i]])
    {
      order.push_back(c);
    }
  }
  return order;
}
} // namespace

const char* MethodName(Method method)
{
  const int i = static_cast<int>(method);
  return i >= 0 && i < MethodCount ? MethodNames[i] : "unknown";
}

bool MethodFromName(const std::string& name, Method& method)
{
  std::string lower;
  for (char c : name)
  {
    lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  if (lower == "cubicspline" || lower == "cubic-spline")
  {
    lower = "spline";
  }
  for (int i = 0; i < MethodCount; ++i)
  {
    if (lower == MethodNames[i])
    {
      method = static_cast<Method>(i);
      return true;
    }
  }
  return false;
}

Eigen::Vector3d BezierPoint(const Eigen::Vector3d& p0prev, const Eigen::Vector3d& p0,
                            const Eigen::Vector3d& p3, const Eigen::Vector3d& p3next, double alpha,
                            double t)
{
  return BezierPoint(p0prev, p0, p3, p3next, alpha, alpha, t);
}

Eigen::Vector3d BezierPoint(const Eigen::Vector3d& p0prev, const Eigen::Vector3d& p0,
                            const Eigen::Vector3d& p3, const Eigen::Vector3d& p3next,
                            double alpha0, double alpha3, double t)
{
  const Vec3 p1 = p0 + alpha0 * (p0 - p0prev);
  const Vec3 p2 = p3 + alpha3 * (p3 - p3next);
  const double u = 1.0 - t;
  return u * u * u * p0 + 3.0 * u * u * t * p1 + 3.0 * u * t * t * p2 + t * t * t * p3;
}

Eigen::Quaterniond Slerp(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q1, double t)
{
  Eigen::Quaterniond a = q0.normalized(), b = q1.normalized();
  double d = a.dot(b);
  if (d < 0.0)
  {
    b.coeffs() = -b.coeffs(); // shortest path
    d = -d;
  }
  if (d > 1.0 - 1e-12)
  {
    Eigen::Quaterniond q;
    q.coeffs() = (1.0 - t) * a.coeffs() + t * b.coeffs();
    return q.normalized();
  }
  const double theta = std::acos(std::min(1.0, d));
  const double st = std::sin(theta);
  Eigen::Quaterniond q;
  q.coeffs() =
    (std::sin((1.0 - t) * theta) / st) * a.coeffs() + (std::sin(t * theta) / st) * b.coeffs();
  return q;
}

Eigen::Quaterniond MinimalRotation(const Eigen::Vector3d& from, const Eigen::Vector3d& to)
{
  // Eigen's FromTwoVectors is the rotation about from x to by their angle: the smallest one.
  return Eigen::Quaterniond::FromTwoVectors(from, to);
}

bool NotAKnotSpline(const std::vector<double>& x, const Eigen::MatrixXd& y,
                    const std::vector<double>& xs, Eigen::MatrixXd& out, Eigen::MatrixXd* slopes)
{
  const auto n = static_cast<Eigen::Index>(x.size());
  out.resize(static_cast<Eigen::Index>(xs.size()), y.cols());
  if (slopes)
  {
    slopes->setZero(static_cast<Eigen::Index>(xs.size()), y.cols());
  }
  if (n < 2 || y.rows() != n)
  {
    return false;
  }
  // Second derivatives M at the knots: M_0 = M_{n-1} = 0 for two knots (a line).
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, y.cols());
  auto slopeChange = [&](Eigen::Index i)
  {
    const double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
    return Eigen::RowVectorXd(6.0 *
                              ((y.row(i + 1) - y.row(i)) / h1 - (y.row(i) - y.row(i - 1)) / h0));
  };
  if (n == 3)
  {
    // Three knots: not-a-knot is the parabola through them (M constant).
    const double h0 = x[1] - x[0], h1 = x[2] - x[1];
    const Eigen::RowVectorXd m = slopeChange(1) / (3.0 * (h0 + h1));
    M.row(0) = M.row(1) = M.row(2) = m;
  }
  else if (n >= 4)
  {
    // Rows 1..n-2: h0 M_{i-1} + 2 (h0 + h1) M_i + h1 M_{i+1} = 6 (slope change). Not-a-knot (the
    // third derivative continuous at the second and the last-but-one knots) gives M_0 from M_1,
    // M_2 and M_{n-1} from M_{n-2}, M_{n-3}; put into rows 1 and n-2, the system for M_1..M_{n-2}
    // is tridiagonal and diagonally dominant: the Thomas algorithm solves it in O(n).
    const Eigen::Index m = n - 2;
    std::vector<double> lo(m), di(m), up(m);
    Eigen::MatrixXd r(m, y.cols());
    for (Eigen::Index i = 1; i + 1 < n; ++i)
    {
      const double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
      lo[i - 1] = h0;
      di[i - 1] = 2.0 * (h0 + h1);
      up[i - 1] = h1;
      r.row(i - 1) = slopeChange(i);
    }
    const double h0 = x[1] - x[0], h1 = x[2] - x[1];
    const double g0 = x[n - 2] - x[n - 3], g1 = x[n - 1] - x[n - 2];
    // M_0 = ((h0 + h1) M_1 - h0 M_2) / h1; M_{n-1} = ((g0 + g1) M_{n-2} - g1 M_{n-3}) / g0.
    di[0] += lo[0] * (h0 + h1) / h1;
    up[0] -= lo[0] * h0 / h1;
    di[m - 1] += up[m - 1] * (g0 + g1) / g0;
    lo[m - 1] -= up[m - 1] * g1 / g0;
    for (Eigen::Index k = 1; k < m; ++k)
    {
      const double w = lo[k] / di[k - 1];
      di[k] -= w * up[k - 1];
      r.row(k) -= w * r.row(k - 1);
    }
    M.row(m) = r.row(m - 1) / di[m - 1];
    for (Eigen::Index k = m - 2; k >= 0; --k)
    {
      M.row(k + 1) = (r.row(k) - up[k] * M.row(k + 2)) / di[k];
    }
    M.row(0) = ((h0 + h1) * M.row(1) - h0 * M.row(2)) / h1;
    M.row(n - 1) = ((g0 + g1) * M.row(n - 2) - g1 * M.row(n - 3)) / g0;
  }
  for (std::size_t q = 0; q < xs.size(); ++q)
  {
    const double v = xs[q];
    auto it = std::upper_bound(x.begin(), x.end(), v);
    Eigen::Index i = std::max<Eigen::Index>(
      0, std::min<Eigen::Index>(n - 2, static_cast<Eigen::Index>(it - x.begin()) - 1));
    const double h = x[i + 1] - x[i];
    const double A = (x[i + 1] - v) / h, B = 1.0 - A;
    out.row(static_cast<Eigen::Index>(q)) = A * y.row(i) + B * y.row(i + 1) +
      ((A * A * A - A) * M.row(i) + (B * B * B - B) * M.row(i + 1)) * (h * h / 6.0);
    if (slopes)
    {
      // d/dv of the above (dA/dv = -1/h, dB/dv = 1/h).
      slopes->row(static_cast<Eigen::Index>(q)) = (y.row(i + 1) - y.row(i)) / h +
        ((1.0 - 3.0 * A * A) * M.row(i) + (3.0 * B * B - 1.0) * M.row(i + 1)) * (h / 6.0);
    }
  }
  return true;
}

bool Pchip(const std::vector<double>& x, const Eigen::MatrixXd& y, const std::vector<double>& xs,
           Eigen::MatrixXd& out)
{
  const auto n = static_cast<Eigen::Index>(x.size());
  out.resize(static_cast<Eigen::Index>(xs.size()), y.cols());
  if (n < 2 || y.rows() != n)
  {
    return false;
  }
  Eigen::VectorXd h(n - 1);
  for (Eigen::Index i = 0; i + 1 < n; ++i)
  {
    h(i) = x[i + 1] - x[i];
  }
  Eigen::MatrixXd d(n, y.cols());
  for (Eigen::Index c = 0; c < y.cols(); ++c)
  {
    Eigen::VectorXd delta(n - 1);
    for (Eigen::Index i = 0; i + 1 < n; ++i)
    {
      delta(i) = (y(i + 1, c) - y(i, c)) / h(i);
    }
    if (n == 2)
    {
      d(0, c) = d(1, c) = delta(0);
      continue;
    }
    for (Eigen::Index i = 1; i + 1 < n; ++i)
    {
      if (delta(i - 1) * delta(i) <= 0.0)
      {
        d(i, c) = 0.0;
      }
      else
      {
        const double w1 = 2.0 * h(i) + h(i - 1), w2 = h(i) + 2.0 * h(i - 1);
        d(i, c) = (w1 + w2) / (w1 / delta(i - 1) + w2 / delta(i));
      }
    }
    // SciPy's one-sided three-point end rule, kept shape-preserving.
    auto end = [](double h0, double h1, double m0, double m1)
    {
      double v = ((2.0 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
      if ((v > 0) != (m0 > 0) || m0 == 0.0)
      {
        v = 0.0;
      }
      else if ((m0 > 0) != (m1 > 0) && std::abs(v) > 3.0 * std::abs(m0))
      {
        v = 3.0 * m0;
      }
      return v;
    };
    d(0, c) = end(h(0), h(1), delta(0), delta(1));
    d(n - 1, c) = end(h(n - 2), h(n - 3), delta(n - 2), delta(n - 3));
  }
  for (std::size_t q = 0; q < xs.size(); ++q)
  {
    const double v = xs[q];
    auto it = std::upper_bound(x.begin(), x.end(), v);
    Eigen::Index i = std::max<Eigen::Index>(
      0, std::min<Eigen::Index>(n - 2, static_cast<Eigen::Index>(it - x.begin()) - 1));
    const double hh = h(i), t = (v - x[i]) / hh;
    const double t2 = t * t, t3 = t2 * t;
    const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2,
                 h11 = t3 - t2;
    out.row(static_cast<Eigen::Index>(q)) =
      h00 * y.row(i) + h10 * hh * d.row(i) + h01 * y.row(i + 1) + h11 * hh * d.row(i + 1);
  }
  return true;
}

bool FillGaps(TakeArrays& take, const Settings& settings, Result& result, std::string& error)
{
  result = Result();
  const long long F = take.Frames;
  const int J = take.Joints;
  if (F < 0 || J < 0 || (F * J > 0 && (!take.Positions || !take.Valid)))
  {
    error = "the take's positions or Valid flags are missing";
    return false;
  }
  if (!take.Parents.empty() && static_cast<int>(take.Parents.size()) != J)
  {
    error = "the take has " + std::to_string(take.Parents.size()) + " parents for " +
      std::to_string(J) + " joints";
    return false;
  }
  for (const auto& segment : take.Segments)
  {
    if (segment.first < 0 || segment.first >= J || segment.second < 0 || segment.second >= J ||
        segment.first == segment.second)
    {
      error = "a segment names a joint the take does not have";
      return false;
    }
  }
  for (const auto& b : take.Bones)
  {
    if (b.Joint < 0 || b.Joint >= J || b.From < 0 || b.From >= J || b.To < 0 || b.To >= J ||
        b.From == b.To || !(b.Axis.norm() > 0.0))
    {
      error = "a bone axis names a joint the take does not have, or has a zero axis";
      return false;
    }
  }
  const bool range = settings.RangeFirst >= 0;
  if (range && (settings.RangeLast < settings.RangeFirst || settings.RangeLast >= F))
  {
    error = "the frame range " + std::to_string(settings.RangeFirst) + ".." +
      std::to_string(settings.RangeLast) + " is not inside the take's " + std::to_string(F) +
      " frames";
    return false;
  }
  if (settings.Alpha == AlphaMode::Given && !std::isfinite(settings.AlphaValue))
  {
    error = "alpha must be a finite number";
    return false;
  }
  // What the fill may build on: samples that are not missing, outside the range.
  std::vector<std::uint8_t> known(static_cast<std::size_t>(F * J));
  for (long long f = 0; f < F; ++f)
  {
    const bool inRange = range && f >= settings.RangeFirst && f <= settings.RangeLast;
    for (int j = 0; j < J; ++j)
    {
      known[f * J + j] = !inRange && take.Valid[f * J + j] != Missing;
    }
  }
  // The gaps: maximal runs of unknown samples per joint (in range mode, those meeting it).
  for (int j = 0; j < J; ++j)
  {
    long long f = 0;
    while (f < F)
    {
      if (known[f * J + j])
      {
        ++f;
        continue;
      }
      const long long first = f;
      while (f < F && !known[f * J + j])
      {
        ++f;
      }
      const long long last = f - 1;
      if (range && (last < settings.RangeFirst || first > settings.RangeLast))
      {
        continue;
      }
      GapRecord g;
      g.Joint = j;
      g.First = first;
      g.Last = last;
      g.Used = settings.FillMethod;
      result.Gaps.push_back(g);
    }
  }
  Filler filler(take, known, settings);
  if (settings.FillMethod == Method::Bezier && settings.Alpha == AlphaMode::Fit)
  {
    for (const auto& g : result.Gaps)
    {
      const long long L = g.Last - g.First + 1;
      if (!filler.FittedAlpha.count(L))
      {
        filler.FittedAlpha[L] = filler.FitAlpha(L);
      }
    }
  }
  std::vector<std::uint8_t> filled(static_cast<std::size_t>(F * J), 0);
  auto fillOne = [&](GapRecord& g)
  {
    const long long length = g.Last - g.First + 1;
    if (g.First == 0 && g.Last == F - 1)
    {
      g.Note = "never measured";
      return;
    }
    if (g.First == 0)
    {
      g.Note = "at the start of the take: nothing measured before it";
      return;
    }
    if (g.Last == F - 1)
    {
      g.Note = "at the end of the take: nothing measured after it";
      return;
    }
    if (settings.MaxGap > 0 && length > settings.MaxGap)
    {
      g.Note = "longer than the maximum gap of " + std::to_string(settings.MaxGap) + " frames";
      return;
    }
    Eigen::Matrix3Xd out;
    const Hidden none;
    filler.Fill(settings.FillMethod, g.Joint, g.First, g.Last, none, out, g.Used, g.Note);
    if (settings.FillMethod == Method::Bezier && settings.Alpha == AlphaMode::Fit &&
        g.Used == Method::Bezier)
    {
      char buffer[64];
      std::snprintf(buffer, sizeof buffer, "alpha fit %.4g", filler.FittedAlpha[length]);
      g.Note = buffer;
    }
    const long long s = g.First - 1, e = g.Last + 1;
    // On a skeleton whose parent is measured from s to e, the joint's rotation relative to its
    // parent (what a BVH's channels hold) is interpolated and carried by the parent's measured
    // orientation; otherwise the orientation itself.
    const int parent = take.Parents.empty() ? -1 : take.Parents[static_cast<std::size_t>(g.Joint)];
    bool local = take.Orientations && parent >= 0;
    for (long long f = s; f <= e && local; ++f)
    {
      local = known[static_cast<std::size_t>(f * J + parent)] != 0;
    }
    auto orientation = [&](long long f, int j)
    {
      return QuaternionFromWXYZ(take.Orientations + 4 * (f * J + j));
    };
    for (long long k = g.First; k <= g.Last; ++k)
    {
      const long long idx = k * J + g.Joint;
      Eigen::Map<Vec3>(take.Positions + 3 * idx) = out.col(k - g.First);
      if (take.Orientations)
      {
        Eigen::Quaterniond q;
        if (local)
        {
          const Eigen::Quaterniond q0 =
            orientation(s, parent).conjugate() * orientation(s, g.Joint);
          const Eigen::Quaterniond q1 =
            orientation(e, parent).conjugate() * orientation(e, g.Joint);
          q = (orientation(k, parent) * Slerp(q0, q1, T01(k, s, e))).normalized();
        }
        else
        {
          q = Slerp(orientation(s, g.Joint), orientation(e, g.Joint), T01(k, s, e));
        }
        if (q.w() < 0.0)
        {
          q.coeffs() = -q.coeffs(); // the take's convention: w >= 0
        }
        QuaternionToWXYZ(q, take.Orientations + 4 * idx);
      }
      take.Valid[idx] = Filled;
      filled[idx] = 1;
    }
    g.Filled = true;
  };
  ParallelRanges(result.Gaps.size(), settings.Threads,
                 [&](int, std::size_t begin, std::size_t end)
                 {
                   for (std::size_t i = begin; i < end; ++i)
                   {
                     fillOne(result.Gaps[i]);
                   }
                 });
  for (const auto& g : result.Gaps)
  {
    (g.Filled ? result.FilledSamples : result.SkippedSamples) += g.Last - g.First + 1;
  }
  // The hierarchy: the take's parents, else the segments the caller names (a body map's).
  std::vector<int> parents = take.Parents;
  bool hierarchy = std::any_of(parents.begin(), parents.end(), [](int p) { return p >= 0; });
  if (!hierarchy)
  {
    parents.assign(J, -1);
    for (const auto& segment : take.Segments)
    {
      parents[segment.second] = segment.first;
      hierarchy = true;
    }
  }
  if ((!hierarchy && take.Bones.empty()) || result.FilledSamples == 0)
  {
    return true;
  }
  // Segment lengths: the median over frames where both ends are measured, restored from the
  // roots outwards by moving each filled child along its parent->child direction.
  const std::vector<int> order = RootFirstOrder(parents);
  auto position = [&](long long f, int j)
  {
    return Eigen::Map<Vec3>(take.Positions + 3 * (f * J + j));
  };
  std::vector<double> lengths(J, -1.0);
  std::vector<char> childFilled(J, 0);
  for (int j = 0; j < J; ++j)
  {
    for (long long f = 0; f < F && !childFilled[j]; ++f)
    {
      childFilled[j] = filled[f * J + j];
    }
  }
  for (int c = 0; c < J; ++c)
  {
    const int p = parents[c];
    if (p < 0 || p >= J || !(childFilled[c] || childFilled[p]))
    {
      continue;
    }
    std::vector<double> d;
    for (long long f = 0; f < F; ++f)
    {
      if (take.Valid[f * J + c] == Measured && take.Valid[f * J + p] == Measured &&
          known[f * J + c] && known[f * J + p])
      {
        d.push_back((position(f, c) - position(f, p)).norm());
      }
    }
    if (!d.empty())
    {
      std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
      lengths[c] = d[d.size() / 2];
    }
  }
  if (settings.RestoreLengths)
  {
    for (int c : order)
    {
      const int p = parents[c];
      if (p < 0 || p >= J || lengths[c] < 0.0 || !childFilled[c])
      {
        continue;
      }
      for (long long f = 0; f < F; ++f)
      {
        if (!filled[f * J + c] || take.Valid[f * J + p] == Missing)
        {
          continue;
        }
        const Vec3 base = position(f, p);
        const Vec3 d = position(f, c) - base;
        const double norm = d.norm();
        if (lengths[c] == 0.0)
        {
          position(f, c) = base;
        }
        else if (norm > 0.0)
        {
          position(f, c) = base + d * (lengths[c] / norm);
        }
      }
    }
  }
  if (!settings.CorrectOrientations || !take.Orientations)
  {
    return true;
  }
  // Orientation correction: a joint whose bone (to its longest child) keeps one direction in
  // the joint's own frame over the measured frames carries its sensor along that bone; turn
  // its filled orientations onto the filled bone by the smallest rotation.
  auto orientation = [&](long long f, int j)
  {
    return QuaternionFromWXYZ(take.Orientations + 4 * (f * J + j));
  };
  auto turnOnto = [&](long long f, int j, const Vec3& axis, const Vec3& bone)
  {
    const Eigen::Quaterniond q = orientation(f, j);
    Eigen::Quaterniond turned = MinimalRotation(q * axis, bone.normalized()) * q;
    turned.normalize();
    if (turned.w() < 0.0)
    {
      turned.coeffs() = -turned.coeffs();
    }
    QuaternionToWXYZ(turned, take.Orientations + 4 * (f * J + j));
  };
  // Bones the caller knows (the body map's BoneAxis): no axis is learned.
  for (const auto& b : take.Bones)
  {
    for (long long f = 0; f < F; ++f)
    {
      if (!filled[f * J + b.Joint] || take.Valid[f * J + b.From] == Missing ||
          take.Valid[f * J + b.To] == Missing)
      {
        continue;
      }
      const Vec3 d = position(f, b.To) - position(f, b.From);
      if (d.norm() > 0.0)
      {
        turnOnto(f, b.Joint, b.Axis.normalized(), d);
      }
    }
  }
  for (int p = 0; p < J && take.Bones.empty(); ++p)
  {
    if (!childFilled[p])
    {
      continue;
    }
    int bone = -1;
    for (int c = 0; c < J; ++c)
    {
      if (parents[c] == p && lengths[c] > 0.0 && (bone < 0 || lengths[c] > lengths[bone]))
      {
        bone = c;
      }
    }
    if (bone < 0)
    {
      continue;
    }
    Vec3 sum = Vec3::Zero();
    long long count = 0;
    for (long long f = 0; f < F; ++f)
    {
      if (take.Valid[f * J + p] == Measured && take.Valid[f * J + bone] == Measured &&
          known[f * J + p] && known[f * J + bone])
      {
        const Vec3 d = position(f, bone) - position(f, p);
        if (d.norm() > 0.0)
        {
          sum += orientation(f, p).conjugate() * d.normalized();
          ++count;
        }
      }
    }
    // Mean resultant length near 1: the axis is fixed in the joint's frame.
    if (count == 0 || sum.norm() / static_cast<double>(count) < 0.999)
    {
      continue;
    }
    const Vec3 axis = sum.normalized();
    for (long long f = 0; f < F; ++f)
    {
      if (!filled[f * J + p] || take.Valid[f * J + bone] == Missing)
      {
        continue;
      }
      const Vec3 d = position(f, bone) - position(f, p);
      if (d.norm() > 0.0)
      {
        turnOnto(f, p, axis, d);
      }
    }
  }
  return true;
}
} // namespace interp
} // namespace mocap
