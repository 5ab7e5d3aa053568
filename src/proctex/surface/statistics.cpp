#include "proctex/surface/statistics.h"

#include <algorithm>
#include <cmath>

#include "proctex/surface/spatial_grid.h"

namespace proctex::surface {

double coefficient_of_variation(const std::vector<double>& values) {
  if (values.empty()) return 0.0;
  double sum = 0.0, squares = 0.0;
  for (double v : values) sum += v, squares += v * v;
  const double n = static_cast<double>(values.size()), mean = sum / n;
  return mean > 0.0 ? std::sqrt(std::max(0.0, squares / n - mean * mean)) / mean : 0.0;
}

std::vector<double> nearest_neighbour_distances(const std::vector<Vec3f>& points, float spacing) {
  std::vector<double> nearest(points.size(), -1.0);
  std::vector<std::size_t> pending(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) pending[i] = i;
  // Nearly every point has a neighbour within 2 spacings (a random point misses with
  // probability e^(-4 pi)); the few that do not are looked for again, further out.
  for (const float reach : {2.0f * spacing, 8.0f * spacing}) {
    const SpatialGrid grid(points, reach);
    std::vector<std::size_t> missed;
    for (const std::size_t i : pending) {
      float best = reach * reach;
      bool found = false;
      grid.for_each_near(points[i], reach, [&](std::uint32_t j, float d2) {
        if (j == i || d2 > best) return;
        best = d2;
        found = true;
      });
      if (found) nearest[i] = std::sqrt(static_cast<double>(best));
      else missed.push_back(i);
    }
    pending = std::move(missed);
  }
  std::vector<double> distances;
  distances.reserve(points.size());
  for (const double d : nearest)
    if (d >= 0.0) distances.push_back(d);
  return distances;
}

double nearest_neighbour_cv(const std::vector<Vec3f>& points, float spacing) {
  return coefficient_of_variation(nearest_neighbour_distances(points, spacing));
}

}  // namespace proctex::surface
