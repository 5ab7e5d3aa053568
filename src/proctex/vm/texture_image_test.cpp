#include "proctex/vm/texture_image.h"

#include <gtest/gtest.h>

#include <cmath>

namespace proctex::vm {
namespace {

// A w x h texture whose texel (x, y) (y from the top row) has red x + 10 y, green 1, blue the
// row from the bottom, alpha 0.5.
std::shared_ptr<const TextureImage> ramp(int w, int h, TextureWrap wrap = TextureWrap::Repeat) {
  std::vector<float> rgba;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) rgba.insert(rgba.end(), {float(x + 10 * y), 1.0f, float(h - 1 - y), 0.5f});
  return make_texture(w, h, rgba, wrap);
}

TEST(TextureImage, BilinearIsExactAtTexelCentresAndMidpoints) {
  const auto t = ramp(4, 2);
  // Texel centres: (i + 0.5) / w. Row 0 of the image is the top: v near 1.
  EXPECT_FLOAT_EQ(sample_level(*t, 0, 0.125f, 0.75f)[0], 0.0f);
  EXPECT_FLOAT_EQ(sample_level(*t, 0, 0.375f, 0.75f)[0], 1.0f);
  EXPECT_FLOAT_EQ(sample_level(*t, 0, 0.125f, 0.25f)[0], 10.0f);
  EXPECT_FLOAT_EQ(sample_level(*t, 0, 0.125f, 0.25f)[2], 0.0f);  // the bottom row
  // Midpoints: the mean of the two (or four) texels.
  EXPECT_FLOAT_EQ(sample_level(*t, 0, 0.25f, 0.75f)[0], 0.5f);
  EXPECT_FLOAT_EQ(sample_level(*t, 0, 0.25f, 0.5f)[0], 5.5f);
  EXPECT_FLOAT_EQ(sample_level(*t, 0, 0.25f, 0.5f)[3], 0.5f);
}

TEST(TextureImage, WrapModes) {
  // Between the last and the first texel of a row (u = 1): repeat blends them, clamp keeps the
  // last, mirror reflects (the last texel again).
  const float v = 0.75f;
  EXPECT_FLOAT_EQ(sample_level(*ramp(4, 2, TextureWrap::Repeat), 0, 1.0f, v)[0], 1.5f);
  EXPECT_FLOAT_EQ(sample_level(*ramp(4, 2, TextureWrap::Clamp), 0, 1.0f, v)[0], 3.0f);
  EXPECT_FLOAT_EQ(sample_level(*ramp(4, 2, TextureWrap::Mirror), 0, 1.0f, v)[0], 3.0f);
  // Far outside: repeat and mirror are periodic (mirror over two widths), clamp holds the edge.
  EXPECT_FLOAT_EQ(sample_level(*ramp(4, 2, TextureWrap::Repeat), 0, 5.375f, v)[0], 1.0f);
  EXPECT_FLOAT_EQ(sample_level(*ramp(4, 2, TextureWrap::Mirror), 0, 1.125f, v)[0], 3.0f);
  EXPECT_FLOAT_EQ(sample_level(*ramp(4, 2, TextureWrap::Mirror), 0, 1.375f, v)[0], 2.0f);
  EXPECT_FLOAT_EQ(sample_level(*ramp(4, 2, TextureWrap::Clamp), 0, -7.0f, v)[0], 0.0f);
  EXPECT_FLOAT_EQ(sample_level(*ramp(4, 2), 0, NAN, v)[0], 0.0f);
}

TEST(TextureImage, MipPyramidHalvesDownToOneTexel) {
  const auto t = ramp(8, 4);
  ASSERT_EQ(t->levels.size(), 4u);  // 8x4, 4x2, 2x1, 1x1
  EXPECT_EQ(t->levels[1].width, 4);
  EXPECT_EQ(t->levels[3].height, 1);
  // Level 1's first texel (bottom left) is the mean of level 0's bottom-left 2x2: rows 2 and 3
  // from the top, columns 0 and 1: (20 + 21 + 30 + 31) / 4.
  EXPECT_FLOAT_EQ(fetch(*t, 0, 0, 1)[0], 25.5f);
  // The last level is the mean of everything: x + 10 y averages 3.5 + 15.
  EXPECT_FLOAT_EQ(fetch(*t, 0, 0, 3)[0], 18.5f);
  const auto odd = ramp(5, 3);
  EXPECT_EQ(odd->levels[1].width, 2);
  EXPECT_EQ(odd->levels.back().width, 1);
}

TEST(TextureImage, LevelOfDetailIsGlsRho) {
  const auto t = ramp(64, 32);
  // One texel per pixel along x: level 0; two: level 1; the larger footprint decides.
  EXPECT_FLOAT_EQ(level_of_detail(*t, 1.0f / 64, 0.0f, 0.0f, 1.0f / 32), 0.0f);
  EXPECT_FLOAT_EQ(level_of_detail(*t, 2.0f / 64, 0.0f, 0.0f, 1.0f / 32), 1.0f);
  EXPECT_FLOAT_EQ(level_of_detail(*t, 0.0f, 0.0f, 0.0f, 8.0f / 32), 3.0f);
  EXPECT_NEAR(level_of_detail(*t, 3.0f / 64, 4.0f / 32, 0.0f, 0.0f), std::log2(5.0f), 1e-6f);
  EXPECT_LT(level_of_detail(*t, 0.0f, 0.0f, 0.0f, 0.0f), -100.0f);  // no footprint: magnified
}

TEST(TextureImage, TrilinearBlendsTheTwoLevelsAroundTheLod) {
  const auto t = ramp(8, 8);
  const float u = 0.3f, v = 0.6f;
  const float l1 = sample_level(*t, 1, u, v)[0], l2 = sample_level(*t, 2, u, v)[0];
  EXPECT_FLOAT_EQ(sample(*t, u, v, 1.25f)[0], l1 + 0.25f * (l2 - l1));
  EXPECT_FLOAT_EQ(sample(*t, u, v, -3.0f)[0], sample_level(*t, 0, u, v)[0]);
  EXPECT_FLOAT_EQ(sample(*t, u, v, 99.0f)[0], sample_level(*t, 3, u, v)[0]);
}

TEST(TextureImage, FetchAndWrapNames) {
  const auto t = ramp(4, 2);
  EXPECT_FLOAT_EQ(fetch(*t, 3, 1, 0)[0], 3.0f);  // (3, 1) from the bottom left: the top row
  EXPECT_FLOAT_EQ(fetch(*t, 3, 0, 0)[0], 13.0f);
  EXPECT_FLOAT_EQ(fetch(*t, 4, 0, 0)[3], 0.0f);  // outside
  EXPECT_FLOAT_EQ(fetch(*t, 0, 0, 9)[3], 0.0f);
  EXPECT_EQ(parse_texture_wrap("mirror"), TextureWrap::Mirror);
  EXPECT_FALSE(parse_texture_wrap("wrap"));
}

}  // namespace
}  // namespace proctex::vm
