#include "proctex/surface/field_files.h"

#include <algorithm>
#include <cstring>
#include <map>

#include "proctex/base/error.h"
#include "proctex/base/srgb.h"
#include "proctex/surface/cell_ply.h"

namespace proctex::surface {

namespace {

// The vertex colour's channels, as the colour shorthand reads them.
constexpr const char* kColourChannels[] = {"red", "green", "blue", "alpha"};
// The suffix of the linear copy of a stored colour channel (not a name a PLY property can have).
constexpr const char* kLinear = "@linear";

struct LoadedFile {
  std::shared_ptr<const CellSamples> cells;
};

// The declared field an input binding belongs to: "color" for "color.x", else the name itself.
std::string declared_name(const std::string& binding) {
  const auto dot = binding.find('.');
  return dot == std::string::npos ? binding : binding.substr(0, dot);
}

// The texture's bindings for the field `input`: itself when it is a float field (or names one
// component, "color.x"), else its components in order; empty when the texture has none.
std::vector<std::string> bindings_of(const std::string& input, const std::vector<std::string>& inputs) {
  if (std::find(inputs.begin(), inputs.end(), input) != inputs.end()) return {input};
  std::vector<std::string> components;
  for (const char c : std::string("xyzw")) {
    const std::string name = input + "." + c;
    if (std::find(inputs.begin(), inputs.end(), name) == inputs.end()) break;
    components.push_back(name);
  }
  return components;
}

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const auto comma = text.find(',', start);
    parts.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return parts;
    start = comma + 1;
  }
}

LoadedFile load_file(const FieldRequest& r, float scale, Vec3f offset) {
  PlyVertices ply;
  try {
    ply = read_ply_vertices(r.path);
  } catch (const UserError& e) {
    throw UserError(describe(r) + ": " + e.what());
  }
  for (Vec3f& p : ply.positions) p = p * scale + offset;
  // Integer colour channels hold sRGB-encoded values (as MeshLab and Blender show them): each
  // gets a copy in linear light, 0..1, which is what a texture computes with and what is summed
  // between the cells. Alpha is not encoded.
  for (const char* channel : kColourChannels) {
    const int k = ply.find(channel);
    if (k < 0) continue;
    const float full = ply.full_scale[static_cast<std::size_t>(k)];
    std::vector<float> linear = ply.values[static_cast<std::size_t>(k)];
    const bool encoded = full > 1.0f && std::string(channel) != "alpha";
    for (float& v : linear) v = encoded ? decode_srgb(v / full) : v / full;
    ply.names.push_back(std::string(channel) + kLinear);
    ply.values.push_back(std::move(linear));
  }
  LoadedFile file;
  file.cells = std::make_shared<CellSamples>(std::move(ply.positions), std::move(ply.normals), std::move(ply.names),
                                             std::move(ply.values), ply.spacing * scale);
  return file;
}

}  // namespace

void BoundField::sample(std::size_t count, const float* const p[3], const float* const n[3], float* out) const {
  cells->sample(values, count, p, n, out);
}

std::string describe(const FieldRequest& r) {
  return r.origin.empty() ? "--field " + r.path + ":" + r.property : r.origin;
}

std::vector<BoundField> load_fields(const std::vector<FieldRequest>& requests, const std::vector<std::string>& inputs,
                                    float scale, Vec3f offset) {
  std::map<std::string, LoadedFile> files;
  std::vector<BoundField> out;
  for (const FieldRequest& r : requests) {
    const std::vector<std::string> bindings = bindings_of(r.input, inputs);
    if (bindings.empty())
      throw UserError(describe(r) + ": the texture has no surface field input '" + r.input + "' (declare `in float " +
                      r.input + ";` or `in vec3 " + r.input + ";`)");
    for (const BoundField& f : out)
      if (std::find(bindings.begin(), bindings.end(), f.input) != bindings.end())
        throw UserError(describe(r) + ": the surface field '" + declared_name(f.input) + "' is given twice");
    LoadedFile& file = files[r.path];
    if (!file.cells) file = load_file(r, scale, offset);

    std::vector<std::string> properties = split_commas(r.property);
    // The PLY vertex colour, for a vector field.
    const bool colour = bindings.size() > 1 && (r.property == "color" || r.property == "rgb");
    if (colour) {
      properties.assign(std::begin(kColourChannels), std::begin(kColourChannels) + std::min<std::size_t>(bindings.size(), 4));
      for (std::string& p : properties) p += kLinear;
    }
    if (properties.size() != bindings.size())
      throw UserError(describe(r) + ": the surface field '" + r.input + "' has " + std::to_string(bindings.size()) +
                      " component" + (bindings.size() == 1 ? "" : "s") + ", but " + std::to_string(properties.size()) +
                      " propert" + (properties.size() == 1 ? "y is" : "ies are") + " given (" +
                      (bindings.size() == 1 ? "give one property" : "give CELLS.ply:a,b,... or CELLS.ply:color") + ")");
    for (std::size_t c = 0; c < bindings.size(); ++c) {
      const int values = file.cells->find(properties[c]);
      if (values < 0) {
        std::string names;
        for (const std::string& n : file.cells->names())
          if (!n.ends_with(kLinear)) names += (names.empty() ? "" : ", ") + n;
        const std::string wanted = colour ? properties[c].substr(0, properties[c].size() - std::strlen(kLinear))
                                          : properties[c];
        throw UserError(describe(r) + ": " + r.path + " has no vertex property '" + wanted + "' (it has " +
                        (names.empty() ? "none" : names) + ")");
      }
      out.push_back({bindings[c], file.cells, values});
    }
  }
  return out;
}

std::string missing_field(const std::vector<BoundField>& fields, const std::vector<std::string>& inputs) {
  for (const std::string& input : inputs) {
    bool given = false;
    for (const BoundField& f : fields) given = given || f.input == input;
    if (!given) return declared_name(input);
  }
  return "";
}

}  // namespace proctex::surface
