// Lowering of statements and structured control flow under lane masks.
#include <algorithm>

#include "proctex/lang/detail/lowering.h"

namespace proctex::lang::detail {

using ir::Op;
using Kind = MaskContext::Kind;

void Lowerer::push_context(Kind kind, std::optional<Reg> m, bool owned,
                           const FunctionInfo* function) {
  ctx_.push_back(MaskContext{kind, m, owned, false, function});
  ++region_;
}

void Lowerer::pop_context() {
  ctx_.pop_back();
  --region_;
}

Reg Lowerer::active_mask(SourceLoc loc) {
  (void)loc;
  if (auto m = mask()) return *m;
  return bool_constant(true);
}

void Lowerer::home(VarState& var, SourceLoc loc) {
  for (std::size_t i = 0; i < var.regs.size(); ++i) {
    const Reg r = fresh(reg_type(var.regs[i]), component_name(var.name, var.type, i));
    emit(Op::Mov, {r}, {var.regs[i]}, 0, loc);
    var.regs[i] = r;
  }
  var.owned = true;
}

void Lowerer::own_mask(MaskContext& ctx) {
  if (ctx.owned) return;
  const Reg r = fresh(ir::Type::Bool);
  if (ctx.mask) emit(Op::Mov, {r}, {*ctx.mask});
  else emit(Op::Const, {r}, {}, 1);
  ctx.mask = r;
  ctx.owned = true;
}

// Before a region that may be skipped: give every outer variable it may assign a home of its
// own, and make the masks its exits will update registers of their own.
void Lowerer::prepare_region(const Effects& effects, SourceLoc loc) {
  for (const void* key : effects.writes) {
    auto it = vars_.find(key);
    if (it != vars_.end() && !it->second.owned) home(it->second, loc);
  }
  if (effects.returns) {
    // The innermost function's return value is written by `return`.
    for (auto c = ctx_.rbegin(); c != ctx_.rend(); ++c) {
      if (c->kind == Kind::Function) {
        if (c->function) {
          auto it = vars_.find(c->function);
          if (it != vars_.end() && !it->second.owned) home(it->second, loc);
        }
        break;
      }
    }
  }
  // The outermost context an exit of the region can reach; every context from there inwards
  // has its mask updated in place.
  std::size_t first = ctx_.size();
  auto nearest = [&](Kind kind) {
    for (std::size_t i = ctx_.size(); i-- > 0;)
      if (ctx_[i].kind == kind) return i;
    return ctx_.size();
  };
  if (effects.discards) first = 0;
  if (effects.returns) first = std::min(first, nearest(Kind::Function));
  if (effects.breaks) first = std::min(first, nearest(Kind::Loop));
  if (effects.continues) first = std::min(first, nearest(Kind::LoopBody));
  for (std::size_t i = first; i < ctx_.size(); ++i) own_mask(ctx_[i]);
}

void Lowerer::exit_lanes(StmtKind kind, SourceLoc loc) {
  const std::optional<Reg> m = mask();
  if (kind == StmtKind::Discard && discard_) {
    if (m) emit(Op::BOr, {*discard_}, {*discard_, *m}, 0, loc);
    else emit(Op::Const, {*discard_}, {}, 1, loc);
  }
  for (std::size_t i = ctx_.size(); i-- > 0;) {
    MaskContext& c = ctx_[i];
    const bool innermost = i + 1 == ctx_.size();
    if (innermost || !m) {
      c.dead = true;  // every lane it had is leaving
    } else {
      if (!c.owned) own_mask(c);  // not reached when prepare_region did its job
      emit(Op::BAndNot, {*c.mask}, {*c.mask, *m}, 0, loc);
    }
    const bool target = (kind == StmtKind::Break && c.kind == Kind::Loop) ||
                        (kind == StmtKind::Continue && c.kind == Kind::LoopBody) ||
                        (kind == StmtKind::Return && c.kind == Kind::Function);
    if (target) break;
  }
}

void Lowerer::declare(const VarSymbol& symbol, const Expr* init) {
  Value v;
  if (symbol.storage == Storage::Const && symbol.const_value) {
    std::vector<ir::Type> types;
    component_types(symbol.type, types);
    v.type = symbol.type;
    for (std::size_t i = 0; i < types.size() && i < symbol.const_value->size(); ++i)
      v.regs.push_back(constant(types[i], (*symbol.const_value)[i]));
  } else if (init) {
    v = expr(*init);
  } else {
    v = zeros(symbol.type);
  }
  VarState state;
  state.regs = std::move(v.regs);
  state.region = region_;
  state.owned = false;
  state.name = symbol.name;
  state.type = symbol.type;
  vars_[&symbol] = std::move(state);
  if (!scopes_.empty()) scopes_.back().push_back(&symbol);
}

void Lowerer::block(const std::vector<std::unique_ptr<Stmt>>& stmts) {
  scopes_.emplace_back();
  for (const auto& s : stmts) {
    if (dead()) break;
    statement(*s);
  }
  for (const VarSymbol* symbol : scopes_.back()) vars_.erase(symbol);
  scopes_.pop_back();
}

void Lowerer::lower_if(const Stmt& s) {
  const Value cond = expr(*s.expr);
  Effects effects;
  scan_statement(*s.body, effects, 0);
  if (s.else_body) scan_statement(*s.else_body, effects, 0);
  prepare_region(effects, s.loc);
  const std::optional<Reg> parent = mask();
  const Reg c = cond.regs[0];
  const Reg m_then = parent ? op(Op::BAnd, ir::Type::Bool, {*parent, c}, s.loc)
                            : op(Op::Mov, ir::Type::Bool, {c}, s.loc);
  std::optional<Reg> m_else;
  if (s.else_body)
    m_else = parent ? op(Op::BAndNot, ir::Type::Bool, {*parent, c}, s.loc)
                    : op(Op::BNot, ir::Type::Bool, {c}, s.loc);
  const std::uint32_t after_then = p_.add_label();
  emit(Op::BranchNone, {}, {m_then}, after_then, s.loc);
  push_context(Kind::Branch, m_then, true);
  statement(*s.body);
  pop_context();
  emit(Op::Label, {}, {}, after_then, s.loc);
  if (m_else) {
    const std::uint32_t after_else = p_.add_label();
    emit(Op::BranchNone, {}, {*m_else}, after_else, s.loc);
    push_context(Kind::Branch, *m_else, true);
    statement(*s.else_body);
    pop_context();
    emit(Op::Label, {}, {}, after_else, s.loc);
  }
}

void Lowerer::lower_loop(const Stmt& s) {
  scopes_.emplace_back();  // the for-init's variables
  if (s.kind == StmtKind::For && s.init) statement(*s.init);
  Effects effects;
  if (s.expr) scan_expression(*s.expr, effects);
  if (s.step) scan_expression(*s.step, effects);
  scan_statement(*s.body, effects, 1);
  // break and continue inside the body end at this loop; only return and discard go further.
  effects.breaks = effects.continues = false;
  prepare_region(effects, s.loc);
  const std::uint32_t loop = p_.add_loop();
  const std::uint32_t top = p_.add_label();
  const std::uint32_t exit = p_.add_label();
  emit(Op::LoopBegin, {}, {}, loop, s.loc);
  const Reg loop_mask = fresh(ir::Type::Bool, "loop" + std::to_string(loop));
  if (auto parent = mask()) emit(Op::Mov, {loop_mask}, {*parent}, 0, s.loc);
  else emit(Op::Const, {loop_mask}, {}, 1, s.loc);
  push_context(Kind::Loop, loop_mask, true);
  emit(Op::Label, {}, {}, top, s.loc);
  auto test = [&]() {
    if (s.expr) {
      const Value c = expr(*s.expr);
      emit(Op::BAnd, {loop_mask}, {loop_mask, c.regs[0]}, 0, s.expr->loc);
    }
    emit(Op::BranchNone, {}, {loop_mask}, exit, s.loc);
  };
  if (s.kind != StmtKind::DoWhile) test();
  // One tick per iteration that runs the body: a loop of exactly the budget's length passes.
  emit(Op::LoopTick, {}, {}, loop, s.loc);
  const Reg body_mask = op(Op::Mov, ir::Type::Bool, {loop_mask}, s.loc);
  push_context(Kind::LoopBody, body_mask, true);
  statement(*s.body);
  pop_context();
  if (s.kind == StmtKind::DoWhile) {
    test();
  } else if (s.step) {
    expr(*s.step);
  }
  emit(Op::Jump, {}, {}, top, s.loc);
  emit(Op::Label, {}, {}, exit, s.loc);
  pop_context();
  for (const VarSymbol* symbol : scopes_.back()) vars_.erase(symbol);
  scopes_.pop_back();
}

void Lowerer::statement(const Stmt& s) {
  if (dead()) return;
  switch (s.kind) {
    case StmtKind::Block: block(s.stmts); break;
    case StmtKind::Expr: expr(*s.expr); break;
    case StmtKind::Decl:
      for (const Declarator& d : s.decl->vars)
        if (d.symbol) declare(*d.symbol, d.init.get());
      break;
    case StmtKind::If: lower_if(s); break;
    case StmtKind::For:
    case StmtKind::While:
    case StmtKind::DoWhile: lower_loop(s); break;
    case StmtKind::Return:
      if (s.expr) {
        const Value v = expr(*s.expr);
        for (auto c = ctx_.rbegin(); c != ctx_.rend(); ++c) {
          if (c->kind != Kind::Function) continue;
          if (c->function) {
            auto it = vars_.find(c->function);
            if (it != vars_.end()) {
              LValue place;
              place.var = c->function;
              place.type = v.type;
              for (std::size_t i = 0; i < v.regs.size(); ++i)
                place.components.push_back({Slot{static_cast<std::uint32_t>(i), std::nullopt}});
              write(place, v, s.loc);
            }
          }
          break;
        }
      }
      exit_lanes(StmtKind::Return, s.loc);
      break;
    case StmtKind::Break:
    case StmtKind::Continue:
    case StmtKind::Discard: exit_lanes(s.kind, s.loc); break;
    case StmtKind::Empty:
    case StmtKind::Struct: break;
  }
}

}  // namespace proctex::lang::detail
