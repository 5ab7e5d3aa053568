#pragma once
// The parser's class, shared by parser.cpp (declarations, statements) and parser_expr.cpp.
#include <set>
#include <string>
#include <vector>

#include "proctex/lang/detail/parser.h"

namespace proctex::lang::detail {

// Thrown to abandon the current statement or declaration after its error has been reported.
struct ParseAbort {};

class Parser {
 public:
  Parser(const std::vector<Token>& tokens, std::vector<Diagnostic>& diagnostics)
      : tokens_(tokens), diags_(diagnostics) {}
  TranslationUnit run();

  // Declarations and statements (parser.cpp).
  void external_declaration(TranslationUnit& unit);
  struct Qualifiers {
    SourceLoc loc;
    bool any = false;
    bool is_const = false, uniform = false, in = false, out = false, inout = false,
         varying = false;
  };
  Qualifiers qualifiers();
  bool at_type_start() const;
  bool at_declaration_start() const;
  TypeSpec type_spec();
  std::shared_ptr<StructDecl> struct_body();
  void declarators(VarDecl& decl);
  void parse_array_suffix(bool& is_array, ExprPtr& size);
  std::unique_ptr<FunctionDecl> function_rest(TypeSpec ret, const Token& name);
  StmtPtr statement();
  StmtPtr block();
  StmtPtr simple_statement();
  StmtPtr declaration_statement(const Qualifiers& quals);
  void skip_precision();
  void synchronize();

  // Expressions (parser_expr.cpp).
  ExprPtr expression();             // with the comma operator
  ExprPtr assignment();
  ExprPtr conditional();
  ExprPtr binary(int precedence);
  ExprPtr unary();
  ExprPtr postfix();
  ExprPtr primary();
  void call_arguments(Expr& call);
  ExprPtr make(ExprKind kind, SourceLoc loc, std::vector<ExprPtr> args);

  // Tokens.
  const Token& peek(std::size_t ahead = 0) const {
    const std::size_t i = pos_ + ahead;
    return i < tokens_.size() ? tokens_[i] : tokens_.back();
  }
  bool at(Tok kind) const { return peek().kind == kind; }
  const Token& next() {
    const Token& t = peek();
    if (pos_ + 1 < tokens_.size()) ++pos_;
    return t;
  }
  bool accept(Tok kind) {
    if (!at(kind)) return false;
    next();
    return true;
  }
  const Token& expect(Tok kind, std::string_view context);
  [[noreturn]] void fail(SourceLoc loc, std::string message);
  void error(SourceLoc loc, std::string message);
  std::string got() const;  // "got 'x'" for messages

  struct DepthGuard {
    Parser& parser;
    explicit DepthGuard(Parser& p, SourceLoc loc);
    ~DepthGuard() { --parser.depth_; }
  };

  const std::vector<Token>& tokens_;
  std::vector<Diagnostic>& diags_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  std::set<std::string, std::less<>> struct_names_;
};

}  // namespace proctex::lang::detail
