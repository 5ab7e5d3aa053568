#pragma once
// --field [INPUT=]CELLS.ply:PROPERTY, for render and bake.
#include <string>

#include "proctex/surface/field_files.h"

namespace proctex::cli {

// INPUT defaults to PROPERTY. UserError naming --field for a malformed value or a missing file.
surface::FieldRequest parse_field(const std::string& text);

}  // namespace proctex::cli
