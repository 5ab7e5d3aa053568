#include "proctex/synth/neighbourhood.h"

namespace proctex::synth {

std::vector<Offset> square_offsets(int n) {
  const int r = n / 2;
  std::vector<Offset> out;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) out.push_back({dx, dy});
  return out;
}

std::vector<Offset> causal_offsets(int n) {
  const int r = n / 2;
  std::vector<Offset> out;
  for (int dy = -r; dy <= 0; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      if (dy == 0 && dx >= 0) break;
      out.push_back({dx, dy});
    }
  return out;
}

void gather(const image::Image& image, int x, int y, const std::vector<Offset>& offsets, Edges edges, float* out) {
  const int c = image.channels;
  for (const Offset& o : offsets) {
    const int sx = edge_index(x + o.dx, image.width, edges), sy = edge_index(y + o.dy, image.height, edges);
    const float* p = &image.pixels[image.index(sx, sy, 0)];
    for (int k = 0; k < c; ++k) *out++ = p[k];
  }
}

VectorSet all_neighbourhoods(const image::Image& image, const std::vector<Offset>& offsets, Edges edges) {
  VectorSet set;
  set.dims = static_cast<int>(offsets.size()) * image.channels;
  set.data.resize(image.pixel_count() * static_cast<std::size_t>(set.dims));
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      gather(image, x, y, offsets, edges,
             set.row(static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x)));
  return set;
}

}  // namespace proctex::synth
