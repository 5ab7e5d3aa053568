// Expressions: types, lvalues, implicit int->float conversions, overload resolution and
// constructors.
#include <algorithm>
#include <set>

#include "proctex/ir/program.h"
#include "proctex/lang/detail/checker_impl.h"
#include "proctex/lang/detail/const_eval.h"

namespace proctex::lang::detail {

namespace {

// For an undeclared name that is one of the texture's inputs: how to declare it.
std::string input_hint(const std::string& name) {
  const ir::InputInfo* input = ir::find_input(name);
  if (!input) return "";
  static const char* kTypes[] = {"", "float", "vec2", "vec3", "vec4"};
  const char* type = input->components >= 1 && input->components <= 4 ? kTypes[input->components] : "float";
  return "; it is a texture input: declare it with 'in " + std::string(type) + " " + name + ";' before its use";
}

}  // namespace

namespace {

bool is_scalar_of(const Type& t, Base b) { return t.is_scalar() && t.base == b; }

std::string op_text(Tok op) { return std::string(spelling(op)); }


int swizzle_index(char c, int& set) {
  static const char* sets[3] = {"xyzw", "rgba", "stpq"};
  for (int s = 0; s < 3; ++s)
    for (int i = 0; i < 4; ++i)
      if (sets[s][i] == c) {
        if (set >= 0 && set != s) return -2;
        set = s;
        return i;
      }
  return -1;
}

}  // namespace

ExprPtr make_convert(ExprPtr operand, const Type& target) {
  auto e = std::make_unique<Expr>(ExprKind::Convert, operand->loc);
  e->type = target;
  e->is_const = operand->is_const;
  e->side_effects = operand->side_effects;
  e->height = operand->height + 1;
  e->args.push_back(std::move(operand));
  return e;
}

int Checker::conversion_cost(const Type& from, const Type& to) {
  if (from == to) return 0;
  if (from.is_basic() && to.is_basic() && from.base == Base::Int && to.base == Base::Float &&
      from.cols == to.cols && from.rows == to.rows)
    return 1;
  return -1;
}

bool Checker::coerce(ExprPtr& e, const Type& target) {
  if (e->type.is_error() || target.is_error()) return true;
  const int cost = conversion_cost(e->type, target);
  if (cost < 0) return false;
  if (cost > 0) e = make_convert(std::move(e), target);
  return true;
}

void Checker::mark_read(VarSymbol& var, SourceLoc loc) {
  var.used = true;
  if (!var.initialised && !var.global && !var.warned_uninitialised &&
      (var.storage == Storage::Local || var.storage == Storage::Param)) {
    var.warned_uninitialised = true;
    warning(loc, "'" + var.name + "' is read before it is written");
  }
}

void Checker::mark_write(VarSymbol& var, SourceLoc loc) {
  switch (var.storage) {
    case Storage::Input: error(loc, "cannot assign to input '" + var.name + "'"); return;
    case Storage::Uniform: error(loc, "cannot assign to uniform '" + var.name + "'"); return;
    case Storage::Const: error(loc, "cannot assign to constant '" + var.name + "'"); return;
    default: break;
  }
  var.written = true;
  var.initialised = true;
  if (var.global && current_) current_->writes_globals.insert(&var);
}

void Checker::apply_usage(Expr& e, Usage usage) {
  Expr* root = &e;
  while (root->kind == ExprKind::Member || root->kind == ExprKind::Index) root = root->args[0].get();
  if (root->kind != ExprKind::Ident || !root->var) return;
  if (usage == Usage::Read || usage == Usage::ReadWrite) mark_read(*root->var, root->loc);
  if (usage == Usage::Write || usage == Usage::ReadWrite) mark_write(*root->var, root->loc);
}

Type Checker::ident(Expr& e, Usage usage) {
  VarSymbol* var = scopes_.find(e.name);
  if (!var) {
    if (!functions_[e.name].empty() || is_builtin_name(e.name) || e.name == "spline")
      error(e.loc, "'" + e.name + "' is a function; call it with arguments");
    else if (structs_.count(e.name))
      error(e.loc, "'" + e.name + "' is a type, not a variable");
    else
      error(e.loc, "'" + e.name + "' was not declared in this scope" + input_hint(e.name));
    return Type::error();
  }
  e.var = var;
  e.is_const = var->storage == Storage::Const && var->const_value.has_value();
  e.lvalue = var->storage == Storage::Local || var->storage == Storage::Output ||
             var->storage == Storage::Param;
  if (usage != Usage::Defer) apply_usage(e, usage);
  return var->type;
}

std::string Checker::arg_list(const Expr& call) const {
  std::string text;
  for (std::size_t i = 0; i < call.args.size(); ++i) {
    if (i) text += ", ";
    text += call.args[i]->type.name();
  }
  return text;
}

Type Checker::expr(ExprPtr& e, Usage usage) {
  Type t;
  switch (e->kind) {
    case ExprKind::IntLit:
      t = Type::scalar(Base::Int);
      e->is_const = true;
      break;
    case ExprKind::FloatLit:
      t = Type::scalar(Base::Float);
      e->is_const = true;
      break;
    case ExprKind::BoolLit:
      t = Type::scalar(Base::Bool);
      e->is_const = true;
      break;
    case ExprKind::Ident: t = ident(*e, usage); break;
    case ExprKind::Unary: t = unary(e); break;
    case ExprKind::Binary: t = binary(e); break;
    case ExprKind::Assign: t = assign(e); break;
    case ExprKind::IncDec: {
      const Type operand = expr(e->args[0], Usage::ReadWrite);
      e->side_effects = true;
      if (operand.is_error()) return e->type = Type::error();
      if (!operand.is_numeric()) {
        error(e->loc, "invalid operand to '" + op_text(e->op) + "': '" + operand.name() + "'");
        return e->type = Type::error();
      }
      if (!e->args[0]->lvalue) error(e->loc, "the operand of '" + op_text(e->op) + "' is not assignable");
      t = operand;
      break;
    }
    case ExprKind::Ternary: t = ternary(e); break;
    case ExprKind::Call: t = call(e); break;
    case ExprKind::Member: t = member(*e, usage); break;
    case ExprKind::Index: t = index(*e, usage); break;
    case ExprKind::Comma:
      for (auto& part : e->args) {
        t = expr(part);
        e->side_effects |= part->side_effects;
      }
      break;
    case ExprKind::Length: {
      // The length is part of the type: it reads nothing (Defer marks no use).
      const Type base = expr(e->args[0], Usage::Defer);
      if (base.is_error()) return e->type = Type::error();
      if (!base.is_array()) {
        error(e->loc, "length() is only defined for arrays, not '" + base.name() + "'");
        return e->type = Type::error();
      }
      e->is_const = true;
      t = Type::scalar(Base::Int);
      break;
    }
    case ExprKind::Convert: t = e->type; break;
  }
  for (const auto& a : e->args) e->side_effects |= a->side_effects;
  e->type = t;
  return t;
}

Type Checker::unary(ExprPtr& e) {
  const Type t = expr(e->args[0]);
  if (t.is_error()) return Type::error();
  e->is_const = e->args[0]->is_const;
  bool ok = false;
  switch (e->op) {
    case Tok::Plus:
    case Tok::Minus: ok = t.is_numeric(); break;
    case Tok::Bang: ok = is_scalar_of(t, Base::Bool); break;
    case Tok::Tilde: ok = t.is_basic() && t.base == Base::Int && !t.is_matrix(); break;
    default: break;
  }
  if (!ok) {
    error(e->loc, "invalid operand to unary '" + op_text(e->op) + "': '" + t.name() + "'");
    return Type::error();
  }
  return t;
}

// The result type of `lhs op rhs` for arithmetic, bitwise and shift operators, converting an int
// operand to float when the other is float. Error type (reported when `report`) if invalid.
Type Checker::arithmetic_result(Tok op, ExprPtr& lhs, ExprPtr& rhs, SourceLoc loc, bool report) {
  const Type a0 = lhs->type, b0 = rhs->type;
  auto fail = [&]() {
    if (report)
      error(loc, "invalid operands to binary '" + op_text(op) + "': '" + a0.name() + "' and '" +
                     b0.name() + "'");
    return Type::error();
  };
  if (!a0.is_numeric() || !b0.is_numeric()) return fail();
  const bool integer_op = op == Tok::Percent || op == Tok::Amp || op == Tok::Pipe ||
                          op == Tok::Caret || op == Tok::Shl || op == Tok::Shr;
  if (integer_op) {
    if (a0.base != Base::Int || b0.base != Base::Int) return fail();
    if (op == Tok::Shl || op == Tok::Shr) {
      if (b0.is_scalar() || b0 == a0) return a0;
      return fail();
    }
  } else if (a0.base != b0.base) {
    // int -> float on the int side.
    if (a0.base == Base::Int) lhs = make_convert(std::move(lhs), a0.with_base(Base::Float));
    else rhs = make_convert(std::move(rhs), b0.with_base(Base::Float));
  }
  const Type a = lhs->type, b = rhs->type;
  if (op == Tok::Star && (a.is_matrix() || b.is_matrix())) {
    if (a.is_matrix() && b.is_matrix()) {
      if (a.cols != b.rows) return fail();
      return Type::matrix(b.cols, a.rows);
    }
    if (a.is_matrix() && b.is_vector()) {
      if (b.rows != a.cols) return fail();
      return Type::vector(Base::Float, a.rows);
    }
    if (a.is_vector() && b.is_matrix()) {
      if (a.rows != b.rows) return fail();
      return Type::vector(Base::Float, b.cols);
    }
  }
  if (a == b) return a;
  if (a.is_scalar()) return b;
  if (b.is_scalar()) return a;
  return fail();
}

Type Checker::binary(ExprPtr& e) {
  const Type a = expr(e->args[0]);
  const Type b = expr(e->args[1]);
  if (a.is_error() || b.is_error()) return Type::error();
  e->is_const = e->args[0]->is_const && e->args[1]->is_const;
  const Tok op = e->op;
  auto fail = [&]() {
    error(e->loc, "invalid operands to binary '" + op_text(op) + "': '" + a.name() + "' and '" +
                      b.name() + "'");
    return Type::error();
  };
  switch (op) {
    case Tok::AmpAmp:
    case Tok::PipePipe:
    case Tok::CaretCaret:
      if (!is_scalar_of(a, Base::Bool) || !is_scalar_of(b, Base::Bool)) return fail();
      return Type::scalar(Base::Bool);
    case Tok::Less:
    case Tok::Greater:
    case Tok::LessEq:
    case Tok::GreaterEq:
      if (!a.is_scalar() || !b.is_scalar() || !a.is_numeric() || !b.is_numeric()) return fail();
      if (a.base != b.base) {
        if (a.base == Base::Int) coerce(e->args[0], b);
        else coerce(e->args[1], a);
      }
      return Type::scalar(Base::Bool);
    case Tok::EqEq:
    case Tok::BangEq:
      if (a.is_void() || b.is_void()) return fail();
      if (!(a == b)) {
        if (conversion_cost(a, b) == 1) coerce(e->args[0], b);
        else if (conversion_cost(b, a) == 1) coerce(e->args[1], a);
        else return fail();
      }
      return Type::scalar(Base::Bool);
    default: return arithmetic_result(op, e->args[0], e->args[1], e->loc, true);
  }
}

Type Checker::assign(ExprPtr& e) {
  const bool compound = e->op != Tok::Assign;
  lvalue_reported_ = diags_.size();
  const Type a = expr(e->args[0], compound ? Usage::ReadWrite : Usage::Write);
  const bool reported = diags_.size() != lvalue_reported_;
  const Type b = expr(e->args[1]);
  e->side_effects = true;
  if (a.is_error() || b.is_error()) return a;
  if (!e->args[0]->lvalue) {
    if (!reported) error(e->args[0]->loc, "the left side of '" + op_text(e->op) + "' is not assignable");
    return a;
  }
  if (!compound) {
    if (!coerce(e->args[1], a))
      error(e->loc, "cannot assign a value of type '" + b.name() + "' to '" + a.name() + "'");
    return a;
  }
  // x op= y means x = x op y; the result must have x's type.
  const Tok op = compound_base(e->op);
  ExprPtr lhs_view = std::make_unique<Expr>(ExprKind::Ident, e->args[0]->loc);
  lhs_view->type = a;
  const Type r = arithmetic_result(op, lhs_view, e->args[1], e->loc, true);
  if (r.is_error()) return a;
  if (!(r == a) && !(lhs_view->kind == ExprKind::Convert))
    error(e->loc, "invalid operands to '" + op_text(e->op) + "': '" + a.name() + "' and '" +
                      b.name() + "'");
  else if (lhs_view->kind == ExprKind::Convert)
    error(e->loc, "cannot apply '" + op_text(e->op) + "' to an int with a float operand");
  return a;
}

Type Checker::ternary(ExprPtr& e) {
  check_condition(e->args[0], "the condition of '?:'");
  Type a = expr(e->args[1]);
  Type b = expr(e->args[2]);
  e->is_const = e->args[0]->is_const && e->args[1]->is_const && e->args[2]->is_const;
  if (a.is_error() || b.is_error()) return Type::error();
  if (!(a == b)) {
    if (conversion_cost(a, b) == 1) coerce(e->args[1], b);
    else if (conversion_cost(b, a) == 1) coerce(e->args[2], a);
    else {
      error(e->loc, "the branches of '?:' have different types: '" + a.name() + "' and '" +
                        b.name() + "'");
      return Type::error();
    }
  }
  if (e->args[1]->type.is_void()) {
    error(e->loc, "the branches of '?:' cannot be void");
    return Type::error();
  }
  return e->args[1]->type;
}

Type Checker::member(Expr& e, Usage usage) {
  const Type base = expr(e.args[0], usage);
  if (base.is_error()) return Type::error();
  e.is_const = e.args[0]->is_const;
  if (base.is_struct()) {
    for (std::size_t i = 0; i < base.def->fields.size(); ++i) {
      if (base.def->fields[i].name == e.name) {
        e.field = static_cast<int>(i);
        e.lvalue = e.args[0]->lvalue;
        return base.def->fields[i].type;
      }
    }
    error(e.loc, "'" + base.name() + "' has no member named '" + e.name + "'");
    return Type::error();
  }
  // GLSL ES 3.00 has no scalar swizzles (f.x); desktop GLSL 4.20 added them.
  if (!base.is_basic() || base.is_matrix() || base.is_scalar()) {
    error(e.loc, "cannot select '" + e.name + "' from a value of type '" + base.name() + "'");
    return Type::error();
  }
  if (e.name.size() > 4) {
    error(e.loc, "swizzle '" + e.name + "' has more than 4 components");
    return Type::error();
  }
  int set = -1;
  bool distinct = true;
  for (char c : e.name) {
    const int i = swizzle_index(c, set);
    if (i == -2) {
      error(e.loc, "swizzle '" + e.name + "' mixes component sets (xyzw, rgba, stpq)");
      return Type::error();
    }
    if (i < 0 || i >= base.rows) {
      error(e.loc, "invalid swizzle '" + e.name + "' on '" + base.name() + "'");
      return Type::error();
    }
    const auto index = static_cast<std::uint8_t>(i);
    if (std::find(e.swizzle.begin(), e.swizzle.end(), index) != e.swizzle.end()) distinct = false;
    e.swizzle.push_back(index);
  }
  e.lvalue = e.args[0]->lvalue && distinct;
  return e.swizzle.size() == 1 ? Type::scalar(base.base)
                               : Type::vector(base.base, static_cast<int>(e.swizzle.size()));
}

Type Checker::index(Expr& e, Usage usage) {
  const Type base = expr(e.args[0], usage);
  const Type i = expr(e.args[1]);
  if (base.is_error() || i.is_error()) return Type::error();
  if (!base.is_array() && !base.is_vector() && !base.is_matrix()) {
    error(e.loc, "cannot index a value of type '" + base.name() + "'");
    return Type::error();
  }
  if (!is_scalar_of(i, Base::Int)) {
    error(e.args[1]->loc, "an index must be an int, not '" + i.name() + "'");
    return Type::error();
  }
  const int size = base.is_array() ? base.array : base.is_matrix() ? base.cols : base.rows;
  if (e.args[1]->is_const) {
    if (auto value = evaluate_constant(*e.args[1], *options_.evaluate); value && !value->empty()) {
      const auto n = static_cast<std::int32_t>((*value)[0]);
      if (n < 0 || n >= size)
        error(e.args[1]->loc, "index " + std::to_string(n) + " is out of range for '" +
                                  base.name() + "'");
    }
  }
  e.is_const = e.args[0]->is_const && e.args[1]->is_const;
  e.lvalue = e.args[0]->lvalue;
  return base.element();
}

Type Checker::call(ExprPtr& e) {
  Expr& c = *e;
  if (c.ctor_type) {
    for (auto& a : c.args) expr(a);
    TypeSpec& spec = *c.ctor_type;
    const bool unsized = spec.is_array && !spec.array_size;
    spec.is_array = spec.is_array && !unsized;
    Type t = resolve_type(spec);
    if (unsized && !t.is_error()) t = apply_array(t, true, nullptr, c.loc, static_cast<int>(c.args.size()));
    return constructor(c, t);
  }
  if (!scopes_.find(c.name)) {
    if (auto it = structs_.find(c.name); it != structs_.end()) {
      for (auto& a : c.args) expr(a);
      return constructor(c, Type{Base::Struct, 1, 1, 0, it->second});
    }
  }
  if (c.name == "spline") {
    for (auto& a : c.args) expr(a);
    return spline(c);
  }
  return user_or_builtin_call(c);
}

Type Checker::constructor(Expr& c, Type type) {
  c.call = CallKind::Constructor;
  if (type.is_error()) return Type::error();
  bool any_error = false;
  c.is_const = true;
  for (auto& a : c.args) {
    any_error |= a->type.is_error();
    c.is_const &= a->is_const;
  }
  if (any_error) return Type::error();
  const std::string name = type.name();
  if (type.is_void()) {
    error(c.loc, "cannot construct a void value");
    return Type::error();
  }
  if (type.is_array() || type.is_struct()) {
    std::vector<Type> wanted;
    if (type.is_array()) wanted.assign(static_cast<std::size_t>(type.array), type.element());
    else
      for (const Field& f : type.def->fields) wanted.push_back(f.type);
    if (c.args.size() != wanted.size()) {
      error(c.loc, "constructor of '" + name + "' expects " + std::to_string(wanted.size()) +
                       " arguments, got " + std::to_string(c.args.size()));
      return Type::error();
    }
    for (std::size_t i = 0; i < wanted.size(); ++i) {
      if (!coerce(c.args[i], wanted[i])) {
        error(c.args[i]->loc, "cannot convert argument " + std::to_string(i + 1) + " of '" +
                                  name + "' from '" + c.args[i]->type.name() + "' to '" +
                                  wanted[i].name() + "'");
        return Type::error();
      }
    }
    return type;
  }
  if (c.args.empty()) {
    error(c.loc, "constructor of '" + name + "' needs arguments");
    return Type::error();
  }
  for (auto& a : c.args) {
    if (!a->type.is_basic()) {
      error(a->loc, "cannot construct '" + name + "' from a value of type '" + a->type.name() + "'");
      return Type::error();
    }
  }
  const int needed = type.size();
  if (c.args.size() == 1) {
    const Type& a = c.args[0]->type;
    if (a.is_scalar() || type.is_scalar()) return type;  // broadcast, diagonal, or first component
    if (type.is_matrix() && a.is_matrix()) return type;
    if (type.is_vector() && a.size() >= needed) return type;
    if (type.is_matrix() && a.size() != needed) {
      error(c.loc, "not enough data for constructor '" + name + "': it needs " +
                       std::to_string(needed) + " components, got " + std::to_string(a.size()));
      return Type::error();
    }
    if (a.size() < needed) {
      error(c.loc, "not enough data for constructor '" + name + "': it needs " +
                       std::to_string(needed) + " components, got " + std::to_string(a.size()));
      return Type::error();
    }
    return type;
  }
  if (type.is_scalar()) {
    error(c.loc, "too many arguments to constructor '" + name + "'");
    return Type::error();
  }
  int total = 0;
  for (auto& a : c.args) {
    if (type.is_matrix() && a->type.is_matrix()) {
      error(a->loc, "a matrix constructor with several arguments cannot take a matrix");
      return Type::error();
    }
    if (total >= needed) {
      error(a->loc, "too many arguments to constructor '" + name + "'");
      return Type::error();
    }
    total += a->type.size();
  }
  if (total < needed) {
    error(c.loc, "not enough data for constructor '" + name + "': it needs " +
                     std::to_string(needed) + " components, got " + std::to_string(total));
    return Type::error();
  }
  if (type.is_matrix() && total > needed) {
    error(c.loc, "too many components for constructor '" + name + "'");
    return Type::error();
  }
  return type;
}

Type Checker::spline(Expr& c) {
  c.call = CallKind::Spline;
  for (auto& a : c.args)
    if (a->type.is_error()) return Type::error();
  if (c.args.size() < 5) {
    error(c.loc, "spline needs a parameter and at least 4 knots, got " +
                     std::to_string(c.args.empty() ? 0 : c.args.size() - 1) + " knots");
    return Type::error();
  }
  if (!coerce(c.args[0], Type::scalar(Base::Float))) {
    error(c.args[0]->loc, "the first argument of spline must be a float, not '" +
                              c.args[0]->type.name() + "'");
    return Type::error();
  }
  Type knot = c.args[1]->type;
  if (knot.base == Base::Int && knot.is_scalar()) knot = Type::scalar(Base::Float);
  if (!(knot == Type::scalar(Base::Float)) && !(knot == Type::vector(Base::Float, 3)) &&
      !(knot == Type::vector(Base::Float, 4))) {
    error(c.args[1]->loc, "spline knots must be float, vec3 or vec4, not '" + knot.name() + "'");
    return Type::error();
  }
  for (std::size_t i = 1; i < c.args.size(); ++i) {
    if (!coerce(c.args[i], knot)) {
      error(c.args[i]->loc, "spline knot " + std::to_string(i - 1) + " has type '" +
                                c.args[i]->type.name() + "', the first knot '" + knot.name() + "'");
      return Type::error();
    }
  }
  return knot;
}

Type Checker::user_or_builtin_call(Expr& c) {
  for (auto& a : c.args) expr(a, Usage::Defer);
  for (auto& a : c.args)
    if (a->type.is_error()) return Type::error();
  const auto& users = functions_[c.name];
  const auto& rows = builtin_overloads(c.name);
  if (users.empty() && rows.empty()) {
    if (scopes_.find(c.name)) {
      error(c.loc, "'" + c.name + "' is not a function");
    } else {
      const std::string near = nearest_builtin_name(c.name);
      error(c.loc, "'" + c.name + "' was not declared in this scope" +
                       (near.empty() ? std::string() : "; did you mean the built-in '" + near + "'?"));
    }
    return Type::error();
  }
  struct Best {
    int cost = 1 << 30;
    const FunctionInfo* user = nullptr;
    const BuiltinRow* row = nullptr;
    BuiltinShape shape;
    std::vector<Type> params;
    std::vector<bool> outs;
    Type ret;
  } best;
  std::set<std::size_t> arities;
  auto consider = [&](const std::vector<Type>& params, const std::vector<bool>& outs) -> int {
    if (params.size() != c.args.size()) return -1;
    int cost = 0;
    for (std::size_t i = 0; i < params.size(); ++i) {
      const int k = conversion_cost(c.args[i]->type, params[i]);
      if (k < 0 || (outs[i] && k > 0)) return -1;
      cost += k;
    }
    return cost;
  };
  for (const FunctionInfo* f : users) {
    arities.insert(f->params.size());
    std::vector<bool> outs;
    for (ParamDir d : f->dirs) outs.push_back(d != ParamDir::In);
    const int cost = consider(f->params, outs);
    if (cost >= 0 && cost < best.cost) best = Best{cost, f, nullptr, {}, f->params, outs, f->ret};
  }
  for (const BuiltinRow* row : rows) {
    const int count = builtin_param_count(*row);
    arities.insert(static_cast<std::size_t>(count));
    if (static_cast<std::size_t>(count) != c.args.size()) continue;
    for (const BuiltinShape& shape : builtin_shapes(*row)) {
      std::vector<Type> params;
      std::vector<bool> outs;
      for (int i = 0; i < count; ++i) {
        bool out = false;
        params.push_back(builtin_type(*row, i, shape, &out));
        outs.push_back(out);
      }
      const int cost = consider(params, outs);
      if (cost >= 0 && cost < best.cost)
        best = Best{cost, nullptr, row, shape, params, outs, builtin_type(*row, -1, shape)};
    }
  }
  if (!best.user && !best.row) {
    if (!arities.count(c.args.size())) {
      std::string expected;
      std::size_t k = 0;
      for (std::size_t n : arities) {
        if (k++) expected += k == arities.size() ? " or " : ", ";
        expected += std::to_string(n);
      }
      error(c.loc, "wrong number of arguments to '" + c.name + "': expected " + expected +
                       ", got " + std::to_string(c.args.size()));
      return Type::error();
    }
    // A shape ruled out only by the row's minimum size (snoise in 1D) gets its own message.
    for (const BuiltinRow* row : rows) {
      if (row->min_n <= 1 || builtin_param_count(*row) != static_cast<int>(c.args.size())) continue;
      if (c.args[0]->type == Type::scalar(Base::Float) ||
          c.args[0]->type == Type::scalar(Base::Int)) {
        error(c.loc, "'" + c.name + "' is not defined in 1D; its coordinate must be a vec2, vec3 or vec4");
        return Type::error();
      }
    }
    std::string candidates;
    std::set<std::string> seen;
    for (const FunctionInfo* f : users) {
      const std::string s = f->signature();
      if (seen.insert(s).second) candidates += (candidates.empty() ? "" : ", ") + s;
    }
    for (const BuiltinRow* row : rows) {
      const std::string s = builtin_generic_signature(*row);
      if (seen.insert(s).second) candidates += (candidates.empty() ? "" : ", ") + s;
    }
    error(c.loc, "no matching function for call to '" + c.name + "(" + arg_list(c) +
                     ")'; candidates are: " + candidates);
    return Type::error();
  }
  c.is_const = best.row != nullptr && best.row->foldable;
  for (std::size_t i = 0; i < c.args.size(); ++i) {
    Expr& arg = *c.args[i];
    const bool is_inout = best.user && best.user->dirs[i] == ParamDir::InOut;
    if (best.outs[i]) {
      if (!arg.lvalue) {
        const std::size_t before = diags_.size();
        apply_usage(arg, is_inout ? Usage::ReadWrite : Usage::Write);
        if (diags_.size() == before)
          error(arg.loc, "argument " + std::to_string(i + 1) + " of '" + c.name +
                             "' must be assignable (it is an 'out' parameter)");
      } else {
        apply_usage(arg, is_inout ? Usage::ReadWrite : Usage::Write);
      }
    } else {
      apply_usage(arg, Usage::Read);
      coerce(c.args[i], best.params[i]);
    }
    c.is_const &= c.args[i]->is_const && !best.outs[i];
  }
  if (best.user) {
    c.call = CallKind::User;
    c.callee = best.user;
    c.side_effects = true;
    if (current_) {
      current_->calls.push_back(const_cast<FunctionInfo*>(best.user));
      current_->call_locs.push_back(c.loc);
    }
  } else {
    c.call = CallKind::Builtin;
    c.builtin = best.row;
    c.builtin_n = best.shape.n;
    c.builtin_cols = best.shape.cols;
    c.builtin_rows = best.shape.rows;
  }
  return best.ret;
}

}  // namespace proctex::lang::detail
