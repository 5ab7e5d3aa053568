#pragma once
// Small test exemplars made in code: a smooth random field with some structure, so that
// neighbourhoods differ but have a few strong principal axes, like real textures; and a
// structured one, a brick wall.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "proctex/base/hash.h"
#include "proctex/image/image.h"
#include "proctex/synth/coord_map.h"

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

// A running-bond brick wall: 12 x 6 pixel bricks (mortar 1 pixel), every other row shifted by
// half a brick, each brick a random shade of red, with a little per-pixel grain. The wall
// repeats every period_x x period_y pixels (multiples of 12: a brick's width, two rows' height),
// grain included, so a wall whose size is its period tiles seamlessly.
inline image::Image brick_texture(int width, int height, int channels, std::uint64_t seed = 1, int period_x = 240,
                                  int period_y = 240) {
  constexpr int kBrickWidth = 12, kBrickHeight = 6;
  const auto hash_unit = [seed](std::uint64_t a, std::uint64_t b, std::uint64_t salt) {
    return static_cast<float>(mix64(mix64(mix64(seed ^ salt) + a) + b) >> 40) * (1.0f / 16777216.0f);
  };
  image::Image out(width, height, channels);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const int px = x % period_x, py = y % period_y;
      const int row = py / kBrickHeight;
      const int shifted = (px + (row % 2) * (kBrickWidth / 2)) % period_x;
      const int column = shifted / kBrickWidth;
      const bool mortar = shifted % kBrickWidth == 0 || py % kBrickHeight == 0;
      const float shade = 0.75f + 0.5f * hash_unit(static_cast<std::uint64_t>(row), static_cast<std::uint64_t>(column), 1);
      const float grain = 0.08f * (hash_unit(static_cast<std::uint64_t>(px), static_cast<std::uint64_t>(py), 2) - 0.5f);
      const float rgb[3] = {mortar ? 0.78f : 0.62f * shade, mortar ? 0.76f : 0.28f * shade, mortar ? 0.70f : 0.2f * shade};
      for (int c = 0; c < channels; ++c) out.at(x, y, c) = c < 3 ? rgb[c] + grain : 1.0f;
    }
  return out;
}

// An output of the given size, each pixel copied from the exemplar pixel its coordinate names.
struct Copy {
  image::Image image;
  CoordMap coords;
};

inline Copy tiling(const image::Image& exemplar, int width, int height) {
  Copy out{{}, CoordMap(width, height)};
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      out.coords.at(x, y) = Coord{static_cast<std::uint16_t>(x % exemplar.width), static_cast<std::uint16_t>(y % exemplar.height)};
  out.image = apply_coords(out.coords, exemplar);
  return out;
}

// size x size patches from random exemplar spots pasted side by side: seams at every patch edge.
inline Copy patch_paste(const image::Image& exemplar, int width, int height, int size, std::uint64_t seed) {
  SplitMix64 rng(seed);
  Copy out{{}, CoordMap(width, height)};
  for (int py = 0; py < height; py += size)
    for (int px = 0; px < width; px += size) {
      const int sx = static_cast<int>(rng.below(static_cast<std::uint32_t>(exemplar.width - size + 1)));
      const int sy = static_cast<int>(rng.below(static_cast<std::uint32_t>(exemplar.height - size + 1)));
      for (int y = py; y < std::min(height, py + size); ++y)
        for (int x = px; x < std::min(width, px + size); ++x)
          out.coords.at(x, y) = Coord{static_cast<std::uint16_t>(sx + x - px), static_cast<std::uint16_t>(sy + y - py)};
    }
  out.image = apply_coords(out.coords, exemplar);
  return out;
}

}  // namespace proctex::synth
