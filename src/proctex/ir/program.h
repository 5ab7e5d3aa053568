#pragma once
// An IR program: the contract between the PTL front end (lang/) and the executors (vm/).
//
// Registers. Every register holds one 32-bit value per lane: a float, an int, or a bool stored
// as 0 or 1. The front end scalarises everything: a vec3 is three float registers, a mat4 sixteen
// (column-major: column c, row r is component 4c + r), arrays and structs are their elements.
// Registers are mutable; a register may be written by several instructions.
//
// Execution. Instructions run in order over every lane of a batch (a uniform instruction, see
// RegisterInfo::uniform, runs once for the batch). There is no implicit execution mask: the front
// end expresses divergent control flow with bool registers ("masks") and `sel`. Inside
// `if (c) x = e;` it computes m = c (and'ed with the enclosing mask), skips the block with
// `br_none m, Lend`, and writes x by `x = sel m, e, x`. So an instruction may compute garbage on
// lanes that are not active (division by zero, sqrt of a negative); every op is total (no traps,
// int division by zero gives 0) and garbage never reaches an active lane's result.
//   br_none m, L   jumps when m is false on every active lane; br_any m, L when it is true on one.
//   Active lanes are lanes [0, count) of the batch; for a uniform m only lane 0 is looked at.
//   Loops: loop_begin #k before the loop zeroes counter k; loop_tick #k at the top of each
//   iteration increments it and stops the whole evaluation with an error naming the
//   instruction's source line when the counter passes the executor's iteration budget.
//
// Tables. Inputs, surface fields and parameters are registers that the executor fills before
// the first instruction; outputs are registers it reads after the last. A program may declare a discard
// register: lanes where it is true at the end are "discarded" (transparent; colour 0, opacity 0).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "proctex/base/source_loc.h"
#include "proctex/ir/ops.h"

namespace proctex::ir {

enum class Type : std::uint8_t { Float, Int, Bool };
char type_letter(Type type);  // 'f', 'i', 'b'

using Reg = std::uint32_t;

struct RegisterInfo {
  Type type = Type::Float;
  // Set by mark_uniform(): the register has the same value on every lane of a batch.
  bool uniform = false;
  // A name for people reading the IR ("position.x"); may be empty.
  std::string name;
};

struct Instruction {
  Op op = Op::Mov;
  std::vector<Reg> dst;
  std::vector<Reg> src;
  // Const: the value's 32 bits. Label, Jump, BranchNone, BranchAny: a label id. LoopBegin,
  // LoopTick: a loop id. Noise: an index into Program::noise_sites. Spline: components per knot.
  std::uint32_t imm = 0;
  SourceLoc loc;
};

// The static part of a noise call; the numeric part arrives in source registers.
//   src: dims coordinates, then the config operands in NoiseConfig order, then (periodic only)
//        dims int periods. Config operands must be uniform registers.
//   dst: the value, then (gradient only) dims partial derivatives.
// The numbers mean what the fields of noise::NoiseSpec mean.
enum class NoiseBasis : std::uint8_t { White, Value, ValueLinear, Gradient, ValueGradient, Simplex, Cellular };
enum class NoiseFractal : std::uint8_t { None, Fbm, Turbulence, Ridged, Hybrid };
enum class NoiseCellReturn : std::uint8_t { F1, F2, F2MinusF1, CellId };
enum class NoiseMetric : std::uint8_t { Euclidean, Manhattan, Chebyshev };

// Config operands, in this order: seed (int), then floats.
enum class NoiseConfig : std::uint8_t {
  Seed, Octaves, Lacunarity, Gain, Offset, RidgeGain, GradientWeight, Jitter, WarpAmplitude,
  WarpFrequency, Count
};
inline constexpr int kNoiseConfigCount = static_cast<int>(NoiseConfig::Count);

// An image texture, `uniform sampler2D name;`: the caller binds an image to it by name
// (vm::ParameterValues::set_texture), and `texture` instructions sample it.
struct TextureSlot {
  std::string name;
  SourceLoc loc;
};

// How a `texture` instruction reads its slot, and its operands (all float unless said):
//   Implicit  u v -> r g b a: the level of detail from the 2x2 quad's derivatives of u and v
//   Bias      u v bias -> r g b a: the same plus bias
//   Lod       u v lod -> r g b a
//   Grad      u v dudx dvdx dudy dvdy -> r g b a
//   Fetch     x y level (ints) -> r g b a: one texel, no filtering
//   Size      level (int) -> width height (ints)
enum class TextureMode : std::uint8_t { Implicit, Bias, Lod, Grad, Fetch, Size };
inline constexpr int kTextureModeCount = 6;
inline std::uint32_t texture_imm(std::uint32_t slot, TextureMode mode) {
  return (slot << 4) | static_cast<std::uint32_t>(mode);
}
inline std::uint32_t texture_slot(std::uint32_t imm) { return imm >> 4; }
inline TextureMode texture_mode(std::uint32_t imm) { return static_cast<TextureMode>(imm & 15u); }
std::size_t texture_source_count(TextureMode mode);
std::size_t texture_destination_count(TextureMode mode);
std::string_view texture_mode_name(TextureMode mode);

struct NoiseSite {
  NoiseBasis basis = NoiseBasis::Gradient;
  NoiseFractal fractal = NoiseFractal::None;
  NoiseCellReturn cell = NoiseCellReturn::F1;
  NoiseMetric metric = NoiseMetric::Euclidean;
  std::uint8_t dims = 3;  // 1..4
  bool gradient = false;  // also return the analytic gradient
  bool periodic = false;  // dims int period operands follow the config operands

  std::size_t source_count() const { return dims + kNoiseConfigCount + (periodic ? dims : 0u); }
  std::size_t destination_count() const { return 1u + (gradient ? dims : 0u); }
  bool operator==(const NoiseSite&) const = default;
};

// Spline (imm = k components per knot, 1, 3 or 4): src = t, then n >= 4 knots of k floats each
// (knot j component c at src[1 + j k + c]); dst = k floats. Catmull-Rom as noise/spline.h.

// The shading inputs a program can read; the executor's caller supplies them per lane.
struct InputInfo {
  std::string_view name;
  int components;
  bool varying;  // false: one value for the whole evaluation (time)
};
// P, N, uv, Pref, I, time, tile, C, Cd, gl_FragCoord; see ../../../docs/ptl.md.
const std::vector<InputInfo>& known_inputs();
const InputInfo* find_input(std::string_view name);

struct InputBinding {
  std::string name;  // one of known_inputs()
  int component = 0;
  Reg reg = 0;
};

// A surface field: a float input that is not one of known_inputs(), supplied by the caller per
// lane under its name (vm::ShadingBatch::fields), e.g. a reaction-diffusion chemical stored at
// a mesh's cells. Always varying; a field the caller does not supply reads 0. A vector field
// (`in vec3 color;`) is one binding per component, named "color.x", "color.y", "color.z".
struct FieldBinding {
  std::string name;  // an identifier, not one of known_inputs(), or IDENT.x|y|z|w
  Reg reg = 0;
};

// Whether `name` can name a surface field: an identifier ([A-Za-z_][A-Za-z0-9_]*) that is not a
// built-in input, optionally followed by a component, .x .y .z or .w. (The language also
// refuses the reserved prefix gl_.)
bool valid_field_name(std::string_view name);

struct Parameter {
  std::string name;
  std::string type;               // the PTL type as written: "float", "vec3", "int", ...
  std::vector<Reg> regs;          // one per scalar component
  std::vector<std::uint32_t> defaults;  // the default's bits, one per component
  SourceLoc loc;
  // The source wrote the default (`uniform float f = 2.0;`); false: declared without a value
  // (the default is 0), which is how a texture asks for a tool's convention to be bound, such
  // as Shadertoy's iTime (texture/conventions.h). IR text always writes the defaults.
  bool declared_value = true;
};

enum class OutputRole : std::uint8_t {
  Color,    // gl_FragColor or the one `out vec3`/`out vec4` colour (vec3: alpha 1)
  Normal,   // out vec3 Nout: the bumped normal
  Opacity,  // out float Oout
  Other,    // any other `out` variable, by name (renderer material channels)
};

struct Output {
  std::string name;
  OutputRole role = OutputRole::Color;
  std::vector<Reg> regs;
};

struct Program {
  std::string source_name;  // the file it came from, for run-time messages
  std::vector<RegisterInfo> regs;
  std::vector<Instruction> code;
  std::vector<InputBinding> inputs;
  std::vector<FieldBinding> fields;  // in declaration order
  std::vector<Parameter> params;
  std::vector<Output> outputs;
  std::vector<NoiseSite> noise_sites;
  std::vector<TextureSlot> textures;
  std::optional<Reg> discard;
  std::uint32_t label_count = 0;
  std::uint32_t loop_count = 0;

  Reg add_register(Type type, std::string name = {});
  std::uint32_t add_label() { return label_count++; }
  std::uint32_t add_loop() { return loop_count++; }
  Instruction& emit(Op op, std::vector<Reg> dst, std::vector<Reg> src, std::uint32_t imm = 0,
                    SourceLoc loc = {});
};

// Bits of a constant.
std::uint32_t float_bits(float value);
float bits_float(std::uint32_t bits);

}  // namespace proctex::ir
