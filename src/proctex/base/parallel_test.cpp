#include "proctex/base/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <vector>

namespace proctex {

TEST(Parallel, EveryIndexIsVisitedOnceWithAnyThreadCount) {
  for (int threads : {1, 2, 0}) {
    std::vector<std::atomic<int>> visits(10007);
    parallel_for_chunks(visits.size(), 100, threads, [&](std::size_t b, std::size_t e) {
      EXPECT_LE(e - b, 100u);
      for (std::size_t i = b; i < e; ++i) visits[i]++;
    });
    for (auto& v : visits) ASSERT_EQ(v.load(), 1);
  }
}

TEST(Parallel, ChunkBoundariesDoNotDependOnThreads) {
  auto boundaries = [](int threads) {
    std::vector<std::atomic<int>> starts(1000);
    parallel_for_chunks(1000, 64, threads, [&](std::size_t b, std::size_t) { starts[b] = 1; });
    std::vector<int> out;
    for (auto& s : starts) out.push_back(s.load());
    return out;
  };
  EXPECT_EQ(boundaries(1), boundaries(2));
}

}  // namespace proctex
