// The optimisation passes: constant folding, dead-code removal, uniform marking.
#include <gtest/gtest.h>

#include "proctex/ir/passes.h"
#include "proctex/ir/printer.h"

namespace proctex::ir {
namespace {

// A stand-in for the VM's evaluator that knows fadd and flt only.
bool tiny_evaluator(const Program&, const Instruction& in, std::span<const std::uint32_t> src,
                    std::span<std::uint32_t> dst) {
  if (in.op == Op::FAdd) {
    dst[0] = float_bits(bits_float(src[0]) + bits_float(src[1]));
    return true;
  }
  if (in.op == Op::FLt) {
    dst[0] = bits_float(src[0]) < bits_float(src[1]);
    return true;
  }
  return false;
}

TEST(IrPasses, FoldsChainsAndConstantBranches) {
  Program p;
  const Reg a = p.add_register(Type::Float), b = p.add_register(Type::Float);
  const Reg c = p.add_register(Type::Float), m = p.add_register(Type::Bool);
  const Reg out = p.add_register(Type::Float);
  p.emit(Op::Const, {a}, {}, float_bits(1.5f));
  p.emit(Op::FAdd, {b}, {a, a});
  p.emit(Op::FAdd, {c}, {b, a});
  p.emit(Op::FLt, {m}, {c, a});  // 4.5 < 1.5: false
  const std::uint32_t end = p.add_label();
  p.emit(Op::Mov, {out}, {c});
  p.emit(Op::BranchNone, {}, {m}, end);
  p.emit(Op::Sel, {out}, {m, a, out});
  p.emit(Op::Label, {}, {}, end);
  p.outputs.push_back({"o", OutputRole::Opacity, {out}});
  optimize(p, tiny_evaluator);
  // Everything folds: out is c = 4.5, and the dead branch is gone.
  const std::string text = print(p);
  EXPECT_NE(text.find("const 4.5"), std::string::npos) << text;
  EXPECT_EQ(text.find("br_none"), std::string::npos) << text;
  EXPECT_EQ(text.find("sel"), std::string::npos) << text;
  EXPECT_EQ(text.find("fadd"), std::string::npos) << text;
}

TEST(IrPasses, DoesNotFoldRegistersWrittenTwice) {
  Program p;
  const Reg a = p.add_register(Type::Float), b = p.add_register(Type::Float);
  p.emit(Op::Const, {a}, {}, float_bits(1.0f));
  p.emit(Op::FAdd, {a}, {a, a});  // a is a loop-style accumulator: not a constant
  p.emit(Op::FAdd, {b}, {a, a});
  p.outputs.push_back({"o", OutputRole::Opacity, {b}});
  EXPECT_EQ(fold_constants(p, tiny_evaluator), 0);
}

TEST(IrPasses, RemovesUnusedAndUnreachableCode) {
  Program p;
  const Reg x = p.add_register(Type::Float), y = p.add_register(Type::Float);
  p.inputs.push_back({"P", 0, x});
  p.emit(Op::FMul, {y}, {x, x});  // unused
  const std::uint32_t l = p.add_label();
  p.emit(Op::Jump, {}, {}, l);
  p.emit(Op::FAdd, {y}, {x, x});  // unreachable
  p.emit(Op::Label, {}, {}, l);
  p.outputs.push_back({"o", OutputRole::Opacity, {x}});
  EXPECT_GT(remove_dead_code(p), 0);
  EXPECT_TRUE(p.code.empty()) << print(p);
}

TEST(IrPasses, MarksUniformAndVarying) {
  Program p;
  const Reg px = p.add_register(Type::Float), t = p.add_register(Type::Float);
  const Reg k = p.add_register(Type::Float), u = p.add_register(Type::Float);
  const Reg v = p.add_register(Type::Float), acc = p.add_register(Type::Float);
  p.inputs.push_back({"P", 0, px});
  p.inputs.push_back({"time", 0, t});
  p.params.push_back({"K", "float", {k}, {0}, {}});
  p.emit(Op::FMul, {u}, {k, t});
  p.emit(Op::FMul, {v}, {u, px});
  p.emit(Op::Mov, {acc}, {u});
  p.emit(Op::FAdd, {acc}, {acc, v});  // a second write makes acc varying
  mark_uniform(p);
  EXPECT_FALSE(p.regs[px].uniform);
  EXPECT_TRUE(p.regs[t].uniform);
  EXPECT_TRUE(p.regs[k].uniform);
  EXPECT_TRUE(p.regs[u].uniform);
  EXPECT_FALSE(p.regs[v].uniform);
  EXPECT_FALSE(p.regs[acc].uniform);
}

// A surface field is varying and written by the executor: never folded, never dropped, even
// when nothing reads it.
TEST(IrPasses, KeepsSurfaceFieldsVarying) {
  Program p;
  const Reg b = p.add_register(Type::Float), unused = p.add_register(Type::Float);
  const Reg one = p.add_register(Type::Float), out = p.add_register(Type::Float);
  p.fields.push_back({"b", b});
  p.fields.push_back({"unused", unused});
  p.emit(Op::Const, {one}, {}, float_bits(1.0f));
  p.emit(Op::FAdd, {out}, {b, one});
  p.outputs.push_back({"o", OutputRole::Opacity, {out}});
  optimize(p, tiny_evaluator);
  ASSERT_EQ(p.fields.size(), 2u);
  EXPECT_FALSE(p.regs[b].uniform);
  EXPECT_FALSE(p.regs[unused].uniform);
  EXPECT_FALSE(p.regs[out].uniform);
  EXPECT_NE(print(p).find("fadd %0, %2"), std::string::npos) << print(p);
}

TEST(IrPasses, VaryingNoiseConfigurationIsAnError) {
  Program p;
  const Reg px = p.add_register(Type::Float), seed = p.add_register(Type::Int);
  const Reg half = p.add_register(Type::Float), out = p.add_register(Type::Float);
  p.inputs.push_back({"P", 0, px});
  p.emit(Op::Const, {seed}, {}, 0);
  p.emit(Op::Const, {half}, {}, float_bits(0.5f));
  p.noise_sites.push_back(NoiseSite{NoiseBasis::Gradient, NoiseFractal::Fbm, {}, {}, 1, false, false});
  std::vector<Reg> src = {px, seed, px};  // octaves = P.x: varies
  for (int i = 2; i < kNoiseConfigCount; ++i) src.push_back(half);
  p.emit(Op::Noise, {out}, src, 0, {4, 12});
  p.outputs.push_back({"o", OutputRole::Opacity, {out}});
  mark_uniform(p);
  const std::vector<Diagnostic> errors = check_uniform_operands(p);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].loc.line, 4u);
  EXPECT_NE(errors[0].message.find("octaves"), std::string::npos) << errors[0].message;
}

}  // namespace
}  // namespace proctex::ir
