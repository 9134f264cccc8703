// The one thread pool (core/parallel.h).

#include "core/parallel.h"

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace hamilton {
namespace {

TEST(Parallel, ThreadCountIsBetweenOneAndTheJobs) {
  EXPECT_EQ(ThreadCount(4, 2), 2);
  EXPECT_EQ(ThreadCount(3, 100), 3);
  EXPECT_EQ(ThreadCount(5, 0), 1);
  EXPECT_GE(ThreadCount(0, 1000), 1);  // all hardware threads
  EXPECT_LE(ThreadCount(0, 1), 1);
}

TEST(Parallel, EveryIndexOnceAndThreadZeroIsTheCaller) {
  const long jobs = 300;
  std::vector<std::atomic<int>> seen(jobs);
  std::mutex mutex;
  std::set<std::thread::id> zero_ids;
  std::set<int> threads;
  ParallelFor(jobs, 3, [&](long i, int thread) {
    ++seen[i];
    // Long enough jobs that every thread, the caller among them, takes some.
    std::this_thread::sleep_for(std::chrono::microseconds(200));
    std::lock_guard<std::mutex> lock(mutex);
    threads.insert(thread);
    if (thread == 0) zero_ids.insert(std::this_thread::get_id());
  });
  for (long i = 0; i < jobs; ++i) EXPECT_EQ(seen[i], 1) << i;
  EXPECT_LE(threads.size(), 3u);
  EXPECT_TRUE(*threads.begin() >= 0 && *threads.rbegin() < 3);
  ASSERT_EQ(zero_ids.size(), 1u);
  EXPECT_EQ(*zero_ids.begin(), std::this_thread::get_id());
  ParallelFor(0, 2, [&](long, int) { ADD_FAILURE() << "no job expected"; });
}

TEST(Parallel, TheLowestFailingIndexIsTheErrorWhateverTheTiming) {
  // Index 3 fails late, index 40 at once: a plain loop would throw 3's, and so does ParallelFor.
  for (int repeat = 0; repeat < 20; ++repeat) {
    try {
      ParallelFor(100, 4, [&](long i, int) {
        if (i == 3) {
          std::this_thread::sleep_for(std::chrono::milliseconds(5));
          throw std::runtime_error("3");
        }
        if (i >= 40) throw std::runtime_error(std::to_string(i));
      });
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "3");
    }
  }
}

TEST(Parallel, TheFirstExceptionStopsTheLoopAndReachesTheCaller) {
  std::atomic<long> ran{0};
  EXPECT_THROW(ParallelFor(100000, 2,
                           [&](long i, int) {
                             ++ran;
                             if (i == 10) throw std::runtime_error("job 10");
                           }),
               std::runtime_error);
  EXPECT_LT(ran.load(), 100000);  // the others stopped before their next index
}

}  // namespace
}  // namespace hamilton
