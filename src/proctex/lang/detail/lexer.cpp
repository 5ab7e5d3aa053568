#include "proctex/lang/detail/lexer.h"

#include "proctex/lang/detail/preprocessor.h"

namespace proctex::lang::detail {

std::vector<Token> lex(std::string_view source, std::vector<Diagnostic>& diagnostics) {
  return preprocess(source, diagnostics);
}

}  // namespace proctex::lang::detail
