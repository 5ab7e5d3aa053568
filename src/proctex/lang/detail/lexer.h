#pragma once
// Source text to PTL's tokens: the scanner (scanner.h) run through the preprocessor
// (preprocessor.h).
#include <string_view>
#include <vector>

#include "proctex/base/diagnostic.h"
#include "proctex/lang/detail/token.h"

namespace proctex::lang::detail {

// The tokens of `source`, ending with one Tok::End. Errors (a bad character, an unterminated
// comment, a bad number or directive) are appended to `diagnostics`; lexing goes on after each.
std::vector<Token> lex(std::string_view source, std::vector<Diagnostic>& diagnostics);

}  // namespace proctex::lang::detail
