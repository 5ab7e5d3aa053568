// The default method on photographed exemplars (GIMP's patterns, examples/exemplars), judged by
// the score against the two ways of faking it: pasting random exemplar patches, and tiling the
// exemplar. It must match the exemplar better than the patches do, draw on as much of it, and
// never copy most of the image in one piece as the tiling does.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "proctex/image/image_io.h"
#include "proctex/synth/score.h"
#include "proctex/synth/synth_test_util.h"
#include "proctex/synth/synthesis.h"

namespace proctex::synth {
namespace {

image::Image exemplar(const std::string& name) {
  return image::read_image(std::string(PROCTEX_SOURCE_DIR) + "/examples/exemplars/" + name + ".png");
}

Score scored(const image::Image& e, const image::Image& output, const CoordMap& coords) {
  ScoreOptions options;
  options.coords = &coords;
  options.max_samples = 4096;
  return score_synthesis(e, output, options);
}

class Quality : public ::testing::TestWithParam<const char*> {};

TEST_P(Quality, TheDefaultMethodBeatsPatchesAndTiling) {
  const image::Image e = exemplar(GetParam());
  constexpr int kSize = 192;
  SynthOptions options;
  options.width = options.height = kSize;
  const SynthResult synthesised = synthesize(e, options);
  const Copy patches = patch_paste(e, kSize, kSize, 16, 3);
  const Copy tiled = tiling(e, kSize, kSize);
  const Score ours = scored(e, synthesised.image, synthesised.coords);
  const Score pasted = scored(e, patches.image, patches.coords);
  const Score tiles = scored(e, tiled.image, tiled.coords);
  std::printf("%-10s coherence %.3f / patches %.3f / tiling %.3f; coverage %.3f / %.3f / %.3f; largest island %.3f / %.3f / %.3f\n",
              GetParam(), ours.coherence_mean, pasted.coherence_mean, tiles.coherence_mean, ours.coverage,
              pasted.coverage, tiles.coverage, ours.islands->largest_share, pasted.islands->largest_share,
              tiles.islands->largest_share);
  EXPECT_LT(ours.coherence_mean, pasted.coherence_mean);
  EXPECT_LT(ours.coherence_p90, pasted.coherence_p90);
  EXPECT_GE(ours.coverage, pasted.coverage - 0.02);
  EXPECT_LT(ours.islands->largest_share, 0.5);
  EXPECT_GT(tiles.islands->largest_share, 0.9);  // the score sees the tiling as one copy
  EXPECT_LT(ours.histogram_distance, 0.1);
}

INSTANTIATE_TEST_SUITE_P(Exemplars, Quality,
                         ::testing::Values("bricks", "burlap", "parquet", "granite", "clouds", "leaves", "bark",
                                           "rocks"));

}  // namespace
}  // namespace proctex::synth

namespace proctex::synth {
namespace {

// --tileable: the neighbourhoods across the wrap match the exemplar about as well as those inside
// (the seam ratio; its spread is wide because the interior is mostly verbatim patches, so one
// seed's wrap may cut a patch seam or not), and far better than a plain output's wrap.
TEST(Quality, ATileableOutputWrapsSeamlesslySlow) {
  for (const char* name : {"granite", "bricks"}) {
    const image::Image e = exemplar(name);
    double tileable_sum = 0.0;
    for (std::uint64_t seed : {1, 2, 3}) {
      SynthOptions options;
      options.width = options.height = 192;
      options.seed = seed;
      ScoreOptions scoring;
      scoring.tileable = true;
      scoring.max_samples = 4096;
      options.tileable = true;
      const double tileable = *score_synthesis(e, synthesize(e, options).image, scoring).seam_ratio;
      options.tileable = false;
      const double plain = *score_synthesis(e, synthesize(e, options).image, scoring).seam_ratio;
      std::printf("%-8s seed %d: seam ratio %.2f tileable, %.2f plain\n", name, static_cast<int>(seed), tileable, plain);
      EXPECT_LT(tileable, 2.0) << name << " seed " << seed;
      EXPECT_GT(plain, 2.5) << name << " seed " << seed;
      tileable_sum += tileable;
    }
    EXPECT_LT(tileable_sum / 3.0, 1.3) << name;
  }
}

}  // namespace
}  // namespace proctex::synth
