#include "proctex/lang/detail/pp_expression.h"

#include <string>

namespace proctex::lang::detail {

namespace {

// Precedence climbing over the tokens; values wrap as 32-bit ints (the arithmetic is done in
// 64 bits and truncated).
class ConditionParser {
 public:
  ConditionParser(std::span<const Token> tokens, SourceLoc directive, std::vector<Diagnostic>& diags)
      : tokens_(tokens), directive_(directive), diags_(diags) {}

  std::optional<std::int32_t> run() {
    if (tokens_.empty()) return fail(directive_, "expected an expression after the directive");
    const auto value = binary(0);
    if (!value) return std::nullopt;
    if (pos_ < tokens_.size()) return fail(tokens_[pos_].loc, "unexpected '" + std::string(tokens_[pos_].text) + "' in the #if expression");
    return value;
  }

 private:
  static int precedence(Tok op) {
    switch (op) {
      case Tok::PipePipe: return 1;
      case Tok::AmpAmp: return 2;
      case Tok::Pipe: return 3;
      case Tok::Caret: return 4;
      case Tok::Amp: return 5;
      case Tok::EqEq: case Tok::BangEq: return 6;
      case Tok::Less: case Tok::Greater: case Tok::LessEq: case Tok::GreaterEq: return 7;
      case Tok::Shl: case Tok::Shr: return 8;
      case Tok::Plus: case Tok::Minus: return 9;
      case Tok::Star: case Tok::Slash: case Tok::Percent: return 10;
      default: return 0;
    }
  }

  std::optional<std::int32_t> fail(SourceLoc loc, std::string message) {
    if (!failed_) diags_.push_back(Diagnostic{Severity::Error, loc, std::move(message)});
    failed_ = true;
    return std::nullopt;
  }

  static std::int32_t wrap(std::int64_t v) { return static_cast<std::int32_t>(static_cast<std::uint32_t>(v)); }

  std::optional<std::int32_t> binary(int min_precedence) {
    auto lhs = unary();
    while (lhs && pos_ < tokens_.size()) {
      const Token& op = tokens_[pos_];
      const int p = precedence(op.kind);
      if (p == 0 || p < min_precedence) break;
      ++pos_;
      const auto rhs = binary(p + 1);
      if (!rhs) return std::nullopt;
      const std::int64_t a = *lhs, b = *rhs;
      switch (op.kind) {
        case Tok::PipePipe: lhs = (a || b) ? 1 : 0; break;
        case Tok::AmpAmp: lhs = (a && b) ? 1 : 0; break;
        case Tok::Pipe: lhs = wrap(a | b); break;
        case Tok::Caret: lhs = wrap(a ^ b); break;
        case Tok::Amp: lhs = wrap(a & b); break;
        case Tok::EqEq: lhs = a == b; break;
        case Tok::BangEq: lhs = a != b; break;
        case Tok::Less: lhs = a < b; break;
        case Tok::Greater: lhs = a > b; break;
        case Tok::LessEq: lhs = a <= b; break;
        case Tok::GreaterEq: lhs = a >= b; break;
        case Tok::Shl:
        case Tok::Shr:
          if (b < 0 || b > 31) return fail(op.loc, "shift by " + std::to_string(b) + " in the #if expression (give 0 to 31)");
          lhs = op.kind == Tok::Shl ? wrap(static_cast<std::int64_t>(static_cast<std::uint32_t>(a) << b)) : wrap(a >> b);
          break;
        case Tok::Plus: lhs = wrap(a + b); break;
        case Tok::Minus: lhs = wrap(a - b); break;
        case Tok::Star: lhs = wrap(a * b); break;
        case Tok::Slash:
        case Tok::Percent:
          if (b == 0) return fail(op.loc, "division by zero in the #if expression");
          lhs = op.kind == Tok::Slash ? wrap(a / b) : wrap(a % b);
          break;
        default: break;
      }
    }
    return lhs;
  }

  std::optional<std::int32_t> unary() {
    if (pos_ >= tokens_.size()) {
      const SourceLoc at = tokens_.empty() ? directive_ : tokens_.back().loc;
      return fail(at, "the #if expression ends too early");
    }
    const Token& t = tokens_[pos_++];
    switch (t.kind) {
      case Tok::IntLiteral: return static_cast<std::int32_t>(t.int_value);
      case Tok::Plus: return unary();
      case Tok::Minus: {
        const auto v = unary();
        return v ? std::optional<std::int32_t>(wrap(-static_cast<std::int64_t>(*v))) : std::nullopt;
      }
      case Tok::Tilde: {
        const auto v = unary();
        return v ? std::optional<std::int32_t>(~*v) : std::nullopt;
      }
      case Tok::Bang: {
        const auto v = unary();
        return v ? std::optional<std::int32_t>(*v == 0) : std::nullopt;
      }
      case Tok::LParen: {
        const auto v = binary(0);
        if (!v) return std::nullopt;
        if (pos_ >= tokens_.size() || tokens_[pos_].kind != Tok::RParen)
          return fail(t.loc, "'(' without ')' in the #if expression");
        ++pos_;
        return v;
      }
      case Tok::Identifier:
        return fail(t.loc, "'" + std::string(t.text) + "' is not a defined macro (in a #if expression only integers and defined NAME count)");
      case Tok::FloatLiteral:
        return fail(t.loc, "a #if expression takes integers, not '" + std::string(t.text) + "'");
      default:
        return fail(t.loc, "unexpected '" + std::string(t.text) + "' in the #if expression");
    }
  }

  std::span<const Token> tokens_;
  SourceLoc directive_;
  std::vector<Diagnostic>& diags_;
  std::size_t pos_ = 0;
  bool failed_ = false;
};

}  // namespace

std::optional<std::int32_t> evaluate_condition(std::span<const Token> tokens, SourceLoc directive,
                                               std::vector<Diagnostic>& diagnostics) {
  return ConditionParser(tokens, directive, diagnostics).run();
}

}  // namespace proctex::lang::detail
