#pragma once
// Relaxation of random points by repulsion (Turk 1991, "Relaxation"): each pass, every point
// gathers the points within the repulsion radius r = 2 sqrt(A / n) (A the surface area, n the
// points), maps them onto the plane of its own triangle, and sums their repulsive forces; then
// every point walks along the surface by its force (walk.h). Forces are all computed from the
// positions before the pass, so the result does not depend on the order or the thread count.
#include <cstddef>
#include <functional>
#include <vector>

#include "proctex/surface/sampling.h"
#include "proctex/surface/surface_mesh.h"

namespace proctex::surface {

// 2 sqrt(A / n).
float repulsion_radius(const SurfaceMesh& mesh, std::size_t points);

struct RelaxOptions {
  // Passes to make; negative: until the largest move is below 1% of r, at most 100.
  int iterations = -1;
  // The first `fixed` points repel but do not move (a coarser level of a point hierarchy).
  std::size_t fixed = 0;
  int threads = 0;
  std::function<void(int pass, float largest_move)> on_pass;
};

struct RelaxReport {
  int passes = 0;
  float radius = 0.0f;        // r
  float largest_move = 0.0f;  // in the last pass
  double seconds = 0.0;
};

RelaxReport relax(const SurfaceMesh& mesh, std::vector<SurfacePoint>& points,
                  const RelaxOptions& options = {});

}  // namespace proctex::surface
