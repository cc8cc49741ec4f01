#include "grasp/common/parallel.hpp"

#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace grasp {
namespace {

TEST(ParallelFor, CallsEveryIndexExactlyOnceAtAnyThreadCount) {
  for (int threads : {1, 2, 3, 8}) {
    std::vector<std::atomic<int>> calls(1000);
    const int used = parallel_for(calls.size(), threads, [&](std::size_t i) { ++calls[i]; });
    EXPECT_EQ(used, threads);
    for (std::size_t i = 0; i < calls.size(); ++i) ASSERT_EQ(calls[i], 1) << "index " << i;
  }
}

TEST(ParallelFor, UsesNoMoreThreadsThanIndices) {
  std::mutex m;
  std::set<std::thread::id> ids;
  EXPECT_EQ(parallel_for(2, 8,
                         [&](std::size_t) {
                           std::lock_guard<std::mutex> lock(m);
                           ids.insert(std::this_thread::get_id());
                         }),
            2);
  EXPECT_LE(ids.size(), 2u);
  EXPECT_EQ(parallel_for(0, 4, [](std::size_t) { FAIL() << "called for an empty range"; }), 0);
}

TEST(ParallelFor, OneThreadRunsInOrderOnTheCaller) {
  std::vector<std::size_t> order;
  const auto caller = std::this_thread::get_id();
  parallel_for(5, 1, [&](std::size_t i) {
    EXPECT_EQ(std::this_thread::get_id(), caller);
    order.push_back(i);
  });
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
}

TEST(ParallelFor, RethrowsTheFirstErrorAndStopsStartingWork) {
  // On one thread the order is fixed: index 10 throws, and no later index starts.
  std::vector<std::size_t> started;
  try {
    parallel_for(100, 1, [&](std::size_t i) {
      started.push_back(i);
      if (i == 10) throw std::invalid_argument("index 10 is bad");
    });
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "index 10 is bad");
  }
  EXPECT_EQ(started.size(), 11u);
  // On several threads the error still comes back to the caller (how many other
  // indices ran meanwhile depends on the schedule).
  EXPECT_THROW(parallel_for(1000, 3,
                            [](std::size_t i) {
                              if (i == 500) throw std::invalid_argument("bad");
                            }),
               std::invalid_argument);
}

TEST(ResolveThreads, ZeroMeansAllHardwareThreads) {
  EXPECT_EQ(resolve_threads(3), 3);
  EXPECT_GE(resolve_threads(0), 1);
}

}  // namespace
}  // namespace grasp
