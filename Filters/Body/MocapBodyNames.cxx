#include "MocapBodyNames.h"

#include <algorithm>
#include <cctype>

namespace mocap
{
namespace body
{
namespace names
{
std::string Lower(const std::string& s)
{
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::string Normalise(const std::string& name, bool keepPrefix)
{
  std::string s = name;
  if (!keepPrefix)
  {
    const auto colon = s.rfind(':');
    if (colon != std::string::npos)
    {
      s = s.substr(colon + 1);
    }
  }
  std::string out;
  for (unsigned char c : s)
  {
    if (std::isalnum(c))
    {
      out.push_back(static_cast<char>(std::tolower(c)));
    }
  }
  return out;
}

Resolver::Resolver(const std::vector<std::string>& names, const std::string& requiredPrefix)
{
  for (const auto& n : names)
  {
    if (!requiredPrefix.empty() && Lower(n).rfind(requiredPrefix, 0) != 0)
    {
      continue;
    }
    const std::string key = requiredPrefix.empty() ? Normalise(n)
                                                   : Normalise(n.substr(requiredPrefix.size()));
    this->Map.emplace(key, n); // the first of duplicates wins
  }
}

std::string Resolver::Find(const std::vector<std::string>& keys) const
{
  for (const auto& c : keys)
  {
    auto it = this->Map.find(c);
    if (it != this->Map.end())
    {
      return it->second;
    }
  }
  return std::string();
}

std::string JoinCandidates(const std::vector<std::string>& c)
{
  std::string s;
  for (std::size_t i = 0; i < c.size(); ++i)
  {
    s += (i ? "|" : "") + c[i];
  }
  return s;
}

std::string JoinNames(const std::vector<std::string>& n)
{
  std::string s;
  for (std::size_t i = 0; i < n.size(); ++i)
  {
    s += (i ? "+" : "") + n[i];
  }
  return s;
}

Role Mirror(Role r)
{
  const int i = RoleIndex(r);
  if (i < RoleIndex(Role::RightShoulder))
  {
    return r;
  }
  // Right and left roles alternate from RightShoulder on.
  const bool right = (i - RoleIndex(Role::RightShoulder)) % 2 == 0;
  return static_cast<Role>(right ? i + 1 : i - 1);
}

std::vector<std::string> Side(const std::vector<std::string>& left, bool right)
{
  if (!right)
  {
    return left;
  }
  std::vector<std::string> out;
  for (const auto& c : left)
  {
    if (c.rfind("left", 0) == 0)
    {
      out.push_back("right" + c.substr(4));
    }
    else if (!c.empty() && c[0] == 'l')
    {
      out.push_back("r" + c.substr(1));
    }
    else
    {
      out.push_back(c);
    }
  }
  return out;
}

PositionSource PointsOf(
  const std::vector<std::string>& names, const Eigen::Vector3d& offset, const std::string& frame)
{
  PositionSource p;
  p.Type = PositionSource::Points;
  p.Names = names;
  p.Offset = offset;
  p.OffsetFrame = frame;
  return p;
}
} // namespace names
} // namespace body
} // namespace mocap
