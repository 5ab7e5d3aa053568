#pragma once
// The meaning of every lane-wise IR op, as one inline scalar function per op. The scalar
// executor, evaluate_constant and the batched kernels' loops all call these same functions, so
// the two executors and the constant folder agree bit for bit (the project builds with
// -ffp-contract=off and without -ffast-math, so a vectorised loop rounds exactly as the scalar
// code does).
//
// Registers hold 32-bit patterns (Bits); Lane<F> adapts a typed function F to bits: float and
// int32 operands are the bit patterns, bool operands are "not zero" and bool results 0 or 1.
#include <bit>
#include <climits>
#include <cmath>
#include <cstdint>
#include <utility>

#include "proctex/ir/ops.h"
#include "proctex/noise/building_blocks.h"

namespace proctex::vm::detail {

using Bits = std::uint32_t;

namespace lane {

// Moves: any type, so they work on bits.
inline Bits mov(Bits a) { return a; }
inline Bits sel(bool c, Bits a, Bits b) { return c ? a : b; }

// Float arithmetic (GLSL definitions).
inline float fadd(float a, float b) { return a + b; }
inline float fsub(float a, float b) { return a - b; }
inline float fmul(float a, float b) { return a * b; }
inline float fdiv(float a, float b) { return a / b; }
inline float fmod(float x, float y) { return noise::mod(x, y); }
// GLSL min/max: y < x ? y : x, which is std::min's definition.
inline float fmin(float a, float b) { return b < a ? b : a; }
inline float fmax(float a, float b) { return a < b ? b : a; }
inline float fneg(float a) { return -a; }
inline float fabs(float a) { return std::fabs(a); }
// 1 for x > 0, -1 for x < 0, 0 otherwise (also for -0 and NaN).
inline float fsign(float a) { return a > 0.0f ? 1.0f : (a < 0.0f ? -1.0f : 0.0f); }
// floor, ceil, trunc and round give NaNs quieted (a + a): the SSE4.1/AVX rounding instruction
// quiets a signalling NaN, the plain x86-64 expansion returns it unchanged, and the executors
// must agree on every bit whichever code the compiler picks.
inline float quiet_if_nan(float a, float rounded) { return a != a ? a + a : rounded; }
inline float floor(float a) { return quiet_if_nan(a, std::floor(a)); }
inline float ceil(float a) { return quiet_if_nan(a, std::ceil(a)); }
inline float fract(float a) { return a - std::floor(a); }
inline float trunc(float a) { return quiet_if_nan(a, std::trunc(a)); }
inline float round(float a) { return quiet_if_nan(a, std::round(a)); }  // half away from zero
// Half to even: below 2^23, |x| + 2^23 has no fraction bits left, so the addition rounds |x| to
// an integer in the default rounding mode (nearest, ties to even); from 2^23 on every float is
// an integer. Written out (rather than std::rint) so that the loop vectorises on plain x86-64.
inline float roundeven(float a) {
  const float m = std::fabs(a);
  if (!(m < 8388608.0f)) return a;
  const float r = (m + 8388608.0f) - 8388608.0f;
  return std::copysign(r, a);
}
inline float sqrt(float a) { return std::sqrt(a); }
inline float inversesqrt(float a) { return 1.0f / std::sqrt(a); }
inline float exp(float a) { return std::exp(a); }
inline float exp2(float a) { return std::exp2(a); }
inline float log(float a) { return std::log(a); }
inline float log2(float a) { return std::log2(a); }
inline float pow(float a, float b) { return std::pow(a, b); }
inline float sin(float a) { return std::sin(a); }
inline float cos(float a) { return std::cos(a); }
inline float tan(float a) { return std::tan(a); }
inline float asin(float a) { return std::asin(a); }
inline float acos(float a) { return std::acos(a); }
inline float atan(float a) { return std::atan(a); }
inline float atan2(float y, float x) { return std::atan2(y, x); }
inline float sinh(float a) { return std::sinh(a); }
inline float cosh(float a) { return std::cosh(a); }
inline float tanh(float a) { return std::tanh(a); }
inline float asinh(float a) { return std::asinh(a); }
inline float acosh(float a) { return std::acosh(a); }
inline float atanh(float a) { return std::atanh(a); }
inline float step(float edge, float x) { return noise::step(edge, x); }
inline float mix(float a, float b, float t) { return noise::mix(a, b, t); }
inline float clamp(float x, float lo, float hi) { return noise::clamp(x, lo, hi); }
inline float smoothstep(float e0, float e1, float x) { return noise::smoothstep(e0, e1, x); }
inline float pulse(float a, float b, float x) { return noise::pulse(a, b, x); }
inline float boxstep(float a, float b, float x) { return noise::boxstep(a, b, x); }
inline float bias(float b, float x) { return noise::bias(b, x); }
inline float gain(float g, float x) { return noise::gain(g, x); }
inline float gammacorrect(float gamma, float x) { return noise::gammacorrect(gamma, x); }
inline float filteredstep(float edge, float x, float w) { return noise::filtered_step(edge, x, w); }
inline float filteredpulse(float a, float b, float x, float w) {
  return noise::filtered_pulse(a, b, x, w);
}
inline bool is_nan(float a) { return a != a; }
inline bool is_inf(float a) { return std::fabs(a) == INFINITY; }

// Float comparisons (ordered: false with a NaN, except fne).
inline bool feq(float a, float b) { return a == b; }
inline bool fne(float a, float b) { return !(a == b); }
inline bool flt(float a, float b) { return a < b; }
inline bool fle(float a, float b) { return a <= b; }
inline bool fgt(float a, float b) { return a > b; }
inline bool fge(float a, float b) { return a >= b; }

// Int arithmetic: two's complement, wrapping (computed in uint32, so nothing overflows in C++).
inline std::uint32_t u(std::int32_t a) { return static_cast<std::uint32_t>(a); }
inline std::int32_t s(std::uint32_t a) { return static_cast<std::int32_t>(a); }
inline std::int32_t iadd(std::int32_t a, std::int32_t b) { return s(u(a) + u(b)); }
inline std::int32_t isub(std::int32_t a, std::int32_t b) { return s(u(a) - u(b)); }
inline std::int32_t imul(std::int32_t a, std::int32_t b) { return s(u(a) * u(b)); }
// Truncating; x / 0 = 0 and INT_MIN / -1 = INT_MIN (the wrapped quotient), never a trap.
inline std::int32_t idiv(std::int32_t a, std::int32_t b) {
  if (b == 0) return 0;
  if (b == -1) return s(0u - u(a));
  return a / b;
}
// C remainder (the sign of a); x % 0 = 0 and INT_MIN % -1 = 0.
inline std::int32_t imod(std::int32_t a, std::int32_t b) {
  if (b == 0 || b == -1) return 0;
  return a % b;
}
inline std::int32_t imin(std::int32_t a, std::int32_t b) { return b < a ? b : a; }
inline std::int32_t imax(std::int32_t a, std::int32_t b) { return a < b ? b : a; }
inline std::int32_t ineg(std::int32_t a) { return s(0u - u(a)); }
inline std::int32_t iabs(std::int32_t a) { return a < 0 ? s(0u - u(a)) : a; }  // INT_MIN stays
inline std::int32_t isign(std::int32_t a) { return a > 0 ? 1 : (a < 0 ? -1 : 0); }
inline std::int32_t iand(std::int32_t a, std::int32_t b) { return a & b; }
inline std::int32_t ior(std::int32_t a, std::int32_t b) { return a | b; }
inline std::int32_t ixor(std::int32_t a, std::int32_t b) { return a ^ b; }
inline std::int32_t inot(std::int32_t a) { return ~a; }
inline std::int32_t ishl(std::int32_t a, std::int32_t n) { return s(u(a) << (u(n) & 31u)); }
inline std::int32_t ishr(std::int32_t a, std::int32_t n) { return a >> (u(n) & 31u); }
inline bool ieq(std::int32_t a, std::int32_t b) { return a == b; }
inline bool ine(std::int32_t a, std::int32_t b) { return a != b; }
inline bool ilt(std::int32_t a, std::int32_t b) { return a < b; }
inline bool ile(std::int32_t a, std::int32_t b) { return a <= b; }
inline bool igt(std::int32_t a, std::int32_t b) { return a > b; }
inline bool ige(std::int32_t a, std::int32_t b) { return a >= b; }

// Bool.
inline bool band(bool a, bool b) { return a & b; }
inline bool bor(bool a, bool b) { return a | b; }
inline bool bxor(bool a, bool b) { return a ^ b; }
inline bool bandnot(bool a, bool b) { return a & !b; }
inline bool bnot(bool a) { return !a; }
inline bool beq(bool a, bool b) { return a == b; }

// Conversions.
inline float itof(std::int32_t a) { return static_cast<float>(a); }
// Truncates toward zero; NaN gives 0 and out-of-range values saturate.
inline std::int32_t ftoi(float a) {
  if (!(a == a)) return 0;
  if (a >= 2147483648.0f) return INT_MAX;
  if (a <= -2147483648.0f) return INT_MIN;
  return static_cast<std::int32_t>(a);
}
inline float btof(bool a) { return a ? 1.0f : 0.0f; }
inline std::int32_t btoi(bool a) { return a ? 1 : 0; }
inline bool ftob(float a) { return a != 0.0f; }
inline bool itob(std::int32_t a) { return a != 0; }
inline std::int32_t fbits(float a) { return std::bit_cast<std::int32_t>(a); }
inline float bitsf(std::int32_t a) { return std::bit_cast<float>(a); }

}  // namespace lane

// Every op that is one lane function of its sources, with that function. Const, the
// derivatives, noise, spline and the control ops are handled by the executors themselves.
// clang-format off
#define PROCTEX_VM_LANE_OPS(X)                                                              \
  X(Mov, mov) X(Sel, sel)                                                                   \
  X(FAdd, fadd) X(FSub, fsub) X(FMul, fmul) X(FDiv, fdiv) X(FMod, fmod) X(FMin, fmin)       \
  X(FMax, fmax) X(FNeg, fneg) X(FAbs, fabs) X(FSign, fsign) X(Floor, floor) X(Ceil, ceil)   \
  X(Fract, fract) X(Trunc, trunc) X(Round, round) X(RoundEven, roundeven) X(Sqrt, sqrt)     \
  X(InvSqrt, inversesqrt) X(Exp, exp) X(Exp2, exp2) X(Log, log) X(Log2, log2) X(Pow, pow)   \
  X(Sin, sin) X(Cos, cos) X(Tan, tan) X(Asin, asin) X(Acos, acos) X(Atan, atan)             \
  X(Atan2, atan2) X(Sinh, sinh) X(Cosh, cosh) X(Tanh, tanh) X(Asinh, asinh)                 \
  X(Acosh, acosh) X(Atanh, atanh) X(Step, step) X(Mix, mix) X(Clamp, clamp)                 \
  X(Smoothstep, smoothstep) X(Pulse, pulse) X(Boxstep, boxstep) X(Bias, bias)               \
  X(Gain, gain) X(GammaCorrect, gammacorrect) X(FilteredStep, filteredstep)                 \
  X(FilteredPulse, filteredpulse) X(IsNan, is_nan) X(IsInf, is_inf)                         \
  X(FEq, feq) X(FNe, fne) X(FLt, flt) X(FLe, fle) X(FGt, fgt) X(FGe, fge)                   \
  X(IAdd, iadd) X(ISub, isub) X(IMul, imul) X(IDiv, idiv) X(IMod, imod) X(IMin, imin)       \
  X(IMax, imax) X(INeg, ineg) X(IAbs, iabs) X(ISign, isign) X(IAnd, iand) X(IOr, ior)       \
  X(IXor, ixor) X(INot, inot) X(IShl, ishl) X(IShr, ishr)                                   \
  X(IEq, ieq) X(INe, ine) X(ILt, ilt) X(ILe, ile) X(IGt, igt) X(IGe, ige)                   \
  X(BAnd, band) X(BOr, bor) X(BXor, bxor) X(BAndNot, bandnot) X(BNot, bnot) X(BEq, beq)     \
  X(IToF, itof) X(FToI, ftoi) X(BToF, btof) X(BToI, btoi) X(FToB, ftob) X(IToB, itob)       \
  X(FBits, fbits) X(BitsF, bitsf)
// clang-format on

template <typename T>
T from_bits(Bits b);
template <>
inline float from_bits<float>(Bits b) {
  return std::bit_cast<float>(b);
}
template <>
inline std::int32_t from_bits<std::int32_t>(Bits b) {
  return std::bit_cast<std::int32_t>(b);
}
template <>
inline Bits from_bits<Bits>(Bits b) {
  return b;
}
template <>
inline bool from_bits<bool>(Bits b) {
  return b != 0;
}

inline Bits to_bits(float v) { return std::bit_cast<Bits>(v); }
inline Bits to_bits(std::int32_t v) { return std::bit_cast<Bits>(v); }
inline Bits to_bits(Bits v) { return v; }
inline Bits to_bits(bool v) { return v ? 1u : 0u; }

// Lane<F>::apply(sources...) runs F on bit patterns; Lane<F>::arity is its source count.
template <auto F>
struct Lane;
template <typename R, typename... A, R (*F)(A...)>
struct Lane<F> {
  static constexpr std::size_t arity = sizeof...(A);
  template <typename... B>
  static Bits apply(B... bits) {
    return to_bits(F(from_bits<A>(bits)...));
  }
  static Bits apply_array(const Bits* src) { return apply_indexed(src, std::index_sequence_for<A...>{}); }

 private:
  template <std::size_t... I>
  static Bits apply_indexed(const Bits* src, std::index_sequence<I...>) {
    return apply(src[I]...);
  }
};

// One lane of an op, from an array of its source bits.
using LaneFunction = Bits (*)(const Bits* src);
// The lane function and source count of a lane op; {nullptr, 0} for other ops.
struct LaneOp {
  LaneFunction function;
  std::size_t arity;
};
inline LaneOp lane_op(ir::Op op) {
  switch (op) {
#define PROCTEX_VM_LANE_CASE(id, fn) \
  case ir::Op::id:                   \
    return {&Lane<&lane::fn>::apply_array, Lane<&lane::fn>::arity};
    PROCTEX_VM_LANE_OPS(PROCTEX_VM_LANE_CASE)
#undef PROCTEX_VM_LANE_CASE
    default:
      return {nullptr, 0};
  }
}

// Fine derivatives over a 2x2 quad (v[0] = (x, y), v[1] = (x+1, y), v[2] = (x, y+1),
// v[3] = (x+1, y+1)): dFdx is the difference along the quad's row, dFdy along its column.
inline void quad_dfdx(const float v[4], float out[4]) {
  const float top = v[1] - v[0], bottom = v[3] - v[2];
  out[0] = out[1] = top;
  out[2] = out[3] = bottom;
}
inline void quad_dfdy(const float v[4], float out[4]) {
  const float left = v[2] - v[0], right = v[3] - v[1];
  out[0] = out[2] = left;
  out[1] = out[3] = right;
}

}  // namespace proctex::vm::detail
