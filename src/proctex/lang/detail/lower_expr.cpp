// Lowering of expressions: values are vectors of scalar registers.
#include <algorithm>

#include "proctex/lang/detail/const_eval.h"
#include "proctex/lang/detail/lowering.h"

namespace proctex::lang::detail {

using ir::Op;

Reg Lowerer::fresh(ir::Type type, const std::string& name) { return p_.add_register(type, name); }

Reg Lowerer::constant(ir::Type type, std::uint32_t bits) {
  const std::uint64_t key = (static_cast<std::uint64_t>(type) << 32) | bits;
  if (auto it = pool_index_.find(key); it != pool_index_.end()) return it->second;
  const Reg r = fresh(type);
  pool_.push_back(ir::Instruction{Op::Const, {r}, {}, bits, {}});
  pool_index_[key] = r;
  return r;
}

void Lowerer::emit(Op op, std::vector<Reg> dst, std::vector<Reg> src, std::uint32_t imm,
                   SourceLoc loc) {
  if (p_.code.size() >= kMaxInstructions) throw ProgramTooLarge{};
  p_.emit(op, std::move(dst), std::move(src), imm, loc);
}

Reg Lowerer::op(Op op, ir::Type type, std::vector<Reg> src, SourceLoc loc) {
  const Reg r = fresh(type);
  emit(op, {r}, std::move(src), 0, loc);
  return r;
}

Value Lowerer::zeros(const Type& type) {
  std::vector<ir::Type> types;
  component_types(type, types);
  Value v{type, {}};
  for (ir::Type t : types) v.regs.push_back(constant(t, 0));
  return v;
}

void Lowerer::finish() {
  p_.code.insert(p_.code.begin(), pool_.begin(), pool_.end());
  pool_.clear();
}

namespace {

Op float_op(Tok op) {
  switch (op) {
    case Tok::Plus: return Op::FAdd;
    case Tok::Minus: return Op::FSub;
    case Tok::Star: return Op::FMul;
    case Tok::Slash: return Op::FDiv;
    default: return Op::FAdd;
  }
}

Op int_op(Tok op) {
  switch (op) {
    case Tok::Plus: return Op::IAdd;
    case Tok::Minus: return Op::ISub;
    case Tok::Star: return Op::IMul;
    case Tok::Slash: return Op::IDiv;
    case Tok::Percent: return Op::IMod;
    case Tok::Amp: return Op::IAnd;
    case Tok::Pipe: return Op::IOr;
    case Tok::Caret: return Op::IXor;
    case Tok::Shl: return Op::IShl;
    case Tok::Shr: return Op::IShr;
    default: return Op::IAdd;
  }
}


Value slice(const Value& v, const Type& type, int offset) {
  Value out{type, {}};
  const int n = type.components();
  out.regs.assign(v.regs.begin() + offset, v.regs.begin() + offset + n);
  return out;
}

}  // namespace

Value Lowerer::convert(const Value& v, const Type& to, SourceLoc loc) {
  Value out{to, {}};
  const ir::Type target = ir_type(to.base);
  for (Reg r : v.regs) {
    const ir::Type from = reg_type(r);
    if (from == target) {
      out.regs.push_back(r);
      continue;
    }
    Op conv = Op::Mov;
    if (target == ir::Type::Float) conv = from == ir::Type::Int ? Op::IToF : Op::BToF;
    else if (target == ir::Type::Int) conv = from == ir::Type::Float ? Op::FToI : Op::BToI;
    else conv = from == ir::Type::Float ? Op::FToB : Op::IToB;
    out.regs.push_back(op(conv, target, {r}, loc));
  }
  return out;
}

Reg Lowerer::reduce(Op reduce_op, const std::vector<Reg>& regs, SourceLoc loc) {
  Reg acc = regs[0];
  for (std::size_t i = 1; i < regs.size(); ++i) acc = op(reduce_op, ir::Type::Bool, {acc, regs[i]}, loc);
  return acc;
}

Value Lowerer::arithmetic(Tok tok, const Value& a, const Value& b, const Type& result,
                          SourceLoc loc) {
  Value out{result, {}};
  const Type& ta = a.type;
  const Type& tb = b.type;
  if (tok == Tok::Star && (ta.is_matrix() || tb.is_matrix()) && !ta.is_scalar() &&
      !tb.is_scalar()) {
    // Linear-algebra products; column c, row r of a matrix is component c * rows + r.
    auto dot = [&](auto lhs_at, auto rhs_at, int k_count) {
      Reg acc = op(Op::FMul, ir::Type::Float, {lhs_at(0), rhs_at(0)}, loc);
      for (int k = 1; k < k_count; ++k)
        acc = op(Op::FAdd, ir::Type::Float,
                 {acc, op(Op::FMul, ir::Type::Float, {lhs_at(k), rhs_at(k)}, loc)}, loc);
      return acc;
    };
    if (ta.is_matrix() && tb.is_matrix()) {
      for (int c = 0; c < tb.cols; ++c)
        for (int r = 0; r < ta.rows; ++r)
          out.regs.push_back(dot([&](int k) { return a.regs[k * ta.rows + r]; },
                                 [&](int k) { return b.regs[c * tb.rows + k]; }, ta.cols));
    } else if (ta.is_matrix()) {
      for (int r = 0; r < ta.rows; ++r)
        out.regs.push_back(dot([&](int k) { return a.regs[k * ta.rows + r]; },
                               [&](int k) { return b.regs[k]; }, ta.cols));
    } else {
      for (int c = 0; c < tb.cols; ++c)
        out.regs.push_back(dot([&](int k) { return a.regs[k]; },
                               [&](int k) { return b.regs[c * tb.rows + k]; }, tb.rows));
    }
    return out;
  }
  const bool is_float = result.base == Base::Float;
  const Op o = is_float ? float_op(tok) : int_op(tok);
  const ir::Type t = is_float ? ir::Type::Float : ir::Type::Int;
  const int n = result.components();
  for (int i = 0; i < n; ++i) {
    const Reg x = a.regs.size() == 1 ? a.regs[0] : a.regs[static_cast<std::size_t>(i)];
    const Reg y = b.regs.size() == 1 ? b.regs[0] : b.regs[static_cast<std::size_t>(i)];
    out.regs.push_back(op(o, t, {x, y}, loc));
  }
  return out;
}

Value Lowerer::binary(const Expr& e) {
  const Tok tok = e.op;
  if (tok == Tok::AmpAmp || tok == Tok::PipePipe) return logical(e);
  const Value a = expr(*e.args[0]);
  const Value b = expr(*e.args[1]);
  switch (tok) {
    case Tok::CaretCaret:
      return Value{e.type, {op(Op::BXor, ir::Type::Bool, {a.regs[0], b.regs[0]}, e.loc)}};
    case Tok::Less:
    case Tok::Greater:
    case Tok::LessEq:
    case Tok::GreaterEq: {
      const bool f = a.type.base == Base::Float;
      Op o = f ? Op::FLt : Op::ILt;
      if (tok == Tok::Greater) o = f ? Op::FGt : Op::IGt;
      if (tok == Tok::LessEq) o = f ? Op::FLe : Op::ILe;
      if (tok == Tok::GreaterEq) o = f ? Op::FGe : Op::IGe;
      return Value{e.type, {op(o, ir::Type::Bool, {a.regs[0], b.regs[0]}, e.loc)}};
    }
    case Tok::EqEq:
    case Tok::BangEq: {
      const bool eq = tok == Tok::EqEq;
      std::vector<Reg> parts;
      for (std::size_t i = 0; i < a.regs.size(); ++i) {
        const ir::Type t = reg_type(a.regs[i]);
        Op o = t == ir::Type::Float ? (eq ? Op::FEq : Op::FNe)
               : t == ir::Type::Int ? (eq ? Op::IEq : Op::INe)
                                    : (eq ? Op::BEq : Op::BXor);
        parts.push_back(op(o, ir::Type::Bool, {a.regs[i], b.regs[i]}, e.loc));
      }
      if (parts.empty()) return Value{e.type, {bool_constant(eq)}};
      return Value{e.type, {reduce(eq ? Op::BAnd : Op::BOr, parts, e.loc)}};
    }
    default: return arithmetic(tok, a, b, e.type, e.loc);
  }
}

Value Lowerer::expr(const Expr& e) {
  switch (e.kind) {
    case ExprKind::IntLit:
      return Value{e.type, {int_constant(static_cast<std::int32_t>(e.int_value))}};
    case ExprKind::FloatLit:
      return Value{e.type, {float_constant(static_cast<float>(e.float_value))}};
    case ExprKind::BoolLit: return Value{e.type, {bool_constant(e.bool_value)}};
    case ExprKind::Ident: {
      if (e.var->storage == Storage::Const && e.var->const_value) {
        std::vector<ir::Type> types;
        component_types(e.type, types);
        Value v{e.type, {}};
        for (std::size_t i = 0; i < types.size() && i < e.var->const_value->size(); ++i)
          v.regs.push_back(constant(types[i], (*e.var->const_value)[i]));
        return v;
      }
      auto it = vars_.find(e.var);
      if (it == vars_.end()) return zeros(e.type);
      return Value{e.type, it->second.regs};
    }
    case ExprKind::Convert: return convert(expr(*e.args[0]), e.type, e.loc);
    case ExprKind::Unary: {
      const Value v = expr(*e.args[0]);
      Value out{e.type, {}};
      Op o = Op::Mov;
      ir::Type t = ir_type(e.type.base);
      switch (e.op) {
        case Tok::Plus: return v;
        case Tok::Minus: o = e.type.base == Base::Float ? Op::FNeg : Op::INeg; break;
        case Tok::Bang: o = Op::BNot; break;
        case Tok::Tilde: o = Op::INot; break;
        default: break;
      }
      for (Reg r : v.regs) out.regs.push_back(op(o, t, {r}, e.loc));
      return out;
    }
    case ExprKind::Binary: return binary(e);
    case ExprKind::Assign: return assign(e);
    case ExprKind::IncDec: return incdec(e);
    case ExprKind::Ternary: return ternary(e);
    case ExprKind::Call: return call(e);
    case ExprKind::Member: {
      const Value base = expr(*e.args[0]);
      if (e.field >= 0) {
        const Field& f = base.type.def->fields[static_cast<std::size_t>(e.field)];
        return slice(base, f.type, f.offset);
      }
      Value out{e.type, {}};
      for (std::uint8_t i : e.swizzle) out.regs.push_back(base.regs[i]);
      return out;
    }
    case ExprKind::Index: return index(e);
    case ExprKind::Comma: {
      Value last;
      for (const auto& part : e.args) last = expr(*part);
      return last;
    }
    case ExprKind::Length:
      return Value{e.type, {int_constant(e.args[0]->type.array)}};
  }
  return zeros(e.type);
}

std::optional<std::int32_t> Lowerer::constant_index(const Expr& e, const Value& v) {
  if (!e.is_const) return std::nullopt;
  if (e.kind == ExprKind::IntLit) return static_cast<std::int32_t>(e.int_value);
  (void)v;
  if (auto value = evaluate_constant(e, evaluate_); value && !value->empty())
    return static_cast<std::int32_t>((*value)[0]);
  return std::nullopt;
}

Value Lowerer::index(const Expr& e) {
  const Value base = expr(*e.args[0]);
  const Value idx = expr(*e.args[1]);
  const Type elem = e.type;
  const int size = elem.components();
  const Type& bt = base.type;
  const int count = bt.is_array() ? bt.array : bt.is_matrix() ? bt.cols : bt.rows;
  if (auto k = constant_index(*e.args[1], idx)) {
    const int i = std::clamp(*k, 0, count - 1);
    return slice(base, elem, i * size);
  }
  // A chain of selects; an index out of range reads the last element.
  Value out = slice(base, elem, (count - 1) * size);
  for (int k = count - 2; k >= 0; --k) {
    const Reg hit = op(Op::IEq, ir::Type::Bool, {idx.regs[0], int_constant(k)}, e.loc);
    for (int j = 0; j < size; ++j) {
      const Reg r = base.regs[static_cast<std::size_t>(k * size + j)];
      out.regs[static_cast<std::size_t>(j)] =
          op(Op::Sel, reg_type(r), {hit, r, out.regs[static_cast<std::size_t>(j)]}, e.loc);
    }
  }
  return out;
}

LValue Lowerer::lvalue(const Expr& e) {
  switch (e.kind) {
    case ExprKind::Ident: {
      LValue place;
      place.var = e.var;
      place.type = e.type;
      const int n = e.type.components();
      for (int i = 0; i < n; ++i)
        place.components.push_back({Slot{static_cast<std::uint32_t>(i), std::nullopt}});
      return place;
    }
    case ExprKind::Member: {
      LValue base = lvalue(*e.args[0]);
      LValue place;
      place.var = base.var;
      place.type = e.type;
      if (e.field >= 0) {
        const Field& f = base.type.def->fields[static_cast<std::size_t>(e.field)];
        place.components.assign(base.components.begin() + f.offset,
                                base.components.begin() + f.offset + f.type.components());
      } else {
        for (std::uint8_t i : e.swizzle) place.components.push_back(base.components[i]);
      }
      return place;
    }
    case ExprKind::Index: {
      LValue base = lvalue(*e.args[0]);
      const Value idx = expr(*e.args[1]);
      LValue place;
      place.var = base.var;
      place.type = e.type;
      const int size = e.type.components();
      const Type& bt = base.type;
      const int count = bt.is_array() ? bt.array : bt.is_matrix() ? bt.cols : bt.rows;
      if (auto k = constant_index(*e.args[1], idx)) {
        const int i = std::clamp(*k, 0, count - 1);
        place.components.assign(base.components.begin() + i * size,
                                base.components.begin() + (i + 1) * size);
        return place;
      }
      place.components.resize(static_cast<std::size_t>(size));
      for (int k = 0; k < count; ++k) {
        const Reg hit = op(Op::IEq, ir::Type::Bool, {idx.regs[0], int_constant(k)}, e.loc);
        for (int j = 0; j < size; ++j) {
          for (Slot slot : base.components[static_cast<std::size_t>(k * size + j)]) {
            slot.guard = slot.guard ? op(Op::BAnd, ir::Type::Bool, {*slot.guard, hit}, e.loc) : hit;
            place.components[static_cast<std::size_t>(j)].push_back(slot);
          }
        }
      }
      return place;
    }
    default: break;
  }
  return LValue{};
}

Value Lowerer::read(const LValue& place) {
  Value out{place.type, {}};
  auto it = vars_.find(place.var);
  if (it == vars_.end()) return zeros(place.type);
  const VarState& var = it->second;
  for (const auto& alternatives : place.components) {
    Reg acc = var.regs[alternatives.back().component];
    for (std::size_t a = alternatives.size() - 1; a-- > 0;) {
      const Slot& slot = alternatives[a];
      const Reg r = var.regs[slot.component];
      acc = slot.guard ? op(Op::Sel, reg_type(r), {*slot.guard, r, acc}) : r;
    }
    out.regs.push_back(acc);
  }
  return out;
}

void Lowerer::write_component(VarState& var, std::uint32_t component, Reg value,
                              std::optional<Reg> guard, SourceLoc loc) {
  const std::optional<Reg> m = mask();
  Reg& target = var.regs[component];
  if (var.region >= region_ || !m) {
    // Every lane that can still read the variable is active: rebind.
    target = guard ? op(Op::Sel, reg_type(target), {*guard, value, target}, loc) : value;
    var.owned = false;
    return;
  }
  const Reg g = guard ? op(Op::BAnd, ir::Type::Bool, {*m, *guard}, loc) : *m;
  if (!var.owned) home(var, loc);
  emit(Op::Sel, {var.regs[component]}, {g, value, var.regs[component]}, 0, loc);
}

void Lowerer::write(const LValue& place, Value value, SourceLoc loc) {
  auto it = vars_.find(place.var);
  if (it == vars_.end()) return;
  VarState& var = it->second;
  // A value that reads the registers being written in place (v.xy = v.yx) is copied first.
  for (Reg& r : value.regs) {
    if (std::find(var.regs.begin(), var.regs.end(), r) != var.regs.end())
      r = op(Op::Mov, reg_type(r), {r}, loc);
  }
  for (std::size_t j = 0; j < place.components.size() && j < value.regs.size(); ++j)
    for (const Slot& slot : place.components[j])
      write_component(var, slot.component, value.regs[j], slot.guard, loc);
}

Value Lowerer::assign(const Expr& e) {
  if (e.op == Tok::Assign) {
    Value rhs = expr(*e.args[1]);
    const LValue place = lvalue(*e.args[0]);
    write(place, rhs, e.loc);
    return rhs;
  }
  const LValue place = lvalue(*e.args[0]);
  const Value rhs = expr(*e.args[1]);
  const Value old = read(place);
  const Value result = arithmetic(compound_base(e.op), old, rhs, place.type, e.loc);
  write(place, result, e.loc);
  return result;
}

Value Lowerer::incdec(const Expr& e) {
  const LValue place = lvalue(*e.args[0]);
  Value old = read(place);
  if (e.postfix)
    for (Reg& r : old.regs) r = op(Op::Mov, reg_type(r), {r}, e.loc);
  const bool is_float = place.type.base == Base::Float;
  const Value one{Type::scalar(place.type.base),
                  {is_float ? float_constant(1.0f) : int_constant(1)}};
  const Value result = arithmetic(e.op == Tok::PlusPlus ? Tok::Plus : Tok::Minus, old, one,
                                  place.type, e.loc);
  write(place, result, e.loc);
  return e.postfix ? old : result;
}

Value Lowerer::constructor(const Expr& e) {
  const Type& t = e.type;
  std::vector<Value> args;
  for (const auto& a : e.args) args.push_back(expr(*a));
  Value out{t, {}};
  if (t.is_array() || t.is_struct()) {
    for (const Value& v : args) out.regs.insert(out.regs.end(), v.regs.begin(), v.regs.end());
    return out;
  }
  const Type scalar = Type::scalar(t.base);
  if (args.size() == 1 && args[0].type.is_scalar()) {
    const Reg s = convert(Value{args[0].type, {args[0].regs[0]}}, scalar, e.loc).regs[0];
    if (t.is_matrix()) {
      const Reg zero = float_constant(0.0f);
      for (int c = 0; c < t.cols; ++c)
        for (int r = 0; r < t.rows; ++r) out.regs.push_back(c == r ? s : zero);
    } else {
      out.regs.assign(static_cast<std::size_t>(t.size()), s);
    }
    return out;
  }
  if (args.size() == 1 && t.is_matrix() && args[0].type.is_matrix()) {
    const Value& m = args[0];
    for (int c = 0; c < t.cols; ++c)
      for (int r = 0; r < t.rows; ++r) {
        if (c < m.type.cols && r < m.type.rows)
          out.regs.push_back(m.regs[static_cast<std::size_t>(c * m.type.rows + r)]);
        else
          out.regs.push_back(float_constant(c == r ? 1.0f : 0.0f));
      }
    return out;
  }
  for (const Value& v : args) {
    for (Reg r : v.regs) {
      if (static_cast<int>(out.regs.size()) == t.size()) break;
      out.regs.push_back(r);
    }
  }
  return convert(out, t, e.loc);
}

Value Lowerer::ternary(const Expr& e) {
  const Value c = expr(*e.args[0]);
  if (!e.args[1]->side_effects && !e.args[2]->side_effects) {
    const Value a = expr(*e.args[1]);
    const Value b = expr(*e.args[2]);
    Value out{e.type, {}};
    for (std::size_t i = 0; i < a.regs.size(); ++i)
      out.regs.push_back(op(Op::Sel, reg_type(a.regs[i]), {c.regs[0], a.regs[i], b.regs[i]}, e.loc));
    return out;
  }
  // Branches with side effects run under their masks.
  Effects effects;
  scan_expression(*e.args[1], effects);
  scan_expression(*e.args[2], effects);
  prepare_region(effects, e.loc);
  std::vector<ir::Type> types;
  component_types(e.type, types);
  Value out{e.type, {}};
  for (ir::Type t : types) {
    const Reg r = fresh(t);
    emit(Op::Const, {r}, {}, 0, e.loc);
    out.regs.push_back(r);
  }
  const std::optional<Reg> parent = mask();
  const Reg m_then = parent ? op(Op::BAnd, ir::Type::Bool, {*parent, c.regs[0]}, e.loc)
                            : op(Op::Mov, ir::Type::Bool, {c.regs[0]}, e.loc);
  const Reg m_else = parent ? op(Op::BAndNot, ir::Type::Bool, {*parent, c.regs[0]}, e.loc)
                            : op(Op::BNot, ir::Type::Bool, {c.regs[0]}, e.loc);
  for (int branch = 0; branch < 2; ++branch) {
    const Reg m = branch == 0 ? m_then : m_else;
    const std::uint32_t skip = p_.add_label();
    emit(Op::BranchNone, {}, {m}, skip, e.loc);
    push_context(MaskContext::Kind::Branch, m, true);
    const Value v = expr(*e.args[static_cast<std::size_t>(1 + branch)]);
    for (std::size_t i = 0; i < out.regs.size(); ++i)
      emit(Op::Sel, {out.regs[i]}, {m, v.regs[i], out.regs[i]}, 0, e.loc);
    pop_context();
    emit(Op::Label, {}, {}, skip, e.loc);
  }
  return out;
}

Value Lowerer::logical(const Expr& e) {
  const bool is_and = e.op == Tok::AmpAmp;
  const Value a = expr(*e.args[0]);
  if (!e.args[1]->side_effects) {
    const Value b = expr(*e.args[1]);
    return Value{e.type, {op(is_and ? Op::BAnd : Op::BOr, ir::Type::Bool, {a.regs[0], b.regs[0]}, e.loc)}};
  }
  // The right operand has side effects: evaluate it only where it decides the result.
  Effects effects;
  scan_expression(*e.args[1], effects);
  prepare_region(effects, e.loc);
  const Reg result = fresh(ir::Type::Bool);
  emit(Op::Mov, {result}, {a.regs[0]}, 0, e.loc);
  const std::optional<Reg> parent = mask();
  Reg m;
  if (is_and)
    m = parent ? op(Op::BAnd, ir::Type::Bool, {*parent, a.regs[0]}, e.loc)
               : op(Op::Mov, ir::Type::Bool, {a.regs[0]}, e.loc);
  else
    m = parent ? op(Op::BAndNot, ir::Type::Bool, {*parent, a.regs[0]}, e.loc)
               : op(Op::BNot, ir::Type::Bool, {a.regs[0]}, e.loc);
  const std::uint32_t skip = p_.add_label();
  emit(Op::BranchNone, {}, {m}, skip, e.loc);
  push_context(MaskContext::Kind::Branch, m, true);
  const Value b = expr(*e.args[1]);
  emit(Op::Sel, {result}, {m, b.regs[0], result}, 0, e.loc);
  pop_context();
  emit(Op::Label, {}, {}, skip, e.loc);
  return Value{e.type, {result}};
}

}  // namespace proctex::lang::detail
