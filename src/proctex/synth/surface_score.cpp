#include "proctex/synth/surface_score.h"

#include <algorithm>
#include <cmath>

#include "proctex/base/parallel.h"
#include "proctex/surface/retile.h"
#include "proctex/synth/neighbourhood.h"
#include "proctex/synth/score.h"
#include "proctex/synth/search.h"
#include "proctex/synth/surface_neighbourhood.h"

namespace proctex::synth {

SurfaceScore score_on_surface(const image::Image& exemplar, const surface::CellGraph& cells,
                              const std::vector<Vec3f>& field, const std::vector<float>& colours,
                              const std::vector<char>* include, std::size_t max_samples, int threads) {
  constexpr int kSide = 7;  // the image score's default N
  ScoreOptions self;
  self.neighbourhood = kSide;
  self.threads = threads;
  const double normaliser = score_synthesis(exemplar, exemplar, self).exemplar_distance;

  // Exemplar neighbourhoods whose square lies inside (as the image score takes them).
  const int r = kSide / 2, c = exemplar.channels;
  VectorSet set;
  set.dims = kSide * kSide * c;
  for (int y = r; y < exemplar.height - r; ++y)
    for (int x = r; x < exemplar.width - r; ++x) {
      set.data.resize(set.data.size() + static_cast<std::size_t>(set.dims));
      gather(exemplar, x, y, square_offsets(kSide), Edges::mirror, set.row(set.size() - 1));
    }
  const ExactSearch search(set);

  std::vector<Vec3f> positions(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) positions[i] = cells.sites[i].position;
  const LevelMesh mesh = level_mesh(std::move(positions), cells.normals, surface::retile_triangles(cells));
  std::vector<std::uint32_t> points;
  for (std::uint32_t v = 0; v < cells.size(); ++v)
    if (!include || (*include)[v]) points.push_back(v);
  const std::size_t step = std::max<std::size_t>(1, points.size() / std::max<std::size_t>(1, max_samples));
  const std::size_t count = (points.size() + step - 1) / step;
  std::vector<double> distance(count, -1.0);
  parallel_for_chunks(count, 64, threads, [&](std::size_t begin, std::size_t end) {
    FlattenScratch scratch;
    std::vector<float> values(static_cast<std::size_t>(set.dims));
    std::vector<std::uint8_t> known(kSide * kSide);
    for (std::size_t s = begin; s < end; ++s) {
      const std::uint32_t v = points[s * step];
      flatten(mesh, FlatFrame{v, field[v], cells.spacing, kSide}, colours.data(), c, nullptr, values.data(), known.data(),
              scratch);
      if (std::find(known.begin(), known.end(), std::uint8_t{0}) != known.end()) continue;
      distance[s] = std::sqrt(search.nearest(values.data()).distance2 / static_cast<float>(set.dims));
    }
  });
  SurfaceScore score;
  double sum = 0.0;
  for (double d : distance)
    if (d >= 0.0) sum += d, ++score.samples;
  score.coherence_mean = score.samples ? sum / static_cast<double>(score.samples) / normaliser : 0.0;
  image::Image measured(static_cast<int>(std::max<std::size_t>(points.size(), 1)), 1, c);
  for (std::size_t s = 0; s < points.size(); ++s)
    std::copy_n(colours.data() + static_cast<std::size_t>(points[s]) * static_cast<std::size_t>(c), c,
                measured.pixels.data() + s * static_cast<std::size_t>(c));
  score.histogram_distance = points.empty() ? 0.0 : histogram_distance(exemplar, measured);
  return score;
}

}  // namespace proctex::synth
