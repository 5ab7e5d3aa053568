// One semantics for every operation: the front end's constant evaluation (`const`, uniform
// defaults) and the executors must compute the same bits, NaN, infinities and signed zeros
// included. Each case is compiled as `const T c = EXPR(literals);` beside the same EXPR on
// uniforms whose defaults are those literals (parameters are never folded, so it runs on the
// executors), and both results come out through intBitsToFloat / float bits.
// Found: `const float a = min(0.0/0.0, 1.0);` was 1 (the front end had its own table, with
// std::fmin), while the VM and GLSL give NaN.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "proctex/texture/points.h"
#include "proctex/texture/texture.h"
#include "proctex/vm/parameter_values.h"

namespace proctex {
namespace {

// Literal spellings of the special values (each a constant expression PTL accepts).
const std::vector<std::string> kFloats = {"(0.0/0.0)", "(1.0/0.0)", "(-1.0/0.0)", "0.0", "(-0.0)", "1.0",
                                          "(-1.0)",    "0.5",       "(-2.5)",     "1e30", "3.0"};
const std::vector<std::string> kFewFloats = {"(0.0/0.0)", "(1.0/0.0)", "(-0.0)", "0.0", "0.25", "(-2.0)"};
const std::vector<std::string> kInts = {"0", "1", "(-1)", "7", "(-7)", "(-2147483647 - 1)", "2147483647", "31", "33"};

const std::vector<std::string> kUnaryFloat = {
    "abs(#0)", "sign(#0)", "floor(#0)", "ceil(#0)", "fract(#0)", "trunc(#0)", "round(#0)", "roundEven(#0)",
    "sqrt(#0)", "inversesqrt(#0)", "exp(#0)", "exp2(#0)", "log(#0)", "log2(#0)", "sin(#0)", "cos(#0)",
    "tan(#0)", "asin(#0)", "acos(#0)", "atan(#0)", "sinh(#0)", "cosh(#0)", "tanh(#0)", "asinh(#0)",
    "acosh(#0)", "atanh(#0)", "-(#0)", "radians(#0)", "float(isnan(#0))", "float(isinf(#0))",
    "float(int(#0))", "float(bool(#0))", "intBitsToFloat(floatBitsToInt(#0))"};
const std::vector<std::string> kBinaryFloat = {
    "#0 + #1", "#0 - #1", "#0 * #1", "#0 / #1", "mod(#0, #1)", "min(#0, #1)", "max(#0, #1)", "pow(#0, #1)",
    "atan(#0, #1)", "step(#0, #1)", "float(#0 < #1)", "float(#0 <= #1)", "float(#0 == #1)", "float(#0 != #1)",
    "float(#0 > #1)", "float(#0 >= #1)"};
const std::vector<std::string> kTernaryFloat = {"mix(#0, #1, #2)", "clamp(#0, #1, #2)", "smoothstep(#0, #1, #2)",
                                                "(#0 < #1 ? #2 : #1)"};
const std::vector<std::string> kUnaryInt = {"abs(#0)", "sign(#0)", "-(#0)", "~(#0)", "int(float(#0))"};
const std::vector<std::string> kBinaryInt = {"#0 + #1", "#0 - #1", "#0 * #1", "#0 / #1", "#0 % #1",
                                             "min(#0, #1)", "max(#0, #1)", "#0 & #1", "#0 | #1", "#0 ^ #1",
                                             "#0 << #1", "#0 >> #1", "int(#0 < #1)", "int(#0 == #1)"};

std::string substitute(std::string expression, const std::vector<std::string>& args) {
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string slot = "#" + std::to_string(k);
    for (std::size_t at; (at = expression.find(slot)) != std::string::npos;) expression.replace(at, slot.size(), args[k]);
  }
  return expression;
}

// The const result's bits and the run-time result's bits.
std::pair<std::uint32_t, std::uint32_t> both_ways(const std::string& type, const std::string& expression,
                                                  const std::vector<std::string>& literals) {
  std::vector<std::string> names;
  std::string source;
  for (std::size_t k = 0; k < literals.size(); ++k) {
    names.push_back("u" + std::to_string(k));
    source += "uniform " + type + " " + names.back() + " = " + literals[k] + ";\n";
  }
  const std::string bits = type == "float" ? "" : "intBitsToFloat";
  source += "const " + type + " c = " + substitute(expression, literals) + ";\n";
  source += "out vec4 color;\nvoid main() {\n  " + type + " r = " + substitute(expression, names) + ";\n";
  source += "  color = vec4(" + bits + "(c), " + bits + "(r), 0.0, 1.0);\n}\n";
  const texture::CompileResult compiled = texture::Texture::compile(source, "case.ptl");
  if (!compiled.texture) {
    ADD_FAILURE() << compiled.formatted() << "\n" << source;
    return {0, 0};
  }
  const vm::ParameterValues values(compiled.texture->executable());
  const auto rgba = texture::evaluate_points(*compiled.texture, values, {{0.0f, 0.0f, 0.0f}});
  return {std::bit_cast<std::uint32_t>(rgba[0][0]), std::bit_cast<std::uint32_t>(rgba[0][1])};
}

void check_all(const std::string& type, const std::vector<std::string>& expressions, const std::vector<std::string>& values,
               int arity) {
  int cases = 0;
  for (const std::string& expression : expressions) {
    std::vector<std::size_t> pick(static_cast<std::size_t>(arity), 0);
    for (;;) {
      std::vector<std::string> literals;
      for (std::size_t k : pick) literals.push_back(values[k]);
      const auto [folded, run] = both_ways(type, expression, literals);
      EXPECT_EQ(folded, run) << substitute(expression, literals) << ": const gives "
                             << std::bit_cast<float>(folded) << ", run time " << std::bit_cast<float>(run);
      ++cases;
      std::size_t digit = 0;
      while (digit < pick.size() && ++pick[digit] == values.size()) pick[digit++] = 0;
      if (digit == pick.size()) break;
    }
  }
  EXPECT_GT(cases, 0);
}

TEST(ConstSemantics, TheFoundCase) {
  const auto [folded, run] = both_ways("float", "min(#0, #1)", {"(0.0/0.0)", "1.0"});
  EXPECT_TRUE(std::isnan(std::bit_cast<float>(folded)));
  EXPECT_EQ(folded, run);
}

TEST(ConstSemantics, UnaryFloatOperations) { check_all("float", kUnaryFloat, kFloats, 1); }
TEST(ConstSemantics, BinaryFloatOperations) { check_all("float", kBinaryFloat, kFloats, 2); }
TEST(ConstSemantics, TernaryFloatOperations) { check_all("float", kTernaryFloat, kFewFloats, 3); }
TEST(ConstSemantics, UnaryIntOperations) { check_all("int", kUnaryInt, kInts, 1); }
TEST(ConstSemantics, BinaryIntOperations) { check_all("int", kBinaryInt, kInts, 2); }

}  // namespace
}  // namespace proctex
