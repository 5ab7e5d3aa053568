#include "proctex/lang/detail/const_eval.h"

#include <cmath>
#include <cstring>

#include "proctex/lang/detail/lowering.h"

namespace proctex::lang::detail {

namespace {

using ir::Op;

float as_f(std::uint32_t bits) { return ir::bits_float(bits); }
std::int32_t as_i(std::uint32_t bits) { return static_cast<std::int32_t>(bits); }
std::uint32_t of_f(float v) { return ir::float_bits(v); }
std::uint32_t of_i(std::int32_t v) { return static_cast<std::uint32_t>(v); }
std::uint32_t of_b(bool v) { return v ? 1u : 0u; }

float glsl_mod(float x, float y) { return x - y * std::floor(x / y); }
float smooth(float a, float b, float x) {
  float t = (x - a) / (b - a);
  t = t < 0.0f ? 0.0f : (t > 1.0f ? 1.0f : t);
  return t * t * (3.0f - 2.0f * t);
}
float sign_of(float x) { return x > 0.0f ? 1.0f : (x < 0.0f ? -1.0f : 0.0f); }

// One pure scalar instruction; false for ops the folder does not evaluate.
bool evaluate(const ir::Instruction& in, std::vector<std::uint32_t>& r) {
  auto s = [&](std::size_t i) { return r[in.src[i]]; };
  auto f = [&](std::size_t i) { return as_f(s(i)); };
  auto n = [&](std::size_t i) { return as_i(s(i)); };
  std::uint32_t v = 0;
  switch (in.op) {
    case Op::Const: v = in.imm; break;
    case Op::Mov: v = s(0); break;
    case Op::Sel: v = s(0) ? s(1) : s(2); break;
    case Op::FAdd: v = of_f(f(0) + f(1)); break;
    case Op::FSub: v = of_f(f(0) - f(1)); break;
    case Op::FMul: v = of_f(f(0) * f(1)); break;
    case Op::FDiv: v = of_f(f(0) / f(1)); break;
    case Op::FMod: v = of_f(glsl_mod(f(0), f(1))); break;
    case Op::FMin: v = of_f(std::fmin(f(0), f(1))); break;
    case Op::FMax: v = of_f(std::fmax(f(0), f(1))); break;
    case Op::FNeg: v = of_f(-f(0)); break;
    case Op::FAbs: v = of_f(std::fabs(f(0))); break;
    case Op::FSign: v = of_f(sign_of(f(0))); break;
    case Op::Floor: v = of_f(std::floor(f(0))); break;
    case Op::Ceil: v = of_f(std::ceil(f(0))); break;
    case Op::Fract: v = of_f(f(0) - std::floor(f(0))); break;
    case Op::Trunc: v = of_f(std::trunc(f(0))); break;
    case Op::Round: v = of_f(std::round(f(0))); break;
    case Op::RoundEven: v = of_f(std::nearbyint(f(0))); break;
    case Op::Sqrt: v = of_f(std::sqrt(f(0))); break;
    case Op::InvSqrt: v = of_f(1.0f / std::sqrt(f(0))); break;
    case Op::Exp: v = of_f(std::exp(f(0))); break;
    case Op::Exp2: v = of_f(std::exp2(f(0))); break;
    case Op::Log: v = of_f(std::log(f(0))); break;
    case Op::Log2: v = of_f(std::log2(f(0))); break;
    case Op::Pow: v = of_f(std::pow(f(0), f(1))); break;
    case Op::Sin: v = of_f(std::sin(f(0))); break;
    case Op::Cos: v = of_f(std::cos(f(0))); break;
    case Op::Tan: v = of_f(std::tan(f(0))); break;
    case Op::Asin: v = of_f(std::asin(f(0))); break;
    case Op::Acos: v = of_f(std::acos(f(0))); break;
    case Op::Atan: v = of_f(std::atan(f(0))); break;
    case Op::Atan2: v = of_f(std::atan2(f(0), f(1))); break;
    case Op::Sinh: v = of_f(std::sinh(f(0))); break;
    case Op::Cosh: v = of_f(std::cosh(f(0))); break;
    case Op::Tanh: v = of_f(std::tanh(f(0))); break;
    case Op::Asinh: v = of_f(std::asinh(f(0))); break;
    case Op::Acosh: v = of_f(std::acosh(f(0))); break;
    case Op::Atanh: v = of_f(std::atanh(f(0))); break;
    case Op::Step: v = of_f(f(1) < f(0) ? 0.0f : 1.0f); break;
    case Op::Mix: v = of_f(f(0) * (1.0f - f(2)) + f(1) * f(2)); break;
    case Op::Clamp: v = of_f(std::fmin(std::fmax(f(0), f(1)), f(2))); break;
    case Op::Smoothstep: v = of_f(smooth(f(0), f(1), f(2))); break;
    case Op::IsNan: v = of_b(std::isnan(f(0))); break;
    case Op::IsInf: v = of_b(std::isinf(f(0))); break;
    case Op::FEq: v = of_b(f(0) == f(1)); break;
    case Op::FNe: v = of_b(f(0) != f(1)); break;
    case Op::FLt: v = of_b(f(0) < f(1)); break;
    case Op::FLe: v = of_b(f(0) <= f(1)); break;
    case Op::FGt: v = of_b(f(0) > f(1)); break;
    case Op::FGe: v = of_b(f(0) >= f(1)); break;
    case Op::IAdd: v = s(0) + s(1); break;
    case Op::ISub: v = s(0) - s(1); break;
    case Op::IMul: v = s(0) * s(1); break;
    case Op::IDiv:
      v = s(1) == 0 ? 0u : (n(0) == INT32_MIN && n(1) == -1) ? s(0) : of_i(n(0) / n(1));
      break;
    case Op::IMod:
      v = s(1) == 0 ? 0u : (n(0) == INT32_MIN && n(1) == -1) ? 0u : of_i(n(0) % n(1));
      break;
    case Op::IMin: v = of_i(n(0) < n(1) ? n(0) : n(1)); break;
    case Op::IMax: v = of_i(n(0) > n(1) ? n(0) : n(1)); break;
    case Op::INeg: v = 0u - s(0); break;
    case Op::IAbs: v = n(0) < 0 ? 0u - s(0) : s(0); break;
    case Op::ISign: v = of_i(n(0) > 0 ? 1 : (n(0) < 0 ? -1 : 0)); break;
    case Op::IAnd: v = s(0) & s(1); break;
    case Op::IOr: v = s(0) | s(1); break;
    case Op::IXor: v = s(0) ^ s(1); break;
    case Op::INot: v = ~s(0); break;
    case Op::IShl: v = s(0) << (s(1) & 31u); break;
    case Op::IShr: v = of_i(n(0) >> (s(1) & 31u)); break;
    case Op::IEq: v = of_b(s(0) == s(1)); break;
    case Op::INe: v = of_b(s(0) != s(1)); break;
    case Op::ILt: v = of_b(n(0) < n(1)); break;
    case Op::ILe: v = of_b(n(0) <= n(1)); break;
    case Op::IGt: v = of_b(n(0) > n(1)); break;
    case Op::IGe: v = of_b(n(0) >= n(1)); break;
    case Op::BAnd: v = s(0) & s(1); break;
    case Op::BOr: v = s(0) | s(1); break;
    case Op::BXor: v = s(0) ^ s(1); break;
    case Op::BAndNot: v = s(0) & ~s(1) & 1u; break;
    case Op::BNot: v = s(0) ^ 1u; break;
    case Op::BEq: v = of_b(s(0) == s(1)); break;
    case Op::IToF: v = of_f(static_cast<float>(n(0))); break;
    case Op::FToI: {
      const float x = f(0);
      if (std::isnan(x)) v = 0;
      else if (x >= 2147483648.0f) v = of_i(INT32_MAX);
      else if (x <= -2147483648.0f) v = of_i(INT32_MIN);
      else v = of_i(static_cast<std::int32_t>(x));
      break;
    }
    case Op::BToF: v = of_f(s(0) ? 1.0f : 0.0f); break;
    case Op::BToI: v = s(0) ? 1u : 0u; break;
    case Op::FToB: v = of_b(f(0) != 0.0f); break;
    case Op::IToB: v = of_b(s(0) != 0); break;
    case Op::FBits:
    case Op::BitsF: v = s(0); break;
    default: return false;
  }
  r[in.dst[0]] = v;
  return true;
}

}  // namespace

std::optional<std::vector<std::uint32_t>> evaluate_constant(const Expr& e) {
  if (e.type.is_error()) return std::nullopt;
  ir::Program scratch;
  Lowerer lower(scratch);
  Value v;
  try {
    v = lower.expr(e);
  } catch (const ProgramTooLarge&) {
    return std::nullopt;
  }
  lower.finish();
  std::vector<std::uint32_t> regs(scratch.regs.size(), 0);
  for (const ir::Instruction& in : scratch.code)
    if (in.dst.size() != 1 || !evaluate(in, regs)) return std::nullopt;
  std::vector<std::uint32_t> out;
  for (Reg r : v.regs) out.push_back(regs[r]);
  return out;
}

}  // namespace proctex::lang::detail
