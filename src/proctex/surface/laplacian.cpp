#include "proctex/surface/laplacian.h"

#include <algorithm>
#include <cmath>

#include "proctex/base/error.h"

namespace proctex::surface {

LaplacianKind parse_laplacian(const std::string& name) {
  if (name == "turk") return LaplacianKind::Turk;
  if (name == "fv") return LaplacianKind::FiniteVolume;
  throw UserError("--laplacian " + name + ": unknown Laplacian (use turk or fv)");
}

double finite_volume_area(const CellGraph& graph, std::size_t i) {
  // A cell squeezed against a rim or a cut edge can be tiny, and its weights (over its area)
  // huge, which would force tiny time steps; no cell counts as smaller than a fifth of the mean.
  const double smallest = 0.2 * graph.surface_area / static_cast<double>(std::max<std::size_t>(graph.size(), 1));
  return std::max(static_cast<double>(graph.areas[i]), smallest);
}

std::vector<float> laplacian_weights(const CellGraph& graph, LaplacianKind kind, float h) {
  const std::size_t n = graph.size();
  std::vector<float> w(graph.neighbours.size(), 0.0f);
  if (kind == LaplacianKind::Turk) {
    std::vector<double> perimeter(n, 0.0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) perimeter[i] += graph.edge_lengths[k];
    const double scale = 2.0 * std::sqrt(3.0) / (static_cast<double>(h) * h);
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
        const double mean = 0.5 * (perimeter[i] + perimeter[graph.neighbours[k]]);
        w[k] = static_cast<float>(scale * graph.edge_lengths[k] / mean);
      }
    return w;
  }
  // Lengths scaled so the mean cell's area is h^2: l / d is unchanged, areas scale by k^2.
  const double k = static_cast<double>(h) / graph.spacing;
  for (std::size_t i = 0; i < n; ++i) {
    const double area = finite_volume_area(graph, i) * k * k;
    for (std::uint32_t e = graph.offsets[i]; e < graph.offsets[i + 1]; ++e)
      if (graph.distances[e] > 0.0f && area > 0.0)
        w[e] = static_cast<float>(graph.edge_lengths[e] / graph.distances[e] / area);
  }
  return w;
}

}  // namespace proctex::surface
