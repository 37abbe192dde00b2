// The core's one parallel runtime (Common/Parallel.h): every index once, exceptions reach the
// caller, loops inside loops and loops from several threads at once all complete. The suite also
// runs under ThreadSanitizer in CI, which checks the pool's synchronisation itself.
#include "Parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

TEST(Parallel, EveryIndexOnceInDisjointRanges)
{
  for (const std::int64_t n : { 0, 1, 7, 1000, 100003 })
  {
    for (const std::int64_t grain : { 1, 16, 5000 })
    {
      std::vector<std::atomic<int>> hits(static_cast<std::size_t>(n));
      std::atomic<std::int64_t> smallest{ 3 + n };
      tfd::ParallelFor(3, 3 + n, [&](std::int64_t first, std::int64_t last) {
        EXPECT_LT(first, last);
        if (last - first < grain && last != 3 + n)
        {
          ADD_FAILURE() << "a range of " << last - first << " below the grain " << grain;
        }
        for (std::int64_t i = first; i < last; ++i)
        {
          hits[static_cast<std::size_t>(i - 3)].fetch_add(1);
        }
        std::int64_t s = smallest.load();
        while (first < s && !smallest.compare_exchange_weak(s, first))
        {
        }
      }, grain);
      for (std::int64_t i = 0; i < n; ++i)
      {
        ASSERT_EQ(hits[static_cast<std::size_t>(i)].load(), 1) << n << " " << grain << " " << i;
      }
      if (n > 0)
      {
        EXPECT_EQ(smallest.load(), 3);
      }
    }
  }
  EXPECT_GE(tfd::ParallelConcurrency(), 1);
}

TEST(Parallel, TheFirstExceptionReachesTheCallerAndThePoolServesOn)
{
  std::atomic<int> calls{ 0 };
  EXPECT_THROW(tfd::ParallelFor(0, 10000, [&](std::int64_t first, std::int64_t) {
    calls.fetch_add(1);
    if (first >= 5000)
    {
      throw std::runtime_error("a body failed");
    }
  }), std::runtime_error);
  EXPECT_GT(calls.load(), 0);
  std::atomic<std::int64_t> sum{ 0 };
  tfd::ParallelForEach(0, 1000, [&](std::int64_t i) { sum.fetch_add(i); });
  EXPECT_EQ(sum.load(), 999 * 1000 / 2);
}

TEST(Parallel, LoopsInsideLoopsAndFromSeveralThreadsComplete)
{
  std::atomic<std::int64_t> inner{ 0 };
  tfd::ParallelForEach(0, 64, [&](std::int64_t) {
    tfd::ParallelForEach(0, 100, [&](std::int64_t) { inner.fetch_add(1); });
  });
  EXPECT_EQ(inner.load(), 6400);
  std::atomic<std::int64_t> total{ 0 };
  std::vector<std::thread> callers;
  for (int t = 0; t < 4; ++t)
  {
    callers.emplace_back([&] {
      for (int r = 0; r < 20; ++r)
      {
        tfd::ParallelForEach(0, 500, [&](std::int64_t) { total.fetch_add(1); });
      }
    });
  }
  for (std::thread& c : callers)
  {
    c.join();
  }
  EXPECT_EQ(total.load(), 4 * 20 * 500);
}

// The pool's size: TFD_NUM_THREADS when it is a positive count, else the cores shared among the
// MPI ranks of the machine, never below 1 or above 64.
TEST(Parallel, PoolConcurrencySharesTheCoresAmongRanks)
{
  EXPECT_EQ(tfd::PoolConcurrency(16, nullptr, nullptr), 16);
  EXPECT_EQ(tfd::PoolConcurrency(2, nullptr, "1"), 2);
  EXPECT_EQ(tfd::PoolConcurrency(2, nullptr, "2"), 1);
  EXPECT_EQ(tfd::PoolConcurrency(16, nullptr, "3"), 5);
  EXPECT_EQ(tfd::PoolConcurrency(2, nullptr, "4"), 1); // oversubscribed ranks: one thread each
  EXPECT_EQ(tfd::PoolConcurrency(2, "3", "2"), 3);     // asked for: wins over the share
  EXPECT_EQ(tfd::PoolConcurrency(2, "1", nullptr), 1);
  EXPECT_EQ(tfd::PoolConcurrency(8, "0", nullptr), 8); // not a positive count: ignored
  EXPECT_EQ(tfd::PoolConcurrency(8, "2x", nullptr), 8);
  EXPECT_EQ(tfd::PoolConcurrency(8, "", "-2"), 8);
  EXPECT_EQ(tfd::PoolConcurrency(0, nullptr, nullptr), 1); // cores unknown
  EXPECT_EQ(tfd::PoolConcurrency(256, nullptr, nullptr), 64);
  EXPECT_EQ(tfd::PoolConcurrency(2, "1000", nullptr), 64);
}
