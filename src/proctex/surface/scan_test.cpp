// The surface pipeline on a real scan: the Stanford bunny (examples/meshes/bunny_res4.ply), with
// its holes, repeated triangles and non-manifold fins as the scanner left them.
#include <gtest/gtest.h>

#include "proctex/mesh/mesh_io.h"
#include "proctex/surface/surface_test_util.h"

namespace proctex::surface {
namespace {

using testing::nearest_distances;
using testing::variation;

TEST(Scan, TheBunnyIsPreparedAndCoveredByEvenCells) {
  const SurfaceMesh s = prepare_surface(mesh::load_mesh(PROCTEX_SOURCE_DIR "/examples/meshes/bunny_res4.ply"), "bunny");
  EXPECT_EQ(s.duplicate_triangles, 40u);  // the scan's repeated triangles, dropped
  EXPECT_GT(s.nonmanifold_edges, 0u);     // its fins, cut
  EXPECT_GT(s.boundary_edges, 20u);       // the holes in its base
  std::vector<SurfacePoint> points = random_points(s, 3000, 9);
  const float r = repulsion_radius(s, points.size());
  const double before = variation(nearest_distances(points, r));
  relax(s, points);
  const double after = variation(nearest_distances(points, r));
  EXPECT_GT(before, 0.4);
  EXPECT_LT(after, 0.2);
  // Every point stays on the scan: in its triangle's plane and inside it.
  for (const SurfacePoint& p : points) {
    const Vec3f w = barycentric(s, p.triangle, p.position);
    ASSERT_GT(std::min({w[0], w[1], w[2]}), -1e-4f);
    ASSERT_LT(std::fabs(dot(p.position - s.corner(p.triangle, 0), s.face_normals[p.triangle])), 1e-5f * s.diagonal);
  }
  sort_spatially(points);
  const CellGraph g = build_cells(s, std::move(points));
  double area = 0.0;
  for (float a : g.areas) area += a;
  // The fins and repeated sheets count twice in the mesh's area, so the cells cover a little less.
  EXPECT_GT(area / s.area, 0.93);
  EXPECT_LT(area / s.area, 1.01);
  double degree = 0.0;
  for (std::size_t i = 0; i < g.size(); ++i) degree += static_cast<double>(g.degree(i));
  EXPECT_NEAR(degree / static_cast<double>(g.size()), 6.0, 0.5);
}

}  // namespace
}  // namespace proctex::surface
