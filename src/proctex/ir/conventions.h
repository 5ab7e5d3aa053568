#pragma once
// The uniforms that the tools people write shaders in provide by themselves: glslCanvas and The
// Book of Shaders (u_resolution, u_time, ...) and Shadertoy (iResolution, iTime, ...). The
// language declares Shadertoy's for a Shadertoy shader (which uses them undeclared), the texture
// engine binds them (texture/conventions.h), and `proctex glsl --target shadertoy` leaves them to
// Shadertoy.
#include <span>
#include <string_view>

#include "proctex/ir/program.h"

namespace proctex::ir {

enum class ShaderTool { GlslCanvas, Shadertoy };

struct ConventionUniform {
  std::string_view name;
  std::string_view type;  // as PTL writes it, "float", "vec3", "float[4]"
  ShaderTool tool;
};

// All of them, glslCanvas's first.
std::span<const ConventionUniform> convention_uniforms();
// The one named `name`, or null.
const ConventionUniform* find_convention_uniform(std::string_view name);
// The convention `param` asks for: its name and type are a tool's, and it was declared without a
// value (Parameter::declared_value); null otherwise.
const ConventionUniform* bound_convention(const Parameter& param);

}  // namespace proctex::ir
