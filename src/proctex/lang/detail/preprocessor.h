#pragma once
// GLSL's preprocessor (GLSL ES 3.00 section 3.4, which 1.00 shares): object-like and function-like
// #define, #undef, #if / #ifdef / #ifndef / #elif / #else / #endif with `defined` and GLSL's
// integer expressions, #error, #line, #version, #extension, #pragma. GL_ES, __VERSION__, __LINE__,
// __FILE__ and GL_FRAGMENT_PRECISION_HIGH are defined as in GLSL ES (GL_ES is not after a desktop
// #version such as 330). There are no # or ## operators and no #include, as in GLSL.
//
// Positions: a token from a macro's body is reported at the macro's use; a token from a macro's
// argument keeps its own place, so errors inside macro expansions point into the source as
// written. #line changes __LINE__ and __FILE__, not the positions in diagnostics, so that these
// always name the line as it is in the file.
#include <string_view>
#include <vector>

#include "proctex/base/diagnostic.h"
#include "proctex/lang/detail/token.h"

namespace proctex::lang::detail {

// More tokens than this after expansion is an error (a macro that expands exponentially).
inline constexpr std::size_t kMaxTokens = 1u << 18;

// The program's tokens after preprocessing, ending with one Tok::End; problems go to
// `diagnostics` (errors, and warnings for harmless ones such as an unknown extension enabled).
std::vector<Token> preprocess(std::string_view source, std::vector<Diagnostic>& diagnostics);

}  // namespace proctex::lang::detail
