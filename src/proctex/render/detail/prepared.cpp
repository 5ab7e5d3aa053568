#include "proctex/render/detail/prepared.h"

#include <algorithm>

#include "proctex/base/error.h"
#include "proctex/mesh/mesh_io.h"
#include "proctex/mesh/normals.h"
#include "proctex/render/deformation.h"
#include "proctex/render/detail/fields.h"
#include "proctex/render/lathe.h"
#include "proctex/render/tessellate.h"
#include "proctex/texture/parameters.h"

namespace proctex::render::detail {
namespace {

// `origins`, where given, says where each setting was written (see Object::parameter_origins).
PreparedTexture prepare_texture(const std::string& path, const std::vector<std::string>& settings,
                                const std::vector<std::string>& origins, const std::string& owner,
                                const texture::FrameInputs& frame) {
  PreparedTexture out;
  if (path.empty()) return out;
  texture::CompileResult compiled = texture::Texture::load(path);
  if (!compiled.texture)
    throw UserError(owner + ": the texture does not compile:\n" + compiled.formatted());
  out.texture = compiled.texture;
  out.parameters.emplace(out.texture->executable());
  texture::bind_conventions(*out.parameters, frame);  // the settings below win over them
  for (std::size_t i = 0; i < settings.size(); ++i) {
    try {
      texture::apply_setting(*out.parameters, settings[i]);
    } catch (const UserError& e) {
      if (i < origins.size() && !origins[i].empty()) throw UserError(origins[i] + ": " + e.what());
      throw UserError(owner + ": --set " + settings[i] + ": " + e.what());
    }
  }
  for (const ir::Output& o : out.texture->program().outputs) {
    if (o.role == ir::OutputRole::Normal) out.has_normal = true;
    if (o.role != ir::OutputRole::Other) continue;
    if (o.name == "height" && o.regs.size() == 1) out.has_height = true;
    for (int k = 0; k < kMaterialOutputCount; ++k)
      if (o.name == kMaterialOutputs[k] && o.regs.size() == 1) out.has_output[k] = true;
  }
  return out;
}

}  // namespace

PreparedScene prepare(const Scene& scene, const texture::FrameInputs& frame) {
  PreparedScene out;
  out.scene = &scene;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& object = scene.objects[i];
    const std::string owner =
        "object " + (object.name.empty() ? std::to_string(i + 1) : "'" + object.name + "'");
    PreparedObject p;
    p.source = &object;
    if (std::abs(object.transform.determinant()) < 1e-12f)
      throw UserError(owner + ": the transform is singular (a scale of 0?)");
    p.to_world = object.transform;
    p.to_object = object.transform.inverse();
    p.identity = object.transform.is_identity();
    switch (object.shape.kind) {
      case Shape::Kind::Lathe:
        p.triangles = true;
        p.mesh = lathe_mesh(object.shape.profile.empty() ? vase_profile() : object.shape.profile,
                            kLatheSegments);
        break;
      case Shape::Kind::Mesh: {
        p.triangles = true;
        try {
          p.mesh = mesh::load_mesh(object.shape.mesh_path);
        } catch (const UserError& e) {
          if (object.shape.mesh_origin.empty()) throw;
          throw UserError(object.shape.mesh_origin + ": " + e.what());
        }
        if (object.shape.fit_mesh) {
          // Standing on y = -1, where the default scene's ground is, whatever its proportions.
          const mesh::Bounds before = mesh::bounds(p.mesh);
          p.mesh = mesh::normalized_to_unit(p.mesh, 2.0f);
          const float lift = -1.0f - mesh::bounds(p.mesh).lo[1];
          for (Vec3f& v : p.mesh.positions) v[1] += lift;
          const Vec3f extent = before.hi - before.lo;
          const float largest = std::max({extent[0], extent[1], extent[2]});
          p.fit_scale = largest > 0.0f ? 2.0f / largest : 1.0f;
          p.fit_offset = (before.lo + before.hi) * (-0.5f * p.fit_scale) + vec3(0.0f, lift, 0.0f);
        }
        if (p.mesh.normals.size() != p.mesh.positions.size())
          p.mesh.normals = mesh::smooth_normals(p.mesh);
        break;
      }
      default:
        break;
    }
    if (object.shape.kind == Shape::Kind::Torus &&
        object.deformation.kind == Deformation::Kind::None) {
      p.triangles = true;
      p.projected_torus = true;
      // 192 x 96 quads: the silhouette is within 2.3e-4 of the true one for the benchmark's
      // radii (0.06 pixel at 1024x1024), and the hit point and normal are projected anyway.
      p.mesh = tessellate(object.shape, 192);
    }
    if (object.deformation.kind != Deformation::Kind::None) {
      // Deformed surfaces are triangles; the texture is looked up at the rest points.
      if (!p.triangles) p.mesh = tessellate(object.shape, 192);
      p.triangles = true;
      p.rest = p.mesh.positions;
      for (Vec3f& v : p.mesh.positions) v = deform(object.deformation, v);
      p.mesh.normals = mesh::smooth_normals(p.mesh);
    }
    p.texture = prepare_texture(object.texture, object.parameters, object.parameter_origins, owner, frame);
    if (p.texture.texture)
      for (const ir::InputBinding& input : p.texture.texture->program().inputs)
      {
        p.needs_uv = p.needs_uv || input.name == "uv";
        p.needs_color = p.needs_color || (input.name == "Cd" && !p.mesh.colors.empty());
      }
    prepare_fields(p, object, owner);
    out.objects.push_back(std::move(p));
  }
  out.sky = prepare_texture(scene.background.texture, scene.background.parameters,
                            scene.background.parameter_origins, "the background", frame);
  return out;
}

}  // namespace proctex::render::detail
