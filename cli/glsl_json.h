#pragma once
// A texture's GLSL and what a live editor needs with it, as the JSON of `POST /api/compile` and
// `proctex glsl --json`:
//   {"glsl": TEXT or null, "diagnostics": [{"line", "column", "end_column", "severity",
//    "message"}], "uniforms": [{"name", "type", "default", "range"?}], "varyings": [...],
//    "reads_time": bool}
// A `// range A..B` comment on a uniform's line gives its slider a range.
#include <string>

#include <nlohmann/json.hpp>

#include "proctex/glsl/emitter.h"

namespace proctex::cli {

// Never throws for a bad program: its errors are diagnostics.
nlohmann::json compile_to_json(const std::string& source, const std::string& name,
                               const glsl::EmitOptions& options);

}  // namespace proctex::cli
