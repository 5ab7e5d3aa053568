#pragma once
// The parser: tokens to a TranslationUnit. Errors are recovered at statement and declaration
// level (skip to the next ';' or '}') so that one run reports all of them.
#include <vector>

#include "proctex/base/diagnostic.h"
#include "proctex/lang/detail/ast.h"
#include "proctex/lang/detail/token.h"

namespace proctex::lang::detail {

// Deeper nesting of statements or expressions than this is an error (never unbounded recursion).
inline constexpr int kMaxNesting = 256;

TranslationUnit parse(const std::vector<Token>& tokens, std::vector<Diagnostic>& diagnostics);

}  // namespace proctex::lang::detail
