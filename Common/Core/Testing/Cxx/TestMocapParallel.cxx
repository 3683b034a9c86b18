// mocap::ParallelRanges: every index visited once, ranges contiguous and numbered, and an
// exception on any thread (the calling one included) rethrown on the caller only after every
// thread has finished.
#include "MocapParallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

TEST(Parallel, CoversEveryIndexOnce)
{
  for (const std::size_t count : { std::size_t(1), std::size_t(7), std::size_t(1000) })
  {
    for (const int threads : { 0, 1, 3, 16 })
    {
      std::vector<std::atomic<int>> seen(count);
      std::atomic<int> ranges{ 0 };
      mocap::ParallelRanges(count, threads,
        [&](int, std::size_t begin, std::size_t end)
        {
          ++ranges;
          for (std::size_t i = begin; i < end; ++i)
          {
            ++seen[i];
          }
        });
      for (std::size_t i = 0; i < count; ++i)
      {
        ASSERT_EQ(seen[i], 1) << "index " << i << " of " << count << ", threads " << threads;
      }
      const int expected = threads > 0 ? threads : mocap::DefaultThreads();
      EXPECT_LE(ranges, std::min<int>(expected, static_cast<int>(count)));
    }
  }
  int calls = 0;
  mocap::ParallelRanges(0, 4, [&](int, std::size_t, std::size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(Parallel, RangeNumbersAreContiguousFromZero)
{
  std::vector<std::size_t> begins(4, 99), ends(4, 99);
  mocap::ParallelRanges(10, 4,
    [&](int range, std::size_t begin, std::size_t end)
    {
      begins[range] = begin;
      ends[range] = end;
    });
  // 10 items in 4 ranges of ceil(10 / 4) = 3: [0,3) [3,6) [6,9) [9,10)
  EXPECT_EQ(begins, (std::vector<std::size_t>{ 0, 3, 6, 9 }));
  EXPECT_EQ(ends, (std::vector<std::size_t>{ 3, 6, 9, 10 }));
}

TEST(Parallel, WorkerExceptionIsRethrownAfterAllThreadsFinish)
{
  std::atomic<int> finished{ 0 };
  auto body = [&](int range, std::size_t, std::size_t)
  {
    if (range == 2)
    {
      throw std::runtime_error("range 2 failed");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    ++finished;
  };
  try
  {
    mocap::ParallelRanges(4, 4, body);
    FAIL() << "no exception";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_STREQ(e.what(), "range 2 failed");
  }
  // The three other ranges ran to their end before the exception reached us.
  EXPECT_EQ(finished, 3);
}

TEST(Parallel, CallerExceptionJoinsTheWorkers)
{
  std::atomic<int> finished{ 0 };
  EXPECT_THROW(mocap::ParallelRanges(3, 3,
                 [&](int range, std::size_t, std::size_t)
                 {
                   if (range == 0)
                   {
                     throw std::bad_alloc();
                   }
                   std::this_thread::sleep_for(std::chrono::milliseconds(50));
                   ++finished;
                 }),
    std::bad_alloc);
  EXPECT_EQ(finished, 2);
}

TEST(Parallel, FirstOfSeveralExceptionsWins)
{
  // Every range throws; exactly one exception comes out, and it is one of theirs.
  try
  {
    mocap::ParallelRanges(8, 8,
      [](int range, std::size_t, std::size_t) { throw std::out_of_range(std::to_string(range)); });
    FAIL() << "no exception";
  }
  catch (const std::out_of_range& e)
  {
    const int range = std::stoi(e.what());
    EXPECT_GE(range, 0);
    EXPECT_LT(range, 8);
  }
}
