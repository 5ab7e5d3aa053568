#pragma once
// Random points on a surface, spread by area (Turk 1991, "Relaxation of Random Points"): a point
// lands in a triangle with probability proportional to the triangle's area (a table of partial
// sums), and uniformly inside it.
#include <cstdint>
#include <vector>

#include "proctex/base/vec.h"
#include "proctex/surface/surface_mesh.h"

namespace proctex::surface {

// A point on the surface and the triangle it lies in.
struct SurfacePoint {
  Vec3f position;
  std::uint32_t triangle = kNone;
};

// `count` points; the same for the same seed (point i depends only on the seed and i, so the set
// does not depend on the thread count). Degenerate triangles get none.
std::vector<SurfacePoint> random_points(const SurfaceMesh& mesh, std::size_t count,
                                        std::uint64_t seed, int threads = 0);

}  // namespace proctex::surface

namespace proctex::surface {

// Reorders points along a Morton (Z-order) curve of their positions, so that points near each
// other on the surface are mostly near each other in memory (cells and diffusion then read
// their neighbours from cache).
void sort_spatially(std::vector<SurfacePoint>& points);

}  // namespace proctex::surface
