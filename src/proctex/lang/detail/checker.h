#pragma once
// The type checker: resolves names, types every expression, picks overloads, inserts implicit
// int->float conversions, folds the constants the language requires, and reports every error it
// finds. Its result is the annotated tree plus the tables below, which lowering consumes.
#include "proctex/ir/passes.h"
#include <deque>
#include <vector>

#include "proctex/base/diagnostic.h"
#include "proctex/lang/detail/ast.h"
#include "proctex/lang/detail/symbols.h"

namespace proctex::lang::detail {

struct CheckedProgram {
  std::deque<VarSymbol> symbols;
  std::deque<StructInfo> structs;
  std::deque<FunctionInfo> functions;
  std::vector<VarSymbol*> globals;  // in declaration order (inputs, uniforms, outputs, others)
  std::vector<VarDecl*> global_decls;  // parallel to globals: the declaration of each
  FunctionInfo* main = nullptr;
  VarSymbol* frag_color = nullptr;  // the built-in gl_FragColor
  VarSymbol* frag_coord = nullptr;  // the built-in gl_FragCoord (an input)
};

struct CheckOptions {
  bool warnings = true;
  const ir::ConstantEvaluator* evaluate = nullptr;  // for constant expressions; must be set
};

void check(TranslationUnit& unit, CheckedProgram& out, std::vector<Diagnostic>& diagnostics,
           const CheckOptions& options);

}  // namespace proctex::lang::detail
