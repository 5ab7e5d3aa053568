#include "proctex/noise/sampling.h"

#include <algorithm>
#include <cmath>

#include "proctex/base/parallel.h"

namespace proctex::noise {

std::vector<float> sample_slice(const Noise& noise, const Slice& slice, int threads) {
  std::vector<float> out(static_cast<std::size_t>(slice.width) * static_cast<std::size_t>(slice.height));
  sample_slice_into(noise, slice, threads, out.data());
  return out;
}

void sample_slice_into(const Noise& noise, const Slice& slice, int threads, float* out) {
  const std::size_t w = static_cast<std::size_t>(slice.width);
  const std::size_t count = w * static_cast<std::size_t>(slice.height);
  const int dims = noise.dims();
  // Chunk by chunk, each chunk's coordinates made where they are used: full-size coordinate
  // planes would be fresh memory the kernel must zero, twice the output's size or more.
  constexpr std::size_t kChunk = 4096;
  parallel_for_chunks(count, kChunk, threads, [&](std::size_t begin, std::size_t end) {
    float coords[4][kChunk];
    std::size_t j = begin / w, i = begin % w;  // the pixel, advanced rather than divided per point
    for (std::size_t k = begin; k < end; ++k) {
      // Coordinates in double so that a large origin keeps the pixel spacing.
      const double y = slice.origin[1] + (static_cast<double>(slice.height - static_cast<int>(j)) - 0.5) * slice.step;
      coords[0][k - begin] = static_cast<float>(slice.origin[0] + (static_cast<double>(i) + 0.5) * slice.step);
      if (dims > 1) coords[1][k - begin] = static_cast<float>(y);
      if (dims > 2) coords[2][k - begin] = static_cast<float>(slice.origin[2]);
      if (dims > 3) coords[3][k - begin] = static_cast<float>(slice.origin[3]);
      if (++i == w) i = 0, ++j;
    }
    const float* c[4] = {coords[0], coords[1], coords[2], coords[3]};
    noise.evaluate(end - begin, c, out + begin);
  });
}

ValueStats value_stats(const float* values, std::size_t count) {
  ValueStats s;
  if (count == 0) return s;
  double sum = 0, sum2 = 0;
  s.min = s.max = values[0];
  for (std::size_t i = 0; i < count; ++i) {
    const double v = values[i];
    s.min = std::min(s.min, v);
    s.max = std::max(s.max, v);
    sum += v;
  }
  s.mean = sum / static_cast<double>(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double d = values[i] - s.mean;
    sum2 += d * d;
  }
  s.stddev = std::sqrt(sum2 / static_cast<double>(count));
  return s;
}

}  // namespace proctex::noise
