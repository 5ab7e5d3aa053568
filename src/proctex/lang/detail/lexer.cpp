#include "proctex/lang/detail/lexer.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string>
#include <unordered_map>

namespace proctex::lang::detail {

namespace {

// More tokens than this after macro expansion is an error (a macro that expands exponentially).
constexpr std::size_t kMaxTokens = 1u << 18;
constexpr int kMaxMacroDepth = 32;

const std::unordered_map<std::string_view, Tok>& keyword_table() {
  static const std::unordered_map<std::string_view, Tok> table = {
#define PROCTEX_LANG_KW_ENTRY(id, text) {text, Tok::id},
      PROCTEX_LANG_KEYWORDS(PROCTEX_LANG_KW_ENTRY)
#undef PROCTEX_LANG_KW_ENTRY
  };
  return table;
}

// GLSL words that PTL does not support; an error rather than a confusing "not declared".
constexpr std::array<std::string_view, 14> kUnsupportedWords = {
    "uint",   "uvec2", "uvec3",   "uvec4", "sampler2D", "sampler3D", "samplerCube",
    "switch", "case",  "default", "goto",  "attribute", "double",    "isampler2D"};

// Punctuators, longest first so that maximal munch is a linear scan.
struct Punct {
  std::string_view text;
  Tok kind;
};
const std::vector<Punct>& punctuators() {
  static const std::vector<Punct> table = [] {
    std::vector<Punct> list = {
#define PROCTEX_LANG_PUNCT_ENTRY(id, text) {text, Tok::id},
        PROCTEX_LANG_PUNCTUATORS(PROCTEX_LANG_PUNCT_ENTRY)
#undef PROCTEX_LANG_PUNCT_ENTRY
    };
    std::stable_sort(list.begin(), list.end(),
                     [](const Punct& a, const Punct& b) { return a.text.size() > b.text.size(); });
    return list;
  }();
  return table;
}

bool is_ident_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_ident_char(char c) { return is_ident_start(c) || is_digit(c); }

std::string printable(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x21 && u < 0x7f) return std::string(1, c);
  static const char* hex = "0123456789abcdef";
  return std::string("\\x") + hex[u >> 4] + hex[u & 15];
}

class Lexer {
 public:
  Lexer(std::string_view source, std::vector<Diagnostic>& diagnostics)
      : src_(source), diags_(diagnostics) {}

  std::vector<Token> run() {
    bool line_start = true;  // only whitespace since the last newline
    while (pos_ < src_.size() && !overflow_) {
      const char c = src_[pos_];
      if (c == '\n') {
        advance();
        line_start = true;
        continue;
      }
      if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
        advance();
        continue;
      }
      if (c == '/' && peek(1) == '/') {
        skip_line();
        continue;
      }
      if (c == '/' && peek(1) == '*') {
        skip_block_comment();
        continue;
      }
      if (c == '#') {
        if (!line_start) {
          error(here(), "'#' must start a preprocessor directive at the beginning of a line");
          advance();
          continue;
        }
        directive();
        continue;
      }
      line_start = false;
      Token token;
      if (!next_token(token)) continue;
      emit(token);
    }
    Token end;
    end.kind = Tok::End;
    end.loc = here();
    tokens_.push_back(end);
    return std::move(tokens_);
  }

 private:
  char peek(std::size_t ahead) const {
    return pos_ + ahead < src_.size() ? src_[pos_ + ahead] : '\0';
  }
  void advance() {
    if (src_[pos_] == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    ++pos_;
  }
  SourceLoc here() const { return SourceLoc{line_, col_}; }
  void error(SourceLoc loc, std::string message) {
    diags_.push_back(Diagnostic{Severity::Error, loc, std::move(message)});
  }

  void skip_line() {
    while (pos_ < src_.size() && src_[pos_] != '\n') advance();
  }

  void skip_block_comment() {
    const SourceLoc start = here();
    advance();
    advance();
    while (pos_ < src_.size()) {
      if (src_[pos_] == '*' && peek(1) == '/') {
        advance();
        advance();
        return;
      }
      advance();
    }
    error(start, "unterminated comment");
  }

  // Lexes one token at pos_ (not whitespace, comment or '#'); false after an error.
  bool next_token(Token& token) {
    const std::size_t start = pos_;
    token.loc = here();
    const char c = src_[pos_];
    if (is_ident_start(c)) {
      while (pos_ < src_.size() && is_ident_char(src_[pos_])) advance();
      token.text = src_.substr(start, pos_ - start);
      const auto& keywords = keyword_table();
      if (auto it = keywords.find(token.text); it != keywords.end()) {
        token.kind = it->second;
      } else if (std::find(kUnsupportedWords.begin(), kUnsupportedWords.end(), token.text) !=
                 kUnsupportedWords.end()) {
        error(token.loc, "'" + std::string(token.text) + "' is not supported in PTL");
        token.kind = Tok::Identifier;
      } else {
        token.kind = Tok::Identifier;
      }
      return true;
    }
    if (is_digit(c) || (c == '.' && is_digit(peek(1)))) return number(token);
    for (const Punct& p : punctuators()) {
      if (src_.substr(pos_, p.text.size()) == p.text) {
        for (std::size_t i = 0; i < p.text.size(); ++i) advance();
        token.kind = p.kind;
        token.text = p.text;
        return true;
      }
    }
    error(token.loc, "unexpected character '" + printable(c) + "'");
    advance();
    return false;
  }

  bool number(Token& token) {
    const std::size_t start = pos_;
    bool is_float = false;
    bool ok = true;
    if (src_[pos_] == '0' && (peek(1) == 'x' || peek(1) == 'X')) {
      advance();
      advance();
      std::uint64_t value = 0;
      bool any = false;
      while (pos_ < src_.size() && std::isxdigit(static_cast<unsigned char>(src_[pos_]))) {
        const char d = src_[pos_];
        const int digit = is_digit(d) ? d - '0' : (d | 0x20) - 'a' + 10;
        if (value <= 0xffffffffull) value = value * 16 + static_cast<std::uint64_t>(digit);
        any = true;
        advance();
      }
      if (!any) {
        error(token.loc, "hexadecimal literal has no digits");
        ok = false;
      }
      if (value > 0xffffffffull) {
        error(token.loc, "integer literal is too large");
        ok = false;
      }
      token.kind = Tok::IntLiteral;
      token.int_value = static_cast<std::int64_t>(static_cast<std::int32_t>(
          static_cast<std::uint32_t>(value & 0xffffffffull)));
    } else {
      while (pos_ < src_.size() && is_digit(src_[pos_])) advance();
      if (pos_ < src_.size() && src_[pos_] == '.') {
        is_float = true;
        advance();
        while (pos_ < src_.size() && is_digit(src_[pos_])) advance();
      }
      if (pos_ < src_.size() && (src_[pos_] == 'e' || src_[pos_] == 'E')) {
        const char sign = peek(1);
        const bool has_sign = sign == '+' || sign == '-';
        if (is_digit(peek(has_sign ? 2 : 1))) {
          is_float = true;
          advance();
          if (has_sign) advance();
          while (pos_ < src_.size() && is_digit(src_[pos_])) advance();
        }
      }
      const std::string digits(src_.substr(start, pos_ - start));
      if (is_float) {
        token.kind = Tok::FloatLiteral;
        token.float_value = std::strtod(digits.c_str(), nullptr);
        if (pos_ < src_.size() && (src_[pos_] == 'f' || src_[pos_] == 'F')) advance();
        if (!std::isfinite(static_cast<float>(token.float_value))) {
          error(token.loc, "floating-point literal is out of range");
          ok = false;
        }
      } else {
        token.kind = Tok::IntLiteral;
        const bool octal = digits.size() > 1 && digits[0] == '0';
        std::uint64_t value = 0;
        for (char d : digits) {
          if (octal && d > '7') {
            error(token.loc, "invalid digit '" + std::string(1, d) + "' in octal literal");
            ok = false;
            break;
          }
          value = value * (octal ? 8u : 10u) + static_cast<std::uint64_t>(d - '0');
          if (value > 0xffffffffull) break;
        }
        if (ok && value > 0x80000000ull) {
          error(token.loc, "integer literal is too large");
          ok = false;
        }
        token.int_value = static_cast<std::int64_t>(value & 0xffffffffull);
        if (pos_ < src_.size() && (src_[pos_] == 'u' || src_[pos_] == 'U')) {
          error(token.loc, "unsigned integers are not supported in PTL");
          advance();
          ok = false;
        }
      }
    }
    if (pos_ < src_.size() && is_ident_char(src_[pos_])) {
      const std::size_t suffix = pos_;
      while (pos_ < src_.size() && is_ident_char(src_[pos_])) advance();
      error(token.loc, "invalid suffix '" + std::string(src_.substr(suffix, pos_ - suffix)) +
                           "' on numeric literal");
      ok = false;
    }
    token.text = src_.substr(start, pos_ - start);
    return ok;
  }

  // A preprocessor line: '#', optional spaces, a directive name, its arguments up to the newline.
  void directive() {
    const SourceLoc hash = here();
    advance();
    skip_spaces();
    const std::size_t name_start = pos_;
    while (pos_ < src_.size() && is_ident_char(src_[pos_])) advance();
    const std::string_view name = src_.substr(name_start, pos_ - name_start);
    if (name.empty()) {
      skip_spaces();
      if (pos_ < src_.size() && src_[pos_] != '\n') {
        error(hash, "invalid preprocessor directive");
        skip_line();
      }
      return;
    }
    if (name == "version") {
      skip_line();
      return;
    }
    if (name == "define" || name == "undef") {
      skip_spaces();
      const SourceLoc name_loc = here();
      const std::size_t macro_start = pos_;
      if (pos_ < src_.size() && is_ident_start(src_[pos_]))
        while (pos_ < src_.size() && is_ident_char(src_[pos_])) advance();
      const std::string_view macro = src_.substr(macro_start, pos_ - macro_start);
      if (macro.empty()) {
        error(name_loc, "expected a macro name after '#" + std::string(name) + "'");
        skip_line();
        return;
      }
      if (name == "undef") {
        macros_.erase(macro);
        skip_line();
        return;
      }
      if (pos_ < src_.size() && src_[pos_] == '(') {
        error(name_loc, "function-like macros are not supported");
        skip_line();
        return;
      }
      std::vector<Token> body;
      while (pos_ < src_.size() && src_[pos_] != '\n') {
        const char c = src_[pos_];
        if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
          advance();
          continue;
        }
        if (c == '/' && peek(1) == '/') {
          skip_line();
          break;
        }
        if (c == '/' && peek(1) == '*') {
          skip_block_comment();
          continue;
        }
        Token token;
        if (c == '#') {
          error(here(), "'#' is not allowed in a macro body");
          advance();
          continue;
        }
        if (next_token(token)) body.push_back(token);
      }
      macros_[macro] = std::move(body);
      return;
    }
    error(hash, "unsupported preprocessor directive '#" + std::string(name) + "'");
    skip_line();
  }

  void skip_spaces() {
    while (pos_ < src_.size() && (src_[pos_] == ' ' || src_[pos_] == '\t')) advance();
  }

  void emit(const Token& token) {
    if (token.kind == Tok::Identifier && !macros_.empty()) {
      if (auto it = macros_.find(token.text); it != macros_.end()) {
        expand(token.text, token.loc, 0);
        return;
      }
    }
    push(token);
  }

  void expand(std::string_view name, SourceLoc loc, int depth) {
    if (depth > kMaxMacroDepth) {
      error(loc, "macro expansion nests too deeply");
      return;
    }
    active_.push_back(name);
    // No directive runs during an expansion, so the table (and this body) stays put.
    const std::vector<Token>& body = macros_.at(name);
    for (Token token : body) {
      token.loc = loc;
      if (token.kind == Tok::Identifier &&
          std::find(active_.begin(), active_.end(), token.text) == active_.end() &&
          macros_.count(token.text)) {
        expand(token.text, loc, depth + 1);
      } else {
        push(token);
      }
      if (overflow_) break;
    }
    active_.pop_back();
  }

  void push(const Token& token) {
    if (tokens_.size() >= kMaxTokens) {
      if (!overflow_) error(token.loc, "the program has too many tokens");
      overflow_ = true;
      return;
    }
    tokens_.push_back(token);
  }

  std::string_view src_;
  std::vector<Diagnostic>& diags_;
  std::size_t pos_ = 0;
  std::uint32_t line_ = 1;
  std::uint32_t col_ = 1;
  std::vector<Token> tokens_;
  std::unordered_map<std::string_view, std::vector<Token>> macros_;
  std::vector<std::string_view> active_;
  bool overflow_ = false;
};

}  // namespace

std::vector<Token> lex(std::string_view source, std::vector<Diagnostic>& diagnostics) {
  return Lexer(source, diagnostics).run();
}

}  // namespace proctex::lang::detail
