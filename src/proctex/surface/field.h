#pragma once
// Values given at the cells of a surface, read at any point of it (Turk 1991): a weighted sum of
// the nearby cells' values with a smooth cubic weight, w(d) = 1 - 3 (d/R)^2 + 2 (d/R)^3 for
// d < R = 2 cell spacings, normalised by the sum of the weights, so the pattern shows smooth,
// without the cells' facets. Cells whose normal faces away from the point's (the other side of
// a thin part) are left out.
#include <cstddef>
#include <string>
#include <vector>

#include "proctex/base/vec.h"
#include "proctex/surface/spatial_grid.h"

namespace proctex::surface {

class CellSamples {
 public:
  // Cell positions, normals (may be empty: no facing test), the named values (each one per
  // cell) and the cell spacing.
  CellSamples(std::vector<Vec3f> positions, std::vector<Vec3f> normals, std::vector<std::string> names,
              std::vector<std::vector<float>> values, float spacing);
  CellSamples(const CellSamples&) = delete;
  CellSamples& operator=(const CellSamples&) = delete;

  std::size_t size() const { return positions_.size(); }
  float spacing() const { return spacing_; }
  const std::vector<std::string>& names() const { return names_; }
  // The index of a named value, or -1.
  int find(const std::string& name) const;

  // Writes the smooth value of field `field` at each point (p[c][i], n[c][i]; n may be null).
  // A point with no cell within reach gets the nearest cell's value within twice the reach, or 0.
  void sample(int field, std::size_t count, const float* const p[3], const float* const n[3],
              float* out) const;
  float sample(int field, const Vec3f& p, const Vec3f* n = nullptr) const;
  // The index of the nearest cell facing the same way (Voronoi cells, for pictures), or -1.
  long nearest(const Vec3f& p, const Vec3f* n = nullptr) const;

 private:
  std::vector<Vec3f> positions_, normals_;
  std::vector<std::string> names_;
  std::vector<std::vector<float>> values_;
  float spacing_ = 0.0f, reach_ = 0.0f;
  SpatialGrid grid_;
};

}  // namespace proctex::surface
