#include "proctex/glsl/detail/glsl_text.h"

#include <cmath>
#include <cstdio>

namespace proctex::glsl::detail {

std::string reg_name(ir::Reg reg) { return "ptl_r" + std::to_string(reg); }

std::string float_literal(float value) {
  if (!std::isfinite(value)) {
    const std::uint32_t bits = ir::float_bits(value);
    return "intBitsToFloat(" + constant_text(ir::Type::Int, bits) + ")";
  }
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", static_cast<double>(value));
  std::string text = buffer;
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

std::string constant_text(ir::Type type, std::uint32_t bits) {
  switch (type) {
    case ir::Type::Float: return float_literal(ir::bits_float(bits));
    case ir::Type::Bool: return bits ? "true" : "false";
    case ir::Type::Int: {
      const auto value = static_cast<std::int32_t>(bits);
      if (value == INT32_MIN) return "(-2147483647 - 1)";  // 2147483648 is not an int literal
      return std::to_string(value);
    }
  }
  return "0";
}

}  // namespace proctex::glsl::detail
