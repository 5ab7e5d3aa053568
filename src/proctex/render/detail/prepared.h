#pragma once
// A scene made ready to render: each object's texture compiled with its parameter values, its
// transforms inverted, its triangles (lathes, vases and meshes) in object space, and which of
// the texture's optional material outputs exist.
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "proctex/base/transform.h"
#include "proctex/mesh/mesh.h"
#include "proctex/render/detail/geometry_inputs.h"
#include "proctex/render/scene.h"
#include "proctex/surface/field.h"
#include "proctex/surface/field_files.h"
#include "proctex/texture/conventions.h"
#include "proctex/texture/texture.h"
#include "proctex/vm/parameter_values.h"

namespace proctex::render::detail {

// The optional outputs a texture may write to override the object's material.
inline constexpr const char* kMaterialOutputs[] = {"specular", "roughness", "reflectivity",
                                                   "transmission", "ior"};
inline constexpr int kMaterialOutputCount = 5;

struct PreparedTexture {
  std::shared_ptr<const texture::Texture> texture;
  std::optional<vm::ParameterValues> parameters;
  bool has_output[kMaterialOutputCount] = {};
  bool has_normal = false;  // writes Nout
  bool has_height = false;  // writes `out float height`: bump mapping from its gradient
};

struct PreparedObject {
  const Object* source = nullptr;
  Affine to_world, to_object;
  bool identity = false;              // to_world is the identity: no transforms per hit
  bool triangles = false;             // tessellated (lathe, vase, mesh): `mesh` holds them
  mesh::TriangleMesh mesh;            // object space (deformed, when the object has a deformation)
  std::vector<Vec3f> rest;            // deformed objects: each vertex before the deformation
  // A torus traced as a fine mesh (Embree's triangle kernels are several times faster than the
  // quartic), whose hits are then projected onto the true surface for the shading point,
  // normal and uv.
  bool projected_torus = false;
  bool needs_uv = false;              // the texture reads `uv`
  bool needs_color = false;           // the texture reads `Cd` and the mesh has vertex colours
  PreparedTexture texture;            // empty texture: the material's colour
  // A mesh fitted for --object: object-space points are p * fit_scale + fit_offset of the file's.
  float fit_scale = 1.0f;
  Vec3f fit_offset{};
  std::vector<surface::BoundField> fields;  // one per field input of the texture from files
  // The texture's inputs computed from the surface (geometry_inputs.h), by binding name; for
  // triangles the curvature at each vertex (none for the projected torus, which is analytic) and
  // the geodesic distance at each vertex (the projected torus's too); for cylinders and boxes
  // the distance on their tessellation, looked up by position (and its direction's x, y, z).
  std::vector<std::pair<std::string, GeometryInput>> geometry_inputs;
  bool needs_curvature = false, needs_geodesic = false, needs_geodesic_dir = false;
  std::vector<surface::Curvature> vertex_curvature;
  std::vector<float> vertex_geodesic;
  std::vector<Vec3f> vertex_geodesic_dir;  // with vertex_geodesic (surface::geodesic_direction)
  std::shared_ptr<const surface::CellSamples> geodesic_samples;
  std::vector<Vec3f> geodesic_sources;  // object space
};

struct PreparedScene {
  const Scene* scene = nullptr;
  std::vector<PreparedObject> objects;
  PreparedTexture sky;
};

// Loads textures and meshes. UserError (naming the object and file) for a texture that does not
// compile, a bad parameter setting, or a mesh that cannot be read.
PreparedScene prepare(const Scene& scene, const texture::FrameInputs& frame = {});

}  // namespace proctex::render::detail
