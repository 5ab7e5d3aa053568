// soften: the [1 4 1] / 6 blur the surface method matches against, on an impulse and at edges.
#include "proctex/synth/pyramid.h"

#include <gtest/gtest.h>

namespace proctex::synth {
namespace {

TEST(Soften, AnImpulseSpreadsAsTheSeparableOneFourOneFilter) {
  image::Image impulse(7, 5, 2);
  impulse.at(3, 2, 1) = 36.0f;
  const image::Image soft = soften(impulse, Edges::mirror);
  ASSERT_EQ(soft.width, 7);
  ASSERT_EQ(soft.height, 5);
  const float weights[3] = {1.0f, 4.0f, 1.0f};  // times 36 / 36
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) {
      const bool near = std::abs(x - 3) <= 1 && std::abs(y - 2) <= 1;
      const float want = near ? weights[x - 2] * weights[y - 1] : 0.0f;
      EXPECT_NEAR(soft.at(x, y, 1), want, 1e-5f) << x << "," << y;
      EXPECT_EQ(soft.at(x, y, 0), 0.0f);
    }
}

TEST(Soften, EdgesWrapOrMirrorAndAConstantStaysConstant) {
  image::Image edge(4, 1, 1);
  edge.at(0, 0, 0) = 6.0f;
  const image::Image wrapped = soften(edge, Edges::wrap), mirrored = soften(edge, Edges::mirror);
  // In y the single row is its own neighbour, so only x's filter shows.
  EXPECT_NEAR(wrapped.at(3, 0, 0), 1.0f, 1e-6f);   // the far pixel sees pixel 0 across the wrap
  EXPECT_NEAR(mirrored.at(3, 0, 0), 0.0f, 1e-6f);  // not across a mirror
  EXPECT_NEAR(mirrored.at(0, 0, 0), 4.0f, 1e-6f);
  EXPECT_NEAR(mirrored.at(1, 0, 0), 1.0f, 1e-6f);
  const image::Image grey = soften(image::Image(5, 6, 3, 0.25f), Edges::mirror);
  for (float v : grey.pixels) EXPECT_NEAR(v, 0.25f, 1e-6f);
}

}  // namespace
}  // namespace proctex::synth
