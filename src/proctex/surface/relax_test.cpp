#include "proctex/surface/relax.h"

#include <gtest/gtest.h>

#include <numbers>

#include "proctex/surface/surface_test_util.h"
#include "proctex/surface/walk.h"

namespace proctex::surface {
namespace {

using testing::nearest_distances;
using testing::variation;

// The distance from p to the nearest triangle of the mesh.
float distance_to_mesh(const SurfaceMesh& m, const Vec3f& p) {
  float best = INFINITY;
  for (std::uint32_t t = 0; t < m.triangles.size(); ++t) {
    if (m.degenerate(t)) continue;
    const Vec3f n = m.face_normals[t];
    const Vec3f q = clamp_to_triangle(m, t, p - n * dot(p - m.corner(t, 0), n));
    best = std::min(best, length(p - q));
  }
  return best;
}

TEST(RandomPoints, LieOnTheSurfaceAndFollowArea) {
  const SurfaceMesh s = prepare_surface(testing::uv_sphere(16, 32), "sphere");
  const auto points = random_points(s, 4000, 7);
  for (const SurfacePoint& p : points) ASSERT_LT(distance_to_mesh(s, p.position), 1e-5f * s.diagonal);
  // By area: the band |y| < 0.5 of a sphere holds half its area (Archimedes); the uneven mesh
  // (small triangles at the poles) must not bias it.
  int band = 0;
  for (const SurfacePoint& p : points) band += std::fabs(p.position[1]) < 0.5f;
  EXPECT_NEAR(band / 4000.0, 0.5, 0.03);
  EXPECT_EQ(random_points(s, 4000, 7, 1)[1234].position, points[1234].position);
  EXPECT_NE(random_points(s, 4000, 8)[1234].position, points[1234].position);
}

TEST(Walk, CarriesPointsAcrossEdgesAlongTheSurface) {
  const SurfaceMesh s = prepare_surface(testing::uv_sphere(24, 48), "sphere");
  const auto start = random_points(s, 200, 3);
  for (const SurfacePoint& p : start) {
    const Vec3f n = s.face_normals[p.triangle];
    const Vec3f step = normalize(cross(n, vec3(0.3f, 0.9f, 0.1f))) * 0.4f;  // crosses several edges
    const SurfacePoint q = walk(s, p, step);
    ASSERT_LT(distance_to_mesh(s, q.position), 1e-5f * s.diagonal);
    // A 0.4 walk on the unit sphere ends about 0.4 of arc away: chord 2 sin(0.2) = 0.397.
    EXPECT_NEAR(length(q.position - p.position), 0.397f, 0.02f);
  }
}

TEST(Walk, StopsAtABoundary) {
  const SurfaceMesh s = prepare_surface(testing::sheet(6, 1.0f, 0.0f, true), "holed");
  const SurfacePoint from{vec3(0.1f, 0.5f, 0.0f), 0};
  std::uint32_t t = 0;
  for (; t < s.triangles.size(); ++t) {
    const Vec3f w = barycentric(s, t, from.position);
    if (w[0] >= 0 && w[1] >= 0 && w[2] >= 0) break;
  }
  const SurfacePoint q = walk(s, {from.position, t}, vec3(-1.0f, 0, 0));
  EXPECT_NEAR(q.position[0], 0.0f, 1e-6f);  // the sheet's edge
  const SurfacePoint into_hole = walk(s, {from.position, t}, vec3(0.5f, 0, 0));
  EXPECT_NEAR(into_hole.position[0], 1.0f / 3.0f, 1e-5f);  // the hole's rim
}

TEST(Relax, EvensOutPointsOnTheSurface) {
  const SurfaceMesh s = prepare_surface(testing::uv_sphere(24, 48), "sphere");
  std::vector<SurfacePoint> points = random_points(s, 3000, 11);
  const float r = repulsion_radius(s, points.size());
  const double before = variation(nearest_distances(points, r));
  const RelaxReport report = relax(s, points);
  const double after = variation(nearest_distances(points, r));
  EXPECT_GT(before, 0.4);  // random points clump
  EXPECT_LT(after, 0.12);
  EXPECT_LE(report.passes, 100);
  for (const SurfacePoint& p : points) ASSERT_LT(distance_to_mesh(s, p.position), 1e-5f * s.diagonal);
}

TEST(Relax, SameBitsForAnyThreadCountAndPointsStayOffHoles) {
  const SurfaceMesh s = prepare_surface(testing::sheet(12, 1.0f, 0.0f, true), "holed");
  std::vector<SurfacePoint> a = random_points(s, 800, 2), b = a;
  RelaxOptions one;
  one.iterations = 20;
  one.threads = 1;
  RelaxOptions two = one;
  two.threads = 2;
  relax(s, a, one);
  relax(s, b, two);
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].position, b[i].position);
    const Vec3f p = a[i].position;
    ASSERT_EQ(p[2], 0.0f);
    ASSERT_TRUE(p[0] >= 0.0f && p[0] <= 1.0f && p[1] >= 0.0f && p[1] <= 1.0f);
    const bool in_hole = p[0] > 1.0f / 3 + 1e-5f && p[0] < 2.0f / 3 - 1e-5f &&
                         p[1] > 1.0f / 3 + 1e-5f && p[1] < 2.0f / 3 - 1e-5f;
    ASSERT_FALSE(in_hole) << p[0] << " " << p[1];
  }
}

TEST(Relax, FixedPointsStay) {
  const SurfaceMesh s = prepare_surface(testing::uv_sphere(12, 24), "sphere");
  std::vector<SurfacePoint> points = random_points(s, 500, 4);
  const auto before = points;
  RelaxOptions options;
  options.iterations = 5;
  options.fixed = 100;
  relax(s, points, options);
  for (std::size_t i = 0; i < 100; ++i) EXPECT_EQ(points[i].position, before[i].position);
  EXPECT_NE(points[300].position, before[300].position);
}

}  // namespace
}  // namespace proctex::surface
