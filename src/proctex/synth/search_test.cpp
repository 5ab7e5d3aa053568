// The searches against each other: brute force is the ground truth by construction (it visits
// every vector), the exact search must agree with it, and the tree must stay close.
#include <gtest/gtest.h>

#include <cmath>

#include "proctex/base/hash.h"
#include "proctex/synth/neighbourhood.h"
#include "proctex/synth/search.h"
#include "proctex/synth/synth_test_util.h"

namespace proctex::synth {
namespace {

TEST(Search, BruteForceFindsTheVectorItself) {
  const image::Image texture = test_texture(32, 32, 3);
  const VectorSet set = all_neighbourhoods(texture, square_offsets(5), Edges::mirror);
  for (std::uint32_t i : {0u, 17u, 511u, 1023u}) {
    const Match m = nearest_brute_force(set, set.row(i));
    EXPECT_EQ(m.distance2, 0.0f);
    EXPECT_LE(m.index, i);  // ties go to the lowest index, and only an identical vector ties
  }
}

TEST(Search, ExactSearchAgreesWithBruteForce) {
  const image::Image texture = test_texture(48, 40, 3);
  const VectorSet set = all_neighbourhoods(texture, square_offsets(5), Edges::mirror);
  const ExactSearch exact(set);
  const image::Image other = test_texture(20, 20, 3, 99);
  const VectorSet queries = all_neighbourhoods(other, square_offsets(5), Edges::wrap);
  for (std::size_t q = 0; q < queries.size(); ++q) {
    const Match truth = nearest_brute_force(set, queries.row(q));
    const Match found = exact.nearest(queries.row(q));
    // The rotation onto the principal axes changes rounding only.
    ASSERT_NEAR(found.distance2, truth.distance2, 1e-4f * (1.0f + truth.distance2)) << "query " << q;
  }
}

TEST(Search, ExactSearchHonoursExclusions) {
  const image::Image texture = test_texture(32, 32, 1);
  const VectorSet set = all_neighbourhoods(texture, square_offsets(3), Edges::mirror);
  const ExactSearch exact(set);
  const std::uint32_t self = 300;
  const Match m = exact.nearest(set.row(self), [&](std::uint32_t i) { return i == self; });
  EXPECT_NE(m.index, self);
  Match truth;
  for (std::uint32_t i = 0; i < set.size(); ++i) {
    if (i == self) continue;
    const float d = distance2(set.row(i), set.row(self), set.dims);
    if (d < truth.distance2) truth = Match{i, d};
  }
  EXPECT_NEAR(m.distance2, truth.distance2, 1e-5f * (1.0f + truth.distance2));
}

TEST(Search, TreeSearchStaysCloseToTheTruth) {
  const image::Image texture = test_texture(64, 64, 3);
  const VectorSet set = all_neighbourhoods(texture, square_offsets(5), Edges::mirror);
  const TreeSearch tree(set);
  EXPECT_LT(tree.reduced_dims(), set.dims);
  const image::Image other = test_texture(24, 24, 3, 7);
  const VectorSet queries = all_neighbourhoods(other, square_offsets(5), Edges::wrap);
  double truth_sum = 0.0, tree_sum = 0.0;
  for (std::size_t q = 0; q < queries.size(); ++q) {
    const Match truth = nearest_brute_force(set, queries.row(q));
    const Match found = tree.nearest(queries.row(q));
    ASSERT_GE(found.distance2, truth.distance2 * (1.0f - 1e-5f));
    truth_sum += std::sqrt(truth.distance2);
    tree_sum += std::sqrt(found.distance2);
  }
  // The stated error: the mean distance found is within 10% of the true nearest's.
  EXPECT_LT(tree_sum, 1.10 * truth_sum);
}

}  // namespace
}  // namespace proctex::synth
