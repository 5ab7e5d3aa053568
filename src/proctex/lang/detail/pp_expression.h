#pragma once
// The value of a #if / #elif expression: GLSL's integer operators (unary + - ~ !, * / %, + -,
// << >>, < > <= >=, == !=, &, ^, |, &&, ||) and parentheses over integer literals, in 32-bit
// ints as GLSL computes them. `defined` and macros are already replaced (preprocessor.cpp).
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "proctex/base/diagnostic.h"
#include "proctex/lang/detail/token.h"

namespace proctex::lang::detail {

// Nothing, with a diagnostic at `directive` or at the offending token, for an expression that is
// malformed, uses a name, a float or a division by zero.
std::optional<std::int32_t> evaluate_condition(std::span<const Token> tokens, SourceLoc directive,
                                               std::vector<Diagnostic>& diagnostics);

}  // namespace proctex::lang::detail
