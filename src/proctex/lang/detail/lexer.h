#pragma once
// The lexer and PTL's small preprocessor: `#version` is accepted and ignored, `#define NAME body`
// (object-like macros) and `#undef NAME` are expanded here, and any other directive is an error.
#include <string_view>
#include <vector>

#include "proctex/base/diagnostic.h"
#include "proctex/lang/detail/token.h"

namespace proctex::lang::detail {

// The tokens of `source`, ending with one Tok::End. Errors (a bad character, an unterminated
// comment, a bad number or directive) are appended to `diagnostics`; lexing goes on after each.
std::vector<Token> lex(std::string_view source, std::vector<Diagnostic>& diagnostics);

}  // namespace proctex::lang::detail
