#include "proctex/texture/detail/uv_raster.h"

#include <algorithm>
#include <cmath>

namespace proctex::texture::detail {

namespace {

std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  const std::int64_t q = a / b;
  return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q;
}

// The first sample index whose centre is >= lo, and one past the last whose centre is <= hi,
// clipped to [0, size).
void sample_span(std::int64_t lo, std::int64_t hi, int size, int& first, int& end) {
  const std::int64_t a = -floor_div(-(lo - kSubSample / 2), kSubSample);  // ceil
  const std::int64_t b = floor_div(hi - kSubSample / 2, kSubSample) + 1;
  first = static_cast<int>(std::clamp<std::int64_t>(a, 0, size));
  end = static_cast<int>(std::clamp<std::int64_t>(b, 0, size));
}

}  // namespace

bool setup_uv_triangle(Vec2f a, Vec2f b, Vec2f c, int width, int height, UvRasterTriangle& out) {
  out = UvRasterTriangle{};
  const Vec2f corners[3] = {a, b, c};
  const double scale_x = static_cast<double>(width) * static_cast<double>(kSubSample);
  const double scale_y = static_cast<double>(height) * static_cast<double>(kSubSample);
  for (int i = 0; i < 3; ++i) {
    // llrint (the current rounding mode, to nearest) compiles to one instruction; llround
    // is a call.
    out.x[i] = std::llrint(static_cast<double>(corners[i][0]) * scale_x);
    out.y[i] = std::llrint((1.0 - static_cast<double>(corners[i][1])) * scale_y);
  }
  const EdgeValue area =
      static_cast<EdgeValue>(out.x[1] - out.x[0]) * (out.y[2] - out.y[0]) -
      static_cast<EdgeValue>(out.y[1] - out.y[0]) * (out.x[2] - out.x[0]);
  if (area == 0) return false;
  if (area < 0) {
    std::swap(out.x[1], out.x[2]);
    std::swap(out.y[1], out.y[2]);
  }
  for (int i = 0; i < 3; ++i) {
    const int j = i == 2 ? 0 : i + 1;
    const std::int64_t dx = out.x[j] - out.x[i], dy = out.y[j] - out.y[i];
    out.bias[i] = (dy > 0 || (dy == 0 && dx > 0)) ? 0 : 1;
  }
  const std::int64_t lo_x = std::min({out.x[0], out.x[1], out.x[2]});
  const std::int64_t hi_x = std::max({out.x[0], out.x[1], out.x[2]});
  const std::int64_t lo_y = std::min({out.y[0], out.y[1], out.y[2]});
  const std::int64_t hi_y = std::max({out.y[0], out.y[1], out.y[2]});
  sample_span(lo_x, hi_x, width, out.x0, out.x1);
  sample_span(lo_y, hi_y, height, out.y0, out.y1);
  // Over the box every edge function is a sum of two products of differences of at most the
  // box's extent (plus a sample, for the step past the last column): below 2^29 each, they stay
  // below 2^60.
  constexpr std::int64_t kNarrow = (std::int64_t{1} << 29) - 2 * kSubSample;
  out.wide = hi_x - lo_x > kNarrow || hi_y - lo_y > kNarrow;
  return out.x0 < out.x1 && out.y0 < out.y1;
}

}  // namespace proctex::texture::detail
