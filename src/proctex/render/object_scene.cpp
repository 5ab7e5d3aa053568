#include "proctex/render/object_scene.h"

#include <filesystem>

#include "proctex/base/error.h"
#include "proctex/base/transform.h"

namespace proctex::render {

Scene object_scene(const std::string& texture, const std::string& shape,
                   const std::vector<std::string>& parameters) {
  Scene scene;
  scene.lights.push_back(Light{});
  Object object;
  object.texture = texture;
  object.parameters = parameters;
  object.name = shape;
  float bottom = -1.0f;
  if (shape == "torus") {
    object.shape.kind = Shape::Kind::Torus;
    bottom = -object.shape.minor_radius;
  } else if (shape == "sphere") {
    object.shape.kind = Shape::Kind::Sphere;
  } else if (shape == "plane") {
    // A wall facing the camera, standing on the ground: the plane z = 0, where 2D textures
    // (drawing in P.xy, like the seed's brick shader) show.
    object.shape.kind = Shape::Kind::Plane;
    object.shape.plane_size = 1.5f;
    object.shape.plane_axis = 2;
    bottom = -1.5f;
  } else if (shape == "box") {
    object.shape.kind = Shape::Kind::Box;
    object.shape.half_size = vec3(0.8f, 0.8f, 0.8f);
    object.transform = Affine::rotate(vec3(0, 1, 0), 30.0f);
    bottom = -0.8f;
  } else if (shape == "cylinder") {
    object.shape.kind = Shape::Kind::Cylinder;
    object.shape.radius = 0.7f;
    object.shape.height = 1.6f;
    bottom = -0.8f;
  } else if (shape == "vase") {
    object.shape.kind = Shape::Kind::Lathe;  // the built-in vase profile
    // The profile is about 1.04 tall, standing on y = 0: 2.5 tall, centred on the origin.
    object.transform = Affine::translate(vec3(0.0f, -1.2f, 0.0f)) * Affine::scale(vec3(2.4f, 2.4f, 2.4f));
    bottom = -1.2f;
  } else {
    if (!std::filesystem::exists(shape))
      throw UserError("--object " + shape +
                      ": neither a shape (torus, sphere, plane, vase, box, cylinder) nor an existing "
                      "mesh file");
    object.shape.kind = Shape::Kind::Mesh;
    object.shape.mesh_path = shape;
    object.shape.fit_mesh = true;
  }
  scene.objects.push_back(object);
  {
    Object ground;
    ground.name = "ground";
    ground.shape.kind = Shape::Kind::Plane;
    ground.shape.plane_size = 0.0f;  // unbounded: it meets the horizon
    ground.transform = Affine::translate(vec3(0.0f, bottom, 0.0f));
    ground.material.color = vec3(0.55f, 0.55f, 0.5f);
    ground.material.specular = 0.0f;
    scene.objects.push_back(ground);
  }
  return scene;
}

std::optional<Settings::Filter> parse_filter(std::string_view name) {
  if (name == "gaussian") return Settings::Filter::Gaussian;
  if (name == "mitchell") return Settings::Filter::Mitchell;
  if (name == "box") return Settings::Filter::Box;
  return std::nullopt;
}

std::optional<Settings::ToneMap> parse_tone_map(std::string_view name) {
  if (name == "clamp") return Settings::ToneMap::Clamp;
  if (name == "reinhard") return Settings::ToneMap::Reinhard;
  return std::nullopt;
}

}  // namespace proctex::render
