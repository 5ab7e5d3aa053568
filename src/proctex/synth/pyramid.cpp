#include "proctex/synth/pyramid.h"

#include <algorithm>

namespace proctex::synth {
namespace {

constexpr float kBinomial[5] = {1.0f / 16, 4.0f / 16, 6.0f / 16, 4.0f / 16, 1.0f / 16};

}  // namespace

image::Image downsample(const image::Image& image, Edges edges) {
  const int w = image.width, h = image.height, c = image.channels;
  const int cw = (w + 1) / 2, ch = (h + 1) / 2;
  // Separable: blur rows at the kept columns, then columns at the kept rows.
  image::Image rows(cw, h, c);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < cw; ++x)
      for (int k = 0; k < c; ++k) {
        float sum = 0.0f;
        for (int t = -2; t <= 2; ++t) sum += kBinomial[t + 2] * image.at(edge_index(2 * x + t, w, edges), y, k);
        rows.at(x, y, k) = sum;
      }
  image::Image out(cw, ch, c);
  for (int y = 0; y < ch; ++y)
    for (int x = 0; x < cw; ++x)
      for (int k = 0; k < c; ++k) {
        float sum = 0.0f;
        for (int t = -2; t <= 2; ++t) sum += kBinomial[t + 2] * rows.at(x, edge_index(2 * y + t, h, edges), k);
        out.at(x, y, k) = sum;
      }
  return out;
}

image::Image soften(const image::Image& image, Edges edges) {
  const int w = image.width, h = image.height, c = image.channels;
  constexpr float kSide = 1.0f / 6.0f, kMiddle = 4.0f / 6.0f;
  image::Image rows(w, h, c), out(w, h, c);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int k = 0; k < c; ++k)
        rows.at(x, y, k) = kMiddle * image.at(x, y, k) +
                           kSide * (image.at(edge_index(x - 1, w, edges), y, k) + image.at(edge_index(x + 1, w, edges), y, k));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int k = 0; k < c; ++k)
        out.at(x, y, k) = kMiddle * rows.at(x, y, k) +
                          kSide * (rows.at(x, edge_index(y - 1, h, edges), k) + rows.at(x, edge_index(y + 1, h, edges), k));
  return out;
}

std::vector<image::Image> gaussian_pyramid(const image::Image& image, int levels, Edges edges) {
  std::vector<image::Image> pyramid{image};
  while (static_cast<int>(pyramid.size()) < levels && pyramid.back().width > 1 && pyramid.back().height > 1)
    pyramid.push_back(downsample(pyramid.back(), edges));
  return pyramid;
}

}  // namespace proctex::synth
