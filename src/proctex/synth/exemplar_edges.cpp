#include "proctex/synth/exemplar_edges.h"

namespace proctex::synth {
namespace {

double squared_difference(const image::Image& e, int x0, int y0, int x1, int y1) {
  double sum = 0.0;
  for (int c = 0; c < e.channels; ++c) {
    const double d = static_cast<double>(e.at(x0, y0, c)) - e.at(x1, y1, c);
    sum += d * d;
  }
  return sum;
}

}  // namespace

Edges exemplar_edges(const image::Image& e) {
  constexpr double kTolerance = 2.0;
  const int w = e.width, h = e.height;
  double inside_x = 0.0, wrap_x = 0.0, inside_y = 0.0, wrap_y = 0.0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x + 1 < w; ++x) inside_x += squared_difference(e, x, y, x + 1, y);
    wrap_x += squared_difference(e, w - 1, y, 0, y);
  }
  for (int x = 0; x < w; ++x) {
    for (int y = 0; y + 1 < h; ++y) inside_y += squared_difference(e, x, y, x, y + 1);
    wrap_y += squared_difference(e, x, h - 1, x, 0);
  }
  inside_x /= static_cast<double>(w - 1);
  inside_y /= static_cast<double>(h - 1);
  const bool wraps = wrap_x <= kTolerance * inside_x && wrap_y <= kTolerance * inside_y;
  return wraps ? Edges::wrap : Edges::mirror;
}

}  // namespace proctex::synth
