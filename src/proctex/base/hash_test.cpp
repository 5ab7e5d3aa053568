#include "proctex/base/hash.h"

#include <gtest/gtest.h>

#include <set>

namespace proctex {

TEST(Hash, Mix64IsDeterministicAndSpreadsNeighbours) {
  EXPECT_EQ(mix64(1), mix64(1));
  std::set<std::uint64_t> seen;
  for (std::uint64_t i = 0; i < 1000; ++i) seen.insert(mix64(i));
  EXPECT_EQ(seen.size(), 1000u);
  // One flipped input bit flips about half of the output bits.
  int flipped = __builtin_popcountll(mix64(12345) ^ mix64(12345 ^ 1));
  EXPECT_GT(flipped, 16);
  EXPECT_LT(flipped, 48);
}

TEST(Hash, SplitMixUniformStaysInRangeAndCoversIt) {
  SplitMix64 rng(7);
  double sum = 0;
  float lo = 1, hi = 0;
  for (int i = 0; i < 100000; ++i) {
    float u = rng.uniform();
    ASSERT_GE(u, 0.0f);
    ASSERT_LT(u, 1.0f);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    sum += u;
  }
  EXPECT_NEAR(sum / 100000, 0.5, 0.01);
  EXPECT_LT(lo, 0.001f);
  EXPECT_GT(hi, 0.999f);
  for (int i = 0; i < 1000; ++i) EXPECT_LT(rng.below(10), 10u);
}

TEST(Hash, SplitMixSkipGivesTheDrawsItPassesOver) {
  SplitMix64 in_order(11);
  for (int i = 0; i < 1000; ++i) in_order.next();
  SplitMix64 skipped(11);
  skipped.skip(1000);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(skipped.next(), in_order.next());
  SplitMix64 none(11), fresh(11);
  none.skip(0);
  EXPECT_EQ(none.next(), fresh.next());
}

}  // namespace proctex
