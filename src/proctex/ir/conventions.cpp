#include "proctex/ir/conventions.h"

#include <algorithm>
#include <array>

namespace proctex::ir {

namespace {

// glslCanvas: github.com/patriciogonzalezvivo/glslCanvas (README, "uniforms"); Shadertoy:
// shadertoy.com/howto ("Shader Inputs").
constexpr std::array<ConventionUniform, 19> kUniforms = {{
    {"u_resolution", "vec2", ShaderTool::GlslCanvas},
    {"u_time", "float", ShaderTool::GlslCanvas},
    {"u_delta", "float", ShaderTool::GlslCanvas},
    {"u_mouse", "vec2", ShaderTool::GlslCanvas},
    {"u_date", "vec4", ShaderTool::GlslCanvas},
    {"iResolution", "vec3", ShaderTool::Shadertoy},
    {"iTime", "float", ShaderTool::Shadertoy},
    {"iTimeDelta", "float", ShaderTool::Shadertoy},
    {"iFrame", "int", ShaderTool::Shadertoy},
    {"iFrameRate", "float", ShaderTool::Shadertoy},
    {"iMouse", "vec4", ShaderTool::Shadertoy},
    {"iDate", "vec4", ShaderTool::Shadertoy},
    {"iSampleRate", "float", ShaderTool::Shadertoy},
    {"iChannelTime", "float[4]", ShaderTool::Shadertoy},
    {"iChannelResolution", "vec3[4]", ShaderTool::Shadertoy},
    // Images: declared for a Shadertoy shader that uses them; bound by the user (--set).
    {"iChannel0", "sampler2D", ShaderTool::Shadertoy},
    {"iChannel1", "sampler2D", ShaderTool::Shadertoy},
    {"iChannel2", "sampler2D", ShaderTool::Shadertoy},
    {"iChannel3", "sampler2D", ShaderTool::Shadertoy},
}};

}  // namespace

std::span<const ConventionUniform> convention_uniforms() { return kUniforms; }

const ConventionUniform* find_convention_uniform(std::string_view name) {
  const auto it = std::find_if(kUniforms.begin(), kUniforms.end(), [&](const ConventionUniform& u) { return u.name == name; });
  return it == kUniforms.end() ? nullptr : &*it;
}

const ConventionUniform* bound_convention(const Parameter& param) {
  const ConventionUniform* c = find_convention_uniform(param.name);
  return c && !param.declared_value && c->type == param.type ? c : nullptr;
}

}  // namespace proctex::ir
