#pragma once
// Surface fields read from files for a texture's field inputs (render --field, bake --field,
// [objects.fields]): each file's cells loaded once, each input bound to one of their vertex
// properties.
#include <memory>
#include <string>
#include <vector>

#include "proctex/base/vec.h"
#include "proctex/surface/field.h"

namespace proctex::surface {

// The texture's field input `input` takes vertex property `property` of the PLY file `path`.
// For a vector input (`in vec3 color;`, bound as color.x, color.y, color.z), `property` lists
// one property per component, "a,b,c" (their values as stored), or is `color` (or `rgb`): the
// PLY vertex colour, red, green, blue (and alpha for a vec4) in linear light, 0..1. Colours
// stored as 8- or 16-bit integers are sRGB-encoded (as MeshLab and Blender show them) and are
// decoded at each cell, before the cells are summed; float ones are taken as linear.
struct FieldRequest {
  std::string input;
  std::string path;
  std::string property;
  std::string origin;  // where it was asked for, "FILE:LINE:COL: KEY", or empty (a command line)
};

// One of the texture's field bindings (a float input, or one component of a vector one) and
// the cells' values that supply it.
struct BoundField {
  std::string input;  // the binding's name: "b", or "color.x"
  std::shared_ptr<const CellSamples> cells;
  int values = 0;

  // The field at each point (p[c][i], n[c][i]; n may be null), as CellSamples::sample.
  void sample(std::size_t count, const float* const p[3], const float* const n[3], float* out) const;
};

// How a request is named in messages: its origin, or "--field PATH:PROPERTY".
std::string describe(const FieldRequest& request);

// Loads the requests for a texture whose field bindings are `inputs` (Texture::field_inputs());
// the cells' positions are mapped by p * scale + offset (a mesh fitted for display). UserError,
// starting with describe(request), for a file that cannot be read, a property it lacks (listing
// those it has), the wrong number of properties for a vector, an input the texture does not
// have, or one given twice.
std::vector<BoundField> load_fields(const std::vector<FieldRequest>& requests, const std::vector<std::string>& inputs,
                                    float scale = 1.0f, Vec3f offset = {});

// The first field of `inputs` that no bound field supplies, by its declared name ("color" for
// color.x), or "".
std::string missing_field(const std::vector<BoundField>& fields, const std::vector<std::string>& inputs);

}  // namespace proctex::surface
