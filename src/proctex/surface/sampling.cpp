#include "proctex/surface/sampling.h"

#include <algorithm>
#include <cmath>

#include "proctex/base/hash.h"
#include "proctex/base/parallel.h"

namespace proctex::surface {

std::vector<SurfacePoint> random_points(const SurfaceMesh& mesh, std::size_t count,
                                        std::uint64_t seed, int threads) {
  std::vector<double> partial(mesh.triangles.size());
  double sum = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) partial[t] = sum += mesh.areas[t];
  std::vector<SurfacePoint> points(count);
  parallel_for_chunks(count, 4096, threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      SplitMix64 random(mix64(seed * 0x9e3779b97f4a7c15ull + i));
      const double pick = (static_cast<double>(random.next() >> 11) * 0x1p-53) * sum;
      // The first triangle whose partial sum exceeds the pick; zero-area triangles never are.
      auto it = std::upper_bound(partial.begin(), partial.end(), pick);
      if (it == partial.end()) --it;
      std::size_t t = static_cast<std::size_t>(it - partial.begin());
      while (mesh.areas[t] == 0.0f && t > 0) --t;  // only when pick rounds onto a boundary
      // Uniform in the triangle: sqrt of the first number makes the density flat.
      const float r1 = std::sqrt(random.uniform()), r2 = random.uniform();
      const float wa = 1.0f - r1, wb = r1 * (1.0f - r2), wc = r1 * r2;
      const auto tri = static_cast<std::uint32_t>(t);
      points[i].triangle = tri;
      points[i].position = mesh.corner(tri, 0) * wa + mesh.corner(tri, 1) * wb + mesh.corner(tri, 2) * wc;
    }
  });
  return points;
}

}  // namespace proctex::surface

namespace proctex::surface {
namespace {

std::uint64_t spread_bits(std::uint64_t x) {  // 21 bits to every third of 63
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffull;
  x = (x | x << 16) & 0x1f0000ff0000ffull;
  x = (x | x << 8) & 0x100f00f00f00f00full;
  x = (x | x << 4) & 0x10c30c30c30c30c3ull;
  x = (x | x << 2) & 0x1249249249249249ull;
  return x;
}

}  // namespace

void sort_spatially(std::vector<SurfacePoint>& points) {
  if (points.empty()) return;
  Vec3f lo = points[0].position, hi = lo;
  for (const SurfacePoint& p : points)
    for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], p.position[c]), hi[c] = std::max(hi[c], p.position[c]);
  float extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-30f});
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::uint64_t key = 0;
    for (int c = 0; c < 3; ++c) {
      const float unit = (points[i].position[c] - lo[c]) / extent;
      key |= spread_bits(static_cast<std::uint64_t>(std::clamp(unit, 0.0f, 1.0f) * 2097151.0f)) << c;
    }
    keys[i] = {key, static_cast<std::uint32_t>(i)};
  }
  std::sort(keys.begin(), keys.end());
  std::vector<SurfacePoint> sorted(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) sorted[i] = points[keys[i].second];
  points = std::move(sorted);
}

}  // namespace proctex::surface
