#include "proctex/surface/field.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "proctex/base/error.h"
#include "proctex/surface/cell_ply.h"
#include "proctex/surface/surface_test_util.h"

namespace proctex::surface {
namespace {

std::vector<Vec3f> sites(const CellGraph& g) {
  std::vector<Vec3f> p;
  for (const SurfacePoint& s : g.sites) p.push_back(s.position);
  return p;
}

// Turk's weighted sum of a smooth field reproduces it between the cells, without facets.
TEST(CellSamples, TheWeightedSumFollowsASmoothFieldAndNotTheCells) {
  const SurfaceMesh s = prepare_surface(testing::uv_sphere(24, 48), "sphere");
  const CellGraph g = testing::relaxed_cells(s, 3000);
  std::vector<float> height;
  for (const SurfacePoint& p : g.sites) height.push_back(p.position[1]);
  const CellSamples samples(sites(g), g.normals, {"h"}, {height}, g.spacing);
  ASSERT_EQ(samples.find("h"), 0);
  EXPECT_EQ(samples.find("q"), -1);
  double worst = 0.0, nearest_worst = 0.0;
  for (const SurfacePoint& p : random_points(s, 500, 3)) {
    const Vec3f n = s.normal_at(p.triangle, p.position);
    worst = std::max(worst, static_cast<double>(std::fabs(samples.sample(0, p.position, &n) - p.position[1])));
    const long i = samples.nearest(p.position, &n);
    ASSERT_GE(i, 0);
    nearest_worst = std::max(nearest_worst, static_cast<double>(std::fabs(height[static_cast<std::size_t>(i)] - p.position[1])));
  }
  // The nearest cell is off by up to about half a spacing; the smooth sum by much less.
  EXPECT_LT(worst, 0.25 * nearest_worst);
  EXPECT_LT(worst, 0.2 * g.spacing);
}

TEST(CellSamples, CellsFacingAwayAreLeftOut) {
  // Two sheets 0.01 apart facing opposite ways, with values 0 and 1.
  const SurfaceMesh s = prepare_surface(testing::two_sheets(6, 1.0f, 0.01f), "sheets");
  const CellGraph g = testing::relaxed_cells(s, 800);
  std::vector<float> side;
  for (const SurfacePoint& p : g.sites) side.push_back(p.position[2] > 0.005f ? 1.0f : 0.0f);
  const CellSamples samples(sites(g), g.normals, {"side"}, {side}, g.spacing);
  const Vec3f up = vec3(0, 0, 1), down = vec3(0, 0, -1);
  const Vec3f bottom_normal = g.normals[0][2] > 0 ? up : down;  // the first sheet is z = 0
  const Vec3f top_normal = vec3(0, 0, -bottom_normal[2]);
  EXPECT_EQ(samples.sample(0, vec3(0.5f, 0.5f, 0.0f), &bottom_normal), 0.0f);
  EXPECT_EQ(samples.sample(0, vec3(0.5f, 0.5f, 0.01f), &top_normal), 1.0f);
}

TEST(CellPly, WrittenCellsReadBackWithTheirFieldsAndSpacing) {
  const SurfaceMesh s = prepare_surface(testing::uv_sphere(12, 24), "sphere");
  const CellGraph g = testing::relaxed_cells(s, 400);
  std::vector<float> a(g.size()), b(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) a[i] = static_cast<float>(i), b[i] = 0.5f * static_cast<float>(i);
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "proctex_cell_ply_test.ply";
  write_cells_ply(path, g, {{"a", &a}, {"b", &b}}, {});
  const PlyVertices back = read_ply_vertices(path);
  std::filesystem::remove(path);
  ASSERT_EQ(back.positions.size(), g.size());
  EXPECT_EQ(back.names, (std::vector<std::string>{"a", "b", "area"}));
  EXPECT_EQ(back.positions[17], g.sites[17].position);
  EXPECT_EQ(back.normals[17], g.normals[17]);
  EXPECT_EQ(back.values[static_cast<std::size_t>(back.find("b"))][17], b[17]);
  EXPECT_NEAR(back.spacing, g.spacing, 0.02f * g.spacing);  // sqrt of the mean cell area
}

TEST(CellPly, BrokenFilesAreClearErrors) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "proctex_cell_ply_bad.ply";
  auto message = [&](const std::string& text) {
    { std::ofstream(path, std::ios::binary) << text; }
    std::string what;
    try {
      read_ply_vertices(path);
    } catch (const UserError& e) {
      what = e.what();
    }
    std::filesystem::remove(path);
    return what.substr(what.find(':') == std::string::npos ? 0 : path.string().size());
  };
  EXPECT_EQ(message("obj\n"), ":1: not a PLY file (it must start with 'ply')");
  EXPECT_EQ(message("ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nend_header\n1 2\n3 4\n"),
            ": the vertices have no x, y and z");
  EXPECT_EQ(message("ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
                    "end_header\n1 2 3\n4 5\n"),
            ": element vertex 1 is cut short or not a number");
  EXPECT_EQ(message("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                    "property float z\nend_header\nabcdefghijkl"),
            ": the file is cut short in element vertex 1 (it declares 3)");
  EXPECT_EQ(message("ply\nformat ascii 1.0\nelement vertex -1\nend_header\n"), ":3: element vertex has an impossible count");
}

}  // namespace
}  // namespace proctex::surface
