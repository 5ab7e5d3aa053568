// Geodesic distance by the heat method against the closed forms: the great-circle distance on a
// sphere (within 2% of the sphere's half circumference), the Euclidean distance on a plane, the
// nearest of several sources; unreached pieces and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "proctex/surface/geodesic.h"
#include "proctex/surface/test_meshes.h"

namespace proctex::surface {
namespace {

TEST(Geodesic, IsTheGreatCircleDistanceOnASphere) {
  const float r = 1.5f;
  const mesh::TriangleMesh sphere = testing::icosphere(5, r);  // 20480 faces
  const Vec3f source = sphere.positions[0];
  const std::vector<float> d = geodesic_distance(sphere, {source});
  ASSERT_EQ(d.size(), sphere.positions.size());
  const float half = std::numbers::pi_v<float> * r;
  float worst = 0.0f;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const float exact = r * std::acos(std::clamp(dot(sphere.positions[i], source) / (r * r), -1.0f, 1.0f));
    worst = std::max(worst, std::abs(d[i] - exact));
  }
  EXPECT_LT(worst, 0.02f * half) << "largest error " << worst << " of " << half;
}

TEST(Geodesic, IsTheEuclideanDistanceOnAPlaneFromTheNearestSource) {
  const mesh::TriangleMesh plane = testing::sheet(80, 2.0f);
  const Vec3f a = vec3(0.5f, 0.5f, 0.0f), b = vec3(1.6f, 1.4f, 0.0f);
  const std::vector<float> d = geodesic_distance(plane, {a, b});
  float worst = 0.0f;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Vec3f p = plane.positions[i];
    const float exact = std::min(length(p - a), length(p - b));
    worst = std::max(worst, std::abs(d[i] - exact));
  }
  EXPECT_LT(worst, 0.02f * 2.0f) << "largest error " << worst;
}

// From a region: a disc on a plane (the distance to its rim outside, 0 inside), with a point
// source too, and a cap on a sphere (the great-circle distance to its rim).
TEST(Geodesic, FromARegionIsTheDistanceToItsRim) {
  const mesh::TriangleMesh plane = testing::sheet(80, 2.0f);
  const Vec3f centre = vec3(0.7f, 0.9f, 0.0f), point = vec3(1.8f, 0.2f, 0.0f);
  const float radius = 0.3f;
  std::vector<bool> disc(plane.positions.size());
  for (std::size_t i = 0; i < disc.size(); ++i) disc[i] = length(plane.positions[i] - centre) <= radius;
  const auto worst_on_plane = [&](const std::vector<Vec3f>& points) {
    const std::vector<float> d = geodesic_distance(plane, points, disc);
    EXPECT_EQ(d.size(), plane.positions.size());
    float worst = 0.0f;
    for (std::size_t i = 0; i < d.size(); ++i) {
      const Vec3f p = plane.positions[i];
      float exact = std::max(0.0f, length(p - centre) - radius);
      for (const Vec3f& q : points) exact = std::min(exact, length(p - q));
      worst = std::max(worst, std::abs(d[i] - exact));
      if (disc[i]) {
        EXPECT_EQ(d[i], 0.0f);
      }
    }
    return worst;
  };
  EXPECT_LT(worst_on_plane({}), 0.02f * 2.0f);
  // Where the two sources' distances meet at the sheet's edge the heat method rounds the crease
  // (2.8% of the size there, tested at 3%).
  EXPECT_LT(worst_on_plane({point}), 0.03f * 2.0f);

  const float r = 1.5f, rim = 0.6f;  // the cap within 0.6 rad of the pole
  const mesh::TriangleMesh sphere = testing::icosphere(5, r);
  const Vec3f pole = vec3(0.0f, 0.0f, r);
  const auto angle = [&](const Vec3f& p) { return std::acos(std::clamp(dot(p, pole) / (r * r), -1.0f, 1.0f)); };
  std::vector<bool> cap(sphere.positions.size());
  for (std::size_t i = 0; i < cap.size(); ++i) cap[i] = angle(sphere.positions[i]) <= rim;
  const std::vector<float> s = geodesic_distance(sphere, {}, cap);
  ASSERT_EQ(s.size(), sphere.positions.size());
  float worst = 0.0f;
  for (std::size_t i = 0; i < s.size(); ++i)
    worst = std::max(worst, std::abs(s[i] - r * std::max(0.0f, angle(sphere.positions[i]) - rim)));
  EXPECT_LT(worst, 0.02f * std::numbers::pi_v<float> * r) << "largest error " << worst;
  EXPECT_TRUE(geodesic_distance(sphere, {}, std::vector<bool>(sphere.positions.size(), false)).empty());
}

// A sheet's boundary bends the distance less with the mean of the two boundary conditions: from
// a source near one corner, the far corner is within 1.5% of the size.
TEST(Geodesic, SheetsFarCornerFromANearCorner) {
  const mesh::TriangleMesh plane = testing::sheet(80, 2.0f);
  const Vec3f source = vec3(1.8f, 0.2f, 0.0f);
  const std::vector<float> d = geodesic_distance(plane, {source});
  float worst = 0.0f;
  for (std::size_t i = 0; i < d.size(); ++i) worst = std::max(worst, std::abs(d[i] - length(plane.positions[i] - source)));
  EXPECT_LT(worst, 0.015f * 2.0f) << "largest error " << worst;
}

// The direction away from the sources: on a plane from a point, (p - s) / |p - s|, within 8
// degrees (the sheet's quads all split the same way, which bends gradients by up to 7 degrees
// across the diagonal); on an icosphere along the great circle from the source, within 3 degrees
// away from the source and its antipode, where the ways meet.
TEST(Geodesic, DirectionPointsAwayFromTheSource) {
  const mesh::TriangleMesh plane = testing::sheet(80, 2.0f);
  const Vec3f s = vec3(0.6f, 0.8f, 0.0f);
  const std::vector<Vec3f> d = geodesic_direction(plane, geodesic_distance(plane, {s}));
  ASSERT_EQ(d.size(), plane.positions.size());
  const float cos3 = std::cos(3.0f * std::numbers::pi_v<float> / 180.0f);
  const float cos8 = std::cos(8.0f * std::numbers::pi_v<float> / 180.0f);
  int checked = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Vec3f away = plane.positions[i] - s;
    if (length(away) < 0.15f) continue;
    EXPECT_GT(dot(d[i], away * (1.0f / length(away))), cos8) << "at vertex " << i;
    EXPECT_NEAR(length(d[i]), 1.0f, 1e-5f);
    ++checked;
  }
  EXPECT_GT(checked, 6000);

  const float r = 1.5f;
  const mesh::TriangleMesh sphere = testing::icosphere(5, r);
  const Vec3f pole = sphere.positions[0] * (1.0f / r);
  const std::vector<Vec3f> e = geodesic_direction(sphere, geodesic_distance(sphere, {sphere.positions[0]}));
  for (std::size_t i = 0; i < e.size(); ++i) {
    const Vec3f a = sphere.positions[i] * (1.0f / r);
    if (dot(a, pole) > std::cos(0.1f) || dot(a, pole) < -std::cos(0.2f)) continue;
    const Vec3f along = a * dot(a, pole) - pole;  // the great circle's tangent, away from the pole
    EXPECT_GT(dot(e[i], along * (1.0f / length(along))), cos3) << "at vertex " << i;
  }
  // Unreached vertices have no direction.
  const mesh::TriangleMesh two = testing::two_sheets(10, 1.0f, 0.5f);
  const std::vector<Vec3f> f = geodesic_direction(two, geodesic_distance(two, {vec3(0.5f, 0.5f, 0.0f)}));
  for (std::size_t i = two.positions.size() / 2; i < f.size(); ++i) EXPECT_EQ(length(f[i]), 0.0f);
}

TEST(Geodesic, PiecesNoSourceReachesAreMinusOne) {
  const mesh::TriangleMesh two = testing::two_sheets(10, 1.0f, 0.5f);
  const std::vector<float> d = geodesic_distance(two, {vec3(0.5f, 0.5f, 0.0f)});
  const std::size_t half = two.positions.size() / 2;
  for (std::size_t i = 0; i < half; ++i) EXPECT_GE(d[i], 0.0f);
  for (std::size_t i = half; i < d.size(); ++i) EXPECT_EQ(d[i], -1.0f);
  EXPECT_TRUE(geodesic_distance(two, {}).empty());
  EXPECT_TRUE(geodesic_distance(mesh::TriangleMesh{}, {vec3(0, 0, 0)}).empty());
}

}  // namespace
}  // namespace proctex::surface
