// What a region of code may do: the variables it may assign (directly, through out arguments,
// or through the globals its callees write) and the exits it contains.
#include "proctex/lang/detail/builtins.h"
#include "proctex/lang/detail/lowering.h"

namespace proctex::lang::detail {

const VarSymbol* root_variable(const Expr& e) {
  const Expr* root = &e;
  while (root->kind == ExprKind::Member || root->kind == ExprKind::Index)
    root = root->args[0].get();
  return root->kind == ExprKind::Ident ? root->var : nullptr;
}

void scan_expression(const Expr& e, Effects& effects) {
  auto add = [&](const Expr& target) {
    if (const VarSymbol* v = root_variable(target)) effects.writes.push_back(v);
  };
  if (e.kind == ExprKind::Assign || e.kind == ExprKind::IncDec) add(*e.args[0]);
  if (e.kind == ExprKind::Call && e.call == CallKind::User && e.callee) {
    for (const VarSymbol* g : e.callee->writes_globals) effects.writes.push_back(g);
    for (std::size_t i = 0; i < e.args.size() && i < e.callee->dirs.size(); ++i)
      if (e.callee->dirs[i] != ParamDir::In) add(*e.args[i]);
    if (e.callee->may_discard) effects.discards = true;
  }
  if (e.kind == ExprKind::Call && e.call == CallKind::Builtin && e.builtin) {
    const BuiltinShape shape{e.builtin_n, e.builtin_cols, e.builtin_rows};
    for (std::size_t i = 0; i < e.args.size(); ++i) {
      bool out = false;
      builtin_type(*e.builtin, static_cast<int>(i), shape, &out);
      if (out) add(*e.args[i]);
    }
  }
  for (const auto& a : e.args) scan_expression(*a, effects);
}

void scan_statement(const Stmt& s, Effects& effects, int loop_depth) {
  if (s.expr) scan_expression(*s.expr, effects);
  if (s.step) scan_expression(*s.step, effects);
  switch (s.kind) {
    case StmtKind::Block:
      for (const auto& child : s.stmts) scan_statement(*child, effects, loop_depth);
      break;
    case StmtKind::Decl:
      for (const Declarator& d : s.decl->vars)
        if (d.init) scan_expression(*d.init, effects);
      break;
    case StmtKind::If:
      scan_statement(*s.body, effects, loop_depth);
      if (s.else_body) scan_statement(*s.else_body, effects, loop_depth);
      break;
    case StmtKind::For:
    case StmtKind::While:
    case StmtKind::DoWhile:
      if (s.init) scan_statement(*s.init, effects, loop_depth);
      scan_statement(*s.body, effects, loop_depth + 1);
      break;
    case StmtKind::Break:
      if (loop_depth == 0) effects.breaks = true;
      break;
    case StmtKind::Continue:
      if (loop_depth == 0) effects.continues = true;
      break;
    case StmtKind::Return: effects.returns = true; break;
    case StmtKind::Discard: effects.discards = true; break;
    default: break;
  }
}

}  // namespace proctex::lang::detail
