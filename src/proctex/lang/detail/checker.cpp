#include <algorithm>
#include <functional>

#include "proctex/lang/detail/checker_impl.h"
#include "proctex/lang/detail/const_eval.h"

namespace proctex::lang::detail {

namespace {

Type keyword_type(Tok kind) {
  switch (kind) {
    case Tok::KwVoid: return Type::void_type();
    case Tok::KwBool: return Type::scalar(Base::Bool);
    case Tok::KwInt: return Type::scalar(Base::Int);
    case Tok::KwFloat: return Type::scalar(Base::Float);
    case Tok::KwVec2: return Type::vector(Base::Float, 2);
    case Tok::KwVec3: return Type::vector(Base::Float, 3);
    case Tok::KwVec4: return Type::vector(Base::Float, 4);
    case Tok::KwIvec2: return Type::vector(Base::Int, 2);
    case Tok::KwIvec3: return Type::vector(Base::Int, 3);
    case Tok::KwIvec4: return Type::vector(Base::Int, 4);
    case Tok::KwBvec2: return Type::vector(Base::Bool, 2);
    case Tok::KwBvec3: return Type::vector(Base::Bool, 3);
    case Tok::KwBvec4: return Type::vector(Base::Bool, 4);
    case Tok::KwMat2:
    case Tok::KwMat2x2: return Type::matrix(2, 2);
    case Tok::KwMat3:
    case Tok::KwMat3x3: return Type::matrix(3, 3);
    case Tok::KwMat4:
    case Tok::KwMat4x4: return Type::matrix(4, 4);
    case Tok::KwSampler2D: return Type::scalar(Base::Sampler2D);
    case Tok::KwMat2x3: return Type::matrix(2, 3);
    case Tok::KwMat2x4: return Type::matrix(2, 4);
    case Tok::KwMat3x2: return Type::matrix(3, 2);
    case Tok::KwMat3x4: return Type::matrix(3, 4);
    case Tok::KwMat4x2: return Type::matrix(4, 2);
    case Tok::KwMat4x3: return Type::matrix(4, 3);
    default: return Type::error();
  }
}

std::string known_input_list() {
  std::string list;
  for (const ir::InputInfo& input : ir::known_inputs())
    if (!input.name.starts_with("gl_")) list += std::string(input.name) + ", ";  // gl_FragCoord is predeclared
  return list + "MCposition";
}

}  // namespace

std::string FunctionInfo::signature() const {
  std::string text = ret.name() + " " + name + "(";
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (i) text += ", ";
    if (dirs[i] == ParamDir::Out) text += "out ";
    if (dirs[i] == ParamDir::InOut) text += "inout ";
    text += params[i].name();
  }
  return text + ")";
}

void Checker::error(SourceLoc loc, std::string message) {
  diags_.push_back(Diagnostic{Severity::Error, loc, std::move(message)});
}

void Checker::warning(SourceLoc loc, std::string message) {
  if (options_.warnings) diags_.push_back(Diagnostic{Severity::Warning, loc, std::move(message)});
}

int Checker::array_size(Expr& size) {
  ExprPtr holder(&size);
  const Type t = expr(holder);
  holder.release();
  if (t.is_error()) return 0;
  if (!(t == Type::scalar(Base::Int)) || !size.is_const) {
    error(size.loc, "array size must be a constant integer expression");
    return 0;
  }
  const auto value = evaluate_constant(size, *options_.evaluate);
  if (!value || value->empty()) {
    error(size.loc, "array size must be a constant integer expression");
    return 0;
  }
  const auto n = static_cast<std::int32_t>((*value)[0]);
  if (n <= 0) {
    error(size.loc, "array size must be greater than zero");
    return 0;
  }
  return n;
}

Type Checker::apply_array(Type base, bool is_array, Expr* size, SourceLoc loc, int inferred) {
  if (!is_array || base.is_error()) return base;
  if (base.is_array()) {
    error(loc, "arrays of arrays are not supported");
    return Type::error();
  }
  if (base.is_void()) {
    error(loc, "arrays of void are not allowed");
    return Type::error();
  }
  int n = inferred;
  if (size) n = array_size(*size);
  if (n <= 0) {
    if (!size) error(loc, "an array declared with [] needs an initializer");
    return Type::error();
  }
  base.array = n;
  if (static_cast<long long>(base.components()) > kMaxComponents) {
    error(loc, "the array is too large (more than " + std::to_string(kMaxComponents) +
                   " components)");
    return Type::error();
  }
  return base;
}

Type Checker::resolve_type(TypeSpec& spec) {
  Type t;
  if (spec.inline_struct) {
    const StructInfo* info = declare_struct(*spec.inline_struct);
    t = info ? Type{Base::Struct, 1, 1, 0, info} : Type::error();
  } else if (spec.keyword == Tok::Identifier) {
    auto it = structs_.find(spec.name);
    if (it == structs_.end()) {
      error(spec.loc, "unknown type '" + spec.name + "'");
      return Type::error();
    }
    t = Type{Base::Struct, 1, 1, 0, it->second};
  } else {
    t = keyword_type(spec.keyword);
  }
  t = apply_array(t, spec.is_array && spec.array_size, spec.array_size.get(), spec.loc, 0);
  spec.resolved = t;
  return t;
}

const StructInfo* Checker::declare_struct(StructDecl& decl) {
  if (decl.info) return decl.info;
  if (structs_.count(decl.name) && !scopes_.is_global()) {
    // A local struct may shadow; keep it simple: same table.
  } else if (structs_.count(decl.name)) {
    error(decl.loc, "redefinition of struct '" + decl.name + "'");
    return structs_[decl.name];
  }
  StructInfo& info = out_.structs.emplace_back();
  info.name = decl.name;
  info.loc = decl.loc;
  for (auto& member : decl.members) {
    Type base = resolve_type(member->type);
    for (Declarator& d : member->vars) {
      Type t = apply_array(base, d.is_array, d.array_size.get(), d.loc, 0);
      if (d.is_array && !d.array_size) error(d.loc, "struct member arrays need a size");
      if (t.is_void()) error(d.loc, "struct member '" + d.name + "' cannot be void");
      if (t.base == Base::Sampler2D) error(d.loc, "struct member '" + d.name + "' cannot be a sampler2D");
      for (const Field& f : info.fields)
        if (f.name == d.name) error(d.loc, "duplicate struct member '" + d.name + "'");
      info.fields.push_back(Field{d.name, t, info.components});
      info.components += t.components();
    }
  }
  if (info.fields.empty()) error(decl.loc, "struct '" + decl.name + "' has no members");
  if (info.components > kMaxComponents) {
    error(decl.loc, "struct '" + decl.name + "' is too large");
    info.fields.clear();
    info.components = 0;
  }
  decl.info = &info;
  structs_[decl.name] = &info;
  return &info;
}

VarSymbol* Checker::declare_variable(VarDecl& decl, Declarator& d, Storage storage, bool global) {
  const int inferred = d.init && d.is_array && !d.array_size && d.init->kind == ExprKind::Call &&
                               d.init->ctor_type
                           ? static_cast<int>(d.init->args.size())
                           : 0;
  Type t = apply_array(decl.type.resolved, d.is_array, d.array_size.get(), d.loc, inferred);
  if (t.is_void()) {
    error(d.loc, "variable '" + d.name + "' declared void");
    t = Type::error();
  }
  if (t.base == Base::Sampler2D && (storage != Storage::Uniform || !global || t.is_array() || d.init)) {
    error(d.loc, "'" + d.name + "': a sampler2D is declared only as `uniform sampler2D " + d.name +
                     ";` (at global scope, one image, no value: --set " + d.name + "=IMAGE binds it)");
    t = Type::error();
  }
  if (VarSymbol* previous = scopes_.find_local(d.name)) {
    error(d.loc, "redefinition of '" + d.name + "'");
    (void)previous;
  }
  VarSymbol& symbol = out_.symbols.emplace_back();
  symbol.name = d.name;
  symbol.type = t;
  symbol.storage = storage;
  symbol.loc = d.loc;
  symbol.global = global;
  symbol.decl = &decl;
  symbol.declarator = &d;
  symbol.initialised = global || d.init != nullptr;
  d.symbol = &symbol;
  return &symbol;
}

void Checker::check_initializer(VarSymbol& symbol, Declarator& d) {
  if (!d.init) {
    if (symbol.storage == Storage::Const) error(d.loc, "const variable '" + d.name + "' needs an initializer");
    return;
  }
  const Type t = expr(d.init);
  if (t.is_error() || symbol.type.is_error()) return;
  if (!coerce(d.init, symbol.type)) {
    error(d.init->loc, "cannot initialize '" + d.name + "' of type '" + symbol.type.name() +
                           "' with a value of type '" + t.name() + "'");
    return;
  }
  if (symbol.storage == Storage::Const || symbol.storage == Storage::Uniform) {
    if (!d.init->is_const) {
      error(d.init->loc, std::string(symbol.storage == Storage::Const ? "the initializer of const '"
                                                                      : "the default of uniform '") +
                             d.name + "' must be a constant expression");
      return;
    }
    auto value = evaluate_constant(*d.init, *options_.evaluate);
    if (!value) {
      error(d.init->loc, "cannot evaluate the initializer of '" + d.name + "' at compile time");
      return;
    }
    symbol.const_value = std::move(value);
  }
}

void Checker::global_declaration(VarDecl& decl) {
  resolve_type(decl.type);
  for (Declarator& d : decl.vars) {
    VarSymbol* symbol = declare_variable(decl, d, decl.storage, true);
    if (decl.storage == Storage::Input) {
      const ir::InputInfo* input = ir::find_input(d.name);
      if (d.init) error(d.init->loc, "input '" + d.name + "' cannot have an initializer");
      if (d.name == "MCposition") {
        if (!(symbol->type == Type::vector(Base::Float, 2)) &&
            !(symbol->type == Type::vector(Base::Float, 3)) && !symbol->type.is_error())
          error(d.loc, "input 'MCposition' must be declared as vec2 or vec3, not " +
                           symbol->type.name());
      } else if (!input) {
        surface_field(*symbol, d);
      } else {
        const Type expected = Type::vector(Base::Float, input->components);
        if (!(symbol->type == expected) && !symbol->type.is_error())
          error(d.loc, "input '" + d.name + "' must be declared as " + expected.name() + ", not " +
                           symbol->type.name());
      }
    } else if (decl.storage == Storage::Output) {
      if (d.name == "Nout" && !(symbol->type == Type::vector(Base::Float, 3)))
        error(d.loc, "output 'Nout' (the bumped normal) must be a vec3");
      if (d.name == "Oout" && !(symbol->type == Type::scalar(Base::Float)))
        error(d.loc, "output 'Oout' (the opacity) must be a float");
      check_initializer(*symbol, d);
    } else {
      check_initializer(*symbol, d);
    }
    scopes_.add(symbol);
    out_.globals.push_back(symbol);
    out_.global_decls.push_back(&decl);
  }
}

// An input that is not built in is a surface field, which the caller supplies by name: a float
// (a chemical's concentration, a weight) or a float vector (a colour, a direction), whose
// components every consumer stores and interpolates alike. Anything else is most likely a
// misspelled built-in, hence the list.
void Checker::surface_field(VarSymbol& symbol, const Declarator& d) {
  if (symbol.type.is_error()) return;
  const bool floats = symbol.type.base == Base::Float && (symbol.type.is_scalar() || symbol.type.is_vector());
  if (!floats) {
    error(d.loc, "unknown input '" + d.name + "' of type " + symbol.type.name() +
                     ": a surface field input must be a float, vec2, vec3 or vec4; the built-in inputs are " +
                     known_input_list());
    return;
  }
  if (d.name.starts_with("gl_")) {
    error(d.loc, "'" + d.name + "' cannot name a surface field: names starting with 'gl_' are reserved");
    return;
  }
  if (functions_.count(d.name)) {
    error(d.loc, "surface field '" + d.name + "' has the name of a function");
    return;
  }
  if (structs_.count(d.name)) {
    error(d.loc, "surface field '" + d.name + "' has the name of a struct");
    return;
  }
  symbol.field = true;
}

void Checker::local_declaration(VarDecl& decl) {
  resolve_type(decl.type);
  for (Declarator& d : decl.vars) {
    VarSymbol* symbol = declare_variable(decl, d, decl.storage, false);
    // The initializer is checked before the name is visible (GLSL: `float x = x;` reads the
    // outer x).
    check_initializer(*symbol, d);
    scopes_.add(symbol);
  }
}

void Checker::function(FunctionDecl& fn) {
  Type ret = resolve_type(fn.ret);
  if (ret.base == Base::Sampler2D) {
    error(fn.loc, "function '" + fn.name + "' cannot return a sampler2D");
    ret = Type::error();
  }
  std::vector<Type> params;
  std::vector<ParamDir> dirs;
  for (Param& p : fn.params) {
    Type t = resolve_type(p.type);
    if (t.base == Base::Sampler2D) {
      error(p.loc, "parameter '" + p.name + "': PTL does not pass samplers to functions; use the uniform directly");
      t = Type::error();
    }
    if (t.is_void()) {
      error(p.loc, "parameter '" + p.name + "' cannot be void");
      t = Type::error();
    }
    params.push_back(t);
    dirs.push_back(p.dir);
  }
  if (fn.name == "main") {
    if (!ret.is_void() || !params.empty())
      error(fn.loc, "'main' must be declared as 'void main()'");
  }
  if (scopes_.find(fn.name) || structs_.count(fn.name))
    error(fn.loc, "'" + fn.name + "' is already declared as a variable or type");
  FunctionInfo* info = nullptr;
  for (FunctionInfo* existing : functions_[fn.name]) {
    if (existing->params == params) {
      info = existing;
      break;
    }
  }
  if (info) {
    if (!(info->ret == ret))
      error(fn.loc, "conflicting return type for '" + fn.name + "': was " + info->ret.name());
    if (info->dirs != dirs) error(fn.loc, "conflicting parameter qualifiers for '" + fn.name + "'");
    if (fn.body && info->definition) {
      error(fn.loc, "redefinition of '" + info->signature() + "'");
      info = nullptr;  // check the body anyway, against a throwaway info
    }
  }
  if (!info) {
    info = &out_.functions.emplace_back();
    info->name = fn.name;
    info->ret = ret;
    info->params = params;
    info->dirs = dirs;
    info->loc = fn.loc;
    info->first_declaration = &fn;
    functions_[fn.name].push_back(info);
  }
  fn.info = info;
  if (!fn.body) return;
  info->definition = &fn;
  if (fn.name == "main" && ret.is_void() && params.empty()) out_.main = info;
  current_ = info;
  scopes_.push();
  for (std::size_t i = 0; i < fn.params.size(); ++i) {
    Param& p = fn.params[i];
    if (p.name.empty()) continue;
    if (scopes_.find_local(p.name)) error(p.loc, "redefinition of parameter '" + p.name + "'");
    VarSymbol& symbol = out_.symbols.emplace_back();
    symbol.name = p.name;
    symbol.type = params[i];
    symbol.storage = p.is_const ? Storage::Const : Storage::Param;
    symbol.dir = p.dir;
    symbol.loc = p.loc;
    symbol.initialised = p.dir != ParamDir::Out;
    if (p.is_const && p.dir != ParamDir::In) error(p.loc, "'const' parameters must be 'in'");
    p.symbol = &symbol;
    scopes_.add(&symbol);
  }
  statement(*fn.body);
  scopes_.pop();
  current_ = nullptr;
}

void Checker::check_condition(ExprPtr& cond, const char* what) {
  const Type t = expr(cond);
  if (!t.is_error() && !(t == Type::scalar(Base::Bool)))
    error(cond->loc, std::string(what) + " must be a bool, not " + t.name());
}

void Checker::statement(Stmt& stmt) {
  switch (stmt.kind) {
    case StmtKind::Block:
      if (stmt.new_scope) scopes_.push();
      for (auto& s : stmt.stmts) statement(*s);
      if (stmt.new_scope) scopes_.pop();
      break;
    case StmtKind::Expr: expr(stmt.expr); break;
    case StmtKind::Decl: local_declaration(*stmt.decl); break;
    case StmtKind::Struct: declare_struct(*stmt.struct_decl); break;
    case StmtKind::If:
      check_condition(stmt.expr, "the condition of 'if'");
      scopes_.push();
      statement(*stmt.body);
      scopes_.pop();
      if (stmt.else_body) {
        scopes_.push();
        statement(*stmt.else_body);
        scopes_.pop();
      }
      break;
    case StmtKind::For:
      scopes_.push();
      statement(*stmt.init);
      if (stmt.expr) check_condition(stmt.expr, "the condition of 'for'");
      if (stmt.step) expr(stmt.step);
      ++loop_depth_;
      scopes_.push();
      statement(*stmt.body);
      scopes_.pop();
      --loop_depth_;
      scopes_.pop();
      break;
    case StmtKind::While:
      check_condition(stmt.expr, "the condition of 'while'");
      ++loop_depth_;
      scopes_.push();
      statement(*stmt.body);
      scopes_.pop();
      --loop_depth_;
      break;
    case StmtKind::DoWhile:
      ++loop_depth_;
      scopes_.push();
      statement(*stmt.body);
      scopes_.pop();
      --loop_depth_;
      check_condition(stmt.expr, "the condition of 'do ... while'");
      break;
    case StmtKind::Break:
    case StmtKind::Continue:
      if (loop_depth_ == 0)
        error(stmt.loc, std::string("'") + (stmt.kind == StmtKind::Break ? "break" : "continue") +
                            "' outside of a loop");
      break;
    case StmtKind::Return: {
      if (!current_) break;
      const Type ret = current_->ret;
      if (!stmt.expr) {
        if (!ret.is_void() && !ret.is_error())
          error(stmt.loc, "'return' without a value in a function returning " + ret.name());
        break;
      }
      const Type t = expr(stmt.expr);
      if (t.is_error() || ret.is_error()) break;
      if (ret.is_void()) {
        error(stmt.expr->loc, "'return' with a value in a function returning void");
      } else if (!coerce(stmt.expr, ret)) {
        error(stmt.expr->loc, "cannot return a value of type '" + t.name() +
                                  "' from a function returning '" + ret.name() + "'");
      }
      break;
    }
    case StmtKind::Discard:
      if (current_) current_->may_discard = true;
      break;
    case StmtKind::Empty: break;
  }
}

void Checker::check_recursion() {
  // Depth-first search with colours; a grey callee closes a cycle.
  std::unordered_map<const FunctionInfo*, int> colour;
  std::vector<const FunctionInfo*> path;
  std::function<void(const FunctionInfo*)> visit = [&](const FunctionInfo* f) {
    colour[f] = 1;
    path.push_back(f);
    for (const FunctionInfo* callee : f->calls) {
      if (colour[callee] == 1) {
        auto start = std::find(path.begin(), path.end(), callee);
        std::string cycle;
        for (auto it = start; it != path.end(); ++it) cycle += "'" + (*it)->name + "' -> ";
        cycle += "'" + callee->name + "'";
        error(callee->loc, "recursion is not allowed: " + cycle);
      } else if (colour[callee] == 0) {
        if (path.size() > 64) {
          error(callee->loc, "function calls nest too deeply (more than 64 levels)");
          continue;
        }
        visit(callee);
      }
    }
    path.pop_back();
    colour[f] = 2;
  };
  for (FunctionInfo& f : out_.functions)
    if (colour[&f] == 0) visit(&f);
}

void Checker::propagate_effects() {
  // Callees' global writes and discards belong to their callers too (the graph is acyclic
  // once check_recursion passed; iterate to a fixed point, bounded by the function count).
  for (std::size_t round = 0; round <= out_.functions.size(); ++round) {
    bool changed = false;
    for (FunctionInfo& f : out_.functions) {
      for (const FunctionInfo* callee : f.calls) {
        if (callee->may_discard && !f.may_discard) {
          f.may_discard = true;
          changed = true;
        }
        for (const VarSymbol* g : callee->writes_globals)
          changed |= f.writes_globals.insert(g).second;
      }
    }
    if (!changed) break;
  }
}

namespace {

std::size_t count_nodes(const Expr& e) {
  std::size_t n = 1;
  for (const auto& a : e.args) n += count_nodes(*a);
  return n;
}

std::size_t count_nodes(const Stmt& s) {
  std::size_t n = 1;
  if (s.expr) n += count_nodes(*s.expr);
  if (s.step) n += count_nodes(*s.step);
  if (s.init) n += count_nodes(*s.init);
  if (s.body) n += count_nodes(*s.body);
  if (s.else_body) n += count_nodes(*s.else_body);
  for (const auto& child : s.stmts) n += count_nodes(*child);
  if (s.decl)
    for (const Declarator& d : s.decl->vars)
      if (d.init) n += count_nodes(*d.init);
  return n;
}

}  // namespace

// Functions are inlined at every call, so a program whose call tree multiplies out to far too
// much code is rejected here, before lowering would spend its time finding out.
void Checker::check_inlined_size() {
  constexpr std::size_t kLimit = std::size_t{1} << 20;
  std::unordered_map<const FunctionInfo*, std::size_t> size;
  std::function<std::size_t(const FunctionInfo*)> measure = [&](const FunctionInfo* f) {
    if (auto it = size.find(f); it != size.end()) return it->second;
    size[f] = kLimit;  // guards against cycles (already reported)
    std::size_t n = f->definition && f->definition->body ? count_nodes(*f->definition->body) : 1;
    for (const FunctionInfo* callee : f->calls) n = std::min(kLimit, n + measure(callee));
    size[f] = n;
    return n;
  };
  if (measure(out_.main) >= kLimit)
    error(out_.main->loc, "the program is too large after inlining its functions");
}

void Checker::check_inputs_outputs() {
  VarSymbol* color = nullptr;
  if (out_.frag_color->used || out_.frag_color->written) color = out_.frag_color;
  for (VarSymbol* g : out_.globals) {
    if (g->storage == Storage::Uniform && !g->used)
      warning(g->loc, "uniform '" + g->name + "' is never used");
    if (g->storage != Storage::Output) continue;
    if (g->name == "Nout") {
      g->role = ir::OutputRole::Normal;
    } else if (g->name == "Oout") {
      g->role = ir::OutputRole::Opacity;
    } else if (!color && (g->type == Type::vector(Base::Float, 3) ||
                          g->type == Type::vector(Base::Float, 4))) {
      color = g;
    } else {
      g->role = ir::OutputRole::Other;
    }
  }
  if (color) color->role = ir::OutputRole::Color;
  // After other errors the write may be in a statement that did not parse: say nothing then.
  if ((!color || !color->written) && !has_errors(diags_)) {
    const SourceLoc loc = out_.main ? out_.main->loc : SourceLoc{1, 1};
    error(loc, "the program writes no colour output (gl_FragColor or an 'out vec3'/'out vec4')");
  }
}

void Checker::run(TranslationUnit& unit) {
  scopes_.push();
  // GLSL's predeclared vec4s: the colour output and the window position input.
  auto predeclare = [&](const char* name, Storage storage) {
    VarSymbol& symbol = out_.symbols.emplace_back();
    symbol.name = name;
    symbol.type = Type::vector(Base::Float, 4);
    symbol.storage = storage;
    symbol.global = true;
    symbol.initialised = true;
    scopes_.add(&symbol);
    return &symbol;
  };
  out_.frag_color = predeclare("gl_FragColor", Storage::Output);
  out_.frag_color->role = ir::OutputRole::Color;
  out_.frag_coord = predeclare("gl_FragCoord", Storage::Input);
  for (TopLevel& item : unit.items) {
    if (item.struct_decl) declare_struct(*item.struct_decl);
    if (item.var) global_declaration(*item.var);
    if (item.function) function(*item.function);
  }
  for (FunctionInfo& f : out_.functions) {
    for (std::size_t i = 0; i < f.calls.size(); ++i)
      if (!f.calls[i]->definition)
        error(f.call_locs[i], "function '" + f.calls[i]->signature() + "' is declared but never defined");
  }
  if (!out_.main) {
    error(SourceLoc{1, 1}, "the program has no 'void main()' function");
  } else {
    const std::size_t before = diags_.size();
    check_recursion();
    propagate_effects();
    if (diags_.size() == before) check_inlined_size();
  }
  check_inputs_outputs();
}

void check(TranslationUnit& unit, CheckedProgram& out, std::vector<Diagnostic>& diagnostics,
           const CheckOptions& options) {
  Checker(out, diagnostics, options).run(unit);
}

}  // namespace proctex::lang::detail
