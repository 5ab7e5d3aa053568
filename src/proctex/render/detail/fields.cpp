#include "proctex/render/detail/fields.h"

#include "proctex/base/error.h"
#include "proctex/render/lathe.h"

namespace proctex::render::detail {

void prepare_fields(PreparedObject& object, const Object& source, const std::string& owner) {
  std::vector<std::string> inputs;
  if (object.texture.texture)
    for (const std::string& binding : object.texture.texture->field_inputs()) {
      if (const std::string why = geometry_input_error(binding); !why.empty())
        throw UserError(owner + ": the texture's input " + why);
      if (const auto geometry = geometry_input(binding)) object.geometry_inputs.emplace_back(binding, *geometry);
      else inputs.push_back(binding);
    }
  if (object.needs_curvature() && object.triangles && !object.projected_torus) {
    const Shape& shape = source.shape;
    if (shape.kind == Shape::Kind::Lathe && object.rest.empty())
      object.vertex_curvature = lathe_curvature(shape.profile.empty() ? vase_profile() : shape.profile, kLatheSegments);
    else  // meshes in their file's units (the scale is), deformed shapes as deformed
      object.vertex_curvature = surface::vertex_curvature(object.mesh, {.scale = source.curvature_scale * object.fit_scale});
  }
  object.fields = surface::load_fields(source.fields, inputs, object.fit_scale, object.fit_offset);
  const std::string missing = surface::missing_field(object.fields, inputs);
  if (!missing.empty())
    throw UserError(owner + ": the texture reads the surface field '" + missing +
                    "', but the object carries none of that name (give --field CELLS.ply:" + missing +
                    " or [objects.fields] " + missing + " = \"CELLS.ply\")");
}

void sample_fields(const PreparedObject& object, std::size_t m, const float* const P[3],
                   const float* const N[3], std::vector<float>& planes, std::vector<vm::FieldInput>& table,
                   const surface::Curvature* curvature) {
  planes.resize((object.fields.size() + object.geometry_inputs.size()) * m);
  table.clear();
  for (std::size_t g = 0; g < object.geometry_inputs.size(); ++g) {
    float* out = planes.data() + (object.fields.size() + g) * m;
    const GeometryInput input = object.geometry_inputs[g].second;
    for (std::size_t s = 0; s < m; ++s) out[s] = geometry_value(input, curvature[s]);
    table.push_back({object.geometry_inputs[g].first, out});
  }
  for (std::size_t f = 0; f < object.fields.size(); ++f) {
    const surface::BoundField& field = object.fields[f];
    float* out = planes.data() + f * m;
    field.sample(m, P, N, out);
    table.push_back({field.input, out});
  }
}

}  // namespace proctex::render::detail
