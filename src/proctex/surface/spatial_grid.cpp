#include "proctex/surface/spatial_grid.h"

#include <algorithm>
#include <bit>

namespace proctex::surface {

SpatialGrid::SpatialGrid(std::span<const Vec3f> points, float radius)
    : points_(points), inverse_(radius > 0.0f ? 1.0f / radius : 1.0f) {
  // Twice as many buckets as points keeps collisions (unrelated cells sharing a bucket) rare.
  const std::uint64_t buckets = std::bit_ceil(std::max<std::uint64_t>(2 * points.size(), 64));
  mask_ = buckets - 1;
  starts_.assign(buckets + 1, 0);
  std::vector<std::uint32_t> of(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    of[i] = bucket(cell(points[i][0]), cell(points[i][1]), cell(points[i][2]));
    ++starts_[of[i] + 1];
  }
  for (std::size_t b = 0; b < buckets; ++b) starts_[b + 1] += starts_[b];
  order_.resize(points.size());
  std::vector<std::uint32_t> fill(starts_.begin(), starts_.end() - 1);
  cells_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::uint32_t k = fill[of[i]]++;
    order_[k] = static_cast<std::uint32_t>(i);
    cells_[k] = {cell(points[i][0]), cell(points[i][1]), cell(points[i][2])};
  }
}

}  // namespace proctex::surface
