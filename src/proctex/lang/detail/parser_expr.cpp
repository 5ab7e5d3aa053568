// Expressions, by precedence climbing. Every node records its height; a tree taller than
// kMaxNesting is an error, so later passes can recurse over it safely.
#include <algorithm>

#include "proctex/lang/detail/parser_impl.h"

namespace proctex::lang::detail {

namespace {

// Binary operators by precedence (higher binds tighter); 0: not a binary operator.
int binary_precedence(Tok kind) {
  switch (kind) {
    case Tok::PipePipe: return 1;
    case Tok::CaretCaret: return 2;
    case Tok::AmpAmp: return 3;
    case Tok::Pipe: return 4;
    case Tok::Caret: return 5;
    case Tok::Amp: return 6;
    case Tok::EqEq:
    case Tok::BangEq: return 7;
    case Tok::Less:
    case Tok::Greater:
    case Tok::LessEq:
    case Tok::GreaterEq: return 8;
    case Tok::Shl:
    case Tok::Shr: return 9;
    case Tok::Plus:
    case Tok::Minus: return 10;
    case Tok::Star:
    case Tok::Slash:
    case Tok::Percent: return 11;
    default: return 0;
  }
}

bool is_assignment(Tok kind) {
  switch (kind) {
    case Tok::Assign:
    case Tok::PlusAssign:
    case Tok::MinusAssign:
    case Tok::StarAssign:
    case Tok::SlashAssign:
    case Tok::PercentAssign:
    case Tok::AmpAssign:
    case Tok::PipeAssign:
    case Tok::CaretAssign:
    case Tok::ShlAssign:
    case Tok::ShrAssign: return true;
    default: return false;
  }
}

}  // namespace

ExprPtr Parser::make(ExprKind kind, SourceLoc loc, std::vector<ExprPtr> args) {
  auto e = std::make_unique<Expr>(kind, loc);
  int height = 0;
  for (const ExprPtr& a : args) height = std::max(height, a->height);
  e->height = height + 1;
  e->args = std::move(args);
  if (e->height > kMaxNesting)
    fail(loc, "the expression nests too deeply (more than " + std::to_string(kMaxNesting) +
                  " levels)");
  return e;
}

ExprPtr Parser::expression() {
  ExprPtr first = assignment();
  if (!at(Tok::Comma)) return first;
  std::vector<ExprPtr> parts;
  const SourceLoc loc = first->loc;
  parts.push_back(std::move(first));
  while (accept(Tok::Comma)) {
    parts.push_back(assignment());
    if (parts.size() > 4096) fail(loc, "too many operands of the comma operator");
  }
  return make(ExprKind::Comma, loc, std::move(parts));
}

ExprPtr Parser::assignment() {
  DepthGuard guard(*this, peek().loc);
  ExprPtr lhs = conditional();
  if (!is_assignment(peek().kind)) return lhs;
  const Token& op = next();
  ExprPtr rhs = assignment();
  std::vector<ExprPtr> args;
  args.push_back(std::move(lhs));
  args.push_back(std::move(rhs));
  ExprPtr e = make(ExprKind::Assign, op.loc, std::move(args));
  e->op = op.kind;
  return e;
}

ExprPtr Parser::conditional() {
  ExprPtr cond = binary(1);
  if (!at(Tok::Question)) return cond;
  DepthGuard guard(*this, peek().loc);
  const SourceLoc loc = next().loc;
  ExprPtr then_value = expression();
  expect(Tok::Colon, "in conditional expression");
  ExprPtr else_value = assignment();
  std::vector<ExprPtr> args;
  args.push_back(std::move(cond));
  args.push_back(std::move(then_value));
  args.push_back(std::move(else_value));
  return make(ExprKind::Ternary, loc, std::move(args));
}

ExprPtr Parser::binary(int precedence) {
  ExprPtr lhs = unary();
  for (;;) {
    const int p = binary_precedence(peek().kind);
    if (p < precedence || p == 0) return lhs;
    const Token& op = next();
    ExprPtr rhs;
    {
      DepthGuard guard(*this, op.loc);
      rhs = binary(p + 1);
    }
    std::vector<ExprPtr> args;
    args.push_back(std::move(lhs));
    args.push_back(std::move(rhs));
    lhs = make(ExprKind::Binary, op.loc, std::move(args));
    lhs->op = op.kind;
  }
}

ExprPtr Parser::unary() {
  const Tok kind = peek().kind;
  if (kind == Tok::Plus || kind == Tok::Minus || kind == Tok::Bang || kind == Tok::Tilde ||
      kind == Tok::PlusPlus || kind == Tok::MinusMinus) {
    DepthGuard guard(*this, peek().loc);
    const Token& op = next();
    std::vector<ExprPtr> args;
    args.push_back(unary());
    const bool incdec = kind == Tok::PlusPlus || kind == Tok::MinusMinus;
    ExprPtr e = make(incdec ? ExprKind::IncDec : ExprKind::Unary, op.loc, std::move(args));
    e->op = kind;
    return e;
  }
  return postfix();
}

void Parser::call_arguments(Expr& call) {
  expect(Tok::LParen, "");
  if (at(Tok::KwVoid) && peek(1).kind == Tok::RParen) next();
  int height = 0;
  if (!at(Tok::RParen)) {
    for (;;) {
      call.args.push_back(assignment());
      height = std::max(height, call.args.back()->height);
      if (call.args.size() > 4096) fail(call.loc, "too many arguments");
      if (!accept(Tok::Comma)) break;
    }
  }
  expect(Tok::RParen, "after the arguments");
  call.height = height + 1;
  if (call.height > kMaxNesting) fail(call.loc, "the expression nests too deeply");
}

ExprPtr Parser::postfix() {
  ExprPtr e = primary();
  for (;;) {
    const Tok kind = peek().kind;
    if (kind == Tok::LBracket) {
      const SourceLoc loc = next().loc;
      std::vector<ExprPtr> args;
      args.push_back(std::move(e));
      args.push_back(expression());
      expect(Tok::RBracket, "after the index");
      e = make(ExprKind::Index, loc, std::move(args));
    } else if (kind == Tok::Dot) {
      next();
      const Token& field = expect(Tok::Identifier, "after '.'");
      if (at(Tok::LParen)) {
        if (field.text != "length")
          fail(field.loc, "'" + std::string(field.text) + "' is not a method; only length() is");
        next();
        expect(Tok::RParen, "after 'length('");
        std::vector<ExprPtr> args;
        args.push_back(std::move(e));
        e = make(ExprKind::Length, field.loc, std::move(args));
        continue;
      }
      std::vector<ExprPtr> args;
      args.push_back(std::move(e));
      e = make(ExprKind::Member, field.loc, std::move(args));
      e->name = std::string(field.text);
    } else if (kind == Tok::PlusPlus || kind == Tok::MinusMinus) {
      const SourceLoc loc = next().loc;
      std::vector<ExprPtr> args;
      args.push_back(std::move(e));
      e = make(ExprKind::IncDec, loc, std::move(args));
      e->op = kind;
      e->postfix = true;
    } else {
      return e;
    }
  }
}

ExprPtr Parser::primary() {
  const Token& t = peek();
  switch (t.kind) {
    case Tok::IntLiteral: {
      next();
      auto e = std::make_unique<Expr>(ExprKind::IntLit, t.loc);
      e->int_value = t.int_value;
      return e;
    }
    case Tok::FloatLiteral: {
      next();
      auto e = std::make_unique<Expr>(ExprKind::FloatLit, t.loc);
      e->float_value = t.float_value;
      return e;
    }
    case Tok::KwTrue:
    case Tok::KwFalse: {
      next();
      auto e = std::make_unique<Expr>(ExprKind::BoolLit, t.loc);
      e->bool_value = t.kind == Tok::KwTrue;
      return e;
    }
    case Tok::LParen: {
      DepthGuard guard(*this, t.loc);
      next();
      ExprPtr e = expression();
      expect(Tok::RParen, "to close '('");
      return e;
    }
    case Tok::Identifier: {
      if (peek(1).kind == Tok::LBracket && struct_names_.count(t.text)) {
        // S[2](...) or S[](...): an array constructor of a struct type.
        std::size_t i = 2;
        while (peek(i).kind != Tok::RBracket && peek(i).kind != Tok::End && i < 64) ++i;
        if (peek(i + 1).kind == Tok::LParen) break;
      }
      next();
      auto e = std::make_unique<Expr>(at(Tok::LParen) ? ExprKind::Call : ExprKind::Ident, t.loc);
      e->name = std::string(t.text);
      if (e->kind == ExprKind::Call) call_arguments(*e);
      return e;
    }
    default: break;
  }
  if (is_type_keyword(t.kind) || (t.kind == Tok::Identifier)) {
    // A constructor: vec3(...), float[3](...), float[](...).
    auto e = std::make_unique<Expr>(ExprKind::Call, t.loc);
    auto spec = std::make_unique<TypeSpec>();
    spec->loc = t.loc;
    spec->keyword = next().kind;
    if (spec->keyword == Tok::Identifier) spec->name = std::string(t.text);
    parse_array_suffix(spec->is_array, spec->array_size);
    e->ctor_type = std::move(spec);
    e->name = std::string(t.text);
    if (!at(Tok::LParen)) fail(peek().loc, "expected '(' after type name '" + e->name + "' in expression, got " + got());
    call_arguments(*e);
    return e;
  }
  if (t.kind == Tok::End) fail(t.loc, "expected an expression, got end of file");
  fail(t.loc, "expected an expression, got '" + std::string(t.text) + "'");
}

}  // namespace proctex::lang::detail
