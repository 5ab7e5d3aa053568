// The curvature inputs of textures in renders (`in float curvature;`, gaussian_curvature,
// principal, principal_dir): the closed forms on the analytic shapes (within 1%), a lathe's from
// its profile, and a fine icosphere mesh's estimates (within 5%), at every pixel that sees the
// object; and a clear error for an input of the wrong type.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <string>

#include "proctex/base/error.h"
#include "proctex/render/renderer.h"
#include "proctex/surface/test_meshes.h"

namespace proctex::render {
namespace {
namespace fs = std::filesystem;

// Mode 0: (curvature, gaussian_curvature, k1); 1: (k2, 0, 0); 2: principal_dir; 3: P.
const char* const kTexture = R"(in float curvature;
in float gaussian_curvature;
in vec2 principal;
in vec3 principal_dir;
varying vec3 P;
uniform int Mode = 0;
void main() {
  vec3 c = Mode == 0 ? vec3(curvature, gaussian_curvature, principal.x)
         : Mode == 1 ? vec3(principal.y, 0.0, 0.0) : Mode == 2 ? principal_dir : P;
  gl_FragColor = vec4(c, 1.0);
}
)";

class CurvatureInputs : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("proctex_curvature_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    texture_ = (dir_ / "curvature.ptl").string();
    std::ofstream(texture_) << kTexture;
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The object alone, seen from above and in front, each pixel one sample.
  Scene scene_of(const Shape& shape) const {
    Scene scene;
    scene.settings.width = scene.settings.height = 48;
    scene.settings.filter = Settings::Filter::Box;
    scene.camera.position = vec3(0.0f, 3.0f, -5.0f);
    Object object;
    object.shape = shape;
    object.texture = texture_;
    scene.objects.push_back(object);
    return scene;
  }

  // Per pixel that sees the object: the texture's output in each mode, and the normal.
  struct Pixel {
    std::array<float, 3> mode[4];
    Vec3f normal;
  };
  std::vector<Pixel> pixels(Scene scene) const {
    std::vector<RenderResult> results;
    RenderOptions options;
    options.aovs = true;
    for (int mode = 0; mode < 4; ++mode) {
      scene.objects[0].parameters = {"Mode=" + std::to_string(mode)};
      results.push_back(render(scene, options));
    }
    std::vector<Pixel> out;
    const image::Image& depth = results[0].depth;
    for (int y = 0; y < depth.height; ++y)
      for (int x = 0; x < depth.width; ++x) {
        if (depth.at(x, y) <= 0.0f) continue;
        Pixel p;
        for (int m = 0; m < 4; ++m)
          for (int c = 0; c < 3; ++c) p.mode[m][static_cast<std::size_t>(c)] = results[static_cast<std::size_t>(m)].albedo.at(x, y, c);
        p.normal = vec3(results[0].normal.at(x, y, 0), results[0].normal.at(x, y, 1), results[0].normal.at(x, y, 2));
        out.push_back(p);
      }
    return out;
  }

  // The mesh written as an OBJ file in the test's directory, as a mesh shape.
  Shape mesh_shape(const mesh::TriangleMesh& m, const std::string& name) const {
    const fs::path obj = dir_ / name;
    std::ofstream out(obj);
    for (const Vec3f& v : m.positions) out << "v " << v[0] << " " << v[1] << " " << v[2] << "\n";
    for (const auto& t : m.triangles) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
    Shape shape;
    shape.kind = Shape::Kind::Mesh;
    shape.mesh_path = obj.string();
    return shape;
  }

  fs::path dir_;
  std::string texture_;
};

TEST_F(CurvatureInputs, SphereIsOneOverRadiusEverywhere) {
  Shape sphere;
  sphere.radius = 2.0f;
  const auto seen = pixels(scene_of(sphere));
  ASSERT_GT(seen.size(), 500u);
  for (const Pixel& p : seen) {
    EXPECT_NEAR(p.mode[0][0], 0.5f, 0.005f);
    EXPECT_NEAR(p.mode[0][1], 0.25f, 0.0025f);
    EXPECT_NEAR(p.mode[0][2], 0.5f, 0.005f);
    EXPECT_NEAR(p.mode[1][0], 0.5f, 0.005f);
  }
}

TEST_F(CurvatureInputs, TorusFollowsTheClosedFormAroundTheTube) {
  Shape torus;
  torus.kind = Shape::Kind::Torus;
  torus.radius = 1.0f;
  torus.minor_radius = 0.3f;
  const auto seen = pixels(scene_of(torus));
  ASSERT_GT(seen.size(), 300u);
  for (const Pixel& p : seen) {
    const Vec3f at = vec3(p.mode[3][0], p.mode[3][1], p.mode[3][2]);
    const float cos_v = (std::hypot(at[0], at[2]) - 1.0f) / 0.3f;
    const float k_tube = 1.0f / 0.3f, k_ring = cos_v / (1.0f + 0.3f * cos_v);
    EXPECT_NEAR(p.mode[0][0], 0.5f * (k_tube + k_ring), 0.01f * k_tube);
    EXPECT_NEAR(p.mode[0][1], k_tube * k_ring, 0.01f * k_tube * k_tube / 3.0f);
    EXPECT_NEAR(p.mode[0][2], k_tube, 0.01f * k_tube);
    EXPECT_NEAR(p.mode[1][0], k_ring, 0.01f * k_tube);
  }
}

TEST_F(CurvatureInputs, CylinderBendsAroundItsAxis) {
  Shape cylinder;
  cylinder.kind = Shape::Kind::Cylinder;
  cylinder.radius = 0.8f;
  int side = 0;
  for (const Pixel& p : pixels(scene_of(cylinder))) {
    if (std::abs(p.normal[1]) > 0.5f) {  // a cap: flat
      EXPECT_EQ(p.mode[0][0], 0.0f);
      continue;
    }
    ++side;
    EXPECT_NEAR(p.mode[0][2], 1.0f / 0.8f, 0.01f / 0.8f);
    EXPECT_NEAR(p.mode[1][0], 0.0f, 1e-6f);
    const Vec3f d = vec3(p.mode[2][0], p.mode[2][1], p.mode[2][2]);
    const Vec3f radial = normalize(vec3(p.mode[3][0], 0.0f, p.mode[3][2]));
    EXPECT_NEAR(d[1], 0.0f, 1e-5f) << "k1's direction is around the axis";
    EXPECT_NEAR(dot(d, radial), 0.0f, 1e-5f);
    EXPECT_NEAR(length(d), 1.0f, 1e-5f);
  }
  EXPECT_GT(side, 200);
}

TEST_F(CurvatureInputs, LatheTakesItsCurvatureFromItsProfile) {
  // A sphere of radius 1.5 as a lathe: a semicircle from the south pole up the outside.
  Shape lathe;
  lathe.kind = Shape::Kind::Lathe;
  for (int i = 0; i <= 200; ++i) {
    const float a = std::numbers::pi_v<float> * (static_cast<float>(i) / 200.0f - 0.5f);
    lathe.profile.push_back(Vec2f{{1.5f * std::cos(a), 1.5f * std::sin(a)}});
  }
  lathe.profile.front()[0] = lathe.profile.back()[0] = 0.0f;
  const auto seen = pixels(scene_of(lathe));
  ASSERT_GT(seen.size(), 500u);
  for (const Pixel& p : seen) {
    EXPECT_NEAR(p.mode[0][0], 1.0f / 1.5f, 0.01f / 1.5f);
    EXPECT_NEAR(p.mode[0][1], 1.0f / 2.25f, 0.01f / 2.25f);
  }
}

TEST_F(CurvatureInputs, AFineIcosphereMeshIsWithinFivePercent) {
  const auto seen = pixels(scene_of(mesh_shape(surface::testing::icosphere(4, 1.5f), "icosphere.obj")));
  ASSERT_GT(seen.size(), 300u);
  for (const Pixel& p : seen) {
    EXPECT_NEAR(p.mode[0][0], 1.0f / 1.5f, 0.05f / 1.5f);
    EXPECT_NEAR(p.mode[0][1], 1.0f / 2.25f, 0.05f / 2.25f);
  }
}

// The geodesic texture: (geodesic, P.x, P.y), with P.z through a second render.
const char* const kGeodesic = R"(in float geodesic;
varying vec3 P;
uniform int Mode = 0;
void main() { gl_FragColor = vec4(Mode == 0 ? vec3(geodesic, P.xy) : vec3(P.z, 0.0, 0.0), 1.0); }
)";

// Per pixel that sees the object: the distance and the point.
std::vector<std::pair<float, Vec3f>> geodesic_pixels(Scene scene) {
  RenderOptions options;
  options.aovs = true;
  scene.objects[0].parameters = {"Mode=0"};
  const RenderResult a = render(scene, options);
  scene.objects[0].parameters = {"Mode=1"};
  const RenderResult b = render(scene, options);
  std::vector<std::pair<float, Vec3f>> out;
  for (int y = 0; y < a.depth.height; ++y)
    for (int x = 0; x < a.depth.width; ++x)
      if (a.depth.at(x, y) > 0.0f)
        out.push_back({a.albedo.at(x, y, 0), vec3(a.albedo.at(x, y, 1), a.albedo.at(x, y, 2), b.albedo.at(x, y, 0))});
  return out;
}

TEST_F(CurvatureInputs, GeodesicIsTheGreatCircleDistanceOnASphereAndOnItsMesh) {
  std::ofstream(texture_) << kGeodesic;
  const float r = 1.5f;
  const Vec3f source = normalize(vec3(0.3f, 1.0f, -0.6f)) * r;
  auto great_circle = [&](const Vec3f& p) {
    return r * std::atan2(length(cross(normalize(p), normalize(source))), dot(normalize(p), normalize(source)));
  };
  Shape sphere;
  sphere.radius = r;
  Scene analytic = scene_of(sphere);
  analytic.objects[0].geodesic_sources = {source};
  const auto exact = geodesic_pixels(analytic);
  ASSERT_GT(exact.size(), 500u);
  for (const auto& [d, p] : exact) EXPECT_NEAR(d, great_circle(p), 1e-4f);
  // The heat method on a 20480-face icosphere mesh: within 2% of the half circumference.
  Scene meshed = scene_of(mesh_shape(surface::testing::icosphere(5, r), "sphere.obj"));
  meshed.objects[0].geodesic_sources = {source};
  const auto estimated = geodesic_pixels(meshed);
  ASSERT_GT(estimated.size(), 500u);
  for (const auto& [d, p] : estimated) EXPECT_NEAR(d, great_circle(p), 0.02f * std::numbers::pi_v<float> * r);
}

TEST_F(CurvatureInputs, GeodesicOnAPlaneIsStraightAndACylinderIsMeasuredOnItsTessellation) {
  std::ofstream(texture_) << kGeodesic;
  Shape plane;
  plane.kind = Shape::Kind::Plane;
  plane.plane_size = 2.0f;
  Scene flat = scene_of(plane);
  flat.objects[0].geodesic_sources = {vec3(0.5f, 0.3f, -0.4f), vec3(-1.0f, 0.0f, 1.0f)};  // y is dropped
  for (const auto& [d, p] : geodesic_pixels(flat))
    EXPECT_NEAR(d, std::min(std::hypot(p[0] - 0.5f, p[2] + 0.4f), std::hypot(p[0] + 1.0f, p[2] - 1.0f)), 1e-4f);
  // A cylinder's side unrolls: from a point on it, the distance along the side is the plane's.
  Shape cylinder;
  cylinder.kind = Shape::Kind::Cylinder;
  cylinder.radius = 0.8f;
  cylinder.height = 2.0f;
  Scene tube = scene_of(cylinder);
  tube.objects[0].geodesic_sources = {vec3(0.0f, 0.2f, -0.8f)};  // facing the camera
  int side = 0;
  for (const auto& [d, p] : geodesic_pixels(tube)) {
    // Away from the caps and the sharp rims, where paths over a cap are shorter and the heat
    // method rounds the crease.
    if (std::abs(p[1]) > 0.6f) continue;
    const float around = 0.8f * std::abs(std::atan2(p[0], -p[2]));
    const float exact = std::hypot(around, p[1] - 0.2f);
    ++side;
    EXPECT_NEAR(d, exact, 0.03f) << "at (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  }
  EXPECT_GT(side, 100);
}

// The direction away from the source, `in vec3 geodesic_dir;`: along the great circle on the
// analytic sphere (exact), on an icosphere mesh (within 5 degrees, 0.3 rad or more from the
// source and its antipode; nearer the source, where the distance is a cone on a few triangles,
// up to 7), and from the source point on a plane.
TEST_F(CurvatureInputs, GeodesicDirectionPointsAwayFromTheSource) {
  std::ofstream(texture_) << "in vec3 geodesic_dir;\nvarying vec3 P;\nuniform int Mode = 0;\n"
                              "void main() { gl_FragColor = vec4(Mode == 3 ? P : geodesic_dir, 1.0); }\n";
  // Calls fn(direction, P) at each pixel that sees the object.
  const auto for_each_pixel = [&](const Scene& scene, const auto& fn) {
    for (const Pixel& px : pixels(scene))
      fn(vec3(px.mode[0][0], px.mode[0][1], px.mode[0][2]), vec3(px.mode[3][0], px.mode[3][1], px.mode[3][2]));
  };
  const float r = 1.5f;
  const Vec3f source = normalize(vec3(0.3f, 1.0f, -0.6f));
  Shape sphere;
  sphere.radius = r;
  const Scene analytic = [&] {
    Scene s = scene_of(sphere);
    s.objects[0].geodesic_sources = {source * r};
    return s;
  }();
  Scene meshed = scene_of(mesh_shape(surface::testing::icosphere(5, r), "sphere.obj"));
  meshed.objects[0].geodesic_sources = {source * r};
  const float cos5 = std::cos(5.0f * std::numbers::pi_v<float> / 180.0f);
  for (const bool exact : {true, false}) {
    int seen = 0;
    for_each_pixel(exact ? analytic : meshed, [&](const Vec3f& dir, const Vec3f& p) {
      const Vec3f a = normalize(p);
      if (dot(a, source) > std::cos(0.3f) || dot(a, source) < -std::cos(0.3f)) return;
      const Vec3f along = normalize(a * dot(a, source) - source);
      EXPECT_GT(dot(dir, along), exact ? 0.99999f : cos5) << "at (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
      ++seen;
    });
    EXPECT_GT(seen, 500);
  }
  Shape plane;
  plane.kind = Shape::Kind::Plane;
  plane.plane_size = 2.0f;
  Scene flat = scene_of(plane);
  flat.objects[0].geodesic_sources = {vec3(0.5f, 0.0f, -0.4f)};
  for_each_pixel(flat, [&](const Vec3f& dir, const Vec3f& p) {
    const Vec3f away = normalize(vec3(p[0] - 0.5f, 0.0f, p[2] + 0.4f));
    EXPECT_GT(dot(dir, away), 0.99999f);
  });
  // A cylinder, measured on its tessellation: the unrolled straight line's direction, within 10
  // degrees away from the source and the rims.
  Shape cylinder;
  cylinder.kind = Shape::Kind::Cylinder;
  cylinder.radius = 0.8f;
  cylinder.height = 2.0f;
  Scene tube = scene_of(cylinder);
  tube.objects[0].geodesic_sources = {vec3(0.0f, 0.2f, -0.8f)};
  int side = 0;
  for_each_pixel(tube, [&](const Vec3f& dir, const Vec3f& p) {
    const float angle = std::atan2(p[0], -p[2]);  // from the source, around
    if (std::abs(p[1]) > 0.6f || std::hypot(0.8f * angle, p[1] - 0.2f) < 0.3f) return;
    const Vec3f around = vec3(std::cos(angle), 0.0f, std::sin(angle));
    const Vec3f exact = normalize(around * (0.8f * angle) + vec3(0.0f, p[1] - 0.2f, 0.0f));
    EXPECT_GT(dot(dir, exact), std::cos(10.0f * std::numbers::pi_v<float> / 180.0f)) << "at (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
    ++side;
  });
  EXPECT_GT(side, 100);
}

// Sources given as a region by a texture: a cap around an axis, on the analytic sphere (measured
// on its tessellation) and on an icosphere mesh; the distance is the great-circle distance to
// the cap's rim, within 2% of the half circumference, and 0 inside.
TEST_F(CurvatureInputs, GeodesicFromARegionIsTheDistanceToItsRim) {
  std::ofstream(texture_) << kGeodesic;
  const float r = 1.5f, rim = 0.5f;
  const Vec3f axis = normalize(vec3(0.3f, 1.0f, -0.6f));
  const std::string region = (dir_ / "cap.ptl").string();
  std::ofstream(region) << "varying vec3 P;\nuniform vec3 Axis = vec3(" << axis[0] << ", " << axis[1] << ", " << axis[2]
                        << ");\nvoid main() { gl_FragColor = vec4(vec3(step(" << std::cos(rim)
                        << ", dot(normalize(P), Axis))), 1.0); }\n";
  const auto to_rim = [&](const Vec3f& p) {
    return r * std::max(0.0f, std::acos(std::clamp(dot(normalize(p), axis), -1.0f, 1.0f)) - rim);
  };
  Shape sphere;
  sphere.radius = r;
  for (Scene scene : {scene_of(sphere), scene_of(mesh_shape(surface::testing::icosphere(5, r), "sphere.obj"))}) {
    scene.objects[0].geodesic_regions = {region};
    const auto pixels = geodesic_pixels(scene);
    ASSERT_GT(pixels.size(), 500u);
    int inside = 0;
    for (const auto& [d, p] : pixels) {
      EXPECT_NEAR(d, to_rim(p), 0.02f * std::numbers::pi_v<float> * r) << "at (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
      inside += to_rim(p) == 0.0f;
    }
    EXPECT_GT(inside, 50);
  }
  // A region no point of the surface is in is an error saying so.
  std::ofstream(region) << "void main() { gl_FragColor = vec4(0.0); }\n";
  Scene none = scene_of(sphere);
  none.objects[0].geodesic_regions = {region};
  try {
    render(none);
    ADD_FAILURE() << "rendered";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("its region textures mark no point of the surface"), std::string::npos) << e.what();
  }
}

TEST_F(CurvatureInputs, GeodesicWithoutSourcesIsAnErrorSayingHowToGiveThem) {
  std::ofstream(texture_) << kGeodesic;
  Shape sphere;
  try {
    render(scene_of(sphere));
    ADD_FAILURE() << "rendered";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("no sources for it (give --geodesic-from X,Y,Z or REGION.ptl, or geodesic_from"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(CurvatureInputs, AnInputOfTheWrongTypeIsAnErrorSayingWhich) {
  std::ofstream(texture_) << "in float principal;\nvoid main() { gl_FragColor = vec4(principal); }\n";
  Shape sphere;
  try {
    render(scene_of(sphere));
    ADD_FAILURE() << "rendered";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("'principal' is a vec2, (k1, k2)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace proctex::render
