#pragma once
// Parameter values from the command line: `--set NAME=VALUE`, VALUE like `0.3` or `1,0.3,0.2`.
#include <string>
#include <vector>

#include "proctex/ir/program.h"
#include "proctex/vm/parameter_values.h"

namespace proctex::texture {

// Applies one "NAME=VALUE" setting. Throws UserError saying what is wrong with it (a malformed
// setting, an unknown name, a wrong number of components, listing the program's uniforms),
// without naming the setting: the caller says where it came from.
void apply_setting(vm::ParameterValues& values, const std::string& setting);

// Applies each "NAME=VALUE" setting in order, as `--set` does: a UserError from apply_setting
// is rethrown with "--set SETTING: " in front.
void apply_settings(vm::ParameterValues& values, const std::vector<std::string>& settings);

// "BrickColor (vec3, default 1,0.3,0.2), BrickSize (vec2, default 0.3,0.15)"; "none" if empty.
std::string describe_uniforms(const ir::Program& program);

// The default of one parameter as text, components separated by commas: "1,0.3,0.2".
std::string default_text(const ir::Program& program, const ir::Parameter& parameter);

}  // namespace proctex::texture
