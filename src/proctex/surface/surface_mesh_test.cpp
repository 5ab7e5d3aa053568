#include "proctex/surface/surface_mesh.h"

#include <gtest/gtest.h>

#include <numbers>

#include "proctex/base/error.h"
#include "proctex/surface/test_meshes.h"

namespace proctex::surface {
namespace {

std::string message_of(const mesh::TriangleMesh& m) {
  try {
    prepare_surface(m, "broken.ply");
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

TEST(SurfaceMesh, ClosedSphereHasNoBoundaryAndItsArea) {
  const SurfaceMesh s = prepare_surface(testing::uv_sphere(32, 64), "sphere");
  EXPECT_EQ(s.boundary_edges, 0u);
  EXPECT_NEAR(s.area, 4.0 * std::numbers::pi, 0.02 * 4.0 * std::numbers::pi);
  for (const auto& across : s.across)
    for (std::uint32_t t : across) EXPECT_NE(t, kNone);
}

TEST(SurfaceMesh, HoleRimIsBoundary) {
  const SurfaceMesh s = prepare_surface(testing::sheet(9, 1.0f, 0.0f, true), "holed");
  // The outer rim has 4 * 9 edges, the hole's 4 * 3.
  EXPECT_EQ(s.boundary_edges, 4u * 9u + 4u * 3u);
  EXPECT_NEAR(s.area, 1.0 - 1.0 / 9.0, 1e-5);
}

TEST(SurfaceMesh, SplitSeamIsWelded) {
  mesh::TriangleMesh m = testing::sheet(2, 1.0f);
  // Give the second triangle its own copies of its corners, as a file split for uv would.
  for (std::uint32_t& v : m.triangles[1]) {
    m.positions.push_back(m.positions[v]);
    v = static_cast<std::uint32_t>(m.positions.size() - 1);
  }
  const SurfaceMesh s = prepare_surface(m, "seam");
  EXPECT_EQ(s.boundary_edges, 8u);
  EXPECT_EQ(s.positions.size(), 9u);
}

TEST(SurfaceMesh, DegenerateTrianglesAreSkipped) {
  mesh::TriangleMesh m = testing::sheet(2, 1.0f);
  m.triangles.push_back({0, 1, 1});
  m.positions.push_back(vec3(0.5f, 0, 0));
  m.triangles.push_back({0, 1, static_cast<std::uint32_t>(m.positions.size() - 1)});  // collinear
  const SurfaceMesh s = prepare_surface(m, "sliver");
  EXPECT_EQ(s.degenerate_triangles, 2u);
  EXPECT_NEAR(s.area, 1.0, 1e-6);
}

TEST(SurfaceMesh, BrokenMeshesAreClearErrors) {
  mesh::TriangleMesh fin = testing::sheet(1, 1.0f);
  fin.positions.push_back(vec3(0.5f, 0.5f, 1.0f));
  fin.triangles.push_back({0, 3, 4});  // a third triangle on the diagonal 0-3
  EXPECT_EQ(message_of(fin),
            "broken.ply: not a surface: 1 of its 7 edges are shared by three or more triangles; "
            "the edge from (0, 0, 0) to (1, 1, 0) is shared by 3 triangles (0, 1, 2)");

  mesh::TriangleMesh nan = testing::sheet(1, 1.0f);
  nan.positions[2][1] = std::nanf("");
  EXPECT_EQ(message_of(nan), "broken.ply: vertex 2 has a position that is not a finite number");

  mesh::TriangleMesh index = testing::sheet(1, 1.0f);
  index.triangles[1][2] = 7;
  EXPECT_EQ(message_of(index), "broken.ply: triangle 1 refers to vertex 7, but the mesh has 4 vertices");

  mesh::TriangleMesh flat;
  flat.positions = {vec3(0, 0, 0), vec3(1, 0, 0), vec3(2, 0, 0)};
  flat.triangles = {{0, 1, 2}};
  EXPECT_EQ(message_of(flat), "broken.ply: the mesh has no surface area (every triangle is degenerate)");
  EXPECT_EQ(message_of(mesh::TriangleMesh{}), "broken.ply: the mesh has no triangles");
}

TEST(SurfaceMesh, AFewNonManifoldEdgesAreCutAndDuplicatesDropped) {
  mesh::TriangleMesh m = testing::sheet(8, 1.0f);
  m.positions.push_back(vec3(0.5f, 0.5f, 1.0f));
  const auto fin = static_cast<std::uint32_t>(m.positions.size() - 1);
  const auto diagonal = m.triangles[0];  // {0, 1, 10}: its edge 1-10 is shared with the next square
  m.triangles.push_back({diagonal[1], diagonal[2], fin});
  m.triangles.push_back({diagonal[2], diagonal[1], diagonal[0]});  // triangle 0 again, flipped
  const SurfaceMesh s = prepare_surface(m, "scan");
  EXPECT_EQ(s.duplicate_triangles, 1u);
  EXPECT_EQ(s.nonmanifold_edges, 1u);
  EXPECT_EQ(s.across[0][1], kNone);  // the cut edge
  EXPECT_NE(s.across[0][2], kNone);  // the diagonal 10-0 still joins
}

TEST(SurfaceMesh, BarycentricAndClamp) {
  const SurfaceMesh s = prepare_surface(testing::sheet(1, 2.0f), "sheet");
  const Vec3f w = barycentric(s, 0, vec3(1.5f, 0.5f, 0));
  EXPECT_NEAR(w[0] + w[1] + w[2], 1.0f, 1e-6f);
  const Vec3f back = s.corner(0, 0) * w[0] + s.corner(0, 1) * w[1] + s.corner(0, 2) * w[2];
  EXPECT_NEAR(back[0], 1.5f, 1e-6f);
  EXPECT_NEAR(back[1], 0.5f, 1e-6f);
  const Vec3f c = clamp_to_triangle(s, 0, vec3(3.0f, -1.0f, 0));  // past corner (2, 0)
  EXPECT_NEAR(c[0], 2.0f, 1e-6f);
  EXPECT_NEAR(c[1], 0.0f, 1e-6f);
}

}  // namespace
}  // namespace proctex::surface
