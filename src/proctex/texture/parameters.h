#pragma once
// Parameter values from the command line: `--set NAME=VALUE`, VALUE like `0.3` or `1,0.3,0.2`.
#include <string>
#include <vector>

#include "proctex/ir/program.h"
#include "proctex/vm/parameter_values.h"

namespace proctex::texture {

// Applies each "NAME=VALUE" setting in order. Throws UserError for a malformed setting, an
// unknown name or a wrong number of components; the message lists the program's uniforms.
void apply_settings(vm::ParameterValues& values, const std::vector<std::string>& settings);

// "BrickColor (vec3, default 1,0.3,0.2), BrickSize (vec2, default 0.3,0.15)"; "none" if empty.
std::string describe_uniforms(const ir::Program& program);

// The default of one parameter as text, components separated by commas: "1,0.3,0.2".
std::string default_text(const ir::Program& program, const ir::Parameter& parameter);

}  // namespace proctex::texture
