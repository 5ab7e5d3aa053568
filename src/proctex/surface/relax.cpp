#include "proctex/surface/relax.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "proctex/base/error.h"
#include "proctex/base/parallel.h"
#include "proctex/surface/spatial_grid.h"
#include "proctex/surface/walk.h"

namespace proctex::surface {
namespace {

// A point moves by kStep r times its summed force. A force falls linearly from 1 at distance 0
// to 0 at r. Measured on 20k and 100k points on a sphere: 0.25 oscillates (the largest move
// stays near 0.2 r for 100 passes); 0.15 settles below 1% of r in about 65 passes with
// nearest-neighbour distances varying by 4.2% and cell areas by 5.4%; 0.1 settles sooner (50
// passes) but less evenly (4.7%, 6.2%).
constexpr float kStep = 0.15f;
// No point moves more than this fraction of r in one pass (two points born almost on top of
// each other would otherwise fly apart).
constexpr float kMaxMove = 0.5f;

}  // namespace

float repulsion_radius(const SurfaceMesh& mesh, std::size_t points) {
  return static_cast<float>(2.0 * std::sqrt(mesh.area / static_cast<double>(std::max<std::size_t>(points, 1))));
}

RelaxReport relax(const SurfaceMesh& mesh, std::vector<SurfacePoint>& points,
                  const RelaxOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  RelaxReport report;
  report.radius = repulsion_radius(mesh, points.size());
  const float r = report.radius;
  const bool until_settled = options.iterations < 0;
  const int passes = until_settled ? 100 : options.iterations;
  std::vector<Vec3f> positions(points.size()), normals(points.size()), moves(points.size());
  for (int pass = 0; pass < passes; ++pass) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      positions[i] = points[i].position;
      normals[i] = mesh.normal_at(points[i].triangle, positions[i]);
    }
    const SpatialGrid grid(positions, r);
    parallel_for_chunks(points.size(), 1024, options.threads, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        if (i < options.fixed) {
          moves[i] = Vec3f{};
          continue;
        }
        // The smooth normal's tangent plane: it turns gradually as a point crosses edges, where
        // the triangle's own plane would jump, and points would jitter from pass to pass.
        const Vec3f p = positions[i];
        const Vec3f n = normals[i];
        Vec3f force{};
        grid.for_each_near(p, r, [&](std::uint32_t j, float d2) {
          if (j == i || d2 == 0.0f) return;
          // A point on a surface facing the other way is across a thin part, not beside p.
          if (dot(normals[j], n) < 0.0f) return;
          const Vec3f d = p - positions[j];
          const float dist = std::sqrt(d2);
          const Vec3f in_plane = d - n * dot(d, n);
          force = force + in_plane * ((1.0f - dist / r) / dist);
        });
        Vec3f move = force * (kStep * r);
        const float len = length(move);
        if (len > kMaxMove * r) move = move * (kMaxMove * r / len);
        moves[i] = move;
      }
    });
    parallel_for_chunks(points.size(), 1024, options.threads, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        if (moves[i] == Vec3f{}) continue;
        points[i] = walk(mesh, points[i], moves[i]);
        // The move made, not the one asked for: a point pushed against a rim stays there.
        moves[i] = points[i].position - positions[i];
      }
    });
    float largest = 0.0f;
    for (const Vec3f& m : moves) largest = std::max(largest, dot(m, m));
    largest = std::sqrt(largest);
    report.passes = pass + 1;
    report.largest_move = largest;
    if (options.on_pass) options.on_pass(pass + 1, largest);
    if (until_settled && largest < 0.01f * r) break;
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace proctex::surface
