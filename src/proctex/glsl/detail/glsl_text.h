#pragma once
// Spelling IR values in GLSL: register names and constants that read back as the same bits.
#include <cstdint>
#include <string>

#include "proctex/ir/program.h"

namespace proctex::glsl::detail {

// "ptl_r12". Every name the emitter makes starts with ptl_, which PTL names may not (the
// emitter refuses such a uniform), so that no register hides a uniform of the texture's.
std::string reg_name(ir::Reg reg);

// A float literal that GLSL parses back to exactly `value` ("0.5", "-0.0", "1.00000002e+38"),
// or an intBitsToFloat() of its bits for infinities and NaN.
std::string float_literal(float value);

// The constant `bits` of a register of `type` as a GLSL expression.
std::string constant_text(ir::Type type, std::uint32_t bits);

}  // namespace proctex::glsl::detail
