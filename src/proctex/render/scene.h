#pragma once
// A scene as plain data: what `proctex render` draws. Built by the command line
// (`--object torus` and friends) or read from a TOML scene file (scene_file.h); the renderer
// (renderer.h) turns it into Embree geometry and shading batches. Units are arbitrary; y is up.
#include <string>
#include <utility>
#include <vector>

#include "proctex/base/transform.h"
#include "proctex/base/vec.h"
#include "proctex/surface/field_files.h"

namespace proctex::render {

struct Camera {
  Vec3f position = vec3(0.0f, 3.2f, -4.2f);
  Vec3f look_at = vec3(0.0f, 0.0f, 0.0f);
  Vec3f up = vec3(0.0f, 1.0f, 0.0f);
  float fov_degrees = 40.0f;  // vertical field of view
};

struct Light {
  enum class Type { Point, Directional } type = Type::Point;
  Vec3f position = vec3(-5.0f, 8.0f, -6.0f);  // Point
  Vec3f direction = vec3(0.5f, -1.0f, 0.6f);  // Directional: the way the light travels
  Vec3f color = vec3(1.0f, 1.0f, 1.0f);
  float intensity = 1.0f;
  bool shadows = true;
};

// Shapes in object space, centred on the origin, y up.
struct Shape {
  enum class Kind { Sphere, Torus, Plane, Box, Cylinder, Lathe, Mesh } kind = Kind::Sphere;
  float radius = 1.0f;          // sphere, cylinder; torus: the major radius (centre to tube centre)
  float minor_radius = 0.42f;   // torus: the tube's radius
  float height = 2.0f;          // cylinder (along y, from -height/2 to height/2, capped)
  Vec3f half_size = vec3(1.0f, 1.0f, 1.0f);  // box
  float plane_size = 0.0f;      // plane: half the side of the square; 0 = unbounded
  // plane: the axis of its normal: 1 (y), the ground y = 0, seen in (x, z); 2 (z), the wall
  // z = 0, seen in (x, y), where 2D textures (P.xy, MCposition) draw; 0 (x), the plane x = 0
  int plane_axis = 1;
  std::vector<Vec2f> profile;   // lathe: (radius, y) points, bottom to top, revolved about y
  std::string mesh_path;        // mesh: a file Assimp reads (OBJ, PLY, OFF, STL, glTF)
  std::string mesh_origin;      // where mesh_path was written, "FILE:LINE:COL: KEY", or empty
  bool fit_mesh = false;        // mesh: largest extent 2, centred on the y axis, bottom at y = -1
};

// Moves the surface but not the texture: the texture is looked up at the undeformed (rest)
// point Pref, so it sticks to the object.
struct Deformation {
  enum class Kind { None, Twist, Bend, Taper } kind = Kind::None;
  float amount = 0.0f;  // twist: degrees per unit of y; bend: radians per unit of y;
                        // taper: scale change per unit of y (x and z scale by 1 + amount y)
};

// Surface response; a texture's optional outputs of the same names override these per point.
struct Material {
  float diffuse = 0.8f;
  float specular = 0.3f;       // Blinn-Phong highlight weight
  float roughness = 0.15f;     // highlight width; exponent 2 / roughness^2 - 2
  float reflectivity = 0.0f;   // mirror reflection weight (Fresnel-scaled when ior > 1)
  float transmission = 0.0f;   // refraction weight
  float ior = 1.5f;            // index of refraction
  Vec3f color = vec3(0.8f, 0.8f, 0.8f);  // used when the object has no texture
};

// A surface field an object carries (values at cells, e.g. `proctex rd --mesh` output), given
// to its texture as a field input (`in float b;`), looked up at the rest point by Turk's
// weighted sum (surface/field.h).
using FieldSource = surface::FieldRequest;

struct Object {
  std::string name;
  Shape shape;
  Affine transform;                    // object to world
  std::string texture;                 // path of a PTL texture; empty: the material's colour
  std::vector<std::string> parameters; // "NAME=VALUE" settings for the texture's uniforms
  // Where each setting was written, "FILE:LINE:COL: KEY", for error messages; empty, or an
  // empty entry, for settings from the command line (named as --set) or from code.
  std::vector<std::string> parameter_origins;
  Deformation deformation;
  Material material;
  std::vector<FieldSource> fields;
  // Meshes: the radius over which the curvature inputs are averaged (surface/curvature.h), in the
  // mesh file's units; 0: each vertex's own ring.
  float curvature_scale = 0.0f;
  // Where the texture's `in float geodesic;` is 0: points on (or near) the surface, in object
  // space (a fitted mesh's: in the file's coordinates).
  std::vector<Vec3f> geodesic_sources;
  // And regions where it is 0: paths of PTL textures marking them (texture/region.h), shaded at
  // the same coordinates.
  std::vector<std::string> geodesic_regions;
};

struct Background {
  Vec3f color = vec3(0.05f, 0.05f, 0.07f);
  std::string texture;  // a PTL sky: evaluated with P = the ray's direction; empty: color
  std::vector<std::string> parameters;         // as Object's
  std::vector<std::string> parameter_origins;  // as Object's
};

struct Settings {
  int width = 512, height = 512;
  int spp = 1;                          // spp x spp stratified samples per pixel
  enum class Filter { Box, Gaussian, Mitchell } filter = Filter::Gaussian;
  int max_depth = 4;                    // reflection/refraction bounces
  float ambient = 0.08f;
  // How the linear image becomes an 8-bit picture (PNG; EXR keeps the linear values): scaled by
  // 2^exposure, then `clamp` clips at 1, `reinhard` maps luminance L to L / (1 + L) (keeping the
  // hue), so that highlights roll off instead of clipping.
  float exposure = 0.0f;
  enum class ToneMap { Clamp, Reinhard } tone_map = ToneMap::Clamp;
};

struct Scene {
  Camera camera;
  std::vector<Light> lights;
  std::vector<Object> objects;
  Background background;
  Settings settings;
};

}  // namespace proctex::render
