#include "MocapMotionIndexKernels.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <numeric>

namespace mocap
{
namespace index
{
namespace
{
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
constexpr double Rad2Deg = 57.29577951308232; // 180 / pi

const char* const FeatureNames[FeatureCount] = { "RightHand", "LeftHand", "RightElbow",
  "LeftElbow", "Waist", "RightKnee", "LeftKnee", "RightFoot", "LeftFoot" };

std::uint8_t RoundByte(double x)
{
  // Round to nearest, halves up; x is already within [0, 255].
  const double r = std::floor(x + 0.5);
  return static_cast<std::uint8_t>(r < 0.0 ? 0.0 : (r > 255.0 ? 255.0 : r));
}

struct LimbFeature
{
  body::Role Proximal;
  body::Role Distal;
  int Frame; // 0 waist, 1 back
};

LimbFeature Limb(Feature f)
{
  using body::Role;
  switch (f)
  {
    case Feature::RightHand: return { Role::RightShoulder, Role::RightHand, 1 };
    case Feature::LeftHand: return { Role::LeftShoulder, Role::LeftHand, 1 };
    case Feature::RightElbow: return { Role::RightShoulder, Role::RightElbow, 1 };
    case Feature::LeftElbow: return { Role::LeftShoulder, Role::LeftElbow, 1 };
    case Feature::RightKnee: return { Role::RightHip, Role::RightKnee, 0 };
    case Feature::LeftKnee: return { Role::LeftHip, Role::LeftKnee, 0 };
    case Feature::RightFoot: return { Role::RightHip, Role::RightFoot, 0 };
    case Feature::LeftFoot: return { Role::LeftHip, Role::LeftFoot, 0 };
    default: return { Role::Waist, Role::Waist, 0 };
  }
}

double SafeAsinDegrees(double s)
{
  // Rounding can put |s| a hair above 1 for a limb exactly along the normal.
  return Rad2Deg * std::asin(s > 1.0 ? 1.0 : (s < -1.0 ? -1.0 : s));
}
} // namespace

const char* FeatureName(Feature f)
{
  const int i = static_cast<int>(f);
  return (i >= 0 && i < FeatureCount) ? FeatureNames[i] : "";
}

bool FeatureFromName(const std::string& name, Feature& f)
{
  auto key = [](const std::string& s) {
    std::string out;
    for (unsigned char c : s)
    {
      if (std::isalnum(c))
      {
        out.push_back(static_cast<char>(std::tolower(c)));
      }
    }
    return out;
  };
  for (int i = 0; i < FeatureCount; ++i)
  {
    if (key(FeatureNames[i]) == key(name))
    {
      f = static_cast<Feature>(i);
      return true;
    }
  }
  return false;
}

std::vector<Feature> AllFeatures()
{
  std::vector<Feature> all;
  for (int i = 0; i < FeatureCount; ++i)
  {
    all.push_back(static_cast<Feature>(i));
  }
  return all;
}

std::vector<body::Role> RequiredRoles(const std::vector<Feature>& features)
{
  std::vector<body::Role> roles;
  auto add = [&](body::Role r) {
    if (std::find(roles.begin(), roles.end(), r) == roles.end())
    {
      roles.push_back(r);
    }
  };
  for (Feature f : features)
  {
    if (f == Feature::Waist)
    {
      add(body::Role::Waist);
      continue;
    }
    const LimbFeature l = Limb(f);
    add(l.Frame == 0 ? body::Role::Waist : body::Role::Back);
    add(l.Proximal);
    add(l.Distal);
  }
  return roles;
}

bool RowIsComputable(const body::BodyMap& map, Feature f, std::string& why)
{
  why.clear();
  const auto missing = body::MissingRoles(map, RequiredRoles({ f }));
  for (body::Role r : missing)
  {
    const int k = r == body::Role::Waist ? 0 : (r == body::Role::Back ? 1 : -1);
    const std::string& note = (map.HasRole(r) && k >= 0) ? map.FrameNotes[k]
                                                         : map.Notes[static_cast<int>(r)];
    why += (why.empty() ? "" : "; ") + std::string(body::RoleName(r)) +
      (k >= 0 && map.HasRole(r) ? " frame" : "") + ": " + (note.empty() ? "missing" : note);
  }
  if (missing.empty() && f == Feature::Waist && map.Frames[0].Type == body::FrameSource::Points &&
    map.Frames[0].SecondaryIsUp)
  {
    why = "Waist frame: " + map.FrameNotes[0];
  }
  return why.empty();
}

void FeatureAngles(const body::BodyPose& pose, const std::vector<Feature>& features,
  int planeNormalAxis, const double up[3], double* angles, long long rowStride)
{
  const long long frames = pose.Frames;
  const long long stride = rowStride < 0 ? frames : rowStride;
  const int axis = (planeNormalAxis >= 0 && planeNormalAxis <= 2) ? planeNormalAxis : 0;
  for (std::size_t r = 0; r < features.size(); ++r)
  {
    double* row = angles + static_cast<long long>(r) * stride;
    const Feature feature = features[r];
    if (feature == Feature::Waist)
    {
      if (pose.FrameLevelled[0])
      {
        std::fill(row, row + frames, NaN);
        continue;
      }
      for (long long f = 0; f < frames; ++f)
      {
        const double* m = pose.Frame(f, 0) + 6; // column z
        const double s = m[0] * up[0] + m[1] * up[1] + m[2] * up[2];
        row[f] = std::isfinite(s) ? SafeAsinDegrees(s) : NaN;
      }
      continue;
    }
    const LimbFeature l = Limb(feature);
    for (long long f = 0; f < frames; ++f)
    {
      const double* a = pose.Position(f, l.Proximal);
      const double* b = pose.Position(f, l.Distal);
      const double* n = pose.Frame(f, l.Frame) + 3 * axis;
      const double v0 = b[0] - a[0], v1 = b[1] - a[1], v2 = b[2] - a[2];
      const double len = std::sqrt(v0 * v0 + v1 * v1 + v2 * v2);
      const double dot = v0 * n[0] + v1 * n[1] + v2 * n[2];
      row[f] = (len > 0.0 && std::isfinite(dot)) ? SafeAsinDegrees(dot / len) : NaN;
    }
  }
}

void AngleColour(double theta, std::uint8_t rgb[3])
{
  if (std::isnan(theta))
  {
    rgb[0] = rgb[1] = rgb[2] = MissingGrey;
    return;
  }
  const double t = theta > 90.0 ? 90.0 : (theta < -90.0 ? -90.0 : theta);
  if (t >= 0.0)
  {
    rgb[0] = 255;
    rgb[1] = RoundByte(255.0 * (1.0 - t / 90.0));
  }
  else
  {
    rgb[0] = RoundByte(255.0 * (1.0 + t / 90.0));
    rgb[1] = 255;
  }
  rgb[2] = 0;
}

void AngleColours(const double* theta, std::size_t n, std::uint8_t* rgb)
{
  for (std::size_t i = 0; i < n; ++i)
  {
    AngleColour(theta[i], rgb + 3 * i);
  }
}

void PaperDColour(double d, std::uint8_t rgb[3])
{
  if (std::isnan(d))
  {
    rgb[0] = rgb[1] = rgb[2] = MissingGrey;
    return;
  }
  const double x = d > 510.0 ? 510.0 : (d < -510.0 ? -510.0 : d);
  if (x >= 0.0)
  {
    rgb[0] = 255;
    rgb[1] = RoundByte(255.0 - x / 2.0);
  }
  else
  {
    rgb[0] = RoundByte(255.0 + x / 2.0);
    rgb[1] = 255;
  }
  rgb[2] = 0;
}

void PaperDerivative(const std::uint8_t* rgb, const double* values, long long frames, int rows,
  double* d, std::uint8_t* out)
{
  for (int r = 0; r < rows; ++r)
  {
    const long long base = static_cast<long long>(r) * frames;
    const std::uint8_t* c = rgb + 3 * base;
    const double* v0 = values ? values + base : nullptr;
    double* row = d + base;
    double dmax = 0.0, dmin = 0.0;
    for (long long f = 0; f < frames; ++f)
    {
      if (v0 && (std::isnan(v0[f]) || (f > 0 && std::isnan(v0[f - 1]))))
      {
        row[f] = NaN;
        continue;
      }
      if (f == 0)
      {
        row[f] = 0.0;
        continue;
      }
      const int dr = static_cast<int>(c[3 * f]) - static_cast<int>(c[3 * (f - 1)]);
      const int dg = static_cast<int>(c[3 * f + 1]) - static_cast<int>(c[3 * (f - 1) + 1]);
      const double v = static_cast<double>(dr - dg);
      row[f] = v;
      dmax = std::max(dmax, v);
      dmin = std::min(dmin, v);
    }
    const double up = dmax > 0.0 ? 510.0 / dmax : 0.0;
    const double down = dmin < 0.0 ? 510.0 / -dmin : 0.0;
    std::uint8_t* o = out + 3 * base;
    for (long long f = 0; f < frames; ++f)
    {
      double v = row[f];
      if (!std::isnan(v))
      {
        v = v >= 0.0 ? v * up : v * down;
        row[f] = v;
      }
      PaperDColour(v, o + 3 * f);
    }
  }
}

void SavitzkyGolayDerivative(const double* values, long long frames, int rows, double rate,
  int order, int halfWidth, double* out)
{
  const int m = std::max(1, halfWidth);
  // Per half width w: normaliser of the quadratic fit's first (sum k^2) or second derivative.
  std::vector<double> norm(m + 1, 0.0), centre(m + 1, 0.0);
  for (int w = 1; w <= m; ++w)
  {
    const double W = w;
    const double s2 = W * (W + 1.0) * (2.0 * W + 1.0) / 3.0;
    if (order == 1)
    {
      norm[w] = rate / s2;
    }
    else
    {
      const double s4 = W * (W + 1.0) * (2.0 * W + 1.0) * (3.0 * W * W + 3.0 * W - 1.0) / 15.0;
      const double c = W * (W + 1.0) / 3.0;
      centre[w] = c;
      norm[w] = 2.0 * rate * rate / (s4 - (2.0 * W + 1.0) * c * c);
    }
  }
  std::vector<long long> nextMissing(static_cast<std::size_t>(frames));
  for (int r = 0; r < rows; ++r)
  {
    const double* y = values + static_cast<long long>(r) * frames;
    double* o = out + static_cast<long long>(r) * frames;
    long long next = frames;
    for (long long f = frames - 1; f >= 0; --f)
    {
      if (std::isnan(y[f]))
      {
        next = f;
      }
      nextMissing[f] = next;
    }
    long long previous = -1; // the last missing frame before f
    for (long long f = 0; f < frames; ++f)
    {
      if (std::isnan(y[f]))
      {
        previous = f;
        o[f] = NaN;
        continue;
      }
      const long long room = std::min(f - previous - 1, nextMissing[f] - f - 1);
      const int w = static_cast<int>(std::min<long long>(m, room));
      if (w < 1)
      {
        o[f] = NaN;
        continue;
      }
      double s = 0.0;
      if (order == 1)
      {
        for (int k = 1; k <= w; ++k)
        {
          s += k * (y[f + k] - y[f - k]);
        }
      }
      else
      {
        const double c = centre[w];
        s = -c * y[f];
        for (int k = 1; k <= w; ++k)
        {
          s += (k * k - c) * (y[f + k] + y[f - k]);
        }
      }
      o[f] = s * norm[w];
    }
  }
}

void ScaledColours(const double* values, std::size_t n, double scale, std::uint8_t* rgb)
{
  const double k = scale > 0.0 ? 90.0 / scale : 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    AngleColour(std::isnan(values[i]) ? NaN : values[i] * k, rgb + 3 * i);
  }
}

void BinLargestMagnitude(const double* values, const std::uint8_t* rgb, long long frames,
  int rows, long long width, double* binnedValues, std::uint8_t* binnedRgb)
{
  for (int r = 0; r < rows; ++r)
  {
    const long long base = static_cast<long long>(r) * frames;
    for (long long c = 0; c < width; ++c)
    {
      // 128-bit-safe for any realistic take: frames * width stays far below 2^63.
      const long long first = c * frames / width;
      const long long last = (c + 1) * frames / width;
      long long best = -1;
      double bestMagnitude = -1.0;
      for (long long f = first; f < last; ++f)
      {
        const double v = values[base + f];
        if (!std::isnan(v) && std::fabs(v) > bestMagnitude)
        {
          bestMagnitude = std::fabs(v);
          best = f;
        }
      }
      const long long o = static_cast<long long>(r) * width + c;
      if (best < 0)
      {
        binnedValues[o] = NaN;
        binnedRgb[3 * o] = binnedRgb[3 * o + 1] = binnedRgb[3 * o + 2] = MissingGrey;
      }
      else
      {
        binnedValues[o] = values[base + best];
        for (int k = 0; k < 3; ++k)
        {
          binnedRgb[3 * o + k] = rgb[3 * (base + best) + k];
        }
      }
    }
  }
}

std::vector<KeyFrame> KeyFrames(const double* angles, long long frames, int rows, double rate,
  int halfWidth, long long minimumSpacing, double threshold, int maximum,
  std::vector<double>* scores)
{
  std::vector<double> acc(static_cast<std::size_t>(frames) * rows);
  SavitzkyGolayDerivative(angles, frames, rows, rate, 2, halfWidth, acc.data());
  std::vector<double> score(static_cast<std::size_t>(frames), 0.0);
  for (int r = 0; r < rows; ++r)
  {
    const double* a = acc.data() + static_cast<long long>(r) * frames;
    double sum = 0.0;
    long long count = 0;
    for (long long f = 0; f < frames; ++f)
    {
      if (!std::isnan(a[f]))
      {
        sum += std::fabs(a[f]);
        ++count;
      }
    }
    if (count == 0 || !(sum > 0.0))
    {
      continue; // a row that does not move adds nothing
    }
    // A robust scale: the median |a| (a few violent frames, such as the T-pose that starts
    // many BVH exports, must not flatten the rest); the mean when most frames are still.
    std::vector<double> magnitudes;
    magnitudes.reserve(static_cast<std::size_t>(count));
    for (long long f = 0; f < frames; ++f)
    {
      if (!std::isnan(a[f]))
      {
        magnitudes.push_back(std::fabs(a[f]));
      }
    }
    auto mid = magnitudes.begin() + magnitudes.size() / 2;
    std::nth_element(magnitudes.begin(), mid, magnitudes.end());
    const double scale = *mid > 0.0 ? *mid : sum / static_cast<double>(count);
    for (long long f = 0; f < frames; ++f)
    {
      if (!std::isnan(a[f]))
      {
        score[f] += std::fabs(a[f]) / scale;
      }
    }
  }
  // Candidates: local maxima whose whole smoothing window lies inside the take (at the ends the
  // window shrinks and the estimate is noisy).
  double top = 0.0;
  std::vector<long long> peaks;
  const long long m = std::max(1, halfWidth);
  for (long long f = m; f < frames - m; ++f)
  {
    if (score[f] > 0.0 && score[f] >= score[f - 1] && score[f] > score[f + 1])
    {
      peaks.push_back(f);
      top = std::max(top, score[f]);
    }
  }
  std::stable_sort(peaks.begin(), peaks.end(),
    [&](long long a, long long b) { return score[a] > score[b]; });
  std::vector<KeyFrame> picked;
  for (long long p : peaks)
  {
    if (maximum > 0 && static_cast<int>(picked.size()) >= maximum)
    {
      break;
    }
    if (score[p] < threshold * top)
    {
      break;
    }
    const bool farEnough = std::all_of(picked.begin(), picked.end(), [&](const KeyFrame& k) {
      return std::llabs(k.Frame - p) >= minimumSpacing;
    });
    if (farEnough)
    {
      picked.push_back({ p, score[p] });
    }
  }
  std::sort(picked.begin(), picked.end(),
    [](const KeyFrame& a, const KeyFrame& b) { return a.Frame < b.Frame; });
  if (scores)
  {
    *scores = std::move(score);
  }
  return picked;
}
} // namespace index
} // namespace mocap
