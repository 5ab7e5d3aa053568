// The synthesis score on outputs whose quality is known by construction: the exemplar itself, a
// verbatim tiling, a paste of random patches, white noise, shuffled pixels, a flat colour, a
// seamless and a seamed wrap. Each on a structured (brick) and a stochastic exemplar.
#include "proctex/synth/score.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "proctex/base/hash.h"
#include "proctex/synth/synth_test_util.h"

namespace proctex::synth {
namespace {

struct Exemplar {
  const char* name;
  image::Image image;
};

std::vector<Exemplar> exemplars() {
  return {{"bricks", brick_texture(40, 40, 3, 1)}, {"stochastic", test_texture(40, 40, 3, 1)}};
}

image::Image white_noise(int width, int height, int channels, std::uint64_t seed) {
  SplitMix64 rng(seed);
  image::Image out(width, height, channels);
  for (float& v : out.pixels) v = rng.uniform();
  return out;
}

Score score(const image::Image& exemplar, const image::Image& output, const CoordMap* coords = nullptr,
            bool tileable = false, int threads = 0) {
  ScoreOptions options;
  options.coords = coords;
  options.tileable = tileable;
  options.threads = threads;
  return score_synthesis(exemplar, output, options);
}

TEST(Score, TheExemplarAgainstItselfIsVerbatimAndCoversEverything) {
  for (const Exemplar& e : exemplars()) {
    SCOPED_TRACE(e.name);
    const Score s = score(e.image, e.image);
    EXPECT_EQ(s.coherence_mean, 0.0);
    EXPECT_EQ(s.coherence_p90, 0.0);
    EXPECT_GT(s.coverage, 0.99);
    EXPECT_EQ(s.histogram_distance, 0.0);
    EXPECT_GT(s.exemplar_distance, 0.01);
    EXPECT_EQ(s.samples, 34u * 34u);  // every valid centre: under max_samples
    EXPECT_FALSE(s.seam_ratio);
    EXPECT_FALSE(s.islands);
  }
}

TEST(Score, PatchesAreLessCoherentThanATilingAndNoiseLeastOfAll) {
  for (const Exemplar& e : exemplars()) {
    SCOPED_TRACE(e.name);
    const Copy tiled = tiling(e.image, 64, 64);
    const Copy patches = patch_paste(e.image, 64, 64, 8, 5);
    const Score tiled_score = score(e.image, tiled.image, &tiled.coords);
    const Score patch_score = score(e.image, patches.image, &patches.coords);
    const Score noise_score = score(e.image, white_noise(40, 40, 3, 9));
    EXPECT_LT(tiled_score.coherence_mean, 0.5 * patch_score.coherence_mean);
    EXPECT_LT(tiled_score.coherence_p90, patch_score.coherence_p90);
    EXPECT_GT(noise_score.coherence_mean, 2.0 * patch_score.coherence_mean);
    EXPECT_GT(noise_score.coherence_mean, 2.0);  // far less like the exemplar than it is like itself

    // The modulo joins the tiles into one island; the patches stay apart.
    ASSERT_TRUE(tiled_score.islands);
    EXPECT_GT(tiled_score.islands->largest_share, 0.9);
    EXPECT_EQ(tiled_score.islands->count, 1u);
    ASSERT_TRUE(patch_score.islands);
    EXPECT_LT(patch_score.islands->largest_share, 0.05);
    EXPECT_GT(patch_score.islands->count, 50u);  // 64 patches, a few joined by chance at most
    EXPECT_LT(patch_score.islands->mean_pixels, 80.0);
  }
}

TEST(Score, CoverageIsTheShareOfTheExemplarDrawnOn) {
  for (const Exemplar& e : exemplars()) {
    SCOPED_TRACE(e.name);
    EXPECT_GT(score(e.image, tiling(e.image, 64, 64).image).coverage, 0.9);
    // The exemplar's top-left 20 x 20 pixels, verbatim: their 14 x 14 centres are 4 x 4 of the
    // 9 x 9 blocks (34 x 34 valid centres in blocks of 4).
    image::Image corner(20, 20, 3);
    for (int y = 0; y < 20; ++y)
      for (int x = 0; x < 20; ++x)
        for (int c = 0; c < 3; ++c) corner.at(x, y, c) = e.image.at(x, y, c);
    EXPECT_DOUBLE_EQ(score(e.image, corner).coverage, 16.0 / 81.0);
  }
}

TEST(Score, HistogramDistanceIsTotalVariation) {
  for (const Exemplar& e : exemplars()) {
    SCOPED_TRACE(e.name);
    image::Image shuffled = e.image;
    SplitMix64 rng(3);
    const std::size_t n = shuffled.pixel_count();
    for (std::size_t i = n - 1; i > 0; --i) {
      const std::size_t j = rng.below(static_cast<std::uint32_t>(i + 1));
      for (int c = 0; c < 3; ++c) std::swap(shuffled.pixels[3 * i + c], shuffled.pixels[3 * j + c]);
    }
    ScoreOptions options;
    options.neighbourhood = 3;  // the histogram does not depend on it; the search is quicker
    EXPECT_EQ(score_synthesis(e.image, shuffled, options).histogram_distance, 0.0);
    image::Image green(48, 48, 3);
    for (std::size_t p = 0; p < green.pixel_count(); ++p) green.pixels[3 * p + 1] = 0.9f;
    EXPECT_GT(score_synthesis(e.image, green, options).histogram_distance, 0.99);
  }
}

TEST(Score, SeamRatioSeesAWrapThatDoesNotMatch) {
  const image::Image exemplar = brick_texture(48, 48, 3, 1);
  // Another wall of the same kind whose size is its period: it wraps like its interior.
  const image::Image seamless = brick_texture(72, 72, 3, 2, 72, 72);
  // Cut at 66 x 63 from a wall of period 240: the wrap halves bricks and rows.
  const image::Image seamed = brick_texture(66, 63, 3, 2);
  const Score seamless_score = score(exemplar, seamless, nullptr, true);
  const Score seamed_score = score(exemplar, seamed, nullptr, true);
  ASSERT_TRUE(seamless_score.seam_ratio && seamed_score.seam_ratio);
  EXPECT_NEAR(*seamless_score.seam_ratio, 1.0, 0.15);
  EXPECT_GT(*seamed_score.seam_ratio, 1.5);
  EXPECT_FALSE(score(exemplar, seamed).seam_ratio);
}

TEST(Score, IslandsJoinAcrossTheWrapOfATileableOutput) {
  const image::Image exemplar = test_texture(48, 48, 3, 1);
  // Exemplar columns 20..39 then 0..19: a break in the middle, but column 39 of the output
  // (exemplar 19) continues into column 0 (exemplar 20) across the wrap.
  CoordMap rolled(40, 40);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x)
      rolled.at(x, y) = Coord{static_cast<std::uint16_t>(x < 20 ? x + 20 : x - 20), static_cast<std::uint16_t>(y)};
  const image::Image output = apply_coords(rolled, exemplar);
  const Score plain = score(exemplar, output, &rolled, false), wrapped = score(exemplar, output, &rolled, true);
  ASSERT_TRUE(plain.islands && wrapped.islands);
  EXPECT_EQ(plain.islands->count, 2u);
  EXPECT_DOUBLE_EQ(plain.islands->largest_share, 0.5);
  EXPECT_DOUBLE_EQ(plain.islands->mean_pixels, 800.0);
  EXPECT_EQ(wrapped.islands->count, 1u);
  EXPECT_DOUBLE_EQ(wrapped.islands->largest_share, 1.0);
}

TEST(Score, TheSameForAnyThreadCount) {
  const image::Image exemplar = test_texture(40, 40, 3, 1);
  const Copy patches = patch_paste(exemplar, 64, 56, 8, 11);
  const Score one = score(exemplar, patches.image, &patches.coords, true, 1);
  const Score two = score(exemplar, patches.image, &patches.coords, true, 2);
  EXPECT_EQ(one.coherence_mean, two.coherence_mean);
  EXPECT_EQ(one.coherence_p90, two.coherence_p90);
  EXPECT_EQ(one.coverage, two.coverage);
  EXPECT_EQ(one.histogram_distance, two.histogram_distance);
  EXPECT_EQ(one.seam_ratio, two.seam_ratio);
  EXPECT_EQ(one.exemplar_distance, two.exemplar_distance);
  EXPECT_EQ(one.samples, two.samples);
  ASSERT_TRUE(one.islands && two.islands);
  EXPECT_EQ(one.islands->count, two.islands->count);
  EXPECT_EQ(one.islands->largest_share, two.islands->largest_share);
}

TEST(Score, SamplesFollowTheStrideRule) {
  const image::Image exemplar = brick_texture(16, 16, 3, 1);
  const image::Image output = brick_texture(64, 64, 3, 2);
  ScoreOptions options;
  options.max_samples = 1000;
  // 58 x 58 interior centres; at most 1000 samples: stride 2, 29 x 29.
  EXPECT_EQ(score_synthesis(exemplar, output, options).samples, 29u * 29u);
  // 10 x 10 valid exemplar centres in 3 x 3 blocks of 4: at least 36 samples, though at most 10
  // were asked for; the largest stride giving that many is 11 (6 x 6).
  options.max_samples = 10;
  EXPECT_EQ(score_synthesis(exemplar, output, options).samples, 6u * 6u);
}

// The message of the UserError that scoring these inputs throws.
std::string error_of(const image::Image& exemplar, const image::Image& output, const ScoreOptions& options) {
  try {
    score_synthesis(exemplar, output, options);
  } catch (const UserError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Score, BadInputsAreUserErrorsNamingTheInput) {
  const image::Image exemplar = test_texture(32, 32, 3, 1);
  const image::Image output = test_texture(40, 40, 3, 2);
  const ScoreOptions options;
  EXPECT_EQ(error_of(test_texture(5, 40, 3), output, options), "exemplar: 5x40 is smaller than the 7x7 neighbourhoods");
  EXPECT_EQ(error_of(exemplar, test_texture(40, 6, 3), options), "output: 40x6 is smaller than the 7x7 neighbourhoods");
  EXPECT_EQ(error_of(exemplar, test_texture(40, 40, 1), options),
            "output: 1 channels, but the exemplar has 3; they must be the same");
  EXPECT_EQ(error_of(test_texture(9, 9, 3), output, options),
            "exemplar: 9x9 is too small to compare its 7x7 neighbourhoods with one another: give at least 11 pixels "
            "in width or height");
  ScoreOptions even;
  even.neighbourhood = 4;
  EXPECT_EQ(error_of(exemplar, output, even), "neighbourhood 4: give an odd size of 3 or more");

  const CoordMap small(39, 40);
  ScoreOptions with_coords;
  with_coords.coords = &small;
  EXPECT_EQ(error_of(exemplar, output, with_coords), "coordinate map: 39x40, but the output is 40x40");
  CoordMap outside(40, 40);
  outside.at(3, 2) = Coord{32, 0};
  with_coords.coords = &outside;
  EXPECT_EQ(error_of(exemplar, output, with_coords),
            "coordinate map: pixel (3, 2) points at (32, 0), outside the 32x32 exemplar");
  try {
    score_synthesis(exemplar, output, with_coords);
  } catch (const ScoreInputError& e) {
    EXPECT_EQ(e.input(), ScoreInput::coords);
    EXPECT_EQ(e.detail(), "pixel (3, 2) points at (32, 0), outside the 32x32 exemplar");
  }
}

}  // namespace
}  // namespace proctex::synth
