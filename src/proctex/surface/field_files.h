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
struct FieldRequest {
  std::string input;
  std::string path;
  std::string property;
  std::string origin;  // where it was asked for, "FILE:LINE:COL: KEY", or empty (a command line)
};

struct BoundField {
  std::string input;
  std::shared_ptr<const CellSamples> cells;
  int values = 0;
};

// How a request is named in messages: its origin, or "--field PATH:PROPERTY".
std::string describe(const FieldRequest& request);

// Loads the requests for a texture whose field inputs are `inputs`; the cells' positions are
// mapped by p * scale + offset (a mesh fitted for display). UserError, starting with
// describe(request), for a file that cannot be read, a property it lacks (listing those it has),
// or an input the texture does not have.
std::vector<BoundField> load_fields(const std::vector<FieldRequest>& requests, const std::vector<std::string>& inputs,
                                    float scale = 1.0f, Vec3f offset = {});

// The first of `inputs` that no bound field supplies, or "".
std::string missing_field(const std::vector<BoundField>& fields, const std::vector<std::string>& inputs);

}  // namespace proctex::surface
