#pragma once
// Helpers shared by the surface tests: the pipeline up to cells, and statistics.
#include <cmath>
#include <limits>
#include <vector>

#include "proctex/surface/cells.h"
#include "proctex/surface/relax.h"
#include "proctex/surface/sampling.h"
#include "proctex/surface/statistics.h"
#include "proctex/surface/test_meshes.h"

namespace proctex::surface::testing {

// Coefficient of variation (standard deviation over mean).
inline double variation(const std::vector<double>& v) { return coefficient_of_variation(v); }

// Each point's distance to its nearest other point (within 2, then 8 times `reach` / 2).
inline std::vector<double> nearest_distances(const std::vector<SurfacePoint>& points, float reach) {
  std::vector<Vec3f> p(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) p[i] = points[i].position;
  return nearest_neighbour_distances(p, 0.5f * reach);
}

// Relaxed cells of n points on a mesh.
inline CellGraph relaxed_cells(const SurfaceMesh& mesh, std::size_t n, std::uint64_t seed = 1) {
  std::vector<SurfacePoint> points = random_points(mesh, n, seed);
  relax(mesh, points);
  sort_spatially(points);
  return build_cells(mesh, std::move(points));
}

}  // namespace proctex::surface::testing
