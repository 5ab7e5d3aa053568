#include "proctex/surface/field_files.h"

#include <algorithm>
#include <map>

#include "proctex/base/error.h"
#include "proctex/surface/cell_ply.h"

namespace proctex::surface {

std::string describe(const FieldRequest& r) {
  return r.origin.empty() ? "--field " + r.path + ":" + r.property : r.origin;
}

std::vector<BoundField> load_fields(const std::vector<FieldRequest>& requests, const std::vector<std::string>& inputs,
                                    float scale, Vec3f offset) {
  std::map<std::string, std::shared_ptr<const CellSamples>> files;
  std::vector<BoundField> out;
  for (const FieldRequest& r : requests) {
    if (std::find(inputs.begin(), inputs.end(), r.input) == inputs.end())
      throw UserError(describe(r) + ": the texture has no surface field input '" + r.input + "' (declare `in float " +
                      r.input + ";`)");
    auto& cells = files[r.path];
    if (!cells) {
      PlyVertices ply;
      try {
        ply = read_ply_vertices(r.path);
      } catch (const UserError& e) {
        throw UserError(describe(r) + ": " + e.what());
      }
      for (Vec3f& p : ply.positions) p = p * scale + offset;
      cells = std::make_shared<CellSamples>(std::move(ply.positions), std::move(ply.normals), std::move(ply.names),
                                            std::move(ply.values), ply.spacing * scale);
    }
    const int values = cells->find(r.property);
    if (values < 0) {
      std::string names;
      for (const std::string& n : cells->names()) names += (names.empty() ? "" : ", ") + n;
      throw UserError(describe(r) + ": " + r.path + " has no vertex property '" + r.property + "' (it has " +
                      (names.empty() ? "none" : names) + ")");
    }
    out.push_back({r.input, cells, values});
  }
  return out;
}

std::string missing_field(const std::vector<BoundField>& fields, const std::vector<std::string>& inputs) {
  for (const std::string& input : inputs) {
    bool given = false;
    for (const BoundField& f : fields) given = given || f.input == input;
    if (!given) return input;
  }
  return "";
}

}  // namespace proctex::surface
