#pragma once
// Surface fields on rendered objects: loading the cells an object carries for its texture's
// field inputs, and filling the field planes of a shading batch.
#include <string>
#include <vector>

#include "proctex/render/detail/prepared.h"
#include "proctex/vm/batch.h"

namespace proctex::render::detail {

// Sorts the texture's field inputs into those computed from the surface (geometry_inputs.h; the
// vertex curvature made here) and those read from the object's FieldSources. UserError, naming where the field was given,
// for a file that cannot be read or lacks the property, a field the texture does not read; and,
// naming the object, for a field input of the texture that the object does not supply.
void prepare_fields(PreparedObject& object, const Object& source, const std::string& owner);

// One plane of m values per field of the object, at the points P with normals N (object space),
// in `planes` (resized), and the batch's field table pointing at them; the geometry inputs from
// `geometry` (m values; read only when the object has geometry inputs).
void sample_fields(const PreparedObject& object, std::size_t m, const float* const P[3],
                   const float* const N[3], std::vector<float>& planes, std::vector<vm::FieldInput>& table,
                   const SurfaceGeometry* geometry);

}  // namespace proctex::render::detail
