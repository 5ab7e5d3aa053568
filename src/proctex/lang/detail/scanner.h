#pragma once
// PTL's scanner: source text to preprocessing tokens, one at a time, for the preprocessor
// (preprocessor.h). Comments and whitespace (with line continuations, a backslash before a
// newline) are skipped; a token says whether it starts its line, which is how directives are
// found. What cannot be read (a bad character, a malformed number) is a Tok::Invalid token with
// its errors, so that the preprocessor reports them only where they are compiled, not in a
// skipped #if group.
#include <string_view>
#include <vector>

#include "proctex/base/diagnostic.h"
#include "proctex/lang/detail/token.h"

namespace proctex::lang::detail {

struct ScannedToken {
  Token token;                     // Tok::End at the end of the source
  std::vector<Diagnostic> errors;  // why an Invalid token is invalid; an unterminated comment (at End)
};

class Scanner {
 public:
  explicit Scanner(std::string_view source) : src_(source) {}
  ScannedToken next();

 private:
  char peek(std::size_t ahead) const { return pos_ + ahead < src_.size() ? src_[pos_ + ahead] : '\0'; }
  void advance();
  SourceLoc here() const { return SourceLoc{line_, col_}; }
  void error(SourceLoc loc, std::string message);
  void skip_line();
  void skip_block_comment();
  bool identifier(Token& token);
  bool number(Token& token);

  std::string_view src_;
  std::size_t pos_ = 0;
  std::uint32_t line_ = 1, col_ = 1;
  bool line_start_ = true;  // only whitespace and comments since the last newline
  std::vector<Diagnostic> errors_;
};

}  // namespace proctex::lang::detail
