#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "proctex/ir/assembler.h"
#include "proctex/ir/printer.h"
#include "proctex/ir/verify.h"
#include "proctex/lang/compiler.h"
#include "vm_constant_evaluator.h"

namespace proctex::lang {
namespace {

constexpr const char* kBrick = R"(uniform vec3 BrickColor, MortarColor;
uniform vec2 BrickSize, BrickPct;
varying vec2 MCposition;
void main(void) {
    vec3 color;  vec2 position, useBrick;
    position = MCposition / BrickSize;
    if (fract(position.y * 0.5) > 0.5)  position.x += 0.5;
    position = fract(position);
    useBrick = step(position, BrickPct);
    color = mix(MortarColor, BrickColor, useBrick.x * useBrick.y);
    gl_FragColor = vec4(color, 1.0);
}
)";

std::string messages(const CompileOutput& out) {
  return format_diagnostics(out.diagnostics, "test.ptl", "");
}

ir::Program compile_ok(const std::string& source) {
  CompileOutput out = compile(source, "test.ptl", testing::vm_constant_evaluator());
  EXPECT_TRUE(out.program.has_value()) << messages(out);
  if (!out.program) return {};
  const auto problems = ir::verify(*out.program);
  EXPECT_TRUE(problems.empty()) << format_diagnostics(problems, "ir", "") << ir::print(*out.program);
  return *out.program;
}

TEST(Lowering, BrickCompiles) {
  const ir::Program p = compile_ok(kBrick);
  ASSERT_EQ(p.params.size(), 4u);
  EXPECT_EQ(p.params[0].name, "BrickColor");
  EXPECT_EQ(p.params[0].type, "vec3");
  EXPECT_EQ(p.params[0].regs.size(), 3u);
  EXPECT_EQ(p.params[3].name, "BrickPct");
  ASSERT_EQ(p.inputs.size(), 2u);
  EXPECT_EQ(p.inputs[0].name, "P");
  EXPECT_EQ(p.inputs[1].component, 1);
  ASSERT_EQ(p.outputs.size(), 1u);
  EXPECT_EQ(p.outputs[0].name, "gl_FragColor");
  EXPECT_EQ(p.outputs[0].role, ir::OutputRole::Color);
  EXPECT_EQ(p.outputs[0].regs.size(), 4u);
}

int count(const ir::Program& p, ir::Op op) {
  int n = 0;
  for (const ir::Instruction& in : p.code) n += in.op == op;
  return n;
}

const ir::Instruction* first(const ir::Program& p, ir::Op op) {
  for (const ir::Instruction& in : p.code)
    if (in.op == op) return &in;
  return nullptr;
}

TEST(Lowering, BrickIsStraightLineOutsideItsIf) {
  const ir::Program p = compile_ok(kBrick);
  // One masked region (the if): one br_none, one in-place sel; no loops, no discard.
  EXPECT_EQ(count(p, ir::Op::BranchNone), 1);
  EXPECT_EQ(count(p, ir::Op::Sel), 1);
  EXPECT_EQ(count(p, ir::Op::LoopBegin), 0);
  EXPECT_FALSE(p.discard.has_value());
}

TEST(Lowering, ParametersWithDefaults) {
  const ir::Program p = compile_ok(
      "uniform vec2 BrickSize = vec2(0.3, 0.15);\nuniform int N = 2 + 1;\nuniform bool B = true;\n"
      "uniform mat2 M = mat2(2.0);\nvoid main() { gl_FragColor = vec4(BrickSize, float(N), "
      "B ? M[0][0] : 0.0); }");
  ASSERT_EQ(p.params.size(), 4u);
  EXPECT_EQ(p.params[0].defaults, (std::vector<std::uint32_t>{ir::float_bits(0.3f), ir::float_bits(0.15f)}));
  EXPECT_EQ(p.params[1].type, "int");
  EXPECT_EQ(p.params[1].defaults, std::vector<std::uint32_t>{3u});
  EXPECT_EQ(p.regs[p.params[1].regs[0]].type, ir::Type::Int);
  EXPECT_EQ(p.params[2].defaults, std::vector<std::uint32_t>{1u});
  EXPECT_EQ(p.params[3].type, "mat2");
  EXPECT_EQ(p.params[3].defaults, (std::vector<std::uint32_t>{ir::float_bits(2.0f), 0u, 0u, ir::float_bits(2.0f)}));
  EXPECT_EQ(p.params[0].loc.line, 1u);
}

TEST(Lowering, OutputRolesAndInputs) {
  const ir::Program p = compile_ok(
      "varying vec3 MCposition;\nin vec3 N;\nout vec3 color;\nout vec3 Nout;\nout float Oout;\n"
      "out float roughness;\nvoid main() { color = MCposition; Nout = N; Oout = 0.5; }");
  ASSERT_EQ(p.outputs.size(), 4u);
  EXPECT_EQ(p.outputs[0].name, "color");
  EXPECT_EQ(p.outputs[0].role, ir::OutputRole::Color);
  EXPECT_EQ(p.outputs[1].role, ir::OutputRole::Normal);
  EXPECT_EQ(p.outputs[2].role, ir::OutputRole::Opacity);
  EXPECT_EQ(p.outputs[3].role, ir::OutputRole::Other);
  EXPECT_EQ(p.outputs[3].name, "roughness");
  ASSERT_EQ(p.inputs.size(), 6u);
  EXPECT_EQ(p.inputs[0].name, "P");  // MCposition as vec3 is P
  EXPECT_EQ(p.inputs[2].component, 2);
  EXPECT_EQ(p.inputs[3].name, "N");
}

TEST(Lowering, SurfaceFields) {
  const ir::Program p = compile_ok(
      "in float b;\nvarying float a, unused;\nin vec3 P;\n"
      "void main() { gl_FragColor = vec4(a, b, P.x, 1.0); }");
  ASSERT_EQ(p.fields.size(), 3u);  // every declared field, read or not
  EXPECT_EQ(p.fields[0].name, "b");
  EXPECT_EQ(p.fields[1].name, "a");
  EXPECT_EQ(p.fields[2].name, "unused");
  ASSERT_EQ(p.inputs.size(), 3u);  // P only
  const std::string line = "\nfield %" + std::to_string(p.fields[0].reg) + ":f b\n";
  EXPECT_NE(ir::print(p).find(line), std::string::npos) << ir::print(p);
}

// A vector field is one binding per component, named like an input's components, and the IR
// text of it assembles back.
TEST(Lowering, VectorSurfaceFields) {
  const ir::Program p = compile_ok("in vec3 color;\nvoid main() { gl_FragColor = vec4(color.zyx, 1.0); }");
  ASSERT_EQ(p.fields.size(), 3u);
  EXPECT_EQ(p.fields[0].name, "color.x");
  EXPECT_EQ(p.fields[1].name, "color.y");
  EXPECT_EQ(p.fields[2].name, "color.z");
  const std::string text = ir::print(p);
  const ir::AssembleOutput again = ir::assemble(text);
  ASSERT_TRUE(again.program) << text;
  ASSERT_EQ(again.program->fields.size(), 3u);
  EXPECT_EQ(again.program->fields[2].name, "color.z");
}

TEST(Lowering, LoopsAndDiscard) {
  const ir::Program p = compile_ok(
      "varying vec3 P;\nvoid main() {\n  float s = 0.0;\n  for (int i = 0; i < 4; i++) {\n"
      "    if (s > P.x) break;\n    s += 0.5;\n  }\n  if (s < 0.25) discard;\n"
      "  gl_FragColor = vec4(s);\n}\n");
  EXPECT_EQ(count(p, ir::Op::LoopBegin), 1);
  const ir::Instruction* tick = first(p, ir::Op::LoopTick);
  ASSERT_NE(tick, nullptr);
  EXPECT_EQ(tick->loc.line, 4u);
  EXPECT_EQ(tick->loc.column, 3u);
  EXPECT_EQ(p.loop_count, 1u);
  ASSERT_TRUE(p.discard.has_value());
  EXPECT_EQ(p.regs[*p.discard].type, ir::Type::Bool);
  EXPECT_GE(count(p, ir::Op::BAndNot), 1);  // break removes lanes from the loop mask
}

TEST(Lowering, NoiseCalls) {
  const ir::Program p = compile_ok(
      "varying vec3 P;\nuniform float Oct = 4.0;\nvoid main() {\n  float a = noise(P) + noise(P.xy, 3);\n"
      "  vec3 g = dnoise(P);\n  vec2 f = cellular2(P);\n  float b = fbm(P, Oct) + pnoise(P, ivec3(4));\n"
      "  vec3 v = vecnoise(P);\n  float h = cellhash(P.x);\n"
      "  gl_FragColor = vec4(a + b + h, g.x + f.y, v.z, 1.0);\n}\n");
  std::vector<const ir::Instruction*> noises;
  for (const ir::Instruction& in : p.code)
    if (in.op == ir::Op::Noise) noises.push_back(&in);
  ASSERT_EQ(noises.size(), 11u);
  const ir::NoiseSite& plain = p.noise_sites[noises[0]->imm];
  EXPECT_EQ(plain.basis, ir::NoiseBasis::Gradient);
  EXPECT_EQ(plain.dims, 3);
  EXPECT_EQ(noises[0]->src.size(), 3u + ir::kNoiseConfigCount);
  EXPECT_EQ(noises[1]->src.size(), 2u + ir::kNoiseConfigCount);
  EXPECT_EQ(p.regs[noises[1]->src[2]].type, ir::Type::Int);  // the seed
  EXPECT_EQ(noises[2]->dst.size(), 4u);                       // dnoise: value and gradient
  EXPECT_TRUE(p.noise_sites[noises[2]->imm].gradient);
  EXPECT_EQ(p.noise_sites[noises[3]->imm].cell, ir::NoiseCellReturn::F1);
  EXPECT_EQ(p.noise_sites[noises[4]->imm].cell, ir::NoiseCellReturn::F2);
  EXPECT_EQ(p.noise_sites[noises[5]->imm].fractal, ir::NoiseFractal::Fbm);
  const auto octaves = static_cast<std::size_t>(ir::NoiseConfig::Octaves);
  EXPECT_EQ(noises[5]->src[3 + octaves], p.params[0].regs[0]);
  EXPECT_TRUE(p.noise_sites[noises[6]->imm].periodic);
  EXPECT_EQ(noises[6]->src.size(), 3u + ir::kNoiseConfigCount + 3u);
  EXPECT_EQ(p.noise_sites[noises[10]->imm].basis, ir::NoiseBasis::White);
  EXPECT_EQ(p.noise_sites[noises[10]->imm].dims, 1);
  EXPECT_EQ(p.noise_sites[noises[7]->imm].dims, 3);  // vecnoise
}

TEST(Lowering, SplineAndBuildingBlocks) {
  const ir::Program p = compile_ok(
      "varying vec3 P;\nvoid main() {\n  vec3 c = spline(P.x, vec3(0.0), vec3(1.0), vec3(0.5), vec3(0.2), vec3(1));\n"
      "  float w = filteredstep(0.5, P.y) + pulse(0.2, 0.4, P.z) + bias(0.3, P.x);\n"
      "  gl_FragColor = vec4(c * w, 1.0);\n}\n");
  const ir::Instruction* spline = first(p, ir::Op::Spline);
  ASSERT_NE(spline, nullptr);
  EXPECT_EQ(spline->imm, 3u);
  EXPECT_EQ(spline->src.size(), 1u + 5u * 3u);
  EXPECT_EQ(spline->dst.size(), 3u);
  EXPECT_EQ(count(p, ir::Op::FilteredStep), 1);
  EXPECT_EQ(count(p, ir::Op::DFdx), 1);  // fwidth of its x
  EXPECT_EQ(count(p, ir::Op::Pulse), 1);
}

TEST(Lowering, FunctionsAreInlined) {
  const ir::Program p = compile_ok(
      "varying vec3 P;\nvoid split(vec3 v, out float a, inout vec2 b) { a = v.x; b += v.yz; }\n"
      "float twice(float x) { if (x > 1.0) return x; return 2.0 * x; }\n"
      "void main() {\n  float a; vec2 b = vec2(1.0);\n  split(P, a, b);\n"
      "  gl_FragColor = vec4(twice(a), b, twice(3.0));\n}\n");
  // Two inlined copies of `twice`, each with its early return under a mask.
  EXPECT_EQ(count(p, ir::Op::FGt), 2);
  EXPECT_EQ(count(p, ir::Op::BranchNone), 2);
}

TEST(Lowering, MatricesAndSwizzleWrites) {
  const ir::Program p = compile_ok(
      "varying vec3 P;\nvoid main() {\n  mat3 m = mat3(1.0); m[1] = P;\n  vec3 v = m * P;\n"
      "  v.zx = v.xz; mat2 n = inverse(mat2(P.xy, P.yz));\n  float d = determinant(mat4(2.0));\n"
      "  gl_FragColor = vec4(v.x + n[0][1], v.yz, d);\n}\n");
  EXPECT_FALSE(p.code.empty());
}

TEST(Lowering, ATypicalTextureCompilesToLinearSize) {
  std::string source = "uniform vec3 A = vec3(0.2, 0.3, 0.4);\nvarying vec3 P;\n";
  for (int f = 0; f < 8; ++f)
    source += "float layer" + std::to_string(f) + "(vec3 p, float k) {\n  float s = 0.0;\n"
              "  for (int i = 0; i < 4; i++) {\n    s += abs(noise(p * k, i)) / float(i + 1);\n"
              "    if (s > 2.0) break;\n  }\n  return smoothstep(0.2, 0.8, s);\n}\n";
  source += "void main() {\n  vec3 c = vec3(0.0);\n";
  for (int f = 0; f < 8; ++f)
    source += "  c += A * layer" + std::to_string(f) + "(P, " + std::to_string(f + 1) + ".0);\n";
  source += "  gl_FragColor = vec4(mix(c, vec3(1.0), fbm(P)), 1.0);\n}\n";
  const CompileOutput out = compile(source, "t.ptl", testing::vm_constant_evaluator());
  ASSERT_TRUE(out.program.has_value()) << messages(out);
  // Not timed (a timed test fails on a loaded machine or under the sanitizers): what keeps
  // compiling fast is that inlining 8 functions with a loop each stays linear in size.
  std::printf("typical texture: %zu instructions\n", out.program->code.size());
  EXPECT_LT(out.program->code.size(), 1000u);
}

TEST(Lowering, OversizedProgramsAreAnError) {
  // Each level calls the next four times: 4^12 inlined copies would be far too many.
  std::string source = "float f0(float x) { return x * 2.0; }\n";
  for (int i = 1; i <= 12; ++i)
    source += "float f" + std::to_string(i) + "(float x) { return f" + std::to_string(i - 1) +
              "(x) + f" + std::to_string(i - 1) + "(x + 1.0) + f" + std::to_string(i - 1) +
              "(x) * f" + std::to_string(i - 1) + "(x); }\n";
  source += "void main() { gl_FragColor = vec4(f12(1.0)); }\n";
  const CompileOutput out = compile(source, "t.ptl", testing::vm_constant_evaluator());
  EXPECT_FALSE(out.program.has_value());
  ASSERT_FALSE(out.diagnostics.empty());
  EXPECT_NE(out.diagnostics[0].message.find("too large"), std::string::npos);
}

}  // namespace
}  // namespace proctex::lang
