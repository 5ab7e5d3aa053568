#pragma once
// PTL on the GPU: an IR program (ir/program.h) as a self-contained GLSL fragment shader.
//
// The emitter works from the optimised IR, not from the checked AST, so that the GPU runs what
// the CPU VM runs: overloads, swizzles, structs, arrays, matrices, implicit conversions, inlined
// functions and constant folding are already resolved by the one lowering both share, and every
// op's edge cases (integer division by zero, GLSL's mod, saturating float-to-int) are written
// once per op here exactly as the VM's lane functions define them. The price is a shader that
// reads like assembly (one scalar register per line); docs/glsl.md says more.
//
// Interface of the webgl2 and glsl330 targets (what a preview supplies):
//   in vec3 P, N, Pref, I; in vec2 uv; in vec4 C, Cd;   the varying inputs the texture reads
//   uniform float time; uniform vec2 tile;             the uniform inputs it reads
//   uniform <type> <name>;                             one per PTL uniform (parameter)
//   out vec4 ptl_color;                                RGBA, alpha times opacity; discarded: 0
// The shadertoy target has mainImage(out vec4, in vec2) instead, the parameters as constants,
// P = (uv, 0) over the unit square as `proctex bake` shades it, and time = iTime.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "proctex/base/error.h"
#include "proctex/base/source_loc.h"
#include "proctex/ir/program.h"

namespace proctex::glsl {

enum class Target { WebGL2, Glsl330, Shadertoy };
std::optional<Target> parse_target(std::string_view name);  // "webgl2", "glsl330", "shadertoy"
std::string_view target_name(Target target);

// What cannot run on a GPU, at the source position of the construct that needs it.
class GlslError : public UserError {
 public:
  GlslError(SourceLoc loc, const std::string& message) : UserError(message), loc_(loc) {}
  SourceLoc loc() const { return loc_; }

 private:
  SourceLoc loc_;
};

struct EmitOptions {
  Target target = Target::WebGL2;
  // A loop that runs more iterations than this stops, and the pixel shows kBudgetColour; the CPU
  // VM stops the whole evaluation with an error instead (the GPU cannot report one).
  std::uint64_t max_iterations = 1'000'000;
  // Shadertoy only: the parameters' values, one bit pattern per component in Program::params
  // order; empty means their defaults.
  std::vector<std::vector<std::uint32_t>> parameter_values;
};

// The colour a pixel shows where the CPU would stop with a run-time error: a loop passed its
// budget, or a noise got configuration values (octaves, jitter, ...) that the CPU refuses.
// Magenta.
inline constexpr float kBudgetColour[4] = {1.0f, 0.0f, 1.0f, 1.0f};

struct Shader {
  std::string source;
  std::vector<std::string> varyings;  // the varying inputs the shader declares: "P", "uv", ...
  bool reads_time = false;
  bool reads_tile = false;
  // The image textures (`uniform sampler2D NAME;`) the caller binds: colour textures decoded
  // from sRGB (SRGB8_ALPHA8) with mipmaps, as the CPU reads them (docs/glsl.md).
  std::vector<std::string> textures;
};

// Throws GlslError for a program that cannot run on a GPU (a noise seed that is not a constant,
// a surface field, control flow the front end never makes).
Shader emit(const ir::Program& program, const EmitOptions& options = {});

}  // namespace proctex::glsl
