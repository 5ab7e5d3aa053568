#include "proctex/surface/cells.h"

#include <gtest/gtest.h>

#include <map>
#include <numbers>

#include "proctex/base/transform.h"
#include "proctex/surface/retile.h"
#include "proctex/surface/surface_test_util.h"

namespace proctex::surface {
namespace {

using testing::relaxed_cells;
using testing::variation;

double total_area(const CellGraph& g) {
  double a = 0.0;
  for (float x : g.areas) a += x;
  return a;
}

void expect_symmetric(const CellGraph& g) {
  for (std::uint32_t i = 0; i < g.size(); ++i)
    for (std::uint32_t k = g.offsets[i]; k < g.offsets[i + 1]; ++k) {
      const std::uint32_t j = g.neighbours[k];
      bool found = false;
      for (std::uint32_t m = g.offsets[j]; m < g.offsets[j + 1]; ++m)
        if (g.neighbours[m] == i) {
          found = true;
          EXPECT_EQ(g.edge_lengths[m], g.edge_lengths[k]);
        }
      ASSERT_TRUE(found) << i << " lists " << j;
    }
}

TEST(Cells, EvenCellsCoverTheSphere) {
  const SurfaceMesh s = prepare_surface(testing::uv_sphere(24, 48), "sphere");
  const CellGraph g = relaxed_cells(s, 2000);
  EXPECT_NEAR(total_area(g) / s.area, 1.0, 0.01);
  std::vector<double> areas(g.areas.begin(), g.areas.end());
  EXPECT_LT(variation(areas), 0.12);
  double degree = 0.0;
  for (std::size_t i = 0; i < g.size(); ++i) degree += static_cast<double>(g.degree(i));
  EXPECT_NEAR(degree / static_cast<double>(g.size()), 6.0, 0.2);  // Euler: 6 on average
  expect_symmetric(g);
}

TEST(Cells, RandomPointsGiveUnevenCells) {
  const SurfaceMesh s = prepare_surface(testing::uv_sphere(24, 48), "sphere");
  std::vector<SurfacePoint> points = random_points(s, 2000, 1);
  const CellGraph g = build_cells(s, points);
  std::vector<double> areas(g.areas.begin(), g.areas.end());
  EXPECT_GT(variation(areas), 0.35);
  EXPECT_NEAR(total_area(g) / s.area, 1.0, 0.03);
}

TEST(Cells, HolesAndRimsBoundTheCells) {
  const SurfaceMesh s = prepare_surface(testing::sheet(12, 1.0f, 0.0f, true), "holed");
  const CellGraph g = relaxed_cells(s, 1500);
  EXPECT_NEAR(total_area(g) / s.area, 1.0, 0.01);
  // No neighbour pair is joined across the hole: the segment between them stays on the sheet.
  for (std::uint32_t i = 0; i < g.size(); ++i)
    for (std::uint32_t k = g.offsets[i]; k < g.offsets[i + 1]; ++k) {
      const Vec3f mid = (g.sites[i].position + g.sites[g.neighbours[k]].position) * 0.5f;
      const bool in_hole = mid[0] > 0.36f && mid[0] < 0.64f && mid[1] > 0.36f && mid[1] < 0.64f;
      ASSERT_FALSE(in_hole);
    }
  expect_symmetric(g);
}

TEST(Cells, ThinPartsAreNotBridged) {
  // Two sheets 0.02 apart, far closer than the cell spacing (~0.035 with 1600 points): no cell
  // on one has a neighbour on the other.
  const SurfaceMesh s = prepare_surface(testing::two_sheets(8, 1.0f, 0.02f), "sheets");
  const CellGraph g = relaxed_cells(s, 1600);
  ASSERT_GT(g.spacing, 0.02f);
  int pairs = 0;
  for (std::uint32_t i = 0; i < g.size(); ++i)
    for (std::uint32_t k = g.offsets[i]; k < g.offsets[i + 1]; ++k) {
      ++pairs;
      ASSERT_LT(std::fabs(g.sites[i].position[2] - g.sites[g.neighbours[k]].position[2]), 0.01f);
    }
  EXPECT_GT(pairs, 1600 * 5);
  EXPECT_NEAR(total_area(g) / s.area, 1.0, 0.01);
}

// Turk's re-tiling of a sphere's cells is a closed triangulation: F = 2V - 4 (Euler), every
// edge in two triangles, wound outwards.
TEST(Cells, RetiledSphereIsAClosedTriangulation) {
  const SurfaceMesh s = prepare_surface(testing::uv_sphere(24, 48), "sphere");
  const CellGraph g = relaxed_cells(s, 1500);
  const auto triangles = retile_triangles(g);
  const double v = static_cast<double>(g.size());
  EXPECT_NEAR(static_cast<double>(triangles.size()), 2.0 * v - 4.0, 0.01 * v);
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  int outward = 0;
  for (const auto& t : triangles) {
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = t[static_cast<std::size_t>(e)], b = t[static_cast<std::size_t>((e + 1) % 3)];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
    const Vec3f p0 = g.sites[t[0]].position, p1 = g.sites[t[1]].position, p2 = g.sites[t[2]].position;
    outward += dot(cross(p1 - p0, p2 - p0), p0) > 0.0f;
  }
  int shared_by_two = 0;
  for (const auto& [edge, count] : edges) shared_by_two += count == 2;
  EXPECT_GT(shared_by_two, 0.99 * static_cast<double>(edges.size()));
  EXPECT_EQ(outward, static_cast<int>(triangles.size()));
}

TEST(Cells, TorusCellsAndPolygons) {
  const SurfaceMesh s = prepare_surface(testing::torus(64, 24, 1.0f, 0.35f), "torus");
  std::vector<SurfacePoint> points = random_points(s, 1500, 5);
  relax(s, points);
  CellOptions options;
  options.keep_polygons = true;
  std::vector<CellPolygon> polygons;
  const CellGraph g = build_cells(s, points, options, &polygons);
  EXPECT_NEAR(total_area(g) / s.area, 1.0, 0.015);
  ASSERT_EQ(polygons.size(), g.size());
  for (std::size_t i = 0; i < g.size(); ++i) EXPECT_GE(polygons[i].corners.size(), 3u);
}

}  // namespace
}  // namespace proctex::surface
