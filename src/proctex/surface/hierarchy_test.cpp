// The point hierarchy (Turk 2001): nested levels, each about 4x the one above, each evenly spread.
#include "proctex/surface/hierarchy.h"

#include <gtest/gtest.h>

#include "proctex/base/error.h"
#include "proctex/surface/statistics.h"
#include "proctex/surface/surface_test_util.h"

namespace proctex::surface {
namespace {

std::vector<Vec3f> positions(const std::vector<SurfacePoint>& points, std::size_t n) {
  std::vector<Vec3f> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(points[i].position);
  return out;
}

TEST(Hierarchy, LevelsAreNestedAndGrowFourfold) {
  const SurfaceMesh s = prepare_surface(testing::uv_sphere(24, 48), "sphere");
  HierarchyOptions options;
  options.finest = 4000;
  options.levels = 3;
  const PointHierarchy h = build_hierarchy(s, options);
  ASSERT_EQ(h.level_count(), 3);
  EXPECT_EQ(h.counts, (std::vector<std::size_t>{4000, 1000, 250}));
  ASSERT_EQ(h.points.size(), 4000u);
  for (int l = 0; l < 3; ++l) {
    const CellGraph& g = h.levels[static_cast<std::size_t>(l)];
    ASSERT_EQ(g.size(), h.counts[static_cast<std::size_t>(l)]);
    // Every point of a level is the same point, at the same index, on every finer level.
    for (std::size_t i = 0; i < g.size(); ++i) {
      ASSERT_EQ(g.sites[i].position, h.points[i].position) << "level " << l << " point " << i;
      ASSERT_EQ(g.sites[i].triangle, h.points[i].triangle);
    }
    // Each level is evenly spread: its nearest-neighbour distances vary far less than random points'.
    const double cv = nearest_neighbour_cv(positions(h.points, g.size()), g.spacing);
    const double random_cv = nearest_neighbour_cv(positions(random_points(s, g.size(), 99), g.size()), g.spacing);
    EXPECT_LT(cv, 0.2) << "level " << l;
    EXPECT_LT(cv, 0.5 * random_cv) << "level " << l;
    // Cell areas sum to the surface area on each level.
    double area = 0.0;
    for (float a : g.areas) area += a;
    EXPECT_NEAR(area, g.surface_area, 0.01 * g.surface_area) << "level " << l;
  }
}

TEST(Hierarchy, TheSameForAnyThreadCount) {
  const SurfaceMesh s = prepare_surface(testing::torus(48, 24, 1.0f, 0.35f), "torus");
  HierarchyOptions options;
  options.finest = 1600;
  options.levels = 2;
  options.threads = 1;
  const PointHierarchy one = build_hierarchy(s, options);
  options.threads = 2;
  const PointHierarchy two = build_hierarchy(s, options);
  for (std::size_t i = 0; i < one.points.size(); ++i) ASSERT_EQ(one.points[i].position, two.points[i].position);
}

TEST(Hierarchy, TooFewPointsForTheLevelsIsAClearError) {
  const SurfaceMesh s = prepare_surface(testing::uv_sphere(8, 16), "sphere");
  HierarchyOptions options;
  options.finest = 500;
  options.levels = 4;
  try {
    build_hierarchy(s, options);
    FAIL() << "no error";
  } catch (const UserError& e) {
    EXPECT_STREQ(e.what(),
                 "--vertices 500 over 4 levels leaves 7 points on the coarsest level; it needs at least 16 (more "
                 "vertices or fewer levels)");
  }
}

}  // namespace
}  // namespace proctex::surface
