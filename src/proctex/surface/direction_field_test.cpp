// Direction fields over a point hierarchy: unit, tangent, smooth, and keeping their keys.
#include "proctex/surface/direction_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "proctex/base/error.h"
#include "proctex/base/transform.h"
#include "proctex/surface/surface_test_util.h"

namespace proctex::surface {
namespace {

PointHierarchy sphere_hierarchy() {
  static const SurfaceMesh s = prepare_surface(testing::uv_sphere(24, 48), "sphere");
  HierarchyOptions options;
  options.finest = 3200;
  options.levels = 3;
  return build_hierarchy(s, options);
}

// The mean angle, in degrees, between each point's vector and its neighbours', laid into its
// tangent plane (on a curved surface, vectors at two points differ by the turn of the plane).
double mean_neighbour_angle(const CellGraph& cells, const std::vector<Vec3f>& field) {
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < cells.size(); ++i)
    for (std::uint32_t k = cells.offsets[i]; k < cells.offsets[i + 1]; ++k) {
      const Vec3f there = tangent_direction(field[cells.neighbours[k]], cells.normals[i]);
      const float c = std::clamp(dot(field[i], there), -1.0f, 1.0f);
      sum += std::acos(c) * 180.0 / 3.14159265358979;
      ++count;
    }
  return sum / static_cast<double>(count);
}

void expect_unit_and_tangent(const CellGraph& cells, const std::vector<Vec3f>& field) {
  ASSERT_EQ(field.size(), cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    ASSERT_NEAR(length(field[i]), 1.0f, 1e-4f) << i;
    ASSERT_NEAR(dot(field[i], cells.normals[i]), 0.0f, 1e-4f) << i;
  }
}

TEST(DirectionField, FewKeysFillASmoothUnitTangentField) {
  const PointHierarchy h = sphere_hierarchy();
  // Two keys on the equator, both pointing "up" (+y): the field flows from pole to pole.
  const std::vector<DirectionKey> keys{{{1, 0, 0}, {0, 1, 0}}, {{-1, 0, 0}, {0, 1, 0}}};
  const auto field = hierarchy_directions(h, keys, {});
  ASSERT_EQ(field.size(), 3u);
  for (int l = 0; l < 3; ++l) {
    const CellGraph& cells = h.levels[static_cast<std::size_t>(l)];
    expect_unit_and_tangent(cells, field[static_cast<std::size_t>(l)]);
    // Smooth: on average neighbours' vectors differ by less than the angle the sphere's surface
    // turns between them (its point spacing, in radians on the unit sphere), singular points included.
    const double angle = mean_neighbour_angle(cells, field[static_cast<std::size_t>(l)]);
    std::printf("level %d (%zu points): mean angle to neighbours %.2f degrees\n", l, cells.size(), angle);
    EXPECT_LT(angle, cells.spacing * 180.0 / 3.14159265358979) << "level " << l;
  }
  // The keys are kept at their nearest coarsest points.
  const CellGraph& coarsest = h.levels.back();
  for (const DirectionKey& key : keys) {
    std::uint32_t best = 0;
    for (std::uint32_t i = 1; i < coarsest.size(); ++i)
      if (length(coarsest.sites[i].position - key.position) < length(coarsest.sites[best].position - key.position)) best = i;
    const Vec3f expected = tangent_direction(key.direction, coarsest.normals[best]);
    EXPECT_GT(dot(field.back()[best], expected), 0.9999f);
  }
}

TEST(DirectionField, AGuideIsFollowedWhereItIsTangentAndFilledAtThePoles) {
  const PointHierarchy h = sphere_hierarchy();
  std::vector<Vec3f> guide(h.points.size());
  for (std::size_t i = 0; i < guide.size(); ++i) guide[i] = cross(Vec3f{0, 1, 0}, h.points[i].position);  // around y
  const auto field = hierarchy_directions(h, {}, guide);
  const CellGraph& finest = h.levels[0];
  expect_unit_and_tangent(finest, field[0]);
  for (std::size_t i = 0; i < finest.size(); ++i) {
    const Vec3f t = tangent_direction(guide[i], finest.normals[i]);
    if (dot(t, t) > 0.0f) {
      ASSERT_GT(dot(field[0][i], t), 0.9999f) << i;
    }
  }
}

TEST(DirectionField, KeysAlongTheNormalAreAnError) {
  const PointHierarchy h = sphere_hierarchy();
  EXPECT_THROW(hierarchy_directions(h, {{{1, 0, 0}, {1, 0, 0}}}, {}), UserError);
}

}  // namespace
}  // namespace proctex::surface
