#include "proctex/render/scene_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "proctex/base/error.h"
#include "proctex/texture/parameters.h"
#include "proctex/texture/texture.h"
#include "proctex/vm/parameter_values.h"

namespace proctex::render {
namespace {
namespace fs = std::filesystem;

// Message of the UserError that fn throws, or "" when it throws none.
template <typename Fn>
std::string error_of(Fn&& fn) {
  try {
    fn();
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

std::string parse_error(std::string_view text) {
  return error_of([&] { parse_scene(text, "scene.toml"); });
}

// The message must start with `prefix` (the "file:line:col: key: what" part tests pin down).
#define EXPECT_ERROR_PREFIX(text, prefix)                                          \
  do {                                                                             \
    const std::string message_ = parse_error(text);                                \
    EXPECT_EQ(message_.substr(0, std::string(prefix).size()), prefix) << message_; \
  } while (0)

void expect_near(const Vec3f& actual, const Vec3f& expected) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], 1e-5f) << "component " << i;
}

// A scratch directory with the files a scene refers to.
class SceneFileFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    static int counter = 0;
    dir_ = fs::temp_directory_path() / ("proctex_scene_file_test_" + std::to_string(::getpid()) +
                                        "_" + std::to_string(counter++));
    fs::create_directories(dir_ / "scenes");
    fs::create_directories(dir_ / "textures");
    fs::create_directories(dir_ / "meshes");
    for (const char* name : {"textures/marble.ptl", "scenes/sky.ptl", "meshes/bunny.obj"})
      std::ofstream(dir_ / name) << "// placeholder\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string in_dir(const std::string& name) const {
    return (dir_ / name).lexically_normal().string();
  }
  fs::path scene_path() const { return dir_ / "scenes" / "scene.toml"; }

  fs::path dir_;
};

constexpr std::string_view kFullScene = R"([camera]
position = [1, 2, -3]
look_at = [0, 0.5, 0]
up = [0, 1, 0]
fov = 35

[settings]
width = 320
height = 200
spp = 3
filter = "mitchell"
max_depth = 6
ambient = 0.1
exposure = -0.5
tone_map = "reinhard"

[background]
texture = "sky.ptl"

[[lights]]
type = "point"
position = [-5, 8, -6]
color = [1, 0.9, 0.8]
intensity = 2

[[lights]]
type = "directional"
direction = [0.5, -1, 0.25]
intensity = 0.5
shadows = false

[[objects]]
name = "donut"
shape = "torus"
radius = 1.2
minor_radius = 0.3
texture = "../textures/marble.ptl"
translate = [0, 0.3, 0]
[objects.parameters]
Frequency = 4
Vein = [0.25, 0.22, 0.28]
Amplitude = 1.5
[objects.material]
diffuse = 0.7
specular = 0.5
roughness = 0.2
reflectivity = 0.1
transmission = 0.05
ior = 1.33
color = [0.9, 0.1, 0.2]
[objects.deform]
type = "twist"
amount = 30

[[objects]]
shape = "sphere"
radius = 0.5

[[objects]]
shape = "plane"
size = 4
axis = "z"

[[objects]]
shape = "box"
half_size = [1, 2, 3]

[[objects]]
shape = "cylinder"
radius = 0.4
height = 1.5

[[objects]]
shape = "lathe"
profile = [[0, 0], [1, 0.5], [0.5, 2], [0.45, 1.9]]  # may turn down: a wall with an inside

[[objects]]
shape = "vase"

[[objects]]
shape = "mesh"
file = "../meshes/bunny.obj"
[objects.deform]
type = "taper"
amount = -0.25
)";

TEST_F(SceneFileFiles, FullSceneParsesToItsValues) {
  const Scene scene = parse_scene(kFullScene, scene_path());

  expect_near(scene.camera.position, vec3(1, 2, -3));
  expect_near(scene.camera.look_at, vec3(0, 0.5f, 0));
  expect_near(scene.camera.up, vec3(0, 1, 0));
  EXPECT_FLOAT_EQ(scene.camera.fov_degrees, 35.0f);

  EXPECT_EQ(scene.settings.width, 320);
  EXPECT_EQ(scene.settings.height, 200);
  EXPECT_EQ(scene.settings.spp, 3);
  EXPECT_EQ(scene.settings.filter, Settings::Filter::Mitchell);
  EXPECT_EQ(scene.settings.max_depth, 6);
  EXPECT_FLOAT_EQ(scene.settings.ambient, 0.1f);
  EXPECT_FLOAT_EQ(scene.settings.exposure, -0.5f);
  EXPECT_EQ(scene.settings.tone_map, Settings::ToneMap::Reinhard);
  EXPECT_EQ(scene.background.texture, in_dir("scenes/sky.ptl"));

  ASSERT_EQ(scene.lights.size(), 2u);
  EXPECT_EQ(scene.lights[0].type, Light::Type::Point);
  expect_near(scene.lights[0].position, vec3(-5, 8, -6));
  expect_near(scene.lights[0].color, vec3(1, 0.9f, 0.8f));
  EXPECT_FLOAT_EQ(scene.lights[0].intensity, 2.0f);
  EXPECT_TRUE(scene.lights[0].shadows);
  EXPECT_EQ(scene.lights[1].type, Light::Type::Directional);
  expect_near(scene.lights[1].direction, vec3(0.5f, -1, 0.25f));
  EXPECT_FLOAT_EQ(scene.lights[1].intensity, 0.5f);
  EXPECT_FALSE(scene.lights[1].shadows);

  ASSERT_EQ(scene.objects.size(), 8u);
  const Object& donut = scene.objects[0];
  EXPECT_EQ(donut.name, "donut");
  EXPECT_EQ(donut.shape.kind, Shape::Kind::Torus);
  EXPECT_FLOAT_EQ(donut.shape.radius, 1.2f);
  EXPECT_FLOAT_EQ(donut.shape.minor_radius, 0.3f);
  EXPECT_EQ(donut.texture, in_dir("textures/marble.ptl"));
  // File order, not alphabetical.
  EXPECT_EQ(donut.parameters,
            (std::vector<std::string>{"Frequency=4", "Vein=0.25,0.22,0.28", "Amplitude=1.5"}));
  expect_near(donut.transform.point(vec3(1, 0, 0)), vec3(1, 0.3f, 0));
  EXPECT_FLOAT_EQ(donut.material.diffuse, 0.7f);
  EXPECT_FLOAT_EQ(donut.material.specular, 0.5f);
  EXPECT_FLOAT_EQ(donut.material.roughness, 0.2f);
  EXPECT_FLOAT_EQ(donut.material.reflectivity, 0.1f);
  EXPECT_FLOAT_EQ(donut.material.transmission, 0.05f);
  EXPECT_FLOAT_EQ(donut.material.ior, 1.33f);
  expect_near(donut.material.color, vec3(0.9f, 0.1f, 0.2f));
  EXPECT_EQ(donut.deformation.kind, Deformation::Kind::Twist);
  EXPECT_FLOAT_EQ(donut.deformation.amount, 30.0f);

  EXPECT_EQ(scene.objects[1].shape.kind, Shape::Kind::Sphere);
  EXPECT_FLOAT_EQ(scene.objects[1].shape.radius, 0.5f);
  EXPECT_TRUE(scene.objects[1].texture.empty());
  EXPECT_EQ(scene.objects[1].deformation.kind, Deformation::Kind::None);
  EXPECT_EQ(scene.objects[2].shape.kind, Shape::Kind::Plane);
  EXPECT_FLOAT_EQ(scene.objects[2].shape.plane_size, 4.0f);
  EXPECT_EQ(scene.objects[2].shape.plane_axis, 2);
  EXPECT_EQ(scene.objects[3].shape.kind, Shape::Kind::Box);
  expect_near(scene.objects[3].shape.half_size, vec3(1, 2, 3));
  EXPECT_EQ(scene.objects[4].shape.kind, Shape::Kind::Cylinder);
  EXPECT_FLOAT_EQ(scene.objects[4].shape.radius, 0.4f);
  EXPECT_FLOAT_EQ(scene.objects[4].shape.height, 1.5f);
  EXPECT_EQ(scene.objects[5].shape.kind, Shape::Kind::Lathe);
  ASSERT_EQ(scene.objects[5].shape.profile.size(), 4u);
  EXPECT_FLOAT_EQ(scene.objects[5].shape.profile[1][0], 1.0f);
  EXPECT_FLOAT_EQ(scene.objects[5].shape.profile[1][1], 0.5f);
  EXPECT_EQ(scene.objects[6].shape.kind, Shape::Kind::Lathe);
  EXPECT_TRUE(scene.objects[6].shape.profile.empty());  // the built-in vase
  EXPECT_EQ(scene.objects[7].shape.kind, Shape::Kind::Mesh);
  EXPECT_EQ(scene.objects[7].shape.mesh_path, in_dir("meshes/bunny.obj"));
  EXPECT_EQ(scene.objects[7].deformation.kind, Deformation::Kind::Taper);
  EXPECT_FLOAT_EQ(scene.objects[7].deformation.amount, -0.25f);
}

TEST_F(SceneFileFiles, LoadSceneReadsTheFileAndResolvesAgainstItsDirectory) {
  std::ofstream(scene_path()) << kFullScene;
  const Scene scene = load_scene(scene_path());
  EXPECT_EQ(scene.objects[0].texture, in_dir("textures/marble.ptl"));
  EXPECT_EQ(scene.background.texture, in_dir("scenes/sky.ptl"));
}

TEST_F(SceneFileFiles, AbsolutePathsAreKept) {
  const std::string text =
      "[[objects]]\nshape = \"sphere\"\ntexture = \"" + in_dir("textures/marble.ptl") + "\"\n";
  EXPECT_EQ(parse_scene(text, "elsewhere/scene.toml").objects[0].texture,
            in_dir("textures/marble.ptl"));
}

TEST_F(SceneFileFiles, MissingFileNamesTheFileLineAndKey) {
  const std::string path = scene_path().string();
  const std::string message = error_of([&] {
    parse_scene("[[objects]]\nshape = \"sphere\"\ntexture = \"marble.ptl\"\n", scene_path());
  });
  EXPECT_EQ(message, path + ":3:11: objects[0].texture: file not found: '" +
                         in_dir("scenes/marble.ptl") + "'");
  EXPECT_EQ(
      error_of([&] {
        parse_scene("[background]\ntexture = \"../textures\"\n[[objects]]\nshape = \"vase\"\n",
                    scene_path());
      }),
      path + ":2:11: background.texture: '" + in_dir("textures") + "' is a directory, not a file");
  EXPECT_EQ(error_of([&] {
              parse_scene("[[objects]]\nshape = \"mesh\"\nfile = \"nope.obj\"\n", scene_path());
            }),
            path + ":3:8: objects[0].file: file not found: '" + in_dir("scenes/nope.obj") + "'");
}

TEST_F(SceneFileFiles, SurfaceFieldsAreReadWithTheirOrigins) {
  std::ofstream(dir_ / "meshes" / "cells.ply") << "ply\n";
  const Scene scene = parse_scene(
      "[[objects]]\nshape = \"sphere\"\ntexture = \"../textures/marble.ptl\"\n[objects.fields]\n"
      "b = \"../meshes/cells.ply\"\nfur = \"../meshes/cells.ply:a\"\nflow = \"../meshes/cells.ply:u,v,w\"\n",
      scene_path());
  ASSERT_EQ(scene.objects[0].fields.size(), 3u);
  const FieldSource& b = scene.objects[0].fields[0];
  EXPECT_EQ(b.input, "b");
  EXPECT_EQ(b.property, "b");
  EXPECT_EQ(b.path, in_dir("meshes/cells.ply"));
  EXPECT_EQ(b.origin, scene_path().string() + ":5:5: objects[0].fields.b");
  EXPECT_EQ(scene.objects[0].fields[1].input, "fur");
  EXPECT_EQ(scene.objects[0].fields[1].property, "a");
  EXPECT_EQ(scene.objects[0].fields[2].input, "flow");  // a vector field's properties, one per component
  EXPECT_EQ(scene.objects[0].fields[2].property, "u,v,w");
  const std::string path = scene_path().string();
  EXPECT_EQ(error_of([&] {
              parse_scene("[[objects]]\nshape = \"sphere\"\n[objects.fields]\nb = \"x.ply\"\n", scene_path());
            }),
            path + ":3:10: objects[0].fields: give surface fields to a texture, but the object has no texture");
  EXPECT_EQ(error_of([&] {
              parse_scene("[[objects]]\nshape = \"sphere\"\ntexture = \"../textures/marble.ptl\"\n"
                          "fields = { b = \"gone.ply:b\" }\n", scene_path());
            }),
            path + ":4:16: objects[0].fields.b: file not found: '" + in_dir("scenes/gone.ply") + "'");
}

TEST_F(SceneFileFiles, GeodesicSourcesArePointsAndRegionTextures) {
  std::ofstream(dir_ / "textures" / "cap.ptl") << "// placeholder\n";
  const Scene scene = parse_scene(
      "[[objects]]\nshape = \"sphere\"\ngeodesic_from = [[0, 1, 0], \"../textures/cap.ptl\", [1, 0, 0]]\n", scene_path());
  ASSERT_EQ(scene.objects[0].geodesic_sources.size(), 2u);
  expect_near(scene.objects[0].geodesic_sources[1], vec3(1.0f, 0.0f, 0.0f));
  EXPECT_EQ(scene.objects[0].geodesic_regions, std::vector<std::string>{in_dir("textures/cap.ptl")});
  const std::string path = scene_path().string();
  EXPECT_EQ(error_of([&] { parse_scene("[[objects]]\nshape = \"sphere\"\ngeodesic_from = [\"gone.ptl\"]\n", scene_path()); }),
            path + ":3:18: objects[0].geodesic_from[0]: file not found: '" + in_dir("scenes/gone.ptl") + "'");
  EXPECT_EQ(error_of([&] { parse_scene("[[objects]]\nshape = \"sphere\"\ngeodesic_from = 3\n", scene_path()); }),
            path + ":3:17: objects[0].geodesic_from: expected an array of points [[x, y, z], ...] and region textures "
                   "\"REGION.ptl\", 1 to 10000 of them");
}

TEST(SceneFileLoad, UnreadableFileIsAUserError) {
  EXPECT_EQ(error_of([] { load_scene("/nonexistent/scene.toml"); }),
            "/nonexistent/scene.toml: cannot open: No such file or directory");
  const std::string directory = fs::temp_directory_path().string();
  EXPECT_EQ(error_of([&] { load_scene(directory); }).substr(0, directory.size() + 14),
            directory + ": cannot read:");
}

TEST(SceneFileDefaults, AbsentKeysKeepTheDefaultsOfSceneH) {
  const Scene scene = parse_scene("[[objects]]\nshape = \"sphere\"\n", "scene.toml");
  const Camera camera;
  expect_near(scene.camera.position, camera.position);
  expect_near(scene.camera.look_at, camera.look_at);
  EXPECT_EQ(scene.camera.fov_degrees, camera.fov_degrees);
  const Settings settings;
  EXPECT_EQ(scene.settings.width, settings.width);
  EXPECT_EQ(scene.settings.spp, settings.spp);
  EXPECT_EQ(scene.settings.filter, settings.filter);
  EXPECT_EQ(scene.settings.ambient, settings.ambient);
  expect_near(scene.background.color, Background{}.color);
  // No [[lights]]: the default light.
  ASSERT_EQ(scene.lights.size(), 1u);
  expect_near(scene.lights[0].position, Light{}.position);
  const Object& sphere = scene.objects[0];
  EXPECT_EQ(sphere.shape.radius, Shape{}.radius);
  EXPECT_EQ(sphere.material.ior, Material{}.ior);
  expect_near(sphere.transform.point(vec3(1, 2, 3)), vec3(1, 2, 3));
  EXPECT_TRUE(sphere.parameters.empty());
}

TEST(SceneFileDefaults, AnEmptyLightsArrayMeansNoLights) {
  EXPECT_TRUE(
      parse_scene("lights = []\n[[objects]]\nshape = \"sphere\"\n", "scene.toml").lights.empty());
}

TEST(SceneFileSettings, SizeSetsWidthAndHeight) {
  const Scene scene =
      parse_scene("[settings]\nsize = [640, 360]\n[[objects]]\nshape = \"sphere\"\n", "s.toml");
  EXPECT_EQ(scene.settings.width, 640);
  EXPECT_EQ(scene.settings.height, 360);
}

TEST(SceneFileTransform, ScaleThenRotateThenTranslate) {
  const Scene scene = parse_scene(R"([[objects]]
shape = "sphere"
translate = [1, 0, 0]
rotate = [0, 0, 90]
scale = 2
[[objects]]
shape = "sphere"
rotate = [90, 90, 0]
[[objects]]
shape = "box"
scale = [1, 2, 3]
)",
                                  "scene.toml");
  // (1,0,0) scaled to (2,0,0), turned about z to (0,2,0), moved to (1,2,0).
  expect_near(scene.objects[0].transform.point(vec3(1, 0, 0)), vec3(1, 2, 0));
  // About x first: (0,1,0) to (0,0,1), then about y to (1,0,0). (y first would give (0,0,1).)
  expect_near(scene.objects[1].transform.point(vec3(0, 1, 0)), vec3(1, 0, 0));
  expect_near(scene.objects[2].transform.point(vec3(1, 1, 1)), vec3(1, 2, 3));
}

constexpr std::string_view kSphereObject = "[[objects]]\nshape = \"sphere\"\n";

TEST(SceneFileParameters, NumbersArraysAndBooleansBecomeSettings) {
  fs::path texture = fs::temp_directory_path() /
                     ("proctex_scene_file_param_" + std::to_string(::getpid()) + ".ptl");
  std::ofstream(texture) << "// placeholder\n";
  const Scene scene =
      parse_scene("[[objects]]\nshape = \"sphere\"\ntexture = \"" + texture.string() +
                      "\"\n[objects.parameters]\nBrickColor = [1, 0.3, 0.2]\n"
                      "BrickSize = [0.25, 1e-3]\nOn = true\nScale = -2.5\n",
                  "scene.toml");
  fs::remove(texture);
  EXPECT_EQ(scene.objects[0].parameters,
            (std::vector<std::string>{"BrickColor=1,0.3,0.2", "BrickSize=0.25,0.001", "On=1",
                                      "Scale=-2.5"}));
}

TEST(SceneFileParameters, TheSkyTakesParametersAndEachSettingKnowsItsLine) {
  fs::path texture = fs::temp_directory_path() /
                     ("proctex_scene_file_sky_" + std::to_string(::getpid()) + ".ptl");
  std::ofstream(texture) << "// placeholder\n";
  const Scene scene = parse_scene("[background]\ntexture = \"" + texture.string() +
                                      "\"\n[background.parameters]\nHaze = 0.5\nSun = [1, 2, 3]\n" +
                                      std::string(kSphereObject),
                                  "scene.toml");
  fs::remove(texture);
  EXPECT_EQ(scene.background.parameters, (std::vector<std::string>{"Haze=0.5", "Sun=1,2,3"}));
  EXPECT_EQ(scene.background.parameter_origins,
            (std::vector<std::string>{"scene.toml:4:1: background.parameters.Haze",
                                      "scene.toml:5:1: background.parameters.Sun"}));
  EXPECT_TRUE(scene.objects[0].parameter_origins.empty());
}

// --- Errors: "FILE:LINE:COL: KEY: what is wrong" ---------------------------------------------

constexpr std::string_view kSphere = "[[objects]]\nshape = \"sphere\"\n";

std::string with_sphere(std::string_view text) { return std::string(text) + std::string(kSphere); }

TEST(SceneFileErrors, UnknownShapeListsTheKnownOnes) {
  EXPECT_EQ(parse_error("[[objects]]\nshape = \"donut\"\n"),
            "scene.toml:2:9: objects[0].shape: unknown shape 'donut' (known: sphere, torus, plane, "
            "box, cylinder, lathe, vase, mesh)");
  EXPECT_ERROR_PREFIX(std::string(kSphere) + "[[objects]]\nshape = 3\n",
                      "scene.toml:4:9: objects[1].shape: expected a string, got an integer");
  EXPECT_ERROR_PREFIX("[[objects]]\nname = \"x\"\n", "scene.toml:1:1: objects[0].shape: missing");
}

TEST(SceneFileErrors, UnknownKeysListTheKnownOnes) {
  EXPECT_EQ(parse_error(with_sphere("[camera]\nfov = 30\npositon = [1, 2, 3]\n")),
            "scene.toml:3:1: camera.positon: unknown key (known: position, look_at, up, fov)");
  EXPECT_ERROR_PREFIX(with_sphere("[camra]\n"),
                      "scene.toml:1:2: camra: unknown key (known: camera, ");
  EXPECT_ERROR_PREFIX(with_sphere("[settings]\nsamples = 4\n"),
                      "scene.toml:2:1: settings.samples: unknown key");
  EXPECT_ERROR_PREFIX(with_sphere("[[lights]]\npos = [1, 2, 3]\n"),
                      "scene.toml:2:1: lights[0].pos: unknown key");
  EXPECT_ERROR_PREFIX("[[objects]]\nshape = \"sphere\"\ncolour = [1, 0, 0]\n",
                      "scene.toml:3:1: objects[0].colour: unknown key");
  EXPECT_ERROR_PREFIX("[[objects]]\nshape = \"sphere\"\n[objects.material]\nshiny = 1\n",
                      "scene.toml:4:1: objects[0].material.shiny: unknown key (known: diffuse, ");
  EXPECT_ERROR_PREFIX(
      "[[objects]]\nshape = \"sphere\"\n[objects.deform]\ntype = \"bend\"\nangle = 1\n",
      "scene.toml:5:1: objects[0].deform.angle: unknown key (known: type, amount)");
  EXPECT_ERROR_PREFIX(with_sphere("[background]\ncolor = [0, 0, 0]\nsky = 1\n"),
                      "scene.toml:3:1: background.sky: unknown key");
}

TEST(SceneFileErrors, ShapeParametersMustBelongToTheShape) {
  EXPECT_EQ(
      parse_error("[[objects]]\nshape = \"box\"\nradius = 1\n"),
      "scene.toml:3:1: objects[0].radius: not a parameter of shape 'box' (it takes half_size)");
  EXPECT_ERROR_PREFIX(
      "[[objects]]\nshape = \"vase\"\nprofile = [[0, 0], [1, 1]]\n",
      "scene.toml:3:1: objects[0].profile: not a parameter of shape 'vase' (it takes none)");
  EXPECT_ERROR_PREFIX("[[objects]]\nshape = \"lathe\"\n",
                      "scene.toml:1:1: objects[0].profile: missing: a lathe needs profile");
  EXPECT_ERROR_PREFIX("[[objects]]\nshape = \"mesh\"\n",
                      "scene.toml:1:1: objects[0].file: missing");
  EXPECT_ERROR_PREFIX(
      "[[objects]]\nshape = \"lathe\"\nprofile = [[0, 0]]\n",
      "scene.toml:3:11: objects[0].profile: expected an array of at least 2 points");
  EXPECT_ERROR_PREFIX("[[objects]]\nshape = \"lathe\"\nprofile = [[0, 0], [1, 2, 3]]\n",
                      "scene.toml:3:20: objects[0].profile[1]: expected a point [r, y]");
  EXPECT_ERROR_PREFIX("[[objects]]\nshape = \"lathe\"\nprofile = [[0, 0], [-1, 2]]\n",
                      "scene.toml:3:21: objects[0].profile[1][0]: must be >= 0 (got -1)");
  EXPECT_ERROR_PREFIX("[[objects]]\nshape = \"lathe\"\nprofile = [[0, 1], [1, 0], [1, 0]]\n",
                      "scene.toml:3:28: objects[0].profile[2]: the same as the point before it");
}

TEST(SceneFileErrors, WrongTypes) {
  EXPECT_EQ(parse_error(with_sphere("[camera]\nposition = [1, 2]\n")),
            "scene.toml:2:12: camera.position: expected an array of 3 numbers, got 2 element(s)");
  EXPECT_ERROR_PREFIX(with_sphere("[camera]\nup = \"y\"\n"),
                      "scene.toml:2:6: camera.up: expected an array of 3 numbers, got a string");
  EXPECT_ERROR_PREFIX(with_sphere("[camera]\nlook_at = [0, \"a\", 0]\n"),
                      "scene.toml:2:15: camera.look_at[1]: expected a number, got a string");
  EXPECT_ERROR_PREFIX(with_sphere("[camera]\nfov = \"wide\"\n"),
                      "scene.toml:2:7: camera.fov: expected a number, got a string");
  EXPECT_ERROR_PREFIX(
      with_sphere("[settings]\nwidth = 100.0\n"),
      "scene.toml:2:9: settings.width: expected an integer, got a floating-point number");
  EXPECT_ERROR_PREFIX(with_sphere("[settings]\nsize = [100]\n"),
                      "scene.toml:2:8: settings.size: expected an array of 2 integers");
  EXPECT_ERROR_PREFIX(with_sphere("[[lights]]\nshadows = 1\n"),
                      "scene.toml:2:11: lights[0].shadows: expected true or false, got an integer");
  EXPECT_ERROR_PREFIX(with_sphere("camera = 3\n"),
                      "scene.toml:1:10: camera: expected a table, got an integer");
  EXPECT_ERROR_PREFIX(
      "[objects]\nshape = \"sphere\"\n",
      "scene.toml:1:1: objects: expected an array of tables ([[objects]]), got a table");
  EXPECT_ERROR_PREFIX(with_sphere("lights = [1]\n"),
                      "scene.toml:1:11: lights[0]: expected a table");
  EXPECT_ERROR_PREFIX(
      "[[objects]]\nshape = \"sphere\"\nscale = \"big\"\n",
      "scene.toml:3:9: objects[0].scale: expected a number or an array of 3 numbers");
  EXPECT_ERROR_PREFIX("[[objects]]\nshape = \"sphere\"\nname = 7\n",
                      "scene.toml:3:8: objects[0].name: expected a string, got an integer");
  EXPECT_ERROR_PREFIX(with_sphere("[camera]\nfov = nan\n"),
                      "scene.toml:2:7: camera.fov: expected a finite number");
}

TEST(SceneFileErrors, OutOfRangeValues) {
  EXPECT_EQ(parse_error(with_sphere("[camera]\nfov = 180\n")),
            "scene.toml:2:7: camera.fov: must be in (0, 180) (got 180)");
  EXPECT_ERROR_PREFIX(with_sphere("[camera]\nfov = 0\n"),
                      "scene.toml:2:7: camera.fov: must be in (0, 180)");
  EXPECT_EQ(parse_error(with_sphere("[settings]\nspp = 0\n")),
            "scene.toml:2:7: settings.spp: must be in [1, 256] (got 0)");
  EXPECT_ERROR_PREFIX(with_sphere("[settings]\nwidth = 0\n"),
                      "scene.toml:2:9: settings.width: must be in [1, 16384] (got 0)");
  EXPECT_ERROR_PREFIX(with_sphere("[settings]\nheight = 16385\n"),
                      "scene.toml:2:10: settings.height: must be in [1, 16384] (got 16385)");
  EXPECT_ERROR_PREFIX(with_sphere("[settings]\nsize = [10, 0]\n"),
                      "scene.toml:2:13: settings.size[1]: must be in [1, 16384]");
  EXPECT_ERROR_PREFIX(with_sphere("[settings]\nmax_depth = -1\n"),
                      "scene.toml:2:13: settings.max_depth: must be in [0, 64]");
  EXPECT_ERROR_PREFIX(with_sphere("[settings]\nambient = -0.5\n"),
                      "scene.toml:2:11: settings.ambient: must be >= 0 (got -0.5)");
  EXPECT_EQ(parse_error("[[objects]]\nshape = \"sphere\"\nradius = 0\n"),
            "scene.toml:3:10: objects[0].radius: must be > 0 (got 0)");
  EXPECT_ERROR_PREFIX("[[objects]]\nshape = \"torus\"\nminor_radius = -1\n",
                      "scene.toml:3:16: objects[0].minor_radius: must be > 0");
  EXPECT_ERROR_PREFIX("[[objects]]\nshape = \"box\"\nhalf_size = [1, 0, 1]\n",
                      "scene.toml:3:17: objects[0].half_size[1]: must be > 0");
  EXPECT_ERROR_PREFIX("[[objects]]\nshape = \"plane\"\nsize = -1\n",
                      "scene.toml:3:8: objects[0].size: must be >= 0");
  EXPECT_ERROR_PREFIX(with_sphere("[settings]\ntone_map = \"aces\"\n"),
                      "scene.toml:2:12: settings.tone_map: unknown tone map 'aces' (known: clamp, "
                      "reinhard)");
  EXPECT_ERROR_PREFIX("[[objects]]\nshape = \"plane\"\naxis = \"w\"\n",
                      "scene.toml:3:8: objects[0].axis: unknown axis 'w' (known: x, y, z)");
  EXPECT_ERROR_PREFIX("[[objects]]\nshape = \"sphere\"\naxis = \"z\"\n",
                      "scene.toml:3:1: objects[0].axis: not a parameter of shape 'sphere'");
  EXPECT_ERROR_PREFIX("[[objects]]\nshape = \"sphere\"\n[objects.material]\nior = 0\n",
                      "scene.toml:4:7: objects[0].material.ior: must be > 0 (got 0)");
  EXPECT_ERROR_PREFIX("[[objects]]\nshape = \"sphere\"\n[objects.material]\nroughness = 0\n",
                      "scene.toml:4:13: objects[0].material.roughness: must be in (0, 1]");
  EXPECT_ERROR_PREFIX(
      "[[objects]]\nshape = \"sphere\"\n[objects.material]\nreflectivity = 1.5\n",
      "scene.toml:4:16: objects[0].material.reflectivity: must be in [0, 1] (got 1.5)");
  EXPECT_ERROR_PREFIX("[[objects]]\nshape = \"sphere\"\n[objects.material]\ncolor = [1, -1, 0]\n",
                      "scene.toml:4:13: objects[0].material.color[1]: must be >= 0");
  EXPECT_ERROR_PREFIX(with_sphere("[[lights]]\nintensity = -1\n"),
                      "scene.toml:2:13: lights[0].intensity: must be >= 0");
  EXPECT_ERROR_PREFIX(with_sphere("[[lights]]\ntype = \"directional\"\ndirection = [0, 0, 0]\n"),
                      "scene.toml:3:13: lights[0].direction: must not be zero");
  EXPECT_ERROR_PREFIX("[[objects]]\nshape = \"sphere\"\nscale = [1, 0, 1]\n",
                      "scene.toml:3:9: objects[0].scale: must not be zero");
  EXPECT_ERROR_PREFIX(with_sphere("[camera]\nposition = [0, 1, 0]\nlook_at = [0, 1, 0]\n"),
                      "scene.toml:3:11: camera.look_at: equals camera.position");
  EXPECT_ERROR_PREFIX(with_sphere("[camera]\nposition = [0, 5, 0]\n"),
                      "scene.toml:1:1: camera.up: zero or parallel to the view direction");
}

TEST(SceneFileErrors, UnknownNames) {
  EXPECT_EQ(
      parse_error(with_sphere("[settings]\nfilter = \"tent\"\n")),
      "scene.toml:2:10: settings.filter: unknown filter 'tent' (known: box, gaussian, mitchell)");
  EXPECT_EQ(
      parse_error(with_sphere("[[lights]]\ntype = \"spot\"\n")),
      "scene.toml:2:8: lights[0].type: unknown light type 'spot' (known: point, directional)");
  EXPECT_EQ(parse_error("[[objects]]\nshape = \"sphere\"\n[objects.deform]\ntype = \"melt\"\n"),
            "scene.toml:4:8: objects[0].deform.type: unknown deformation 'melt' (known: twist, "
            "bend, taper)");
  EXPECT_ERROR_PREFIX("[[objects]]\nshape = \"sphere\"\n[objects.deform]\namount = 1\n",
                      "scene.toml:3:1: objects[0].deform.type: missing");
}

TEST(SceneFileErrors, ConflictingKeys) {
  EXPECT_ERROR_PREFIX(
      with_sphere("[settings]\nwidth = 10\nsize = [10, 10]\n"),
      "scene.toml:3:8: settings.size: give either size or width and height, not both");
  EXPECT_ERROR_PREFIX(with_sphere("[background]\ncolor = [0, 0, 0]\ntexture = \"sky.ptl\"\n"),
                      "scene.toml:3:1: background.texture: give either color or texture, not both");
  EXPECT_ERROR_PREFIX(with_sphere("[[lights]]\ndirection = [0, -1, 0]\n"),
                      "scene.toml:2:1: lights[0].direction: a point light has no direction");
  EXPECT_ERROR_PREFIX(with_sphere("[[lights]]\ntype = \"directional\"\nposition = [0, 1, 0]\n"),
                      "scene.toml:3:1: lights[0].position: a directional light has no position");
  EXPECT_ERROR_PREFIX(with_sphere("[background.parameters]\nScale = 2\n"),
                      "scene.toml:1:13: background.parameters: set the uniforms of a texture, but "
                      "the background has no texture");
  EXPECT_ERROR_PREFIX(
      "[[objects]]\nshape = \"sphere\"\n[objects.parameters]\nScale = 2\n",
      "scene.toml:3:10: objects[0].parameters: set the uniforms of a texture, but the "
      "object has no texture");
  EXPECT_ERROR_PREFIX(
      "[[objects]]\nname = \"a\"\nshape = \"sphere\"\n[[objects]]\nname = \"a\"\nshape = \"box\"\n",
      "scene.toml:5:8: objects[1].name: 'a' is also the name of objects[0]");
}

TEST(SceneFileErrors, BadParameters) {
  fs::path texture =
      fs::temp_directory_path() / ("proctex_scene_file_bad_" + std::to_string(::getpid()) + ".ptl");
  std::ofstream(texture) << "// placeholder\n";
  const std::string head = "[[objects]]\nshape = \"sphere\"\ntexture = \"" + texture.string() +
                           "\"\n[objects.parameters]\n";
  EXPECT_ERROR_PREFIX(
      head + "Color = \"red\"\n",
      "scene.toml:5:9: objects[0].parameters.Color: expected a number or an array of "
      "numbers, got a string");
  EXPECT_ERROR_PREFIX(head + "Color = []\n",
                      "scene.toml:5:9: objects[0].parameters.Color: expected a number");
  EXPECT_ERROR_PREFIX(
      head + "Color = [1, \"g\"]\n",
      "scene.toml:5:13: objects[0].parameters.Color[1]: expected a number, got a string");
  EXPECT_ERROR_PREFIX(head + "\"Brick Color\" = 1\n",
                      "scene.toml:5:1: objects[0].parameters.Brick Color: not a uniform name");
  fs::remove(texture);
}

TEST(SceneFileErrors, EmptyScenesAreErrors) {
  EXPECT_EQ(parse_error("[camera]\nfov = 30\n"),
            "scene.toml:1:1: objects: missing: a scene needs at least one object ([[objects]] with "
            "a shape)");
  EXPECT_ERROR_PREFIX("objects = []\n",
                      "scene.toml:1:11: objects: empty: a scene needs at least one object");
}

TEST(SceneFileErrors, SyntaxErrorsCarryTomlsPosition) {
  EXPECT_EQ(parse_error("[camera]\nfov = \n"),
            "scene.toml:2:7: syntax error: Error while parsing key-value pair: expected value, saw "
            "'\\n'");
  EXPECT_ERROR_PREFIX("[camera]\nfov = 1\nfov = 2\n", "scene.toml:3:");
}

// The texture compiles and takes the settings (a misspelled uniform fails here, not at render).
void expect_texture_takes(const std::string& path, const std::vector<std::string>& settings) {
  const texture::CompileResult compiled = texture::Texture::load(path);
  ASSERT_TRUE(compiled.texture) << compiled.formatted();
  vm::ParameterValues values(compiled.texture->executable());
  EXPECT_EQ(error_of([&] { texture::apply_settings(values, settings); }), "") << path;
}

// Every example scene in the repository loads, and its textures compile and take their
// parameters: examples are tests, so they cannot rot.
TEST(SceneFileExamples, EveryExampleSceneLoads) {
  const fs::path directory = fs::path(PROCTEX_SOURCE_DIR) / "examples" / "scenes";
  int count = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(directory)) {
    if (entry.path().extension() != ".toml") continue;
    ++count;
    SCOPED_TRACE(entry.path().string());
    Scene scene;
    ASSERT_EQ(error_of([&] { scene = load_scene(entry.path()); }), "");
    if (!scene.background.texture.empty())
      expect_texture_takes(scene.background.texture, scene.background.parameters);
    for (const Object& object : scene.objects)
      if (!object.texture.empty()) expect_texture_takes(object.texture, object.parameters);
  }
  EXPECT_GE(count, 2);
}

// The complete example at the top of docs/scene.md parses, as if it were in examples/scenes/.
TEST(SceneFileExamples, TheDocumentedExampleLoads) {
  std::ifstream in(fs::path(PROCTEX_SOURCE_DIR) / "docs" / "scene.md");
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t begin = doc.find("```toml\n");
  ASSERT_NE(begin, std::string::npos);
  const std::size_t end = doc.find("```", begin + 8);
  ASSERT_NE(end, std::string::npos);
  const std::string text = doc.substr(begin + 8, end - begin - 8);
  const fs::path as_if = fs::path(PROCTEX_SOURCE_DIR) / "examples" / "scenes" / "docs_example.toml";
  Scene scene;
  ASSERT_EQ(error_of([&] { scene = parse_scene(text, as_if); }), "");
  EXPECT_EQ(scene.lights.size(), 2u);
  EXPECT_EQ(scene.objects.size(), 2u);
}

}  // namespace
}  // namespace proctex::render
