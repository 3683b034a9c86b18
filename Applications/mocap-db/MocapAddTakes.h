// `mocap-db add`'s work on several processes: each take is read, checksummed, given its
// features and written (Database::Prepare) by one of `jobs` forked workers, and the results
// come back, in the order of the takes, to the process that holds the writers' lock, which
// names and registers them (Database::Register). Names, ids and files are those of a serial
// run; HDF5 (not thread-safe in Debian's build) has a process of its own in every worker.
#ifndef MocapAddTakes_h
#define MocapAddTakes_h

#include "MocapDatabase.h"
#include "MocapTakeIO.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace mocap
{
namespace dbapp
{
/// One take to add: a file, the take in it ("" for a file of one take), the name asked for.
struct AddUnit
{
  std::string Path;
  std::string TakeName;
  std::string Requested;
};

struct AddResult
{
  enum Outcome
  {
    Prepared, // Take holds the prepared take, to be registered
    Existing, // the source is already in the database as Message
    Failed    // Message says why (the file and the problem)
  };
  Outcome Kind = Failed;
  std::string Message;
  db::PreparedTake Take;
  double ReadSeconds = 0;
  double DatabaseSeconds = 0;
};

/**
 * Prepare every unit on `jobs` processes (1: in this process, in order) and hand each result
 * to `done`, in the units' order. `db` must be locked for writing. A worker that dies leaves
 * its remaining units Failed, naming the signal; the other workers go on.
 */
void PrepareTakes(const db::Database& db, const std::vector<AddUnit>& units,
  const app::ReadOptions& options, int jobs,
  const std::function<void(std::size_t, AddResult&)>& done);
} // namespace dbapp
} // namespace mocap

#endif
