// The engines' persistent thread pool and barrier, and the block ranges.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

#include "engines/thread_pool.hpp"

namespace rheo {
namespace {

TEST(ThreadPool, RunsEveryIndexOnItsOwnThreadAndReusesThem) {
  ThreadPool pool(3);
  std::vector<std::thread::id> first(3), second(3);
  pool.run([&](int t) { first[static_cast<std::size_t>(t)] = std::this_thread::get_id(); });
  pool.run([&](int t) { second[static_cast<std::size_t>(t)] = std::this_thread::get_id(); });
  EXPECT_EQ(first, second);  // the same threads: none created per run
  EXPECT_EQ(first[0], std::this_thread::get_id());
  EXPECT_NE(first[1], first[0]);
  EXPECT_NE(first[2], first[1]);
}

TEST(SpinBarrier, SeparatesPhasesAndRunsTheCompletionOnce) {
  constexpr int kThreads = 3, kPhases = 2000;
  ThreadPool pool(kThreads);
  SpinBarrier barrier(kThreads);
  std::vector<int> slots(kThreads, 0);
  int completions = 0;
  std::atomic<int> wrong{0};
  pool.run([&](int t) {
    for (int p = 0; p < kPhases; ++p) {
      slots[static_cast<std::size_t>(t)] = p;
      barrier.arriveAndWait([&] { ++completions; });
      for (int s : slots)  // everyone wrote phase p before anyone passed
        if (s != p) wrong.fetch_add(1);
      barrier.arriveAndWait();
    }
  });
  EXPECT_EQ(wrong.load(), 0);
  EXPECT_EQ(completions, kPhases);
}

TEST(BlockRange, CoversEveryItemOnceInOrderWithSizesWithinOne) {
  for (std::size_t n : {0u, 1u, 7u, 64u, 1001u}) {
    for (int workers = 1; workers <= 5; ++workers) {
      std::size_t next = 0, smallest = n, largest = 0;
      for (int w = 0; w < workers; ++w) {
        const auto [begin, end] = blockRange(n, w, workers);
        EXPECT_EQ(begin, next) << n << " items, worker " << w << " of " << workers;
        ASSERT_LE(begin, end);
        smallest = std::min(smallest, end - begin);
        largest = std::max(largest, end - begin);
        next = end;
      }
      EXPECT_EQ(next, n) << n << " items, " << workers << " workers";
      EXPECT_LE(largest - smallest, 1u) << n << " items, " << workers << " workers";
    }
  }
}

}  // namespace
}  // namespace rheo
