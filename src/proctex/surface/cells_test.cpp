#include "proctex/surface/cells.h"

#include <gtest/gtest.h>

#include <numbers>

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
