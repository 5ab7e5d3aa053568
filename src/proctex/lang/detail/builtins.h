#pragma once
// The built-in functions, defined once: each row is one generic overload (its name, its signature
// over genType & co., how it lowers). The checker resolves calls against these rows; lowering
// dispatches on `lower`; docs/ptl.md lists the same names.
//
// Signature letters (first letter: the result, then one per parameter; '&' before a parameter
// makes it `out`):
//   T genType (float, vec2-4)   I genIType       B genBType      f float  i int  b bool
//   V vec2-4                    J ivec2-4        Z bvec2-4       2 3 4  vec2, vec3, vec4
//   M matCxR (any)              N matRxC (M's transpose)         S square matN
//   r vecR (a column of M)      c vecC (a row of M)
//   s sampler2D                 j ivec2
// All letters of one row share one size n (1..4, or 2..4 with V J Z or min_n) and one C x R.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "proctex/ir/ops.h"
#include "proctex/ir/program.h"
#include "proctex/lang/detail/types.h"

namespace proctex::lang::detail {

enum class Lower : std::uint8_t {
  Map,  // component-wise `op` over the operands, scalars broadcast
  Radians, Degrees, Modf, Length, Distance, Dot, Cross, Normalize, FaceForward, Reflect,
  Refract, OuterProduct, Transpose, Determinant, Inverse, Any, All, MixBool, IClamp, Fwidth,
  FilteredStep, FilteredPulse, Noise, Texture
};

// How a noise built-in becomes `noise` instructions.
struct NoiseForm {
  enum class Post : std::uint8_t { None, CellHash, Cellular2, VecNoise };
  ir::NoiseBasis basis = ir::NoiseBasis::Gradient;
  ir::NoiseFractal fractal = ir::NoiseFractal::None;
  ir::NoiseCellReturn cell = ir::NoiseCellReturn::F1;
  bool gradient = false;  // the call returns the gradient
  bool periodic = false;  // the second argument is the period
  // The config operand each argument after p (and the period) supplies, in order.
  std::array<ir::NoiseConfig, 4> configs{};
  int config_count = 0;
  Post post = Post::None;
  float default_lacunarity = 1.92f;  // when the call does not give one
};

struct BuiltinRow {
  std::string_view name;
  std::string_view signature;
  Lower lower = Lower::Map;
  ir::Op op = ir::Op::Mov;
  const NoiseForm* noise = nullptr;
  int min_n = 1;
  bool foldable = true;  // may appear in a constant expression
  ir::TextureMode texture_mode = ir::TextureMode::Implicit;  // Lower::Texture
};

// One instantiation of a row's generic letters.
struct BuiltinShape {
  int n = 1;
  int cols = 0;
  int rows = 0;
};

// The rows named `name` (empty when it is not a built-in).
const std::vector<const BuiltinRow*>& builtin_overloads(std::string_view name);
bool is_builtin_name(std::string_view name);
// The built-in function whose name is nearest to `name` (at most two edits, a third of its
// length), for "did you mean" hints; empty when none is that near. spline counts too.
std::string nearest_builtin_name(std::string_view name);

// Parameter (index >= 0) or result (index -1) type of `row` at `shape`; is_out for `out` ones.
Type builtin_type(const BuiltinRow& row, int index, const BuiltinShape& shape,
                  bool* is_out = nullptr);
int builtin_param_count(const BuiltinRow& row);
// Every shape the row's letters can take.
std::vector<BuiltinShape> builtin_shapes(const BuiltinRow& row, bool ignore_min_n = false);
// "genType mix(genType, genType, float)".
std::string builtin_generic_signature(const BuiltinRow& row);

}  // namespace proctex::lang::detail
