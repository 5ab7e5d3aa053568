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
