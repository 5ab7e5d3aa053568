#include "proctex/synth/appearance.h"

#include <algorithm>
#include <cstdlib>

#include "proctex/base/parallel.h"
#include "proctex/synth/neighbourhood.h"
#include "proctex/synth/search.h"

namespace proctex::synth {

AppearanceLevel appearance_level(const image::Image& exemplar, int neighbourhood, Edges edges, int k, int threads) {
  AppearanceLevel level;
  level.width = exemplar.width;
  level.height = exemplar.height;
  const VectorSet colours = all_neighbourhoods(exemplar, square_offsets(neighbourhood), edges);
  const Pca pca = principal_axes(colours);
  const int keep = std::min(kFeatureDims, colours.dims);
  const std::size_t n = exemplar.pixel_count();
  level.features.assign(n * kFeatureDims, 0.0f);
  // Fewer channels than kFeatureDims (a grey 1x1 level) leave the rest 0, which matches anything equally.
  for (std::size_t i = 0; i < n; ++i) pca.project(colours.row(i), &level.features[i * kFeatureDims], keep);

  level.matches.dims = kMatchDims;
  level.matches.data.resize(n * kMatchDims);
  for (int y = 0; y < level.height; ++y)
    for (int x = 0; x < level.width; ++x) {
      float* out = level.matches.row(static_cast<std::size_t>(y) * static_cast<std::size_t>(level.width) +
                                     static_cast<std::size_t>(x));
      for (const Offset& o : square_offsets(3)) {
        const float* f = level.feature(edge_index(x + o.dx, level.width, edges),
                                       edge_index(y + o.dy, level.height, edges));
        out = std::copy(f, f + kFeatureDims, out);
      }
    }

  level.k = k;
  level.similar.resize(n * static_cast<std::size_t>(k));
  const TreeSearch search(level.matches, 0.97, 8);
  const int w = level.width;
  parallel_for_chunks(n, 1024, threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const int x = static_cast<int>(i % static_cast<std::size_t>(w)), y = static_cast<int>(i / static_cast<std::size_t>(w));
      const auto too_close = [&](std::uint32_t j) {
        const int jx = static_cast<int>(j % static_cast<std::uint32_t>(w)), jy = static_cast<int>(j / static_cast<std::uint32_t>(w));
        int ax = std::abs(jx - x), ay = std::abs(jy - y);
        if (edges == Edges::wrap) {
          ax = std::min(ax, w - ax);
          ay = std::min(ay, level.height - ay);
        }
        return ax < 2 && ay < 2;
      };
      search.nearest_k(level.matches.row(i), k, too_close, &level.similar[i * static_cast<std::size_t>(k)],
                       static_cast<std::uint32_t>(i));
    }
  });
  return level;
}

}  // namespace proctex::synth
