#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "proctex/ir/printer.h"
#include "proctex/ir/verify.h"
#include "proctex/lang/compiler.h"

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
  CompileOutput out = compile(source, "test.ptl");
  EXPECT_TRUE(out.program.has_value()) << messages(out);
  if (!out.program) return {};
  const auto problems = ir::verify(*out.program);
  EXPECT_TRUE(problems.empty()) << format_diagnostics(problems, "ir", "") << ir::print(*out.program);
  return *out.program;
}

TEST(Lowering, BrickCompiles) {
  const ir::Program p = compile_ok(kBrick);
  std::printf("%s\n", ir::print(p).c_str());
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

}  // namespace
}  // namespace proctex::lang
