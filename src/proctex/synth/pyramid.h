#pragma once
// Gaussian image pyramids (Burt and Adelson 1983): each coarser level is the finer one blurred by
// the 5-tap binomial filter [1 4 6 4 1] / 16 and kept at every other pixel. Level 0 is the image
// itself; level l is about 2^-l of its size. Edges either wrap (a toroidal output, a tileable
// exemplar) or mirror (a photograph, whose far edges do not meet).
#include <vector>

#include "proctex/image/image.h"

namespace proctex::synth {

enum class Edges { wrap, mirror };

// The image one level coarser: ceil(w / 2) x ceil(h / 2).
image::Image downsample(const image::Image& image, Edges edges);

// The image blurred by the 3-tap filter [1 4 1] / 6 in x and in y (same size): what a value
// interpolated between irregular points about one pixel apart looks like next to the pixels
// themselves (the cubic B-spline at the integers, the mean blur of linear interpolation). The
// surface method matches its flattened neighbourhoods against the exemplar softened so.
image::Image soften(const image::Image& image, Edges edges);

// Levels 0 (the image) to levels - 1; stops early once a level is 1 pixel in either direction.
std::vector<image::Image> gaussian_pyramid(const image::Image& image, int levels, Edges edges);

// The index of x in [0, n) under the edge rule: wrap is x mod n; mirror reflects about the
// edge pixels (-1 -> 1, n -> n - 2).
inline int edge_index(int x, int n, Edges edges) {
  if (x >= 0 && x < n) return x;
  if (n == 1) return 0;
  if (edges == Edges::wrap) {
    x %= n;
    return x < 0 ? x + n : x;
  }
  const int period = 2 * n - 2;
  x %= period;
  if (x < 0) x += period;
  return x < n ? x : period - x;
}

}  // namespace proctex::synth
