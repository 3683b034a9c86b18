#include "MocapSkeletonKernels.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace mocap
{
namespace skeleton
{
long long FrameAtTime(double t, double start, double rate, long long frames)
{
  if (frames <= 0 || !(rate > 0.0) || !std::isfinite(t))
  {
    return 0;
  }
  const double f = std::round((t - start) * rate);
  if (!(f > 0.0))
  {
    return 0;
  }
  if (f >= static_cast<double>(frames - 1))
  {
    return frames - 1;
  }
  return static_cast<long long>(f);
}

long long FrameAtTime(double t, const double* times, long long frames)
{
  if (frames <= 0 || !times || !std::isfinite(t))
  {
    return 0;
  }
  const double* after = std::lower_bound(times, times + frames, t);
  if (after == times)
  {
    return 0;
  }
  if (after == times + frames)
  {
    return frames - 1;
  }
  const long long f = after - times;
  return t - times[f - 1] <= times[f] - t ? f - 1 : f;
}

bool AreFrameTimes(const double* times, long long frames)
{
  for (long long f = 0; f < frames; ++f)
  {
    if (!std::isfinite(times[f]) || (f > 0 && !(times[f] > times[f - 1])))
    {
      return false;
    }
  }
  return frames > 0;
}

namespace
{
std::string Lower(const std::string& s)
{
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

bool EndsWith(const std::string& s, const char* suffix)
{
  const std::string x(suffix);
  return s.size() > x.size() && s.compare(s.size() - x.size(), x.size(), x) == 0;
}

bool IsSeparator(char c)
{
  return c == '_' || c == '.' || c == '-' || c == ' ';
}
} // namespace

Side JointSide(const std::string& fullName)
{
  const std::size_t colon = fullName.rfind(':');
  const std::string name = colon == std::string::npos ? fullName : fullName.substr(colon + 1);
  if (name.empty())
  {
    return Centre;
  }
  const std::string lower = Lower(name);
  const bool hasLeft = lower.find("left") != std::string::npos ||
    lower.find("gauche") != std::string::npos;
  const bool hasRight = lower.find("right") != std::string::npos ||
    lower.find("droite") != std::string::npos;
  if (hasLeft != hasRight)
  {
    return hasLeft ? Left : Right;
  }
  if (name.size() >= 2)
  {
    const char first = name[0];
    const unsigned char second = static_cast<unsigned char>(name[1]);
    const bool marker = std::isupper(second) || std::isdigit(second) || IsSeparator(name[1]);
    if (first == 'L' && marker)
    {
      return Left;
    }
    if (first == 'R' && marker)
    {
      return Right;
    }
    if ((first == 'l' || first == 'r') && IsSeparator(name[1]))
    {
      return first == 'l' ? Left : Right;
    }
  }
  for (const char* suffix : { "_l", ".l", "-l", " l" })
  {
    if (EndsWith(lower, suffix))
    {
      return Left;
    }
  }
  for (const char* suffix : { "_r", ".r", "-r", " r" })
  {
    if (EndsWith(lower, suffix))
    {
      return Right;
    }
  }
  return Centre;
}

bool IsHeadName(const std::string& fullName)
{
  const std::size_t colon = fullName.rfind(':');
  const std::string lower =
    Lower(colon == std::string::npos ? fullName : fullName.substr(colon + 1));
  return lower.rfind("head", 0) == 0;
}

std::vector<std::pair<int, int>> Bones(const int* parents, int joints)
{
  std::vector<std::pair<int, int>> bones;
  for (int j = 0; j < joints; ++j)
  {
    const int p = parents[j];
    if (p >= 0 && p < joints && p != j)
    {
      bones.emplace_back(p, j);
    }
  }
  return bones;
}

std::vector<std::pair<long long, long long>> PresentRuns(
  const std::uint8_t* valid, long long stride, long long begin, long long end)
{
  std::vector<std::pair<long long, long long>> runs;
  long long runStart = -1;
  for (long long f = begin; f < end; ++f)
  {
    const bool present = valid[f * stride] != 0;
    if (present && runStart < 0)
    {
      runStart = f;
    }
    else if (!present && runStart >= 0)
    {
      runs.emplace_back(runStart, f - 1);
      runStart = -1;
    }
  }
  if (runStart >= 0)
  {
    runs.emplace_back(runStart, end - 1);
  }
  return runs;
}
} // namespace skeleton
} // namespace mocap
