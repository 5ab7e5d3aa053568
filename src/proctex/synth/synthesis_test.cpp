// Properties of both synthesis methods that hold whatever the exemplar: coordinates inside it,
// colours that follow them, the same bits for any thread count, the search doing what it says.
#include <gtest/gtest.h>

#include <limits>

#include "proctex/base/error.h"
#include "proctex/synth/neighbourhood.h"
#include "proctex/synth/synth_test_util.h"
#include "proctex/synth/synthesis.h"

namespace proctex::synth {
namespace {

SynthOptions sized(int w, int h) {
  SynthOptions o;
  o.width = w;
  o.height = h;
  return o;
}

TEST(Synthesis, CoordinatesLieInsideTheExemplarAndColoursFollowThem) {
  const image::Image exemplar = test_texture(48, 40, 3);
  for (Method method : {Method::coherence, Method::wei_levoy}) {
    SynthOptions o = sized(70, 50);
    o.method = method;
    const SynthResult r = synthesize(exemplar, o);
    ASSERT_EQ(r.coords.width, 70);
    ASSERT_EQ(r.image.height, 50);
    for (int y = 0; y < 50; ++y)
      for (int x = 0; x < 70; ++x) {
        const Coord c = r.coords.at(x, y);
        ASSERT_LT(c.x, exemplar.width);
        ASSERT_LT(c.y, exemplar.height);
        for (int k = 0; k < 3; ++k) ASSERT_EQ(r.image.at(x, y, k), exemplar.at(c.x, c.y, k));
      }
  }
}

TEST(Synthesis, TheSameSeedGivesTheSameBitsOnOneAndTwoThreads) {
  const image::Image exemplar = test_texture(64, 64, 3, 5);
  SynthOptions o = sized(96, 80);
  o.threads = 1;
  const SynthResult one = synthesize(exemplar, o);
  o.threads = 2;
  const SynthResult two = synthesize(exemplar, o);
  EXPECT_EQ(one.coords.coords, two.coords.coords);
  o.seed = 2;
  const SynthResult other = synthesize(exemplar, o);
  EXPECT_NE(one.coords.coords, other.coords.coords);
}

TEST(Synthesis, TheOutputDoesNotCopyTheExemplarWhole) {
  // Coherent patches, but not one: many output pixels start a new patch.
  const image::Image exemplar = test_texture(64, 64, 3, 3);
  const SynthResult r = synthesize(exemplar, sized(128, 128));
  int breaks = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 1; x < 128; ++x) {
      const Coord a = r.coords.at(x - 1, y), b = r.coords.at(x, y);
      if (b.x != a.x + 1 || b.y != a.y) ++breaks;
    }
  EXPECT_GT(breaks, 128 * 4);
}

// With one level, every pixel whose causal square is neither wrapped nor still noise at its turn
// must hold the exemplar pixel whose causal square is nearest its own in the final output.
TEST(Synthesis, WeiLevoyExhaustiveChoosesTheTrueNearestNeighbourhood) {
  const image::Image exemplar = test_texture(32, 32, 3, 11);
  SynthOptions o = sized(24, 20);
  o.method = Method::wei_levoy;
  o.search = Search::exhaustive;
  o.levels = 1;
  o.neighbourhood = 5;
  const SynthResult r = synthesize(exemplar, o);
  const std::vector<Offset> causal = causal_offsets(5);
  const int dims = static_cast<int>(causal.size()) * 3;
  std::vector<float> query(static_cast<std::size_t>(dims)), candidate(static_cast<std::size_t>(dims));
  for (int y = 2; y < 20; ++y)
    for (int x = 2; x < 22; ++x) {
      gather(r.image, x, y, causal, Edges::wrap, query.data());
      float best = std::numeric_limits<float>::infinity();
      for (int v = 2; v < 32; ++v)
        for (int u = 2; u < 30; ++u) {
          gather(exemplar, u, v, causal, Edges::mirror, candidate.data());
          best = std::min(best, distance2(query.data(), candidate.data(), dims));
        }
      const Coord c = r.coords.at(x, y);
      gather(exemplar, c.x, c.y, causal, Edges::mirror, candidate.data());
      ASSERT_EQ(distance2(query.data(), candidate.data(), dims), best) << x << "," << y;
    }
}

TEST(Synthesis, OptionsOutOfRangeAreClearErrors) {
  const image::Image exemplar = test_texture(40, 40, 3);
  const auto message = [&](SynthOptions o, const image::Image& e) {
    try {
      synthesize(e, o);
    } catch (const UserError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(sized(64, 64), test_texture(20, 40, 3)), "the exemplar is 20x40; it must be at least 32x32 pixels");
  EXPECT_EQ(message(sized(0, 64), exemplar), "--size 0x64: give 1 to 16384 pixels a side");
  EXPECT_EQ(message(sized(20000, 64), exemplar), "--size 20000x64: give 1 to 16384 pixels a side");
  SynthOptions o = sized(64, 64);
  o.neighbourhood = 4;
  EXPECT_EQ(message(o, exemplar), "--neighbourhood 4: give an odd size from 3 to 21");
  o = sized(64, 64);
  o.jitter = 2.0f;
  EXPECT_EQ(message(o, exemplar), "--jitter 2: give 0 to 1");
  o = sized(64, 64);
  o.passes = 0;
  EXPECT_EQ(message(o, exemplar), "--passes 0: give 1 to 16");
}

}  // namespace
}  // namespace proctex::synth
