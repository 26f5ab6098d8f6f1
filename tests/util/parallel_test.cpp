// The parallel loop that hashes a figure set's pictures keeps results in order and passes
// errors on.
#include "util/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace toptrace {
namespace {

TEST(Parallel, EveryIndexOnceWhateverTheThreadCount) {
  for (const unsigned threads : {0u, 1u, 2u, 7u, 64u}) {
    std::vector<int> hits(50, 0);
    std::atomic<int> calls{0};
    parallel_for(hits.size(), threads, [&](std::size_t i) {
      hits[i] += static_cast<int>(i);
      ++calls;
    });
    EXPECT_EQ(calls, 50) << threads;
    for (std::size_t i = 0; i < hits.size(); ++i) EXPECT_EQ(hits[i], static_cast<int>(i));
  }
  parallel_for(0, 4, [](std::size_t) { FAIL() << "no index to run"; });
}

TEST(Parallel, AnErrorIsRethrownAfterEveryThreadJoined) {
  std::atomic<int> calls{0};
  EXPECT_THROW(parallel_for(1000, 2,
                            [&](std::size_t i) {
                              ++calls;
                              if (i == 3) throw std::runtime_error("three");
                              std::this_thread::sleep_for(std::chrono::microseconds(200));
                            }),
               std::runtime_error);
  EXPECT_LT(calls, 100);  // the rest did not start
  EXPECT_GE(default_threads(), 1u);
}

}  // namespace
}  // namespace toptrace
