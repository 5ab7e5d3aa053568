#include "proctex/lang/detail/scanner.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string>
#include <unordered_map>

namespace proctex::lang::detail {

namespace {

const std::unordered_map<std::string_view, Tok>& keyword_table() {
  static const std::unordered_map<std::string_view, Tok> table = {
#define PROCTEX_LANG_KW_ENTRY(id, text) {text, Tok::id},
      PROCTEX_LANG_KEYWORDS(PROCTEX_LANG_KW_ENTRY)
#undef PROCTEX_LANG_KW_ENTRY
  };
  return table;
}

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

bool is_ident_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_ident_char(char c) { return is_ident_start(c) || is_digit(c); }

std::string printable(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x21 && u < 0x7f) return std::string(1, c);
  static const char* hex = "0123456789abcdef";
  return std::string("\\x") + hex[u >> 4] + hex[u & 15];
}

}  // namespace

void Scanner::advance() {
  if (src_[pos_] == '\n') {
    ++line_;
    col_ = 1;
  } else {
    ++col_;
  }
  ++pos_;
}

void Scanner::error(SourceLoc loc, std::string message) {
  errors_.push_back(Diagnostic{Severity::Error, loc, std::move(message)});
}

void Scanner::skip_line() {
  while (pos_ < src_.size() && src_[pos_] != '\n') advance();
}

void Scanner::skip_block_comment() {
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

ScannedToken Scanner::next() {
  errors_.clear();
  while (pos_ < src_.size()) {
    const char c = src_[pos_];
    if (c == '\n') {
      advance();
      line_start_ = true;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      advance();
      continue;
    }
    // A line continuation joins two lines: the next line's tokens continue this one.
    if (c == '\\' && (peek(1) == '\n' || (peek(1) == '\r' && peek(2) == '\n'))) {
      while (src_[pos_] != '\n') advance();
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
    Token token;
    token.loc = here();
    token.starts_line = line_start_;
    line_start_ = false;
    const std::size_t start = pos_;
    bool made = false;
    if (is_ident_start(c)) {
      made = identifier(token);
    } else if (is_digit(c) || (c == '.' && is_digit(peek(1)))) {
      made = number(token);
    } else {
      for (const Punct& p : punctuators()) {
        if (src_.substr(pos_, p.text.size()) == p.text) {
          token.kind = p.kind;
          token.text = src_.substr(pos_, p.text.size());  // every token's text is a view of the source
          for (std::size_t i = 0; i < p.text.size(); ++i) advance();
          made = true;
          break;
        }
      }
      if (!made) {
        error(token.loc, "unexpected character '" + printable(c) + "'");
      }
    }
    if (!made) {
      // An Invalid token carries the error, so that it is reported only where the token is
      // compiled (not in a skipped #if group).
      if (pos_ == start) advance();
      token.kind = Tok::Invalid;
    }
    token.text = token.kind == Tok::Invalid ? src_.substr(start, pos_ - start) : token.text;
    return ScannedToken{token, std::move(errors_)};
  }
  Token end;
  end.kind = Tok::End;
  end.loc = here();
  end.starts_line = true;
  return ScannedToken{end, std::move(errors_)};
}

bool Scanner::identifier(Token& token) {
  const std::size_t start = pos_;
  while (pos_ < src_.size() && is_ident_char(src_[pos_])) advance();
  token.text = src_.substr(start, pos_ - start);
  const auto& keywords = keyword_table();
  const auto it = keywords.find(token.text);
  token.kind = it != keywords.end() ? it->second : Tok::Identifier;
  return true;
}

bool Scanner::number(Token& token) {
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

}  // namespace proctex::lang::detail
