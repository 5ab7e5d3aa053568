#pragma once
// The checker's class, shared by checker.cpp (declarations, statements, functions) and
// checker_expr.cpp (expressions, calls, constructors).
#include <string>
#include <unordered_map>

#include "proctex/lang/detail/builtins.h"
#include "proctex/lang/detail/checker.h"

namespace proctex::lang::detail {

// How an expression's variables are used: read, written, both, or decided later (call
// arguments, whose use depends on the overload chosen).
enum class Usage : std::uint8_t { Read, Write, ReadWrite, Defer };

class Checker {
 public:
  Checker(CheckedProgram& out, std::vector<Diagnostic>& diags, const CheckOptions& options)
      : out_(out), diags_(diags), options_(options) {}
  void run(TranslationUnit& unit);

  // checker.cpp
  void error(SourceLoc loc, std::string message);
  void warning(SourceLoc loc, std::string message);
  Type resolve_type(TypeSpec& spec);
  Type apply_array(Type base, bool is_array, Expr* size, SourceLoc loc, int inferred);
  int array_size(Expr& size);
  const StructInfo* declare_struct(StructDecl& decl);
  void global_declaration(VarDecl& decl);
  void surface_field(VarSymbol& symbol, const Declarator& d);
  void local_declaration(VarDecl& decl);
  VarSymbol* declare_variable(VarDecl& decl, Declarator& d, Storage storage, bool global);
  void check_initializer(VarSymbol& symbol, Declarator& d);
  void function(FunctionDecl& fn);
  void statement(Stmt& stmt);
  void check_condition(ExprPtr& cond, const char* what);
  void finish();
  void check_recursion();
  void propagate_effects();
  void check_inlined_size();
  void check_inputs_outputs();

  // checker_expr.cpp
  Type expr(ExprPtr& e, Usage usage = Usage::Read);
  Type ident(Expr& e, Usage usage);
  Type unary(ExprPtr& e);
  Type binary(ExprPtr& e);
  Type arithmetic_result(Tok op, ExprPtr& lhs, ExprPtr& rhs, SourceLoc loc, bool report);
  Type assign(ExprPtr& e);
  Type ternary(ExprPtr& e);
  Type member(Expr& e, Usage usage);
  Type index(Expr& e, Usage usage);
  Type call(ExprPtr& e);
  Type constructor(Expr& e, Type type);
  Type user_or_builtin_call(Expr& e);
  Type spline(Expr& e);
  void apply_usage(Expr& e, Usage usage);
  void mark_read(VarSymbol& var, SourceLoc loc);
  void mark_write(VarSymbol& var, SourceLoc loc);
  bool coerce(ExprPtr& e, const Type& target);  // false: not convertible (nothing reported)
  static int conversion_cost(const Type& from, const Type& to);  // -1 impossible
  std::string arg_list(const Expr& call) const;

  CheckedProgram& out_;
  std::vector<Diagnostic>& diags_;
  const CheckOptions& options_;
  Scopes scopes_;
  std::unordered_map<std::string, const StructInfo*> structs_;
  std::unordered_map<std::string, std::vector<FunctionInfo*>> functions_;
  FunctionInfo* current_ = nullptr;  // the function being checked
  int loop_depth_ = 0;
  std::size_t lvalue_reported_ = 0;
};

ExprPtr make_convert(ExprPtr operand, const Type& target);

}  // namespace proctex::lang::detail
