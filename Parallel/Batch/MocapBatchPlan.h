// How batch work is shared out (VTK-free): takes distributed over ranks by size, largest first,
// each to the rank with the least work so far (the LPT rule: within 4/3 of the best split),
// deterministically, so every rank computes the same plan from the same list.
#ifndef MocapBatchPlan_h
#define MocapBatchPlan_h

#include "MocapVTKParallelBatchModule.h" // for export macro

#include <cstdint>
#include <string>
#include <vector>

namespace mocap
{
namespace batch
{
/// The rank (0 .. ranks-1) each item goes to. Ties: the earlier item first, the lower rank.
MOCAPVTKPARALLELBATCH_EXPORT std::vector<int> AssignBySize(
  const std::vector<std::uint64_t>& sizes, int ranks);

/// A file-name-safe form of a take name: [A-Za-z0-9._-] kept, anything else '_', never empty,
/// never "." or "..", never starting with '.'.
MOCAPVTKPARALLELBATCH_EXPORT std::string SafeFileName(const std::string& name);
} // namespace batch
} // namespace mocap

#endif
