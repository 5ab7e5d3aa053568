#pragma once
// Helpers shared by the surface tests: the pipeline up to cells, and statistics.
#include <cmath>
#include <limits>
#include <vector>

#include "proctex/surface/cells.h"
#include "proctex/surface/relax.h"
#include "proctex/surface/sampling.h"
#include "proctex/surface/spatial_grid.h"
#include "proctex/surface/test_meshes.h"

namespace proctex::surface::testing {

// Coefficient of variation (standard deviation over mean).
inline double variation(const std::vector<double>& v) {
  double mean = 0.0, sq = 0.0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  for (double x : v) sq += (x - mean) * (x - mean);
  return std::sqrt(sq / static_cast<double>(v.size())) / mean;
}

// Each point's distance to its nearest other point.
inline std::vector<double> nearest_distances(const std::vector<SurfacePoint>& points, float reach) {
  std::vector<Vec3f> p(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) p[i] = points[i].position;
  const SpatialGrid grid(p, reach);
  std::vector<double> out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    float best = std::numeric_limits<float>::infinity();
    grid.for_each_near(p[i], reach, [&](std::uint32_t j, float d2) {
      if (j != i) best = std::min(best, d2);
    });
    if (std::isfinite(best)) out.push_back(std::sqrt(static_cast<double>(best)));
  }
  return out;
}

// Relaxed cells of n points on a mesh.
inline CellGraph relaxed_cells(const SurfaceMesh& mesh, std::size_t n, std::uint64_t seed = 1) {
  std::vector<SurfacePoint> points = random_points(mesh, n, seed);
  relax(mesh, points);
  sort_spatially(points);
  return build_cells(mesh, std::move(points));
}

}  // namespace proctex::surface::testing
