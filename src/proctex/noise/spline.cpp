#include "proctex/noise/spline.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "proctex/base/error.h"

namespace proctex::noise {
namespace {

void require_knots(std::size_t n) {
  if (n < 4) {
    throw UserError("spline needs at least 4 knots, got " + std::to_string(n));
  }
}

// The span containing x and the position within it.
struct Span {
  std::size_t first;
  float t;
};

Span locate(float x, std::size_t knots) {
  const std::size_t spans = knots - 3;
  // NaN takes the start of the curve (std::clamp would pass it on, and NaN has no span).
  const float c = x >= 0.0f ? std::min(x, 1.0f) : 0.0f;
  const float u = c * static_cast<float>(spans);
  std::size_t span = static_cast<std::size_t>(u);
  span = std::min(span, spans - 1);
  return {span, u - static_cast<float>(span)};
}

// Catmull-Rom basis: the cubic through k1 (t = 0) and k2 (t = 1) with tangents (k2 - k0) / 2
// and (k3 - k1) / 2.
float catmull_rom(float t, float k0, float k1, float k2, float k3) {
  const float c3 = -0.5f * k0 + 1.5f * k1 - 1.5f * k2 + 0.5f * k3;
  const float c2 = k0 - 2.5f * k1 + 2.0f * k2 - 0.5f * k3;
  const float c1 = -0.5f * k0 + 0.5f * k2;
  return ((c3 * t + c2) * t + c1) * t + k1;
}

}  // namespace

float spline(float x, std::span<const float> knots) {
  require_knots(knots.size());
  const Span s = locate(x, knots.size());
  return catmull_rom(s.t, knots[s.first], knots[s.first + 1], knots[s.first + 2],
                     knots[s.first + 3]);
}

Colour spline(float x, std::span<const Colour> knots) {
  require_knots(knots.size());
  const Span s = locate(x, knots.size());
  Colour c;
  for (std::size_t ch = 0; ch < 3; ++ch) {
    c[ch] = catmull_rom(s.t, knots[s.first][ch], knots[s.first + 1][ch], knots[s.first + 2][ch],
                        knots[s.first + 3][ch]);
  }
  return c;
}

void spline(const float* x, std::size_t count, std::span<const float> knots, float* out) {
  require_knots(knots.size());
  for (std::size_t i = 0; i < count; ++i) out[i] = spline(x[i], knots);
}

void spline(const float* x, std::size_t count, std::span<const Colour> knots, float* r, float* g,
            float* b) {
  require_knots(knots.size());
  for (std::size_t i = 0; i < count; ++i) {
    const Colour c = spline(x[i], knots);
    r[i] = c[0];
    g[i] = c[1];
    b[i] = c[2];
  }
}

}  // namespace proctex::noise
