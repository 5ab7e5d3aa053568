// The gutter's dilation (atlas.h): rings of texels around an atlas's charts, filled from them.
#include <algorithm>
#include <atomic>
#include <bit>
#include <cstdint>
#include <vector>

#include "proctex/base/parallel.h"
#include "proctex/texture/atlas.h"

namespace proctex::texture {

std::size_t fill_gutter(image::Image& image, const std::vector<std::uint16_t>& covered_samples,
                        int rings, int threads) {
  const std::size_t width = static_cast<std::size_t>(image.width);
  const std::size_t height = static_cast<std::size_t>(image.height);
  if (rings <= 0 || width == 0 || height == 0) return 0;
  // Which texels have their final value (covered, or filled by an earlier ring), 64 to a word,
  // so that a ring finds its texels with a few word operations per 64 texels (3 rows or'ed, then
  // shifted by one either way) and visits only those.
  const std::size_t words = (width + 63) / 64;
  std::vector<std::uint64_t> filled(words * height, 0), next;
  for (std::size_t y = 0; y < height; ++y)
    for (std::size_t x = 0; x < width; ++x)
      if (covered_samples[y * width + x] > 0) filled[y * words + x / 64] |= std::uint64_t{1} << (x % 64);
  const std::uint64_t last_word_mask =
      width % 64 == 0 ? ~std::uint64_t{0} : (std::uint64_t{1} << (width % 64)) - 1;
  const auto is_filled = [&](std::size_t x, std::size_t y) {
    return (filled[y * words + x / 64] >> (x % 64)) & 1;
  };
  std::size_t total = 0;
  for (int ring = 0; ring < rings; ++ring) {
    next = filled;
    std::atomic<std::size_t> count{0};
    // A ring reads `filled` and the colours of filled texels, and writes `next` and the colours
    // of texels not yet filled, so its rows run in parallel.
    parallel_for_chunks(height, 16, threads, [&](std::size_t begin, std::size_t end) {
      std::vector<std::uint64_t> near(words);  // a row's filled texels or'ed with its neighbours'
      std::size_t local = 0;
      for (std::size_t y = begin; y < end; ++y) {
        const std::size_t y0 = y > 0 ? y - 1 : 0, y1 = std::min(y + 1, height - 1);
        for (std::size_t w = 0; w < words; ++w)
          near[w] = filled[y0 * words + w] | filled[y * words + w] | filled[y1 * words + w];
        for (std::size_t w = 0; w < words; ++w) {
          const std::uint64_t left = w > 0 ? near[w - 1] >> 63 : 0;
          const std::uint64_t right = w + 1 < words ? near[w + 1] << 63 : 0;
          std::uint64_t fresh = (near[w] | near[w] << 1 | left | near[w] >> 1 | right) &
                                ~filled[y * words + w] &
                                (w + 1 == words ? last_word_mask : ~std::uint64_t{0});
          next[y * words + w] |= fresh;
          for (; fresh != 0; fresh &= fresh - 1) {
            const std::size_t x = w * 64 + static_cast<std::size_t>(std::countr_zero(fresh));
            const std::size_t x0 = x > 0 ? x - 1 : 0, x1 = std::min(x + 1, width - 1);
            float sum[4] = {0.0f, 0.0f, 0.0f, 0.0f};
            int neighbours = 0;
            for (std::size_t ny = y0; ny <= y1; ++ny)
              for (std::size_t nx = x0; nx <= x1; ++nx) {
                if (!is_filled(nx, ny)) continue;
                const float* p = &image.pixels[(ny * width + nx) * 4];
                for (int c = 0; c < 4; ++c) sum[c] += p[c];
                ++neighbours;
              }
            float* p = &image.pixels[(y * width + x) * 4];
            for (int c = 0; c < 4; ++c) p[c] = sum[c] / static_cast<float>(neighbours);
            ++local;
          }
        }
      }
      count += local;
    });
    if (count == 0) break;
    total += count;
    filled.swap(next);
  }
  return total;
}

}  // namespace proctex::texture
