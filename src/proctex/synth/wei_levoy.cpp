#include "proctex/synth/wei_levoy.h"

#include <algorithm>
#include <memory>
#include <vector>

#include "proctex/base/hash.h"
#include "proctex/synth/exemplar_edges.h"
#include "proctex/synth/neighbourhood.h"
#include "proctex/synth/pyramid.h"
#include "proctex/synth/search.h"

namespace proctex::synth {
namespace {

// The neighbourhood's shape at one level: the causal square here, the full square at the parent.
struct Shape {
  std::vector<Offset> causal, parent;  // parent empty at the coarsest level
  int dims(int channels) const { return static_cast<int>(causal.size() + parent.size()) * channels; }
};

void gather_neighbourhood(const image::Image& here, const image::Image* coarser, int x, int y, const Shape& shape,
                          Edges edges, float* out) {
  gather(here, x, y, shape.causal, edges, out);
  if (coarser)
    gather(*coarser, x / 2, y / 2, shape.parent, edges,
           out + shape.causal.size() * static_cast<std::size_t>(here.channels));
}

// The exemplar's neighbourhoods at one level, and which pixel each row is. Only pixels whose
// causal square lies inside the exemplar are candidates: a photograph's far edges do not meet.
struct Candidates {
  VectorSet vectors;
  std::vector<Coord> pixels;
};

Candidates exemplar_candidates(const image::Image& here, const image::Image* coarser, const Shape& shape, int radius,
                               Edges edges) {
  Candidates c;
  c.vectors.dims = shape.dims(here.channels);
  if (edges == Edges::wrap) radius = 0;  // a seamless exemplar has no edge to keep away from
  const int x0 = std::min(radius, here.width / 2), x1 = std::max(x0 + 1, here.width - radius);
  const int y0 = std::min(radius, here.height / 2);
  for (int y = y0; y < here.height; ++y)
    for (int x = x0; x < x1; ++x) {
      c.pixels.push_back(Coord{static_cast<std::uint16_t>(x), static_cast<std::uint16_t>(y)});
      c.vectors.data.resize(c.vectors.data.size() + static_cast<std::size_t>(c.vectors.dims));
      gather_neighbourhood(here, coarser, x, y, shape, edges, c.vectors.row(c.pixels.size() - 1));
    }
  return c;
}

// Noise with the exemplar's histogram: each pixel a random exemplar pixel.
CoordMap noise_coords(int width, int height, const image::Image& exemplar, std::uint64_t seed, int level) {
  SplitMix64 rng(mix64(seed ^ (0x5eedull << 20) ^ static_cast<std::uint64_t>(level)));
  CoordMap s(width, height);
  for (Coord& c : s.coords)
    c = Coord{static_cast<std::uint16_t>(rng.below(static_cast<std::uint32_t>(exemplar.width))),
              static_cast<std::uint16_t>(rng.below(static_cast<std::uint32_t>(exemplar.height)))};
  return s;
}

void set_pixel(image::Image& out, int x, int y, const image::Image& exemplar, Coord c) {
  const float* from = &exemplar.pixels[exemplar.index(c.x, c.y, 0)];
  std::copy(from, from + exemplar.channels, &out.pixels[out.index(x, y, 0)]);
}

}  // namespace

CoordMap synthesize_wei_levoy(const image::Image& exemplar, const SynthOptions& options, int levels) {
  const Edges edges = exemplar_edges(exemplar);
  const std::vector<image::Image> pyramid = gaussian_pyramid(exemplar, levels, edges);
  levels = static_cast<int>(pyramid.size());
  const int n = options.neighbourhood > 0 ? options.neighbourhood : 9;
  // The parent square: about half the side, odd, at least 3 (the paper's 9x9 over 5x5).
  const int parent_side = std::max(3, (n / 2) | 1);
  std::vector<int> widths{options.width}, heights{options.height};
  for (int l = 1; l < levels; ++l) {
    widths.push_back((widths.back() + 1) / 2);
    heights.push_back((heights.back() + 1) / 2);
  }
  double total = 0.0, done = 0.0;
  for (int l = 0; l < levels; ++l) total += static_cast<double>(widths[static_cast<std::size_t>(l)]) * heights[static_cast<std::size_t>(l)];

  std::vector<image::Image> output(static_cast<std::size_t>(levels));
  CoordMap coords;
  for (int l = levels - 1; l >= 0; --l) {
    const std::size_t li = static_cast<std::size_t>(l);
    const image::Image& here = pyramid[li];
    const image::Image* coarser = l + 1 < levels ? &pyramid[li + 1] : nullptr;
    const image::Image* output_coarser = l + 1 < levels ? &output[li + 1] : nullptr;
    Shape shape{causal_offsets(n), coarser ? square_offsets(parent_side) : std::vector<Offset>{}};
    const Candidates candidates = exemplar_candidates(here, coarser, shape, n / 2, edges);
    std::unique_ptr<TreeSearch> tree;
    if (options.search == Search::tree) tree = std::make_unique<TreeSearch>(candidates.vectors);

    const int w = widths[li], h = heights[li];
    coords = noise_coords(w, h, here, options.seed, l);
    output[li] = apply_coords(coords, here);
    std::vector<float> query(static_cast<std::size_t>(candidates.vectors.dims));
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        gather_neighbourhood(output[li], output_coarser, x, y, shape, Edges::wrap, query.data());
        const Match m = tree ? tree->nearest(query.data()) : nearest_brute_force(candidates.vectors, query.data());
        const Coord c = candidates.pixels[m.index];
        coords.at(x, y) = c;
        set_pixel(output[li], x, y, here, c);
      }
      done += w;
      if (options.progress) options.progress(done / total);
    }
  }
  return coords;
}

}  // namespace proctex::synth
