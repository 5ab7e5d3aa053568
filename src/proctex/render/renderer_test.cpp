// The renderer end to end on small scenes: lighting, shadows, textures through the VM, filters,
// Fresnel, and the same bits for any thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "proctex/render/camera.h"
#include "proctex/render/detail/optics.h"
#include "proctex/render/detail/prepared.h"
#include "proctex/mesh/normals.h"
#include "proctex/render/film.h"
#include "proctex/render/renderer.h"
#include "proctex/render/scene_file.h"
#include "proctex/base/error.h"

namespace proctex::render {
namespace {

Scene sphere_on_plane(int size) {
  Scene scene;
  scene.settings.width = scene.settings.height = size;
  scene.camera.position = vec3(0.0f, 2.0f, -6.0f);
  scene.camera.look_at = vec3(0.0f, 0.0f, 0.0f);
  Light light;
  light.position = vec3(0.0f, 10.0f, 0.0f);  // straight above
  scene.lights.push_back(light);
  Object sphere;
  sphere.shape.kind = Shape::Kind::Sphere;
  sphere.transform = Affine::translate(vec3(0.0f, 1.0f, 0.0f));
  sphere.material.color = vec3(0.9f, 0.2f, 0.2f);
  scene.objects.push_back(sphere);
  Object ground;
  ground.shape.kind = Shape::Kind::Plane;
  ground.shape.plane_size = 10.0f;
  ground.material.color = vec3(0.8f, 0.8f, 0.8f);
  ground.material.specular = 0.0f;
  scene.objects.push_back(ground);
  return scene;
}

// The pixel a world point projects to.
std::array<int, 2> project(const Scene& scene, const Vec3f& p) {
  const CameraRays camera(scene.camera, scene.settings.width, scene.settings.height);
  // Search the film for the pixel whose ray passes closest to p (small images only).
  int best_x = 0, best_y = 0;
  float best = 1e30f;
  for (int y = 0; y < scene.settings.height; ++y)
    for (int x = 0; x < scene.settings.width; ++x) {
      const Vec3f d = normalize(camera.direction(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f));
      const Vec3f to = p - camera.origin();
      const float along = dot(to, d);
      const float off = length(to - d * along);
      if (off < best) {
        best = off;
        best_x = x;
        best_y = y;
      }
    }
  return {best_x, best_y};
}

TEST(Renderer, LightsTheObjectAndCastsItsShadow) {
  const Scene scene = sphere_on_plane(64);
  const RenderResult r = render(scene);
  const auto top = project(scene, vec3(0.0f, 1.9f, -0.3f));
  const auto shadow = project(scene, vec3(0.0f, 0.0f, -0.5f));  // under the sphere, seen past it
  const auto open = project(scene, vec3(2.5f, 0.0f, 0.0f));
  const float lit_red = r.color.at(top[0], top[1], 0);
  EXPECT_GT(lit_red, r.color.at(top[0], top[1], 1) * 2.0f);  // the sphere is red
  EXPECT_LT(r.color.at(shadow[0], shadow[1], 1), 0.5f * r.color.at(open[0], open[1], 1))
      << "the ground under the sphere should be in shadow";
  // Misses see the background.
  EXPECT_NEAR(r.color.at(0, 0, 2), scene.background.color[2], 1e-4f);
  EXPECT_GT(r.rays, 64.0 * 64.0);  // camera rays and shadow rays
}

TEST(Renderer, GlassLetsTheLightThrough) {
  Scene scene = sphere_on_plane(64);
  scene.objects[0].material.transmission = 1.0f;
  scene.objects[0].material.ior = 1.5f;
  const RenderResult r = render(scene);
  const auto under = project(scene, vec3(0.0f, 0.0f, -1.05f));  // just in front of the ball
  const auto open = project(scene, vec3(2.5f, 0.0f, 0.0f));
  EXPECT_GT(r.color.at(under[0], under[1], 1), 0.6f * r.color.at(open[0], open[1], 1))
      << "a transmissive object should not cast a black shadow";
}

TEST(Renderer, SameBitsForAnyThreadCount) {
  // Several 32-pixel tiles, with a filter whose margin reaches into the neighbouring tiles.
  Scene scene = sphere_on_plane(48);
  scene.settings.width = 100;
  scene.settings.height = 70;
  scene.settings.spp = 2;
  scene.settings.filter = Settings::Filter::Mitchell;
  RenderOptions one, two, three;
  one.threads = 1;
  two.threads = 2;
  three.threads = 3;
  one.aovs = two.aovs = three.aovs = true;
  const RenderResult a = render(scene, one), b = render(scene, two), c = render(scene, three);
  EXPECT_EQ(a.color.pixels, b.color.pixels);
  EXPECT_EQ(a.depth.pixels, b.depth.pixels);
  EXPECT_EQ(a.color.pixels, c.color.pixels);
  EXPECT_EQ(a.normal.pixels, c.normal.pixels);
}

TEST(Renderer, EveryPixelIsResolved) {
  // Sizes that are not whole tiles: each pixel, edges included, must see its samples.
  for (const auto filter :
       {Settings::Filter::Box, Settings::Filter::Gaussian, Settings::Filter::Mitchell}) {
    Scene scene;
    scene.settings.width = 75;
    scene.settings.height = 41;
    scene.settings.filter = filter;
    scene.background.color = vec3(0.25f, 0.5f, 0.75f);
    RenderOptions options;
    options.aovs = true;
    const RenderResult r = render(scene, options);
    ASSERT_EQ(r.color.width, 75);
    ASSERT_EQ(r.color.height, 41);
    int wrong = 0;
    for (int y = 0; y < 41; ++y)
      for (int x = 0; x < 75; ++x)
        for (int ch = 0; ch < 3; ++ch)
          wrong += std::abs(r.color.at(x, y, ch) - 0.25f * static_cast<float>(ch + 1)) > 1e-5f;
    EXPECT_EQ(wrong, 0) << "filter " << static_cast<int>(filter);
    EXPECT_EQ(r.depth.pixel_count(), 75u * 41u);
  }
}

// What render() says of a scene file whose parameters or mesh are wrong: the scene file's line
// and key, then what is wrong.
std::string render_error(const std::string& scene_text) {
  const auto dir = std::filesystem::temp_directory_path() / "proctex_renderer_errors";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "tinted.ptl") << "uniform float Gain = 1.0;\n"
                                       "void main() { gl_FragColor = vec4(Gain); }\n";
  std::ofstream(dir / "broken.obj") << "v 0 0 0\nv 1 0 0\nf 1 2 9\n";
  std::ofstream(dir / "scene.toml") << scene_text;
  try {
    const Scene scene = load_scene(dir / "scene.toml");
    render(scene);
  } catch (const UserError& e) {
    const std::string message = e.what();
    const std::string prefix = (dir / "scene.toml").string();
    return message.rfind(prefix, 0) == 0 ? "scene.toml" + message.substr(prefix.size()) : message;
  }
  return "";
}

bool starts_with(const std::string& text, const std::string& prefix) {
  return text.rfind(prefix, 0) == 0;
}

TEST(Renderer, SceneErrorsNameTheLineAndKey) {
  const std::string object = "[[objects]]\nshape = \"sphere\"\ntexture = \"tinted.ptl\"\n";
  const std::string unknown = render_error(object + "[objects.parameters]\nGain = 2\nGian = 3\n");
  EXPECT_TRUE(starts_with(unknown, "scene.toml:6:1: objects[0].parameters.Gian: the texture has "
                                   "no uniform 'Gian'; its uniforms are Gain"))
      << unknown;
  const std::string size = render_error(object + "[objects.parameters]\nGain = [1, 2]\n");
  EXPECT_TRUE(starts_with(size, "scene.toml:5:1: objects[0].parameters.Gain: 'Gain' is a float "
                                "with 1 component(s), got 2"))
      << size;
  const std::string mesh = render_error("[[objects]]\nshape = \"mesh\"\nfile = \"broken.obj\"\n");
  EXPECT_TRUE(starts_with(mesh, "scene.toml:3:8: objects[0].file: ")) << mesh;
  EXPECT_NE(mesh.find("vertex index out of range"), std::string::npos) << mesh;
}

TEST(Renderer, VertexColoursReachTheTextureAsCd) {
  const auto dir = std::filesystem::temp_directory_path() / "proctex_renderer_cd";
  std::filesystem::create_directories(dir);
  // A triangle facing the camera: red at (-2, 0), green at (2, 0), blue at (0, 3).
  std::ofstream(dir / "rgb.ply") << "ply\nformat ascii 1.0\nelement vertex 3\n"
                                    "property float x\nproperty float y\nproperty float z\n"
                                    "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                                    "element face 1\nproperty list uchar int vertex_indices\n"
                                    "end_header\n-2 0 0 255 0 0\n2 0 0 0 255 0\n0 3 0 0 0 255\n"
                                    "3 0 1 2\n";
  std::ofstream(dir / "cd.ptl") << "varying vec4 Cd;\nvoid main() { gl_FragColor = Cd; }\n";
  Scene scene;
  scene.settings.width = scene.settings.height = 40;
  scene.camera.position = vec3(0.0f, 1.0f, -6.0f);
  scene.camera.look_at = vec3(0.0f, 1.0f, 0.0f);
  Object mesh;
  mesh.shape.kind = Shape::Kind::Mesh;
  mesh.shape.mesh_path = (dir / "rgb.ply").string();
  mesh.texture = (dir / "cd.ptl").string();
  scene.objects.push_back(mesh);
  RenderOptions with_aovs;
  with_aovs.aovs = true;
  const RenderResult r = render(scene, with_aovs);
  // At the centroid the three colours mix equally; near a corner, that corner's colour leads.
  const auto centroid = project(scene, vec3(0.0f, 1.0f, 0.0f));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(r.albedo.at(centroid[0], centroid[1], c), 1.0f / 3.0f, 0.05f);
  const auto near_blue = project(scene, vec3(0.0f, 2.5f, 0.0f));
  EXPECT_GT(r.albedo.at(near_blue[0], near_blue[1], 2), 0.7f);
  EXPECT_LT(r.albedo.at(near_blue[0], near_blue[1], 0), 0.2f);
}

TEST(Renderer, AFittedMeshStandsOnTheDefaultGround) {
  // A wide, flat mesh (4 x 0.5 x 1): fitted, its largest side is 2 and its bottom at y = -1.
  const auto dir = std::filesystem::temp_directory_path() / "proctex_renderer_fit";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "slab.obj") << "v 0 3 0\nv 4 3 0\nv 4 3.5 1\nv 0 3.5 1\nf 1 2 3\nf 1 3 4\n";
  Scene scene;
  Object slab;
  slab.shape.kind = Shape::Kind::Mesh;
  slab.shape.mesh_path = (dir / "slab.obj").string();
  slab.shape.fit_mesh = true;
  scene.objects.push_back(slab);
  const detail::PreparedScene prepared = detail::prepare(scene);
  const mesh::Bounds box = mesh::bounds(prepared.objects[0].mesh);
  EXPECT_NEAR(box.lo[1], -1.0f, 1e-6f);
  EXPECT_NEAR(box.hi[1], -0.75f, 1e-6f);
  EXPECT_NEAR(box.lo[0], -1.0f, 1e-6f);
  EXPECT_NEAR(box.hi[0], 1.0f, 1e-6f);
  EXPECT_NEAR(box.lo[2] + box.hi[2], 0.0f, 1e-6f);
}

TEST(Renderer, TextureColourReachesTheFilm) {
  const auto dir = std::filesystem::temp_directory_path() / "proctex_renderer_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / "green.ptl";
  std::ofstream(path) << "void main() { gl_FragColor = vec4(0.1, 0.7, 0.2, 1.0); }\n";
  Scene scene = sphere_on_plane(32);
  scene.objects[0].texture = path.string();
  RenderOptions with_aovs;
  with_aovs.aovs = true;
  const RenderResult r = render(scene, with_aovs);
  const auto centre = project(scene, vec3(0.0f, 1.0f, -1.0f));
  EXPECT_NEAR(r.albedo.at(centre[0], centre[1], 0), 0.1f, 1e-4f);
  EXPECT_NEAR(r.albedo.at(centre[0], centre[1], 1), 0.7f, 1e-4f);
  EXPECT_GT(r.depth.at(centre[0], centre[1]), 4.0f);
  EXPECT_LT(r.depth.at(centre[0], centre[1]), 6.5f);
}

// The seed's solid texture problem: a deformed object must carry its texture along. The
// texture's colour is its input P, so the albedo seen at a pixel must be the undeformed point of
// the surface there: the world hit point (from the camera ray and the depth AOV) twisted back.
TEST(Renderer, DeformedObjectKeepsItsTexture) {
  const auto dir = std::filesystem::temp_directory_path() / "proctex_renderer_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / "position.ptl";
  std::ofstream(path) << "in vec3 P;\nvoid main() { gl_FragColor = vec4(P * 0.25 + 0.5, 1.0); }\n";
  Scene scene;
  scene.settings.width = scene.settings.height = 40;
  scene.settings.filter = Settings::Filter::Box;  // each pixel is its own sample
  scene.camera.position = vec3(0.0f, 1.0f, -5.0f);
  scene.lights.push_back(Light{});
  Object box;
  box.shape.kind = Shape::Kind::Box;
  box.shape.half_size = vec3(0.6f, 1.2f, 0.6f);
  box.texture = path.string();
  box.deformation.kind = Deformation::Kind::Twist;
  box.deformation.amount = 40.0f;  // degrees per unit of y
  scene.objects.push_back(box);
  RenderOptions with_aovs;
  with_aovs.aovs = true;
  const RenderResult r = render(scene, with_aovs);
  const CameraRays camera(scene.camera, 40, 40);
  int checked = 0;
  for (int y = 2; y < 38; y += 3) {
    for (int x = 2; x < 38; x += 3) {
      const float depth = r.depth.at(x, y);
      if (depth <= 0.0f) continue;
      // The box filter keeps the sample's own film position, which the jitter moved inside the
      // pixel; the pixel centre's ray lands within a pixel of it, so allow that much.
      const Vec3f d = normalize(camera.direction(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f));
      const Vec3f world = camera.origin() + d * depth;
      const float a = -40.0f * world[1] * 3.14159265f / 180.0f;
      const Vec3f rest = vec3(std::cos(a) * world[0] - std::sin(a) * world[2], world[1],
                              std::sin(a) * world[0] + std::cos(a) * world[2]);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(r.albedo.at(x, y, c), rest[c] * 0.25f + 0.5f, 0.03f) << x << "," << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 30);
}

// A texture that writes `out float height` bumps the normal by the height's gradient, found from
// the 2x2 pixel quads: a ramp h = 0.5 x on the plane y = 0 tilts the normal to (-0.5, 1, 0).
TEST(Renderer, BumpFromAHeightsGradient) {
  const auto dir = std::filesystem::temp_directory_path() / "proctex_renderer_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / "ramp.ptl";
  std::ofstream(path) << "in vec3 P;\nout float height;\n"
                         "void main() { height = 0.5 * P.x; gl_FragColor = vec4(0.5); }\n";
  Scene scene;
  scene.settings.width = scene.settings.height = 32;
  scene.camera.position = vec3(0.0f, 3.0f, -2.0f);
  scene.lights.push_back(Light{});
  Object plane;
  plane.shape.kind = Shape::Kind::Plane;
  plane.texture = path.string();
  scene.objects.push_back(plane);
  RenderOptions with_aovs;
  with_aovs.aovs = true;
  const RenderResult r = render(scene, with_aovs);
  const Vec3f expected = normalize(vec3(-0.5f, 1.0f, 0.0f));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(r.normal.at(16, 16, c), expected[c], 0.01f) << c;
}

TEST(Renderer, FresnelConservesEnergy) {
  for (float eta : {1.0f / 1.33f, 1.0f / 1.5f, 1.5f})
    for (float c = 0.05f; c <= 1.0f; c += 0.05f) {
      const float f = detail::fresnel(c, eta);
      EXPECT_GE(f, 0.0f);
      EXPECT_LE(f, 1.0f);
    }
  EXPECT_NEAR(detail::fresnel(1.0f, 1.0f / 1.5f), 0.04f, 1e-3f);  // ((n-1)/(n+1))^2 head-on
  EXPECT_NEAR(detail::fresnel(1e-3f, 1.0f / 1.5f), 1.0f, 0.02f);  // grazing: a mirror
  EXPECT_EQ(detail::fresnel(0.3f, 1.5f), 1.0f);                   // total internal reflection
}

TEST(Renderer, FiltersIntegrateToAPositiveWeight) {
  for (auto kind : {Settings::Filter::Box, Settings::Filter::Gaussian, Settings::Filter::Mitchell}) {
    const Filter filter(kind);
    EXPECT_GT(filter.weight(0.0f, 0.0f), 0.0f);
    EXPECT_EQ(filter.weight(filter.radius() + 0.01f, 0.0f), 0.0f);
    double sum = 0.0;
    for (float x = -3.0f; x <= 3.0f; x += 0.01f) sum += filter.weight(x, 0.0f) * 0.01;
    EXPECT_GT(sum, 0.0);
  }
  image::Image linear(2, 1, 3, 0.5f);
  EXPECT_NEAR(to_srgb(linear).pixels[0], 0.7354f, 1e-3f);
}

TEST(Film, ExposureAndToneMapShapeThePicture) {
  image::Image linear(3, 1, 3);
  const float values[] = {0.25f, 0.25f, 0.25f, 1.0f, 1.0f, 1.0f, 4.0f, 0.0f, 0.0f};
  std::copy(std::begin(values), std::end(values), linear.pixels.begin());
  Settings settings;
  settings.exposure = 1.0f;  // twice as bright: 0.25 shows as 0.5
  image::Image shown = to_display(linear, settings);
  EXPECT_NEAR(shown.pixels[0], 0.7354f, 1e-3f);
  EXPECT_NEAR(shown.pixels[3], 1.0f, 1e-6f);  // clamp: 2 clips
  settings.exposure = 0.0f;
  settings.tone_map = Settings::ToneMap::Reinhard;
  shown = to_display(linear, settings);
  const image::Image expected_grey = to_srgb(image::Image(1, 1, 3, 0.5f));  // L = 1 -> 1/2
  EXPECT_NEAR(shown.pixels[3], expected_grey.pixels[0], 1e-6f);
  // Red of luminance 0.85 rolls off to 4 / 1.85, still over 1 in red, and stays pure red.
  EXPECT_NEAR(shown.pixels[6], 1.0f, 1e-6f);
  EXPECT_EQ(shown.pixels[7], 0.0f);
  EXPECT_LT(shown.pixels[0], to_srgb(linear).pixels[0]);  // dark values darken a little too
}

}  // namespace
}  // namespace proctex::render

namespace proctex::render {
namespace {

TEST(CameraRays, MayReachOnlyBoxesInsideTheBlocksPyramid) {
  Camera c;
  c.position = vec3(0.0f, 0.0f, -5.0f);
  c.look_at = vec3(0.0f, 0.0f, 0.0f);
  const CameraRays camera(c, 64, 64);
  const Vec3f lower = vec3(-0.5f, -0.5f, -0.5f), upper = vec3(0.5f, 0.5f, 0.5f);
  EXPECT_TRUE(camera.may_reach(28, 28, 36, 36, lower, upper));  // the centre block
  EXPECT_FALSE(camera.may_reach(0, 0, 8, 8, lower, upper));     // a corner block
  // The box just inside a block's edge still counts.
  const Vec3f d = camera.direction(8.0f, 32.0f);
  const Vec3f edge = c.position + d * (5.0f / d[2]);
  EXPECT_TRUE(camera.may_reach(0, 28, 8, 36, edge - vec3(0.01f, 0.01f, 0.01f),
                               edge + vec3(0.01f, 0.01f, 0.01f)));
  EXPECT_FALSE(camera.may_reach(0, 28, 8, 36, edge + vec3(0.02f, -0.01f, -0.01f),
                                edge + vec3(0.04f, 0.01f, 0.01f)));
  // Behind the camera, and an empty box: never.
  EXPECT_FALSE(camera.may_reach(28, 28, 36, 36, lower - vec3(0, 0, 10), upper - vec3(0, 0, 10)));
  EXPECT_FALSE(camera.may_reach(28, 28, 36, 36, upper, lower));
}

}  // namespace
}  // namespace proctex::render
