#include "proctex/render/detail/fields.h"

#include "proctex/base/error.h"

namespace proctex::render::detail {

void prepare_fields(PreparedObject& object, const Object& source, const std::string& owner) {
  const std::vector<std::string> inputs =
      object.texture.texture ? object.texture.texture->field_inputs() : std::vector<std::string>{};
  object.fields = surface::load_fields(source.fields, inputs, object.fit_scale, object.fit_offset);
  const std::string missing = surface::missing_field(object.fields, inputs);
  if (!missing.empty())
    throw UserError(owner + ": the texture reads the surface field '" + missing +
                    "', but the object carries none of that name (give --field CELLS.ply:" + missing +
                    " or [objects.fields] " + missing + " = \"CELLS.ply\")");
}

void sample_fields(const PreparedObject& object, std::size_t m, const float* const P[3],
                   const float* const N[3], std::vector<float>& planes, std::vector<vm::FieldInput>& table) {
  planes.resize(object.fields.size() * m);
  table.clear();
  for (std::size_t f = 0; f < object.fields.size(); ++f) {
    const surface::BoundField& field = object.fields[f];
    float* out = planes.data() + f * m;
    field.sample(m, P, N, out);
    table.push_back({field.input, out});
  }
}

}  // namespace proctex::render::detail
