// ParallelFor: every index exactly once, any thread count, errors do not lose other jobs.
#include "orbitank/common/parallel_for.hpp"

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace orbitank {
namespace {

TEST(ParallelFor, RunsEveryIndexExactlyOnceForAnyJobCount) {
  for (int jobs : {0, 1, 2, 3, 16}) {
    std::vector<std::atomic<int>> calls(101);
    ParallelFor(calls.size(), jobs, [&](std::size_t i) { ++calls[i]; });
    for (std::size_t i = 0; i < calls.size(); ++i) EXPECT_EQ(calls[i].load(), 1) << i;
  }
}

TEST(ParallelFor, UsesSeveralThreadsWhenAsked) {
  std::vector<std::thread::id> ids(8);
  std::atomic<int> arrived{0};
  ParallelFor(ids.size(), 2, [&](std::size_t i) {
    ids[i] = std::this_thread::get_id();
    // The first two jobs wait for each other, so they must run on two threads at once.
    if (i < 2) {
      ++arrived;
      while (arrived.load() < 2) std::this_thread::yield();
    }
  });
  EXPECT_NE(ids[0], ids[1]);
}

TEST(ParallelFor, RethrowsLowestFailingIndexAfterRunningTheRest) {
  std::vector<std::atomic<int>> calls(20);
  try {
    ParallelFor(calls.size(), 3, [&](std::size_t i) {
      ++calls[i];
      if (i == 7 || i == 13) throw std::runtime_error("job " + std::to_string(i));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "job 7");
  }
  for (std::size_t i = 0; i < calls.size(); ++i) EXPECT_EQ(calls[i].load(), 1) << i;
}

TEST(ParallelFor, ZeroJobsDoesNothing) {
  int calls = 0;
  ParallelFor(0, 4, [&](std::size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

}  // namespace
}  // namespace orbitank
