#include "proctex/render/detail/fields.h"

#include <map>
#include <memory>

#include "proctex/base/error.h"
#include "proctex/surface/cell_ply.h"

namespace proctex::render::detail {

void prepare_fields(PreparedObject& object, const Object& source, const std::string& owner) {
  const std::vector<std::string> inputs =
      object.texture.texture ? object.texture.texture->field_inputs() : std::vector<std::string>{};
  std::map<std::string, std::shared_ptr<const surface::CellSamples>> files;
  auto where = [&](const FieldSource& f) { return f.origin.empty() ? "--field " + f.path + ":" + f.property : f.origin; };
  for (const FieldSource& f : source.fields) {
    if (std::find(inputs.begin(), inputs.end(), f.input) == inputs.end())
      throw UserError(where(f) + ": the texture has no surface field input '" + f.input + "' (declare `in float " +
                      f.input + ";`)");
    auto& cells = files[f.path];
    if (!cells) {
      surface::PlyVertices ply;
      try {
        ply = surface::read_ply_vertices(f.path);
      } catch (const UserError& e) {
        throw UserError(where(f) + ": " + e.what());
      }
      for (Vec3f& p : ply.positions) p = p * object.fit_scale + object.fit_offset;
      cells = std::make_shared<surface::CellSamples>(std::move(ply.positions), std::move(ply.normals),
                                                     std::move(ply.names), std::move(ply.values),
                                                     ply.spacing * object.fit_scale);
    }
    const int values = cells->find(f.property);
    if (values < 0) {
      std::string names;
      for (const std::string& n : cells->names()) names += (names.empty() ? "" : ", ") + n;
      throw UserError(where(f) + ": " + f.path + " has no vertex property '" + f.property + "' (it has " +
                      (names.empty() ? "none" : names) + ")");
    }
    object.fields.push_back({f.input, cells, values});
  }
  for (const std::string& input : inputs) {
    bool given = false;
    for (const PreparedField& f : object.fields) given = given || f.input == input;
    if (!given)
      throw UserError(owner + ": the texture reads the surface field '" + input +
                      "', but the object carries none of that name (give --field CELLS.ply:" + input +
                      " or [objects.fields] " + input + " = \"CELLS.ply\")");
  }
}

void sample_fields(const PreparedObject& object, std::size_t m, const float* const P[3],
                   const float* const N[3], std::vector<float>& planes, std::vector<vm::FieldInput>& table) {
  planes.resize(object.fields.size() * m);
  table.clear();
  for (std::size_t f = 0; f < object.fields.size(); ++f) {
    const PreparedField& field = object.fields[f];
    float* out = planes.data() + f * m;
    field.cells->sample(field.values, m, P, N, out);
    table.push_back({field.input, out});
  }
}

}  // namespace proctex::render::detail
