#include "proctex/synth/appearance.h"

#include <algorithm>
#include <cstdlib>

#include "proctex/base/parallel.h"
#include "proctex/synth/neighbourhood.h"
#include "proctex/synth/search.h"

namespace proctex::synth {
namespace {

// Fills matches from taps, then the k-coherence sets.
void finish_space(MatchSpace& space, Edges edges, int k, int threads) {
  const int w = space.width, h = space.height, side = space.side, r = side / 2;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  space.matches.dims = padded_match_dims(side, space.tap_dims);
  space.matches.data.assign(n * static_cast<std::size_t>(space.matches.dims), 0.0f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* out = space.matches.row(static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x));
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          const float* t = space.tap(edge_index(x + dx, w, edges), edge_index(y + dy, h, edges));
          out = std::copy(t, t + space.tap_dims, out);
        }
    }

  space.k = k;
  space.similar = similar_sets(space.matches, w, h, edges, k, threads);
}

}  // namespace

std::vector<std::uint32_t> similar_sets(const VectorSet& matches, int w, int h, Edges edges, int k, int threads) {
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  std::vector<std::uint32_t> similar(n * static_cast<std::size_t>(k));
  if (k == 0) return similar;
  const TreeSearch search(matches, 0.97, 8);
  parallel_for_chunks(n, 1024, threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const int x = static_cast<int>(i % static_cast<std::size_t>(w)), y = static_cast<int>(i / static_cast<std::size_t>(w));
      const auto too_close = [&](std::uint32_t j) {
        const int jx = static_cast<int>(j % static_cast<std::uint32_t>(w)), jy = static_cast<int>(j / static_cast<std::uint32_t>(w));
        int ax = std::abs(jx - x), ay = std::abs(jy - y);
        if (edges == Edges::wrap) {
          ax = std::min(ax, w - ax);
          ay = std::min(ay, h - ay);
        }
        return ax < 2 && ay < 2;
      };
      search.nearest_k(matches.row(i), k, too_close, &similar[i * static_cast<std::size_t>(k)],
                       static_cast<std::uint32_t>(i));
    }
  });
  return similar;
}

MatchSpace appearance_space(const image::Image& exemplar, int neighbourhood, Edges edges, int k, int threads) {
  MatchSpace space;
  space.width = exemplar.width;
  space.height = exemplar.height;
  space.tap_dims = kFeatureDims;
  space.side = 3;
  const VectorSet colours = all_neighbourhoods(exemplar, square_offsets(neighbourhood), edges);
  const Pca pca = principal_axes(colours);
  const int keep = std::min(kFeatureDims, colours.dims);
  const std::size_t n = exemplar.pixel_count();
  // Fewer values than kFeatureDims (a tiny grey level) leave the rest 0, which matches anything equally.
  space.taps.assign(n * kFeatureDims, 0.0f);
  for (std::size_t i = 0; i < n; ++i) pca.project(colours.row(i), &space.taps[i * kFeatureDims], keep);
  finish_space(space, edges, k, threads);
  return space;
}

MatchSpace colour_space(const image::Image& exemplar, Edges edges, int k, int threads) {
  MatchSpace space;
  space.width = exemplar.width;
  space.height = exemplar.height;
  space.tap_dims = exemplar.channels;
  space.side = kColourSide;
  space.taps = exemplar.pixels;
  finish_space(space, edges, k, threads);
  return space;
}

}  // namespace proctex::synth
