// The one way kernels here split work across cores: contiguous ranges, one per thread, the
// calling thread taking the first. No pool is kept: the work items (frames, chunks) are large
// enough that starting a thread costs nothing by comparison.
#ifndef MocapParallel_h
#define MocapParallel_h

#include "MocapVTKCommonCoreModule.h" // for export macro

#include <cstddef>
#include <functional>

namespace mocap
{
/// The number of cores (at least 1).
MOCAPVTKCOMMONCORE_EXPORT int DefaultThreads();

/**
 * Call `body(range, begin, end)` for `ranges` = min(threads, count) contiguous ranges that
 * cover [0, count), each on its own thread; `range` numbers them from 0 so that a body can
 * keep per-range results. `threads` <= 0 means DefaultThreads(). Returns when all are done.
 *
 * Exception-safe: an exception thrown by `body` on any thread (the calling one included) does
 * not stop the other ranges; once every thread has been joined, the first exception thrown is
 * rethrown on the calling thread. A range for which no thread can be started runs on the
 * calling thread.
 */
MOCAPVTKCOMMONCORE_EXPORT void ParallelRanges(
  std::size_t count, int threads,
  const std::function<void(int range, std::size_t begin, std::size_t end)>& body);
} // namespace mocap

#endif
