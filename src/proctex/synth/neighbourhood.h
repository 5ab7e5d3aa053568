#pragma once
// Pixel neighbourhoods as vectors: the values of every channel at a fixed list of offsets from
// a centre pixel, read under an edge rule.
#include <vector>

#include "proctex/image/image.h"
#include "proctex/synth/pyramid.h"
#include "proctex/synth/vector_set.h"

namespace proctex::synth {

struct Offset {
  int dx = 0, dy = 0;
};

// The n x n square around the centre (n odd), row by row.
std::vector<Offset> square_offsets(int n);

// Its causal half in scanline order (Wei and Levoy's L shape): the rows above the centre, and
// the pixels left of it in its row; the centre itself is not included.
std::vector<Offset> causal_offsets(int n);

// The values at (x, y) + each offset, channel by channel: offsets.size() * channels floats.
void gather(const image::Image& image, int x, int y, const std::vector<Offset>& offsets, Edges edges, float* out);

// One vector per pixel, row-major (index y * width + x).
VectorSet all_neighbourhoods(const image::Image& image, const std::vector<Offset>& offsets, Edges edges);

}  // namespace proctex::synth
