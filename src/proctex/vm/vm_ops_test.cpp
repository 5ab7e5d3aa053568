// Every lane op's meaning (GLSL definitions and the IR's edge cases), and the batched kernels,
// the scalar functions, evaluate_constant and both executors agreeing bit for bit on them.
#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <limits>
#include <numbers>

#include "proctex/base/cpu.h"
#include "proctex/vm/detail/batch_kernels.h"
#include "proctex/vm/detail/scalar_ops.h"
#include "proctex/vm/vm_test_util.h"

namespace proctex::vm::test {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

std::uint32_t eval_bits(Op op, std::vector<std::uint32_t> src) {
  ir::Program program;
  ir::Instruction in{op, {0}, std::vector<Reg>(src.size(), 0), 0, {}};
  std::uint32_t dst = 0xdeadbeef;
  EXPECT_TRUE(evaluate_constant(program, in, src, {&dst, 1})) << ir::op_info(op).name;
  return dst;
}
float F(Op op, std::initializer_list<float> args) {
  std::vector<std::uint32_t> src;
  for (float a : args) src.push_back(bits(a));
  return std::bit_cast<float>(eval_bits(op, src));
}
std::int32_t I(Op op, std::initializer_list<std::int32_t> args) {
  std::vector<std::uint32_t> src;
  for (std::int32_t a : args) src.push_back(std::bit_cast<std::uint32_t>(a));
  return std::bit_cast<std::int32_t>(eval_bits(op, src));
}
std::uint32_t FB(Op op, std::initializer_list<float> args) {  // float sources, bits result
  std::vector<std::uint32_t> src;
  for (float a : args) src.push_back(bits(a));
  return eval_bits(op, src);
}
std::uint32_t B(Op op, std::initializer_list<std::uint32_t> args) { return eval_bits(op, args); }

TEST(VmOps, FloatArithmetic) {
  EXPECT_EQ(F(Op::FAdd, {1.5f, 2.25f}), 3.75f);
  EXPECT_EQ(F(Op::FSub, {1.5f, 2.25f}), -0.75f);
  EXPECT_EQ(F(Op::FMul, {1.5f, -2.0f}), -3.0f);
  EXPECT_EQ(F(Op::FDiv, {1.0f, 4.0f}), 0.25f);
  EXPECT_EQ(F(Op::FDiv, {1.0f, 0.0f}), kInf);
  // GLSL mod takes the sign of y: x - y floor(x / y).
  EXPECT_EQ(F(Op::FMod, {-1.0f, 3.0f}), 2.0f);
  EXPECT_EQ(F(Op::FMod, {5.5f, 2.0f}), 1.5f);
  EXPECT_EQ(F(Op::FMod, {1.0f, -3.0f}), -2.0f);
  EXPECT_EQ(F(Op::FMin, {1.0f, -2.0f}), -2.0f);
  EXPECT_EQ(F(Op::FMax, {1.0f, -2.0f}), 1.0f);
  EXPECT_EQ(F(Op::FNeg, {2.0f}), -2.0f);
  EXPECT_EQ(bits(F(Op::FNeg, {0.0f})), bits(-0.0f));
  EXPECT_EQ(F(Op::FAbs, {-2.5f}), 2.5f);
  EXPECT_EQ(F(Op::FSign, {-3.0f}), -1.0f);
  EXPECT_EQ(F(Op::FSign, {0.1f}), 1.0f);
  EXPECT_EQ(F(Op::FSign, {0.0f}), 0.0f);
  EXPECT_EQ(F(Op::FSign, {kNaN}), 0.0f);
}

TEST(VmOps, Rounding) {
  EXPECT_EQ(F(Op::Floor, {-1.5f}), -2.0f);
  EXPECT_EQ(F(Op::Ceil, {-1.5f}), -1.0f);
  EXPECT_EQ(F(Op::Fract, {-0.25f}), 0.75f);
  EXPECT_EQ(F(Op::Fract, {2.75f}), 0.75f);
  EXPECT_EQ(F(Op::Trunc, {-1.7f}), -1.0f);
  // round: half away from zero; roundeven: half to even.
  EXPECT_EQ(F(Op::Round, {2.5f}), 3.0f);
  EXPECT_EQ(F(Op::Round, {-2.5f}), -3.0f);
  EXPECT_EQ(F(Op::Round, {0.49999997f}), 0.0f);
  EXPECT_EQ(F(Op::RoundEven, {2.5f}), 2.0f);
  EXPECT_EQ(F(Op::RoundEven, {3.5f}), 4.0f);
  EXPECT_EQ(F(Op::RoundEven, {-2.5f}), -2.0f);
  EXPECT_EQ(F(Op::RoundEven, {-0.5f}), 0.0f);
  EXPECT_EQ(bits(F(Op::RoundEven, {-0.3f})), bits(-0.0f));
  EXPECT_EQ(F(Op::RoundEven, {2.6f}), 3.0f);
  EXPECT_EQ(F(Op::RoundEven, {8388609.0f}), 8388609.0f);
  EXPECT_EQ(F(Op::RoundEven, {1e20f}), 1e20f);
  EXPECT_TRUE(std::isnan(F(Op::RoundEven, {kNaN})));
}

TEST(VmOps, Transcendentals) {
  EXPECT_EQ(F(Op::Sqrt, {9.0f}), 3.0f);
  EXPECT_EQ(F(Op::InvSqrt, {4.0f}), 0.5f);
  EXPECT_TRUE(std::isnan(F(Op::Sqrt, {-1.0f})));
  EXPECT_EQ(F(Op::Exp, {0.0f}), 1.0f);
  EXPECT_EQ(F(Op::Exp2, {3.0f}), 8.0f);
  EXPECT_EQ(F(Op::Log, {1.0f}), 0.0f);
  EXPECT_EQ(F(Op::Log2, {8.0f}), 3.0f);
  EXPECT_EQ(F(Op::Pow, {2.0f, 10.0f}), 1024.0f);
  EXPECT_FLOAT_EQ(F(Op::Sin, {std::numbers::pi_v<float> / 2}), 1.0f);
  EXPECT_EQ(F(Op::Cos, {0.0f}), 1.0f);
  EXPECT_FLOAT_EQ(F(Op::Tan, {std::numbers::pi_v<float> / 4}), 1.0f);
  EXPECT_FLOAT_EQ(F(Op::Asin, {1.0f}), std::numbers::pi_v<float> / 2);
  EXPECT_FLOAT_EQ(F(Op::Acos, {-1.0f}), std::numbers::pi_v<float>);
  EXPECT_FLOAT_EQ(F(Op::Atan, {1.0f}), std::numbers::pi_v<float> / 4);
  // atan2 takes (y, x).
  EXPECT_FLOAT_EQ(F(Op::Atan2, {1.0f, 0.0f}), std::numbers::pi_v<float> / 2);
  EXPECT_FLOAT_EQ(F(Op::Atan2, {0.0f, -1.0f}), std::numbers::pi_v<float>);
  EXPECT_EQ(F(Op::Sinh, {0.0f}), 0.0f);
  EXPECT_EQ(F(Op::Cosh, {0.0f}), 1.0f);
  EXPECT_FLOAT_EQ(F(Op::Tanh, {1.0f}), std::tanh(1.0f));
  EXPECT_FLOAT_EQ(F(Op::Asinh, {std::sinh(1.5f)}), 1.5f);
  EXPECT_FLOAT_EQ(F(Op::Acosh, {std::cosh(1.5f)}), 1.5f);
  EXPECT_FLOAT_EQ(F(Op::Atanh, {std::tanh(0.5f)}), 0.5f);
}

TEST(VmOps, ShapingFunctions) {
  EXPECT_EQ(F(Op::Step, {1.0f, 1.0f}), 1.0f);  // step(edge, x) = x < edge ? 0 : 1
  EXPECT_EQ(F(Op::Step, {1.0f, 0.5f}), 0.0f);
  EXPECT_EQ(F(Op::Mix, {2.0f, 4.0f, 0.25f}), 2.5f);
  EXPECT_EQ(F(Op::Clamp, {5.0f, 0.0f, 1.0f}), 1.0f);
  EXPECT_EQ(F(Op::Clamp, {-5.0f, 0.0f, 1.0f}), 0.0f);
  EXPECT_EQ(F(Op::Smoothstep, {0.0f, 1.0f, 0.5f}), 0.5f);
  EXPECT_EQ(F(Op::Smoothstep, {0.0f, 2.0f, 0.5f}), 0.15625f);  // t = 1/4: 3/16 - 2/64
  EXPECT_EQ(F(Op::Smoothstep, {0.0f, 1.0f, 2.0f}), 1.0f);
  EXPECT_EQ(F(Op::Pulse, {1.0f, 2.0f, 1.5f}), 1.0f);
  EXPECT_EQ(F(Op::Pulse, {1.0f, 2.0f, 2.0f}), 0.0f);
  EXPECT_EQ(F(Op::Pulse, {1.0f, 2.0f, 1.0f}), 1.0f);
  EXPECT_EQ(F(Op::Boxstep, {1.0f, 3.0f, 2.5f}), 0.75f);
  EXPECT_EQ(F(Op::Boxstep, {1.0f, 3.0f, 4.0f}), 1.0f);
  EXPECT_FLOAT_EQ(F(Op::Bias, {0.25f, 0.5f}), 0.25f);
  EXPECT_EQ(F(Op::Gain, {0.5f, 0.3f}), 0.3f);
  EXPECT_FLOAT_EQ(F(Op::Gain, {0.8f, 0.5f}), 0.5f);
  EXPECT_FLOAT_EQ(F(Op::GammaCorrect, {2.0f, 0.25f}), 0.5f);
  EXPECT_EQ(F(Op::FilteredStep, {0.0f, 0.0f, 1.0f}), 0.5f);
  EXPECT_EQ(F(Op::FilteredStep, {0.0f, 0.25f, 1.0f}), 0.75f);
  EXPECT_EQ(F(Op::FilteredStep, {0.0f, -0.1f, 0.0f}), 0.0f);  // width 0: plain step
  EXPECT_EQ(F(Op::FilteredPulse, {0.0f, 1.0f, 0.5f, 0.5f}), 1.0f);
  EXPECT_EQ(F(Op::FilteredPulse, {0.0f, 1.0f, 1.0f, 0.5f}), 0.5f);
  EXPECT_EQ(F(Op::FilteredPulse, {0.0f, 1.0f, 2.0f, 0.0f}), 0.0f);
}

TEST(VmOps, FloatTestsAndComparisons) {
  EXPECT_EQ(FB(Op::IsNan, {kNaN}), 1u);
  EXPECT_EQ(FB(Op::IsNan, {kInf}), 0u);
  EXPECT_EQ(FB(Op::IsInf, {-kInf}), 1u);
  EXPECT_EQ(FB(Op::IsInf, {1e38f}), 0u);
  EXPECT_EQ(FB(Op::FEq, {1.0f, 1.0f}), 1u);
  EXPECT_EQ(FB(Op::FEq, {0.0f, -0.0f}), 1u);
  EXPECT_EQ(FB(Op::FEq, {kNaN, kNaN}), 0u);
  EXPECT_EQ(FB(Op::FNe, {kNaN, kNaN}), 1u);
  EXPECT_EQ(FB(Op::FNe, {1.0f, 2.0f}), 1u);
  EXPECT_EQ(FB(Op::FLt, {1.0f, 2.0f}), 1u);
  EXPECT_EQ(FB(Op::FLt, {kNaN, 2.0f}), 0u);
  EXPECT_EQ(FB(Op::FLe, {2.0f, 2.0f}), 1u);
  EXPECT_EQ(FB(Op::FGt, {2.0f, 1.0f}), 1u);
  EXPECT_EQ(FB(Op::FGe, {1.0f, 2.0f}), 0u);
  EXPECT_EQ(FB(Op::FGe, {kNaN, kNaN}), 0u);
}

TEST(VmOps, IntArithmeticWrapsAndNeverTraps) {
  EXPECT_EQ(I(Op::IAdd, {INT_MAX, 1}), INT_MIN);
  EXPECT_EQ(I(Op::ISub, {INT_MIN, 1}), INT_MAX);
  EXPECT_EQ(I(Op::IMul, {0x10000, 0x10000}), 0);
  EXPECT_EQ(I(Op::IMul, {-3, 7}), -21);
  EXPECT_EQ(I(Op::IDiv, {7, -2}), -3);
  EXPECT_EQ(I(Op::IDiv, {-7, 2}), -3);
  EXPECT_EQ(I(Op::IDiv, {7, 0}), 0);
  EXPECT_EQ(I(Op::IDiv, {INT_MIN, -1}), INT_MIN);
  EXPECT_EQ(I(Op::IMod, {-7, 2}), -1);
  EXPECT_EQ(I(Op::IMod, {7, -2}), 1);
  EXPECT_EQ(I(Op::IMod, {7, 0}), 0);
  EXPECT_EQ(I(Op::IMod, {INT_MIN, -1}), 0);
  EXPECT_EQ(I(Op::IMin, {-1, 3}), -1);
  EXPECT_EQ(I(Op::IMax, {-1, 3}), 3);
  EXPECT_EQ(I(Op::INeg, {5}), -5);
  EXPECT_EQ(I(Op::INeg, {INT_MIN}), INT_MIN);
  EXPECT_EQ(I(Op::IAbs, {-5}), 5);
  EXPECT_EQ(I(Op::IAbs, {INT_MIN}), INT_MIN);
  EXPECT_EQ(I(Op::ISign, {-5}), -1);
  EXPECT_EQ(I(Op::ISign, {0}), 0);
  EXPECT_EQ(I(Op::ISign, {9}), 1);
  EXPECT_EQ(I(Op::IAnd, {12, 10}), 8);
  EXPECT_EQ(I(Op::IOr, {12, 10}), 14);
  EXPECT_EQ(I(Op::IXor, {12, 10}), 6);
  EXPECT_EQ(I(Op::INot, {0}), -1);
  // Shift counts are taken mod 32; ishr is arithmetic.
  EXPECT_EQ(I(Op::IShl, {1, 33}), 2);
  EXPECT_EQ(I(Op::IShl, {1, 31}), INT_MIN);
  EXPECT_EQ(I(Op::IShl, {3, -1}), INT_MIN);  // count 31
  EXPECT_EQ(I(Op::IShr, {-8, 1}), -4);
  EXPECT_EQ(I(Op::IShr, {-8, 32}), -8);
  EXPECT_EQ(I(Op::IShr, {INT_MIN, 31}), -1);
}

TEST(VmOps, IntComparisons) {
  auto cmp = [](Op op, std::int32_t a, std::int32_t b) {
    return B(op, {std::bit_cast<std::uint32_t>(a), std::bit_cast<std::uint32_t>(b)});
  };
  EXPECT_EQ(cmp(Op::IEq, 3, 3), 1u);
  EXPECT_EQ(cmp(Op::INe, 3, 3), 0u);
  EXPECT_EQ(cmp(Op::ILt, -1, 0), 1u);  // signed
  EXPECT_EQ(cmp(Op::ILe, 0, 0), 1u);
  EXPECT_EQ(cmp(Op::IGt, INT_MIN, INT_MAX), 0u);
  EXPECT_EQ(cmp(Op::IGe, INT_MAX, INT_MIN), 1u);
}

TEST(VmOps, Bools) {
  for (std::uint32_t a : {0u, 1u}) {
    for (std::uint32_t b : {0u, 1u}) {
      EXPECT_EQ(B(Op::BAnd, {a, b}), a & b);
      EXPECT_EQ(B(Op::BOr, {a, b}), a | b);
      EXPECT_EQ(B(Op::BXor, {a, b}), a ^ b);
      EXPECT_EQ(B(Op::BAndNot, {a, b}), a & (1u - b));
      EXPECT_EQ(B(Op::BEq, {a, b}), a == b ? 1u : 0u);
    }
    EXPECT_EQ(B(Op::BNot, {a}), 1u - a);
  }
}

TEST(VmOps, MovesAndConversions) {
  EXPECT_EQ(B(Op::Mov, {0x12345678u}), 0x12345678u);
  EXPECT_EQ(B(Op::Sel, {1u, 7u, 9u}), 7u);
  EXPECT_EQ(B(Op::Sel, {0u, 7u, 9u}), 9u);
  EXPECT_EQ(B(Op::IToF, {std::bit_cast<std::uint32_t>(-3)}), bits(-3.0f));
  EXPECT_EQ(B(Op::IToF, {0x7fffffffu}), bits(2147483648.0f));
  auto ftoi = [](float v) { return std::bit_cast<std::int32_t>(FB(Op::FToI, {v})); };
  EXPECT_EQ(ftoi(-2.7f), -2);
  EXPECT_EQ(ftoi(2.7f), 2);
  EXPECT_EQ(ftoi(kNaN), 0);
  EXPECT_EQ(ftoi(3e9f), INT_MAX);
  EXPECT_EQ(ftoi(-3e9f), INT_MIN);
  EXPECT_EQ(ftoi(kInf), INT_MAX);
  EXPECT_EQ(ftoi(-kInf), INT_MIN);
  EXPECT_EQ(ftoi(-2147483648.0f), INT_MIN);
  EXPECT_EQ(ftoi(2147483520.0f), 2147483520);
  EXPECT_EQ(B(Op::BToF, {1u}), bits(1.0f));
  EXPECT_EQ(B(Op::BToF, {0u}), bits(0.0f));
  EXPECT_EQ(B(Op::BToI, {1u}), 1u);
  EXPECT_EQ(FB(Op::FToB, {-0.0f}), 0u);
  EXPECT_EQ(FB(Op::FToB, {kNaN}), 1u);
  EXPECT_EQ(FB(Op::FToB, {0.5f}), 1u);
  EXPECT_EQ(B(Op::IToB, {0u}), 0u);
  EXPECT_EQ(B(Op::IToB, {0x80000000u}), 1u);
  EXPECT_EQ(FB(Op::FBits, {1.0f}), 0x3f800000u);
  EXPECT_EQ(B(Op::BitsF, {0x3f800000u}), bits(1.0f));
}

TEST(VmOps, EvaluateConstantRefusesWhatItCannotFold) {
  ir::Program program;
  std::uint32_t src[1] = {bits(1.0f)}, dst[1] = {};
  for (Op op : {Op::DFdx, Op::DFdy, Op::Label, Op::Jump, Op::BranchNone, Op::BranchAny,
                Op::LoopBegin, Op::LoopTick}) {
    const auto& info = ir::op_info(op);
    ir::Instruction in{op, std::vector<Reg>(info.dst_types.size()),
                       std::vector<Reg>(info.src_types.size()), 0, {}};
    EXPECT_FALSE(evaluate_constant(program, in, std::span(src, in.src.size()),
                                   std::span(dst, in.dst.size())))
        << info.name;
  }
  // Operand counts that do not match the instruction.
  ir::Instruction add{Op::FAdd, {0}, {0, 0}, 0, {}};
  EXPECT_FALSE(evaluate_constant(program, add, std::span(src, 1), std::span(dst, 1)));
  ir::Instruction konst{Op::Const, {0}, {}, 0x40490fdbu, {}};
  EXPECT_TRUE(evaluate_constant(program, konst, {}, std::span(dst, 1)));
  EXPECT_EQ(dst[0], 0x40490fdbu);
}

// Source values that find edge cases: signed zeros, infinities, NaN, denormals, halves, huge and
// tiny numbers, INT_MIN, shift counts around 32, and random bits.
std::vector<std::uint32_t> sample_values(char type, std::size_t count, std::mt19937& rng) {
  std::vector<std::uint32_t> v;
  if (type == 'f') {
    for (std::uint32_t signalling : {0x7fa00001u, 0xffa5a637u}) v.push_back(signalling);
    for (float f : {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -0.5f, 2.5f, -2.5f, 3.5f, kInf, -kInf, kNaN,
                    1e-40f, -1e-40f, 1e30f, -1e30f, 8388608.5f, 3e9f, -3e9f, 0.25f, 7.0f, -3.0f})
      v.push_back(bits(f));
    std::uniform_real_distribution<float> u(-10.0f, 10.0f);
    while (v.size() < count)
      v.push_back((rng() % 4 == 0) ? static_cast<std::uint32_t>(rng()) : bits(u(rng)));
  } else if (type == 'i') {
    for (std::int32_t i : {0, 1, -1, INT_MIN, INT_MAX, 31, 32, 33, -32, 7, -7, 2, -2})
      v.push_back(std::bit_cast<std::uint32_t>(i));
    while (v.size() < count)
      v.push_back(static_cast<std::uint32_t>(rng() % 3 == 0 ? rng() % 64 - 16 : rng()));
  } else {
    while (v.size() < count) v.push_back(static_cast<std::uint32_t>(rng() & 1u));
  }
  return v;
}

std::vector<Op> lane_ops() {
  std::vector<Op> ops;
  for (int i = 0; i < ir::kOpCount; ++i)
    if (detail::lane_op(static_cast<Op>(i)).function) ops.push_back(static_cast<Op>(i));
  return ops;
}

TEST(VmOps, EveryLaneOpHasALaneFunctionAndAKernel) {
  int count = 0;
  for (int i = 0; i < ir::kOpCount; ++i) {
    const Op op = static_cast<Op>(i);
    const auto& info = ir::op_info(op);
    const bool lane = !(info.flags & (ir::kControl | ir::kLaneCross)) && op != Op::Const &&
                      op != Op::Noise && op != Op::Spline;
    EXPECT_EQ(detail::lane_op(op).function != nullptr, lane) << info.name;
    EXPECT_EQ(detail::batch_kernel(op) != nullptr, lane) << info.name;
    if (lane) {
      EXPECT_EQ(detail::lane_op(op).arity, info.src_types.size()) << info.name;
    }
    count += lane;
  }
  EXPECT_GT(count, 90);
}

// The vectorised kernel loop, the lane function and evaluate_constant give the same bits on
// every lane, for every op.
void check_kernels(Isa isa, std::mt19937& rng) {
  constexpr std::size_t n = 301;  // not a multiple of any vector width
  for (Op op : lane_ops()) {
    const auto& info = ir::op_info(op);
    std::vector<std::vector<std::uint32_t>> src;
    for (char t : info.src_types) {
      src.push_back(sample_values(t == 'x' ? 'f' : t, n, rng));
      std::shuffle(src.back().begin(), src.back().end(), rng);
    }
    std::vector<const std::uint32_t*> pointers;
    for (auto& s : src) pointers.push_back(s.data());
    std::vector<std::uint32_t> out(n);
    detail::batch_kernel(op, isa)(out.data(), pointers.data(), n);
    ir::Program program;
    ir::Instruction in{op, {0}, std::vector<Reg>(src.size(), 0), 0, {}};
    for (std::size_t i = 0; i < n; ++i) {
      std::uint32_t lane_src[4];
      for (std::size_t k = 0; k < src.size(); ++k) lane_src[k] = src[k][i];
      std::uint32_t folded = 0;
      ASSERT_TRUE(evaluate_constant(program, in, std::span(lane_src, src.size()), {&folded, 1}));
      const std::uint32_t lane = detail::lane_op(op).function(lane_src);
      ASSERT_EQ(out[i], lane) << info.name << " lane " << i << " " << isa_name(isa);
      ASSERT_EQ(folded, lane) << info.name << " lane " << i;
    }
  }
}

TEST(VmOps, KernelsMatchLaneFunctionsAndEvaluateConstant) {
  std::mt19937 rng(7);
  check_kernels(Isa::Generic, rng);
  check_kernels(detect_isa(), rng);  // the AVX2 loops where the CPU has AVX2
}

// In place (dst = a source) the kernels still compute lane by lane.
TEST(VmOps, KernelsWorkInPlace) {
  std::vector<std::uint32_t> a(100), b(100);
  for (std::size_t i = 0; i < a.size(); ++i) {
    a[i] = bits(static_cast<float>(i));
    b[i] = bits(0.5f);
  }
  const std::uint32_t* src[2] = {a.data(), b.data()};
  detail::batch_kernel(Op::FMul)(a.data(), src, a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ(std::bit_cast<float>(a[i]), 0.5f * static_cast<float>(i));
}

// Every lane op run by both executors on varying and on uniform operands: a program per op
// whose sources come from the inputs (converted to the op's types).
TEST(VmOps, ExecutorsAgreeOnEveryOp) {
  constexpr std::size_t n = 300;
  Inputs in(n, 3, -3.0f, 3.0f);
  for (Op op : lane_ops()) {
    const auto& info = ir::op_info(op);
    for (bool uniform_sources : {false, true}) {
      Builder b;
      const Reg px = b.input("P", 0), py = b.input("P", 1), pz = b.input("P", 2),
                nx = b.input("N", 0);
      const Reg floats[4] = {px, py, pz, nx};
      std::vector<Reg> src;
      for (std::size_t k = 0; k < info.src_types.size(); ++k) {
        const char t = info.src_types[k] == 'x' ? 'f' : info.src_types[k];
        Reg f = uniform_sources ? b.constant(1.25f * static_cast<float>(k) - 1.0f) : floats[k];
        if (t == 'f') {
          src.push_back(f);
        } else if (t == 'i') {
          // Wide ints: the float's bits mixed with a small int from its value.
          const Reg small = b.op(Op::FToI, {b.op(Op::FMul, {f, b.constant(10.0f)})});
          src.push_back(k == 1 ? small : b.op(Op::IXor, {b.op(Op::FBits, {f}), small}));
        } else {
          src.push_back(b.op(Op::FLt, {f, b.constant(0.3f)}));
        }
      }
      const Reg result = b.op(op, src);
      const char t = info.dst_types[0] == 'x' ? 'f' : info.dst_types[0];
      const Reg as_float = t == 'f'   ? result
                           : t == 'i' ? b.op(Op::BitsF, {result})
                                      : b.op(Op::BToF, {result});
      b.color({as_float, as_float, as_float});
      const Executable exe(b.uniform_marked());
      const ParameterValues params(exe);
      SCOPED_TRACE(std::string(info.name) + (uniform_sources ? " uniform" : " varying"));
      const Outputs out = run_both(exe, params, in, n);
      // And the values are the lane function's.
      for (std::size_t i = 0; i < n; i += 37) {
        std::uint32_t lane_src[4];
        for (std::size_t k = 0; k < src.size(); ++k) {
          const char st = info.src_types[k] == 'x' ? 'f' : info.src_types[k];
          const float f = uniform_sources ? 1.25f * static_cast<float>(k) - 1.0f
                                          : (k == 0 ? in.P[0][i] : k == 1 ? in.P[1][i]
                                                      : k == 2 ? in.P[2][i] : in.N[0][i]);
          const std::int32_t small = detail::lane::ftoi(f * 10.0f);
          lane_src[k] = st == 'f' ? bits(f)
                        : st == 'i'
                            ? (k == 1 ? std::bit_cast<std::uint32_t>(small)
                                      : bits(f) ^ std::bit_cast<std::uint32_t>(small))
                            : (f < 0.3f ? 1u : 0u);
        }
        const std::uint32_t expected = detail::lane_op(op).function(lane_src);
        const std::uint32_t expected_float =
            t == 'b' ? bits(expected ? 1.0f : 0.0f) : expected;
        ASSERT_EQ(bits(out.color[0][i]), expected_float) << "lane " << i;
      }
    }
  }
}

}  // namespace
}  // namespace proctex::vm::test
