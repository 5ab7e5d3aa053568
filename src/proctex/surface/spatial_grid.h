#pragma once
// A spatial index for radius queries over points in 3D: a hashed uniform grid whose cells are
// as wide as the query radius, so a query looks at 27 cells and building is a counting sort.
// Building and querying are O(n) for points spread over a surface.
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "proctex/base/vec.h"

namespace proctex::surface {

class SpatialGrid {
 public:
  SpatialGrid() = default;
  // Indexes `points` (kept by reference: they must outlive the grid) for queries of radius up to
  // `radius`.
  SpatialGrid(std::span<const Vec3f> points, float radius);

  // Calls visit(index, squared_distance) for every point within `radius` (<= the grid's) of p.
  template <class Visit>
  void for_each_near(const Vec3f& p, float radius, Visit&& visit) const {
    const float r2 = radius * radius;
    const int cx = cell(p[0]), cy = cell(p[1]), cz = cell(p[2]);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const std::uint32_t b = bucket(cx + dx, cy + dy, cz + dz);
          const int wx = cx + dx, wy = cy + dy, wz = cz + dz;
          for (std::uint32_t k = starts_[b]; k < starts_[b + 1]; ++k) {
            // Two of the 27 cells may share a bucket; a point is visited from its own cell only.
            // (Compared by hand: std::array's operator== is a call to memcmp.)
            const std::array<int, 3>& at = cells_[k];
            if (at[0] != wx || at[1] != wy || at[2] != wz) continue;
            const std::uint32_t i = order_[k];
            const Vec3f d = points_[i] - p;
            const float d2 = dot(d, d);
            if (d2 <= r2) visit(i, d2);
          }
        }
  }

 private:
  int cell(float x) const { return static_cast<int>(std::floor(x * inverse_)); }
  std::uint32_t bucket(int x, int y, int z) const {
    std::uint64_t h = static_cast<std::uint32_t>(x) * 0x9e3779b1ull ^
                      static_cast<std::uint32_t>(y) * 0x85ebca77ull ^
                      static_cast<std::uint32_t>(z) * 0xc2b2ae3dull;
    h ^= h >> 17;
    return static_cast<std::uint32_t>(h & mask_);
  }

  std::span<const Vec3f> points_;
  float inverse_ = 1.0f;
  std::uint64_t mask_ = 0;
  std::vector<std::uint32_t> starts_{0, 0};  // bucket b: order_[starts_[b] .. starts_[b + 1])
  std::vector<std::uint32_t> order_;
  std::vector<std::array<int, 3>> cells_;  // the grid cell of order_[k]
};

}  // namespace proctex::surface
