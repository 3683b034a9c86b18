#include "MocapParallel.h"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace mocap
{
int DefaultThreads()
{
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

namespace
{
// The first exception thrown by any range, kept until every thread has been joined.
class FirstException
{
public:
  void Keep(std::exception_ptr e)
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    if (!this->First)
    {
      this->First = e;
    }
  }
  void RethrowIfAny()
  {
    if (this->First)
    {
      std::rethrow_exception(this->First);
    }
  }

private:
  std::mutex Mutex;
  std::exception_ptr First;
};
} // namespace

void ParallelRanges(std::size_t count, int threads,
                    const std::function<void(int range, std::size_t begin, std::size_t end)>& body)
{
  if (count == 0)
  {
    return;
  }
  const std::size_t ranges = std::min<std::size_t>(
    count, static_cast<std::size_t>(threads > 0 ? threads : DefaultThreads()));
  const std::size_t per = (count + ranges - 1) / ranges;
  FirstException failure;
  auto run = [&](int range, std::size_t begin, std::size_t end)
  {
    try
    {
      body(range, begin, end);
    }
    catch (...)
    {
      failure.Keep(std::current_exception());
    }
  };
  std::vector<std::thread> workers;
  workers.reserve(ranges);
  for (std::size_t r = 1; r < ranges; ++r)
  {
    const std::size_t begin = std::min(count, r * per);
    const std::size_t end = std::min(count, begin + per);
    if (begin >= end)
    {
      continue;
    }
    try
    {
      workers.emplace_back(run, static_cast<int>(r), begin, end);
    }
    catch (...)
    {
      // No thread for this range (the system is out of threads): do it here instead.
      run(static_cast<int>(r), begin, end);
    }
  }
  run(0, 0, std::min(count, per));
  for (auto& w : workers)
  {
    w.join();
  }
  failure.RethrowIfAny();
}
} // namespace mocap
