// Curvature on meshes against the shapes' closed forms: a sphere of radius r has mean curvature
// 1/r and Gaussian 1/r^2 everywhere (within 5% on a fine icosphere); a torus's follow the angle
// around the tube; a cylinder bends by 1/r around its axis and not along it; a scan with holes
// gives finite values, which a larger scale smooths.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "proctex/mesh/mesh_io.h"
#include "proctex/surface/curvature.h"
#include "proctex/surface/test_meshes.h"

namespace proctex::surface {
namespace {

TEST(Curvature, SphereIsOneOverRadiusWithinFivePercent) {
  const float r = 2.0f;
  const mesh::TriangleMesh sphere = testing::icosphere(4, r);  // 5120 faces
  const std::vector<Curvature> c = vertex_curvature(sphere);
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_NEAR(c[i].mean, 1.0f / r, 0.05f / r) << "vertex " << i;
    EXPECT_NEAR(c[i].gaussian, 1.0f / (r * r), 0.05f / (r * r)) << "vertex " << i;
    EXPECT_NEAR(c[i].k1, 1.0f / r, 0.05f / r) << "vertex " << i;
    EXPECT_NEAR(c[i].k2, 1.0f / r, 0.05f / r) << "vertex " << i;
    EXPECT_GE(c[i].k1, c[i].k2);
  }
  // Normals pointing in: the curvature changes sign.
  mesh::TriangleMesh inside = sphere;
  for (auto& t : inside.triangles) std::swap(t[1], t[2]);
  EXPECT_NEAR(vertex_curvature(inside)[0].mean, -1.0f / r, 0.05f / r);
}

TEST(Curvature, TorusFollowsTheAngleAroundTheTube) {
  const float R = 1.0f, r = 0.3f;
  const mesh::TriangleMesh torus = testing::torus(180, 60, R, r);
  const std::vector<Curvature> c = vertex_curvature(torus);
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Vec3f p = torus.positions[i];
    const float ring = std::hypot(p[0], p[2]);
    const float cos_v = (ring - R) / r;  // cos of the angle around the tube, 1 on the outer equator
    const float k_tube = 1.0f / r, k_ring = cos_v / (R + r * cos_v);
    EXPECT_NEAR(c[i].mean, 0.5f * (k_tube + k_ring), 0.03f * k_tube) << "vertex " << i << " cos " << cos_v;
    EXPECT_NEAR(c[i].gaussian, k_tube * k_ring, 0.03f * k_tube * k_tube / 3.0f) << "vertex " << i << " cos " << cos_v;
    EXPECT_NEAR(c[i].k1, k_tube, 0.03f * k_tube) << "vertex " << i;
    EXPECT_NEAR(c[i].k2, k_ring, 0.03f * k_tube) << "vertex " << i;
    // k1 bends around the tube: its direction lies in the plane through the y axis.
    const Vec3f around_y = normalize(vec3(-p[2], 0.0f, p[0]));
    EXPECT_LT(std::abs(dot(c[i].direction, around_y)), 0.05f) << "vertex " << i;
  }
}

TEST(Curvature, CylinderBendsAroundItsAxisAndNotAlongIt) {
  const float r = 0.5f;
  const mesh::TriangleMesh cylinder = testing::tube(96, 40, r, 2.0f);
  const std::vector<Curvature> c = vertex_curvature(cylinder);
  for (std::size_t i = 0; i < c.size(); ++i) {
    // The rims are open: their values come from the fitted shape operator alone.
    EXPECT_NEAR(c[i].k1, 1.0f / r, 0.03f / r) << "vertex " << i;
    EXPECT_NEAR(c[i].k2, 0.0f, 0.03f / r) << "vertex " << i;
    EXPECT_NEAR(c[i].mean, 0.5f / r, 0.03f / r) << "vertex " << i;
    EXPECT_NEAR(c[i].gaussian, 0.0f, 0.03f / (r * r)) << "vertex " << i;
    EXPECT_LT(std::abs(c[i].direction[1]), 0.02f) << "vertex " << i << ": k1 is around the axis, not along it";
  }
}

TEST(Curvature, AScanWithHolesGivesFiniteValuesThatScaleSmooths) {
  const mesh::TriangleMesh bunny = mesh::load_mesh(PROCTEX_SOURCE_DIR "/examples/meshes/bunny_res3.ply");
  auto spread = [](const std::vector<Curvature>& c) {
    double sum = 0.0, sum2 = 0.0;
    for (const Curvature& v : c) {
      EXPECT_TRUE(std::isfinite(v.mean) && std::isfinite(v.gaussian) && std::isfinite(v.k1) && std::isfinite(v.k2));
      EXPECT_GE(v.k1, v.k2);
      sum += v.mean;
      sum2 += static_cast<double>(v.mean) * v.mean;
    }
    const double mean = sum / static_cast<double>(c.size());
    return std::pair{mean, std::sqrt(sum2 / static_cast<double>(c.size()) - mean * mean)};
  };
  const auto [fine_mean, fine_spread] = spread(vertex_curvature(bunny));
  const auto [coarse_mean, coarse_spread] = spread(vertex_curvature(bunny, {.scale = 0.02f}));
  // The bunny (15 cm tall, edges of about 4 mm) is mostly convex; at a scale of 2 cm its bumps
  // and the scan's noise average out.
  EXPECT_GT(fine_mean, 0.0);
  EXPECT_GT(coarse_mean, 0.0);
  EXPECT_LT(coarse_spread, 0.6 * fine_spread) << "fine " << fine_spread << ", coarse " << coarse_spread;
}

TEST(Curvature, InterpolationAlignsDirectionsAndKeepsThemTangent) {
  Curvature a, b, c;
  a.mean = 1.0f, b.mean = 2.0f, c.mean = 4.0f;
  a.direction = vec3(1, 0, 0), b.direction = vec3(-1, 0, 0), c.direction = vec3(1, 0, 0.2f);
  const Curvature m = interpolate_curvature(a, b, c, 0.5f, 0.25f, 0.25f, vec3(0, 0, 1));
  EXPECT_FLOAT_EQ(m.mean, 2.0f);
  EXPECT_NEAR(m.direction[0], 1.0f, 1e-6f);  // b's opposite sign does not cancel a's
  EXPECT_NEAR(m.direction[2], 0.0f, 1e-6f);  // tangent to the normal
}

}  // namespace
}  // namespace proctex::surface
