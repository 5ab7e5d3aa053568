// The sweep distance grows along the direction field.
#include "proctex/surface/sweep.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "proctex/surface/direction_field.h"
#include "proctex/surface/surface_test_util.h"

namespace proctex::surface {
namespace {

// The share of neighbour pairs clearly along the field (the step has at least half the spacing
// along it) whose sweep distance grows in that direction.
double share_increasing(const CellGraph& cells, const std::vector<Vec3f>& field, const std::vector<float>& s) {
  std::size_t along = 0, increasing = 0;
  for (std::size_t i = 0; i < cells.size(); ++i)
    for (std::uint32_t k = cells.offsets[i]; k < cells.offsets[i + 1]; ++k) {
      const std::uint32_t j = cells.neighbours[k];
      if (dot(cells.sites[j].position - cells.sites[i].position, field[i]) < 0.5f * cells.spacing) continue;
      ++along;
      if (s[j] > s[i]) ++increasing;
    }
  return static_cast<double>(increasing) / static_cast<double>(along);
}

TEST(Sweep, TheSweepDistanceIncreasesAlongTheField) {
  struct Case {
    const char* name;
    SurfaceMesh mesh;
    Vec3f axis;
  };
  const Case cases[] = {{"sheet", prepare_surface(testing::sheet(40, 2.0f, 0.0f, true), "sheet"), {1, 0.3f, 0}},
                        {"sphere", prepare_surface(testing::uv_sphere(24, 48), "sphere"), {0, 1, 0}}};
  for (const Case& c : cases) {
    HierarchyOptions options;
    options.finest = 3200;
    options.levels = 3;
    const PointHierarchy h = build_hierarchy(c.mesh, options);
    std::vector<Vec3f> guide(h.points.size(), c.axis);
    const auto field = hierarchy_directions(h, {}, guide);
    const auto s = sweep_distances(h, field);
    for (int l = 0; l < 3; ++l) {
      const double share = share_increasing(h.levels[static_cast<std::size_t>(l)], field[static_cast<std::size_t>(l)],
                                            s[static_cast<std::size_t>(l)]);
      std::printf("%s level %d: %.3f of steps along the field increase the sweep distance\n", c.name, l, share);
      EXPECT_GT(share, 0.97) << c.name << " level " << l;
    }
  }
}

}  // namespace
}  // namespace proctex::surface
