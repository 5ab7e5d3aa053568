// The IR's text form: printing and assembling are inverses, and bad text gets positioned errors.
#include <gtest/gtest.h>

#include "proctex/ir/assembler.h"
#include "proctex/ir/printer.h"
#include "proctex/ir/verify.h"

namespace proctex::ir {
namespace {

Program sample_program() {
  Program p;
  p.source_name = "sample \"x\".ptl";
  const Reg px = p.add_register(Type::Float, "P.x");
  const Reg scale = p.add_register(Type::Float);
  p.inputs.push_back({"P", 0, px});
  p.params.push_back({"Scale", "float", {scale}, {float_bits(0.25f)}, {3, 1}});
  const Reg half = p.add_register(Type::Float);
  const Reg cond = p.add_register(Type::Bool);
  const Reg out = p.add_register(Type::Float, "color.r");
  const Reg n = p.add_register(Type::Float);
  const Reg seed = p.add_register(Type::Int);
  p.emit(Op::Const, {half}, {}, float_bits(0.5f));
  p.emit(Op::Const, {seed}, {}, static_cast<std::uint32_t>(-7));
  p.emit(Op::FLt, {cond}, {px, half}, 0, {5, 9});
  p.emit(Op::FMul, {out}, {px, scale}, 0, {6, 3});
  const std::uint32_t skip = p.add_label();
  p.emit(Op::BranchNone, {}, {cond}, skip);
  p.noise_sites.push_back(NoiseSite{NoiseBasis::Cellular, NoiseFractal::Fbm, NoiseCellReturn::F2,
                                    NoiseMetric::Manhattan, 1, true, false});
  std::vector<Reg> src = {px, seed};
  for (int i = 1; i < kNoiseConfigCount; ++i) src.push_back(half);
  const Reg dn = p.add_register(Type::Float);
  p.emit(Op::Noise, {n, dn}, src, 0, {7, 1});
  p.emit(Op::Sel, {out}, {cond, n, out});
  const std::uint32_t loop = p.add_loop();
  p.emit(Op::LoopBegin, {}, {}, loop);
  p.emit(Op::LoopTick, {}, {}, loop, {8, 2});
  p.emit(Op::Label, {}, {}, skip);
  p.outputs.push_back({"gl_FragColor", OutputRole::Color, {out, out, out, half}});
  const Reg gone = p.add_register(Type::Bool);
  p.emit(Op::Const, {gone}, {}, 0);
  p.discard = gone;
  return p;
}

TEST(IrText, PrintAssemblePrintIsIdentity) {
  const Program original = sample_program();
  ASSERT_TRUE(verify(original).empty()) << format_diagnostics(verify(original), "x", "");
  const std::string text = print(original);
  const AssembleOutput assembled = assemble(text);
  ASSERT_TRUE(assembled.program) << format_diagnostics(assembled.diagnostics, "ir", text);
  EXPECT_EQ(print(*assembled.program), text);
  EXPECT_TRUE(verify(*assembled.program).empty());
  EXPECT_EQ(assembled.program->source_name, original.source_name);
  EXPECT_EQ(assembled.program->noise_sites, original.noise_sites);
}

TEST(IrText, ShowsTypesConstantsAndLocations) {
  const std::string text = print(sample_program());
  EXPECT_NE(text.find("param float Scale %1:f = 0.25"), std::string::npos) << text;
  EXPECT_NE(text.find("%6:i = const -7"), std::string::npos) << text;
  EXPECT_NE(text.find("@5:9"), std::string::npos) << text;
  EXPECT_NE(text.find("noise{basis=cellular fractal=fbm dims=1 gradient=1 cell=f2 metric=manhattan}"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("br_none %3, L0"), std::string::npos) << text;
}

TEST(IrText, SurfaceFieldsRoundTrip) {
  Program p;
  const Reg px = p.add_register(Type::Float, "P.x");
  const Reg b = p.add_register(Type::Float, "b");
  const Reg out = p.add_register(Type::Float);
  p.inputs.push_back({"P", 0, px});
  p.fields.push_back({"b", b});
  p.fields.push_back({"chemical_2", px + 3});
  p.add_register(Type::Float);
  p.emit(Op::FMul, {out}, {px, b}, 0, {3, 9});
  p.outputs.push_back({"o", OutputRole::Opacity, {out}});
  p.outputs.push_back({"c", OutputRole::Other, {px + 3}});
  ASSERT_TRUE(verify(p).empty()) << format_diagnostics(verify(p), "x", "");
  const std::string text = print(p);
  EXPECT_NE(text.find("input %0:f P.x\nfield %1:f b\nfield %3:f chemical_2\n"), std::string::npos)
      << text;
  const AssembleOutput assembled = assemble(text);
  ASSERT_TRUE(assembled.program) << format_diagnostics(assembled.diagnostics, "ir", text);
  EXPECT_EQ(print(*assembled.program), text);
  ASSERT_EQ(assembled.program->fields.size(), 2u);
  EXPECT_EQ(assembled.program->fields[0].name, "b");
  EXPECT_EQ(assembled.program->fields[0].reg, b);
  EXPECT_EQ(assembled.program->fields[1].name, "chemical_2");
  EXPECT_TRUE(verify(*assembled.program).empty());
}

TEST(IrText, ConstantsRoundTrip) {
  for (float value : {0.1f, -0.0f, 1e-38f, 3.4e38f, 1.0f / 3.0f}) {
    const std::string text = constant_text(Type::Float, float_bits(value));
    const AssembleOutput out = assemble("%0:f = const " + text + "\noutput opacity o %0\n");
    ASSERT_TRUE(out.program) << text;
    EXPECT_EQ(out.program->code[0].imm, float_bits(value)) << text;
  }
}

void expect_error(const std::string& text, std::uint32_t line, std::uint32_t column,
                  const std::string& fragment) {
  const AssembleOutput out = assemble(text);
  EXPECT_FALSE(out.program);
  bool found = false;
  for (const Diagnostic& d : out.diagnostics)
    if (d.loc.line == line && d.loc.column == column && d.message.find(fragment) != std::string::npos)
      found = true;
  EXPECT_TRUE(found) << "wanted " << line << ":" << column << " '" << fragment << "' in\n"
                     << format_diagnostics(out.diagnostics, "t.ir", text);
}

TEST(IrText, ErrorsNameLineAndColumn) {
  expect_error("%0:f = fsqrt %1\n", 1, 8, "unknown op 'fsqrt'");
  expect_error("\n  %0:f = const banana\n", 2, 16, "bad constant 'banana'");
  expect_error("  jmp L4\n", 1, 7, "label L4 is not defined");
  expect_error("input %0 Q.x\n", 1, 10, "unknown input 'Q.x'");
  expect_error("input %0 P.w\n", 1, 10, "no component 'w'");
  expect_error("%0:f = mov %1\n", 1, 12, "register %1 has no type");
  expect_error("%0:f = const 1 @x\n", 1, 16, "bad location");
  expect_error("L1:\nL1:\n", 2, 1, "defined twice");
  expect_error("field %0 P\n", 1, 10, "'P' is a built-in input");
  expect_error("field %0 2b\n", 1, 10, "bad field name '2b'");
  expect_error("field %0 color.q\n", 1, 10, "bad field name 'color.q'");
  expect_error("field %0 color.xy\n", 1, 10, "bad field name 'color.xy'");
  expect_error("field %0 .x\n", 1, 10, "bad field name '.x'");
  expect_error("field %0 b\nfield %1 b\n", 2, 10, "field 'b' bound twice");
  expect_error("field %0:i b\n", 1, 7, "needs a float register");
  expect_error("field %0\n", 1, 1, "expected: field %REG NAME");
}

TEST(IrText, ReportsEveryBadLine) {
  const AssembleOutput out = assemble("%0:f = nope\n%1:f = alsonope\n");
  EXPECT_EQ(out.diagnostics.size(), 2u);
}

TEST(IrVerify, CatchesTypeAndCountErrors) {
  Program p;
  const Reg f = p.add_register(Type::Float);
  const Reg i = p.add_register(Type::Int);
  p.emit(Op::FAdd, {f}, {f, i});
  p.emit(Op::FAdd, {f}, {f});
  p.emit(Op::Jump, {}, {}, 3);
  const std::vector<Diagnostic> errors = verify(p);
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_NE(errors[0].message.find("must be float, but %1 is int"), std::string::npos) << errors[0].message;
  EXPECT_NE(errors[1].message.find("takes 1 destination(s) and 2 source(s)"), std::string::npos);
  EXPECT_NE(errors[2].message.find("label L3 is not defined"), std::string::npos);
}

TEST(IrVerify, ChecksSurfaceFields) {
  Program p;
  const Reg f = p.add_register(Type::Float);
  const Reg i = p.add_register(Type::Int);
  p.fields.push_back({"b", f});
  p.fields.push_back({"b", f});
  p.fields.push_back({"N", f});
  p.fields.push_back({"k", i});
  const std::vector<Diagnostic> errors = verify(p);
  ASSERT_EQ(errors.size(), 3u) << format_diagnostics(errors, "x", "");
  EXPECT_NE(errors[0].message.find("field 'b' is bound twice"), std::string::npos) << errors[0].message;
  EXPECT_NE(errors[1].message.find("bad surface field name 'N'"), std::string::npos) << errors[1].message;
  EXPECT_NE(errors[2].message.find("field k must be float"), std::string::npos) << errors[2].message;
}

}  // namespace
}  // namespace proctex::ir
