#include "proctex/lang/detail/parser_impl.h"

namespace proctex::lang::detail {

Parser::DepthGuard::DepthGuard(Parser& p, SourceLoc loc) : parser(p) {
  if (++parser.depth_ > kMaxNesting) {
    --parser.depth_;
    parser.fail(loc, "the program nests too deeply (more than " + std::to_string(kMaxNesting) +
                         " levels)");
  }
  // The destructor undoes the increment only when the constructor completed.
}

void Parser::error(SourceLoc loc, std::string message) {
  diags_.push_back(Diagnostic{Severity::Error, loc, std::move(message)});
}

void Parser::fail(SourceLoc loc, std::string message) {
  error(loc, std::move(message));
  throw ParseAbort{};
}

std::string Parser::got() const {
  const Token& t = peek();
  if (t.kind == Tok::End) return "end of file";
  return "'" + std::string(t.text) + "'";
}

const Token& Parser::expect(Tok kind, std::string_view context) {
  if (!at(kind)) {
    std::string message = "expected " + describe(kind);
    if (!context.empty()) message += " " + std::string(context);
    message += ", got " + got();
    fail(peek().loc, message);
  }
  return next();
}

// Skips to just after the next ';' or to the next '}' that closes an enclosing block, whichever
// comes first, keeping track of brackets opened on the way.
void Parser::synchronize() {
  int braces = 0;
  while (!at(Tok::End)) {
    const Tok kind = peek().kind;
    if (kind == Tok::Semicolon && braces == 0) {
      next();
      return;
    }
    if (kind == Tok::LBrace) ++braces;
    if (kind == Tok::RBrace) {
      if (braces == 0) return;
      if (--braces == 0) {
        next();
        return;
      }
    }
    next();
  }
}

TranslationUnit Parser::run() {
  TranslationUnit unit;
  while (!at(Tok::End)) {
    const std::size_t start = pos_;
    try {
      external_declaration(unit);
    } catch (const ParseAbort&) {
      depth_ = 0;
      synchronize();
      if (at(Tok::RBrace)) next();  // a stray '}' at global scope
    }
    if (pos_ == start) next();  // always make progress
  }
  return unit;
}

Parser::Qualifiers Parser::qualifiers() {
  Qualifiers q;
  q.loc = peek().loc;
  for (;;) {
    const Tok kind = peek().kind;
    if (is_ignored_qualifier(kind)) {
      next();
      continue;
    }
    switch (kind) {
      case Tok::KwConst: q.is_const = true; break;
      case Tok::KwUniform: q.uniform = true; break;
      case Tok::KwIn: q.in = true; break;
      case Tok::KwOut: q.out = true; break;
      case Tok::KwInout: q.inout = true; break;
      case Tok::KwVarying: q.varying = true; break;
      case Tok::KwLayout: {
        // layout(location = 0) and the like: accepted and ignored.
        next();
        expect(Tok::LParen, "after 'layout'");
        int parens = 1;
        while (parens > 0 && !at(Tok::End)) {
          if (at(Tok::LParen)) ++parens;
          if (at(Tok::RParen)) --parens;
          next();
        }
        q.any = true;
        continue;
      }
      default: return q;
    }
    q.any = true;
    next();
  }
}

bool Parser::at_type_start() const {
  const Tok kind = peek().kind;
  if (is_type_keyword(kind) || kind == Tok::KwStruct) return true;
  if (kind == Tok::Identifier && struct_names_.count(peek().text)) {
    const Tok after = peek(1).kind;
    return after == Tok::Identifier || after == Tok::LBracket;
  }
  return false;
}

bool Parser::at_declaration_start() const {
  switch (peek().kind) {
    case Tok::KwConst:
    case Tok::KwUniform:
    case Tok::KwIn:
    case Tok::KwOut:
    case Tok::KwInout:
    case Tok::KwVarying:
    case Tok::KwLayout: return true;
    default: break;
  }
  if (is_ignored_qualifier(peek().kind)) return true;
  if (!at_type_start()) return false;
  // `vec3(...)` at the start of a statement is a constructor expression, not a declaration.
  if (is_type_keyword(peek().kind) && peek(1).kind == Tok::LParen) return false;
  if (is_type_keyword(peek().kind) && peek(1).kind == Tok::LBracket) {
    // float[3](...) is an expression; float[3] x; a declaration.
    std::size_t i = 2;
    while (peek(i).kind != Tok::RBracket && peek(i).kind != Tok::End && i < 64) ++i;
    return peek(i + 1).kind != Tok::LParen;
  }
  return true;
}

void Parser::parse_array_suffix(bool& is_array, ExprPtr& size) {
  if (!at(Tok::LBracket)) return;
  const SourceLoc loc = next().loc;
  if (is_array) fail(loc, "arrays of arrays are not supported");
  is_array = true;
  if (!at(Tok::RBracket)) size = conditional();
  expect(Tok::RBracket, "after array size");
  if (at(Tok::LBracket)) fail(peek().loc, "arrays of arrays are not supported");
}

TypeSpec Parser::type_spec() {
  TypeSpec spec;
  while (is_precision_qualifier(peek().kind)) next();
  spec.loc = peek().loc;
  if (at(Tok::KwStruct)) {
    spec.inline_struct = struct_body();
    spec.keyword = Tok::Identifier;
    spec.name = spec.inline_struct->name;
  } else if (is_type_keyword(peek().kind)) {
    spec.keyword = next().kind;
  } else if (at(Tok::Identifier)) {
    const Token& t = next();
    spec.keyword = Tok::Identifier;
    spec.name = std::string(t.text);
    if (!struct_names_.count(spec.name)) fail(t.loc, "unknown type '" + spec.name + "'");
  } else {
    fail(peek().loc, "expected a type, got " + got());
  }
  parse_array_suffix(spec.is_array, spec.array_size);
  return spec;
}

std::shared_ptr<StructDecl> Parser::struct_body() {
  auto decl = std::make_shared<StructDecl>();
  decl->loc = expect(Tok::KwStruct, "").loc;
  const Token& name = expect(Tok::Identifier, "after 'struct'");
  decl->name = std::string(name.text);
  decl->loc = name.loc;
  expect(Tok::LBrace, "after struct name");
  while (!at(Tok::RBrace) && !at(Tok::End)) {
    auto member = std::make_unique<VarDecl>();
    const Qualifiers q = qualifiers();
    if (q.is_const || q.uniform || q.in || q.out || q.inout || q.varying)
      error(q.loc, "struct members cannot have storage qualifiers");
    member->loc = peek().loc;
    member->type = type_spec();
    if (member->type.inline_struct) error(member->type.loc, "nested struct definitions are not supported");
    for (;;) {
      Declarator d;
      const Token& field = expect(Tok::Identifier, "in struct member declaration");
      d.name = std::string(field.text);
      d.loc = field.loc;
      parse_array_suffix(d.is_array, d.array_size);
      member->vars.push_back(std::move(d));
      if (!accept(Tok::Comma)) break;
    }
    expect(Tok::Semicolon, "after struct member");
    decl->members.push_back(std::move(member));
  }
  expect(Tok::RBrace, "at the end of the struct");
  struct_names_.insert(decl->name);
  return decl;
}

void Parser::declarators(VarDecl& decl) {
  for (;;) {
    Declarator d;
    const Token& name = expect(Tok::Identifier, "in declaration");
    d.name = std::string(name.text);
    d.loc = name.loc;
    parse_array_suffix(d.is_array, d.array_size);
    if (accept(Tok::Assign)) d.init = assignment();
    decl.vars.push_back(std::move(d));
    if (!accept(Tok::Comma)) break;
  }
  expect(Tok::Semicolon, "after declaration");
}

void Parser::skip_precision() {
  next();  // precision
  if (!is_precision_qualifier(peek().kind))
    fail(peek().loc, "expected a precision qualifier after 'precision', got " + got());
  next();
  if (!is_type_keyword(peek().kind)) fail(peek().loc, "expected a type, got " + got());
  next();
  expect(Tok::Semicolon, "after precision statement");
}

void Parser::external_declaration(TranslationUnit& unit) {
  if (accept(Tok::Semicolon)) return;
  if (at(Tok::KwPrecision)) {
    skip_precision();
    return;
  }
  const Qualifiers q = qualifiers();
  if (at(Tok::KwStruct) && !q.any && (peek(2).kind == Tok::LBrace)) {
    auto decl = struct_body();
    if (accept(Tok::Semicolon)) {
      TopLevel item;
      item.struct_decl = decl;
      unit.items.push_back(std::move(item));
      return;
    }
    // struct S { ... } s;
    auto var = std::make_unique<VarDecl>();
    var->loc = decl->loc;
    var->type.loc = decl->loc;
    var->type.keyword = Tok::Identifier;
    var->type.name = decl->name;
    var->type.inline_struct = decl;
    declarators(*var);
    TopLevel item;
    item.var = std::move(var);
    unit.items.push_back(std::move(item));
    return;
  }
  TypeSpec type = type_spec();
  if (at(Tok::Identifier) && peek(1).kind == Tok::LParen) {
    const Token& name = next();
    if (q.any && !(q.is_const && !q.uniform)) error(q.loc, "functions cannot have storage qualifiers");
    auto fn = function_rest(std::move(type), name);
    TopLevel item;
    item.function = std::move(fn);
    unit.items.push_back(std::move(item));
    return;
  }
  auto var = std::make_unique<VarDecl>();
  var->loc = type.loc;
  var->qualifier_loc = q.loc;
  var->type = std::move(type);
  const int storages = int(q.is_const) + int(q.uniform) + int(q.in || q.varying) +
                       int(q.out) + int(q.inout);
  if (storages > 1) error(q.loc, "conflicting storage qualifiers");
  if (q.inout) error(q.loc, "'inout' is only allowed on function parameters");
  if (q.is_const) var->storage = Storage::Const;
  else if (q.uniform) var->storage = Storage::Uniform;
  else if (q.in || q.varying) var->storage = Storage::Input;
  else if (q.out) var->storage = Storage::Output;
  if (at(Tok::Semicolon)) {
    next();  // `float;` or `struct S {...};` via the type path: nothing declared
    if (var->type.inline_struct) {
      TopLevel item;
      item.struct_decl = var->type.inline_struct;
      unit.items.push_back(std::move(item));
    }
    return;
  }
  declarators(*var);
  TopLevel item;
  item.var = std::move(var);
  unit.items.push_back(std::move(item));
}

std::unique_ptr<FunctionDecl> Parser::function_rest(TypeSpec ret, const Token& name) {
  auto fn = std::make_unique<FunctionDecl>();
  fn->loc = name.loc;
  fn->name = std::string(name.text);
  fn->ret = std::move(ret);
  expect(Tok::LParen, "after function name");
  if (at(Tok::KwVoid) && peek(1).kind == Tok::RParen) next();
  if (!at(Tok::RParen)) {
    for (;;) {
      Param param;
      param.loc = peek().loc;
      const Qualifiers q = qualifiers();
      if (q.uniform || q.varying) error(q.loc, "invalid qualifier on a function parameter");
      param.is_const = q.is_const;
      if (q.inout || (q.in && q.out)) param.dir = ParamDir::InOut;
      else if (q.out) param.dir = ParamDir::Out;
      param.type = type_spec();
      param.loc = param.type.loc;
      if (at(Tok::Identifier)) {
        const Token& pname = next();
        param.name = std::string(pname.text);
        param.loc = pname.loc;
        bool is_array = param.type.is_array;
        ExprPtr size;
        parse_array_suffix(is_array, size);
        if (size) {
          param.type.is_array = true;
          param.type.array_size = std::move(size);
        }
      }
      fn->params.push_back(std::move(param));
      if (!accept(Tok::Comma)) break;
    }
  }
  expect(Tok::RParen, "after function parameters");
  if (accept(Tok::Semicolon)) return fn;  // a prototype
  if (!at(Tok::LBrace)) fail(peek().loc, "expected '{' or ';' after function declaration, got " + got());
  fn->body = block();
  fn->body->new_scope = false;
  return fn;
}

StmtPtr Parser::block() {
  DepthGuard guard(*this, peek().loc);
  auto stmt = std::make_unique<Stmt>(StmtKind::Block, expect(Tok::LBrace, "").loc);
  while (!at(Tok::RBrace) && !at(Tok::End)) {
    const std::size_t start = pos_;
    const int depth = depth_;
    try {
      stmt->stmts.push_back(statement());
    } catch (const ParseAbort&) {
      depth_ = depth;
      synchronize();
    }
    if (pos_ == start) next();
  }
  expect(Tok::RBrace, "at the end of the block");
  return stmt;
}

StmtPtr Parser::declaration_statement(const Qualifiers& q) {
  auto decl = std::make_unique<VarDecl>();
  decl->qualifier_loc = q.loc;
  if (q.uniform || q.in || q.out || q.inout || q.varying)
    error(q.loc, "local variables can only be 'const'");
  if (q.is_const) decl->storage = Storage::Const;
  decl->loc = peek().loc;
  if (at(Tok::KwStruct) && peek(2).kind == Tok::LBrace) {
    auto def = struct_body();
    if (accept(Tok::Semicolon)) {
      auto stmt = std::make_unique<Stmt>(StmtKind::Struct, def->loc);
      stmt->struct_decl = def;
      return stmt;
    }
    decl->type.loc = def->loc;
    decl->type.keyword = Tok::Identifier;
    decl->type.name = def->name;
    decl->type.inline_struct = def;
  } else {
    decl->type = type_spec();
  }
  auto stmt = std::make_unique<Stmt>(StmtKind::Decl, decl->loc);
  declarators(*decl);
  stmt->decl = std::move(decl);
  return stmt;
}

// An expression or declaration statement without its own control flow (for-loop init too).
StmtPtr Parser::simple_statement() {
  if (at(Tok::Semicolon)) return std::make_unique<Stmt>(StmtKind::Empty, next().loc);
  if (at_declaration_start()) {
    const Qualifiers q = qualifiers();
    return declaration_statement(q);
  }
  // `color c;`: two names in a row can only be a declaration whose type does not exist.
  if (at(Tok::Identifier) && peek(1).kind == Tok::Identifier)
    fail(peek().loc, "unknown type '" + std::string(peek().text) + "'");
  auto stmt = std::make_unique<Stmt>(StmtKind::Expr, peek().loc);
  stmt->expr = expression();
  expect(Tok::Semicolon, "after expression");
  return stmt;
}

StmtPtr Parser::statement() {
  DepthGuard guard(*this, peek().loc);
  const Token& t = peek();
  switch (t.kind) {
    case Tok::LBrace: return block();
    case Tok::KwPrecision: {
      const SourceLoc loc = t.loc;
      skip_precision();
      return std::make_unique<Stmt>(StmtKind::Empty, loc);
    }
    case Tok::KwIf: {
      auto stmt = std::make_unique<Stmt>(StmtKind::If, next().loc);
      expect(Tok::LParen, "after 'if'");
      stmt->expr = expression();
      expect(Tok::RParen, "after the condition");
      stmt->body = statement();
      if (accept(Tok::KwElse)) stmt->else_body = statement();
      return stmt;
    }
    case Tok::KwWhile: {
      auto stmt = std::make_unique<Stmt>(StmtKind::While, next().loc);
      expect(Tok::LParen, "after 'while'");
      stmt->expr = expression();
      expect(Tok::RParen, "after the condition");
      stmt->body = statement();
      return stmt;
    }
    case Tok::KwDo: {
      auto stmt = std::make_unique<Stmt>(StmtKind::DoWhile, next().loc);
      stmt->body = statement();
      expect(Tok::KwWhile, "after the body of 'do'");
      expect(Tok::LParen, "after 'while'");
      stmt->expr = expression();
      expect(Tok::RParen, "after the condition");
      expect(Tok::Semicolon, "after 'do ... while (...)'");
      return stmt;
    }
    case Tok::KwFor: {
      auto stmt = std::make_unique<Stmt>(StmtKind::For, next().loc);
      expect(Tok::LParen, "after 'for'");
      stmt->init = simple_statement();
      if (!at(Tok::Semicolon)) stmt->expr = expression();
      expect(Tok::Semicolon, "after the loop condition");
      if (!at(Tok::RParen)) stmt->step = expression();
      expect(Tok::RParen, "after the loop header");
      stmt->body = statement();
      return stmt;
    }
    case Tok::KwBreak:
    case Tok::KwContinue:
    case Tok::KwDiscard: {
      const StmtKind kind = t.kind == Tok::KwBreak      ? StmtKind::Break
                            : t.kind == Tok::KwContinue ? StmtKind::Continue
                                                        : StmtKind::Discard;
      auto stmt = std::make_unique<Stmt>(kind, next().loc);
      expect(Tok::Semicolon, ("after '" + std::string(spelling(t.kind)) + "'").c_str());
      return stmt;
    }
    case Tok::KwReturn: {
      auto stmt = std::make_unique<Stmt>(StmtKind::Return, next().loc);
      if (!at(Tok::Semicolon)) stmt->expr = expression();
      expect(Tok::Semicolon, "after return statement");
      return stmt;
    }
    case Tok::KwElse: fail(t.loc, "'else' without a previous 'if'");
    default: return simple_statement();
  }
}

TranslationUnit parse(const std::vector<Token>& tokens, std::vector<Diagnostic>& diagnostics) {
  return Parser(tokens, diagnostics).run();
}

}  // namespace proctex::lang::detail
