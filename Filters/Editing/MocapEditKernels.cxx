#include "MocapEditKernels.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace mocap
{
namespace edit
{
namespace
{
std::string Trimmed(const std::string& s)
{
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos)
  {
    return std::string();
  }
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::string Number(double v)
{
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}
} // namespace

bool ParsePosition(const std::string& input, FramePosition& position, std::string& error)
{
  std::string text = Trimmed(input);
  position = FramePosition();
  if (!text.empty() && (text.back() == 's' || text.back() == 'S'))
  {
    position.Seconds = true;
    text.pop_back();
  }
  if (text.empty())
  {
    error = "'" + input + "' is not a frame or a time (e.g. 120 or 2.5s)";
    return false;
  }
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v))
  {
    error = "'" + input + "' is not a frame or a time (e.g. 120 or 2.5s)";
    return false;
  }
  if (!position.Seconds && v != std::floor(v))
  {
    error = "'" + input + "' is not a whole frame number (add 's' for seconds)";
    return false;
  }
  if (v < 0)
  {
    error = "'" + input + "' is negative";
    return false;
  }
  position.Value = v;
  return true;
}

bool ParseRange(const std::string& text, FramePosition& begin, FramePosition& end,
                std::string& error)
{
  const auto colon = text.find(':');
  if (colon == std::string::npos || text.find(':', colon + 1) != std::string::npos)
  {
    error = "'" + text + "' is not a range A:B (e.g. 120:240 or 1s:2.5s)";
    return false;
  }
  return ParsePosition(text.substr(0, colon), begin, error) &&
    ParsePosition(text.substr(colon + 1), end, error);
}

long long ResolveFrame(const FramePosition& p, double startTime, double rate)
{
  if (!p.Seconds)
  {
    return static_cast<long long>(p.Value);
  }
  const double f = (p.Value - startTime) * rate;
  if (!std::isfinite(f) || f > 9e18 || f < -9e18)
  {
    return f < 0 ? -1 : (1LL << 62);
  }
  return std::llround(f);
}

std::string PositionText(const FramePosition& p)
{
  return Number(p.Value) + (p.Seconds ? "s" : "");
}

bool ResolveRange(const FramePosition& begin, const FramePosition& end, long long frames,
                  double startTime, double rate, FrameRange& range, std::string& error)
{
  const std::string text = PositionText(begin) + ":" + PositionText(end);
  range.Begin = ResolveFrame(begin, startTime, rate);
  range.End = ResolveFrame(end, startTime, rate);
  const std::string extent = "the take's " + std::to_string(frames) +
    " frames (0:" + std::to_string(frames) + ", " + Number(startTime) +
    "s:" + Number(startTime + frames / rate) + "s)";
  if (range.Begin < 0)
  {
    error = "range " + text + " starts before " + extent;
    return false;
  }
  if (range.Begin > range.End)
  {
    error = "range " + text + " is reversed (frames " + std::to_string(range.Begin) + " to " +
      std::to_string(range.End) + ")";
    if (begin.Seconds != end.Seconds)
    {
      // "0:1s" mixes a frame with a time of the take's own clock, which need not start at 0.
      error += ": " + PositionText(begin.Seconds ? end : begin) +
        " is a frame number; seconds are the take's own time, which runs from " +
        Number(startTime) + "s (write both ends in frames, or both with s)";
    }
    return false;
  }
  if (range.Begin == range.End)
  {
    error = "range " + text + " is empty (frames " + std::to_string(range.Begin) + " to " +
      std::to_string(range.End) + "; the end is not included)";
    return false;
  }
  if (range.End > frames)
  {
    error = "range " + text + " (frames " + std::to_string(range.Begin) + " to " +
      std::to_string(range.End) + ") goes beyond " + extent;
    return false;
  }
  return true;
}

bool ResolveInsertion(const FramePosition& at, long long frames, double startTime, double rate,
                      long long& frame, std::string& error)
{
  frame = ResolveFrame(at, startTime, rate);
  if (frame < 0 || frame > frames)
  {
    error = "position " + PositionText(at) + " (frame " + std::to_string(frame) +
      ") is outside the take's " + std::to_string(frames) + " frames (0 to " +
      std::to_string(frames) + ")";
    return false;
  }
  return true;
}

long long ResampledCount(long long frames, double fromRate, double toRate)
{
  if (frames <= 0)
  {
    return 0;
  }
  const double span = static_cast<double>(frames - 1) * toRate / fromRate;
  return static_cast<long long>(std::floor(span + 1e-9)) + 1;
}

std::vector<SamplePlace> ResamplePlaces(long long inCount, double fromRate, long long outCount,
                                        double toRate)
{
  std::vector<SamplePlace> places(static_cast<std::size_t>(std::max(0LL, outCount)));
  for (long long i = 0; i < outCount; ++i)
  {
    // Exact rational position i * from / to, so that coinciding samples have fraction 0.
    const double x = static_cast<double>(i) * fromRate / toRate;
    long long k = static_cast<long long>(std::floor(x + 1e-9));
    double t = x - static_cast<double>(k);
    if (std::fabs(t) < 1e-9)
    {
      t = 0.0;
    }
    if (k >= inCount - 1)
    {
      k = std::max(0LL, inCount - 1);
      t = 0.0;
    }
    places[static_cast<std::size_t>(i)] = { k, std::max(0.0, t) };
  }
  return places;
}

void ResampleCubic(const double* in, std::size_t width, long long inCount,
                   const std::vector<SamplePlace>& places, double* out, const std::uint8_t* valid,
                   std::size_t validStride, std::uint8_t* outValid)
{
  auto ok = [&](long long k)
  {
    return !valid || valid[k * validStride] != 0;
  };
  for (std::size_t i = 0; i < places.size(); ++i)
  {
    const long long k = places[i].Index;
    const double t = places[i].Fraction;
    double* o = out + i * width;
    if (t == 0.0 || k + 1 >= inCount)
    {
      std::copy_n(in + k * width, width, o);
      if (outValid)
      {
        outValid[i * validStride] = valid ? valid[k * validStride] : 1;
      }
      continue;
    }
    if (!ok(k) || !ok(k + 1))
    {
      std::fill_n(o, width, std::nan(""));
      if (outValid)
      {
        outValid[i * validStride] = 0;
      }
      continue;
    }
    // Catmull-Rom through p0..p3; an end, or a missing neighbour, repeats the nearer sample.
    const long long km = (k > 0 && ok(k - 1)) ? k - 1 : k;
    const long long kp = (k + 2 < inCount && ok(k + 2)) ? k + 2 : k + 1;
    const double t2 = t * t, t3 = t2 * t;
    const double c0 = -0.5 * t3 + t2 - 0.5 * t;
    const double c1 = 1.5 * t3 - 2.5 * t2 + 1.0;
    const double c2 = -1.5 * t3 + 2.0 * t2 + 0.5 * t;
    const double c3 = 0.5 * t3 - 0.5 * t2;
    const double* p0 = in + km * width;
    const double* p1 = in + k * width;
    const double* p2 = in + (k + 1) * width;
    const double* p3 = in + kp * width;
    for (std::size_t c = 0; c < width; ++c)
    {
      o[c] = c0 * p0[c] + c1 * p1[c] + c2 * p2[c] + c3 * p3[c];
    }
    if (outValid)
    {
      outValid[i * validStride] = 2;
    }
  }
}

Eigen::Quaterniond Slerp(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double t)
{
  // Eigen's slerp takes the shortest path (it flips b when a.dot(b) < 0).
  Eigen::Quaterniond q = a.slerp(t, b);
  q.normalize();
  return q;
}

Eigen::Vector3d UpVector(const std::string& upAxis)
{
  double sign = 1.0;
  std::string axis = upAxis;
  if (!axis.empty() && (axis[0] == '+' || axis[0] == '-'))
  {
    sign = axis[0] == '-' ? -1.0 : 1.0;
    axis = axis.substr(1);
  }
  if (axis == "X" || axis == "x")
  {
    return sign * Eigen::Vector3d::UnitX();
  }
  if (axis == "Z" || axis == "z")
  {
    return sign * Eigen::Vector3d::UnitZ();
  }
  return sign * Eigen::Vector3d::UnitY();
}

namespace
{
// Two horizontal axes (a right-handed frame with `up`).
void HorizontalAxes(const Eigen::Vector3d& up, Eigen::Vector3d& a, Eigen::Vector3d& b)
{
  const Eigen::Vector3d trial =
    std::fabs(up.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  a = (trial - trial.dot(up) * up).normalized();
  b = up.cross(a);
}
} // namespace

double Heading(const Eigen::Quaterniond& q, const Eigen::Vector3d& up)
{
  Eigen::Vector3d a, b;
  HorizontalAxes(up, a, b);
  // Use whichever horizontal reference axis stays furthest from vertical.
  Eigen::Vector3d v = q * a;
  double angleOffset = 0.0;
  if (std::fabs(v.dot(up)) > 0.7)
  {
    v = q * b;
    angleOffset = -M_PI / 2; // b is a turned by +90 degrees about up
  }
  const double x = v.dot(a), y = v.dot(b);
  if (std::hypot(x, y) < 1e-9)
  {
    return 0.0;
  }
  return std::atan2(y, x) + angleOffset;
}

HorizontalMove MatchRoot(const Eigen::Vector3d& from, double fromHeading, const Eigen::Vector3d& to,
                         double toHeading, const Eigen::Vector3d& up, bool turn)
{
  HorizontalMove move;
  move.Pivot = from;
  if (turn)
  {
    move.Turn = toHeading - fromHeading;
    move.Rotation = Eigen::Quaterniond(Eigen::AngleAxisd(move.Turn, up));
  }
  const Eigen::Vector3d d = to - from;
  move.Translation = d - d.dot(up) * up;
  return move;
}

HorizontalMove Inverse(const HorizontalMove& move)
{
  HorizontalMove inverse;
  inverse.Rotation = move.Rotation.conjugate();
  inverse.Pivot = move.Pivot + move.Translation;
  inverse.Translation = -move.Translation;
  inverse.Turn = -move.Turn;
  return inverse;
}

FrameRange SeamWindow(long long seam, long long half, long long frames)
{
  FrameRange w;
  w.Begin = std::max(1LL, seam - half);
  w.End = std::min(frames - 1, seam + half);
  if (w.End <= w.Begin || half <= 0)
  {
    w.Begin = w.End = std::max(0LL, std::min(seam, frames));
  }
  return w;
}

std::vector<double> FrameJumps(const double* positions, const std::uint8_t* valid, long long frames,
                               int joints)
{
  std::vector<double> jumps(static_cast<std::size_t>(std::max(0LL, frames)), 0.0);
  for (long long f = 1; f < frames; ++f)
  {
    double worst = 0.0;
    for (int j = 0; j < joints; ++j)
    {
      const long long i0 = (f - 1) * joints + j, i1 = f * joints + j;
      if (valid && (valid[i0] == 0 || valid[i1] == 0))
      {
        continue;
      }
      const Eigen::Map<const Eigen::Vector3d> p0(positions + 3 * i0), p1(positions + 3 * i1);
      const double d = (p1 - p0).norm();
      if (std::isfinite(d))
      {
        worst = std::max(worst, d);
      }
    }
    jumps[static_cast<std::size_t>(f)] = worst;
  }
  return jumps;
}

double Percentile(std::vector<double> values, double p)
{
  if (values.empty())
  {
    return 0.0;
  }
  std::sort(values.begin(), values.end());
  const double rank = std::ceil(p / 100.0 * static_cast<double>(values.size()));
  const std::size_t k =
    static_cast<std::size_t>(std::min<double>(values.size() - 1, std::max(0.0, rank - 1)));
  return values[k];
}
} // namespace edit
} // namespace mocap
