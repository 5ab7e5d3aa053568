#pragma once
// Small test exemplars made in code: a smooth random field with some structure, so that
// neighbourhoods differ but have a few strong principal axes, like real textures.
#include <cmath>
#include <cstdint>

#include "proctex/base/hash.h"
#include "proctex/image/image.h"

namespace proctex::synth {

inline image::Image test_texture(int width, int height, int channels, std::uint64_t seed = 1) {
  SplitMix64 rng(seed);
  float phase[8];
  for (float& p : phase) p = 6.2831853f * rng.uniform();
  image::Image out(width, height, channels);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < channels; ++c) {
        const float wave = std::sin(0.45f * static_cast<float>(x) + phase[c]) * std::cos(0.3f * static_cast<float>(y) + phase[c + 3]);
        out.at(x, y, c) = 0.5f + 0.3f * wave + 0.2f * (rng.uniform() - 0.5f);
      }
  return out;
}

}  // namespace proctex::synth
