// Name matching shared by the built-in body maps (private to Filters/Body): how a take's joint
// or marker names are compared with the names a map knows, and the small helpers the maps use
// to say which roles they found and why others are missing.
#ifndef MocapBodyNames_h
#define MocapBodyNames_h

#include "MocapBody.h"

#include <map>
#include <string>
#include <vector>

namespace mocap
{
namespace body
{
namespace names
{
/// Lower case.
std::string Lower(const std::string& s);

/**
 * The key a name is compared by: lower case, only letters and digits (punctuation and spaces
 * dropped), and without a "subject:" prefix (everything up to the last ':') unless
 * `keepPrefix`. "IS070607:L_ASIS" -> "lasis", "r knee 1" -> "rknee1".
 */
std::string Normalise(const std::string& name, bool keepPrefix = false);

/// Finds the take's own spelling of a normalised name.
class Resolver
{
public:
  /// `requiredPrefix` (lower case, e.g. "mixamorig"): only names that start with it count.
  Resolver(const std::vector<std::string>& names, const std::string& requiredPrefix = "");
  /// The take's name for the first candidate key present, or "".
  std::string Find(const std::vector<std::string>& keys) const;
  /// True when the key is present.
  bool Has(const std::string& key) const { return this->Map.count(key) != 0; }

private:
  std::map<std::string, std::string> Map;
};

/// "a|b|c".
std::string JoinCandidates(const std::vector<std::string>& c);

inline int RoleIndex(Role r)
{
  return static_cast<int>(r);
}

/// The other side's role (Waist, Back, Head: itself).
Role Mirror(Role r);

/// Candidate keys for the left side; for the right side a leading "left" / "l" becomes
/// "right" / "r".
std::vector<std::string> Side(const std::vector<std::string>& left, bool right);

/// A role at the centroid of `names`, plus `offset` (metres) in frame `frame`.
PositionSource PointsOf(const std::vector<std::string>& names,
  const Eigen::Vector3d& offset = Eigen::Vector3d::Zero(), const std::string& frame = "");

/// "a+b".
std::string JoinNames(const std::vector<std::string>& names);
} // namespace names
} // namespace body
} // namespace mocap

#endif
