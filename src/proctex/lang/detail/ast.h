#pragma once
// The syntax tree. The parser builds it; the checker annotates it in place (types, resolved
// symbols and overloads, implicit conversions as Convert nodes); lowering reads the annotations.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "proctex/base/source_loc.h"
#include "proctex/lang/detail/token.h"
#include "proctex/lang/detail/types.h"

namespace proctex::lang::detail {

struct VarSymbol;
struct FunctionInfo;
struct BuiltinRow;
struct StructDecl;

// A type as written: a keyword or a struct name, an optional inline struct, an optional array.
struct TypeSpec {
  SourceLoc loc;
  Tok keyword = Tok::End;  // a type keyword, or Tok::Identifier for a struct name
  std::string name;         // the struct name when keyword is Tok::Identifier
  std::shared_ptr<StructDecl> inline_struct;  // `struct S { ... } x;`
  bool is_array = false;
  std::unique_ptr<struct Expr> array_size;  // null for `T[]` (size from the initializer)
  Type resolved;                            // set by the checker
};

enum class ExprKind : std::uint8_t {
  IntLit, FloatLit, BoolLit, Ident, Unary, Binary, Assign, IncDec, Ternary, Call, Member,
  Index, Comma, Convert, Length
};

enum class CallKind : std::uint8_t { Unresolved, User, Builtin, Constructor, Spline };

struct Expr {
  ExprKind kind;
  SourceLoc loc;
  Tok op = Tok::End;       // Unary, Binary, Assign (Assign or compound), IncDec
  bool postfix = false;    // IncDec
  std::string name;        // Ident, Member, Call (callee)
  std::int64_t int_value = 0;
  double float_value = 0.0;
  bool bool_value = false;
  std::unique_ptr<TypeSpec> ctor_type;  // Call of a type keyword or an array type: a constructor
  std::vector<std::unique_ptr<Expr>> args;  // operands in order
  int height = 1;                           // of this subtree, to bound recursion

  // Annotations from the checker.
  Type type;
  bool is_const = false;  // a constant expression (GLSL's rules)
  bool lvalue = false;    // can be assigned
  VarSymbol* var = nullptr;               // Ident
  const FunctionInfo* callee = nullptr;   // User call
  const BuiltinRow* builtin = nullptr;    // Builtin call
  int builtin_n = 1;                      // the generic size the overload was chosen with
  int builtin_cols = 0, builtin_rows = 0; // matrix overloads
  CallKind call = CallKind::Unresolved;
  std::vector<std::uint8_t> swizzle;      // Member of a vector: component indices
  int field = -1;                         // Member of a struct: field index
  bool side_effects = false;              // assigns, or calls a user function

  Expr(ExprKind k, SourceLoc l) : kind(k), loc(l) {}
};
using ExprPtr = std::unique_ptr<Expr>;

enum class Storage : std::uint8_t {
  Local,    // a local variable or a plain global
  Const,    // const (global or local)
  Uniform,  // a parameter
  Input,    // varying / in at global scope
  Output,   // out at global scope, gl_FragColor
  Param,    // a function parameter
};
enum class ParamDir : std::uint8_t { In, Out, InOut };

struct Declarator {
  SourceLoc loc;
  std::string name;
  bool is_array = false;
  ExprPtr array_size;  // null for `x[]`
  ExprPtr init;
  VarSymbol* symbol = nullptr;
};

struct VarDecl {
  SourceLoc loc;
  Storage storage = Storage::Local;
  SourceLoc qualifier_loc;
  TypeSpec type;
  std::vector<Declarator> vars;
};

struct StructDecl {
  SourceLoc loc;
  std::string name;
  std::vector<std::unique_ptr<VarDecl>> members;
  const StructInfo* info = nullptr;  // set by the checker
};

enum class StmtKind : std::uint8_t {
  Block, Expr, Decl, If, For, While, DoWhile, Break, Continue, Return, Discard, Empty, Struct
};

struct Stmt {
  StmtKind kind;
  SourceLoc loc;
  ExprPtr expr;  // Expr, Return value, If/While/DoWhile/For condition
  ExprPtr step;  // For
  std::unique_ptr<Stmt> init;  // For
  std::unique_ptr<Stmt> body;  // If then, loops
  std::unique_ptr<Stmt> else_body;
  std::vector<std::unique_ptr<Stmt>> stmts;  // Block
  std::unique_ptr<VarDecl> decl;             // Decl
  std::shared_ptr<StructDecl> struct_decl;   // Struct
  bool new_scope = true;                     // Block: false for a function body's outer block
  Stmt(StmtKind k, SourceLoc l) : kind(k), loc(l) {}
};
using StmtPtr = std::unique_ptr<Stmt>;

struct Param {
  SourceLoc loc;
  ParamDir dir = ParamDir::In;
  bool is_const = false;
  TypeSpec type;
  std::string name;  // may be empty in a prototype
  VarSymbol* symbol = nullptr;
};

struct FunctionDecl {
  SourceLoc loc;  // of the name
  TypeSpec ret;
  std::string name;
  std::vector<Param> params;
  StmtPtr body;  // null for a prototype
  FunctionInfo* info = nullptr;
};

struct TopLevel {
  std::unique_ptr<VarDecl> var;
  std::unique_ptr<FunctionDecl> function;
  std::shared_ptr<StructDecl> struct_decl;
};

struct TranslationUnit {
  std::vector<TopLevel> items;
};

}  // namespace proctex::lang::detail
