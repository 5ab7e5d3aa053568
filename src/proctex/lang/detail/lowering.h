#pragma once
// Lowering of the checked tree to IR: everything scalarised, functions inlined at each call,
// divergent control flow under lane masks (see ir/program.h).
//
// Variables. Each variable is bound to one register per scalar component. Where every lane that
// can still read a variable is active (top level of main, or a variable declared in the current
// region), an assignment just rebinds the variable to the register of the new value. Inside a
// region that may be skipped (an if branch, a loop, the rhs of && with side effects) a variable
// declared outside it is written in place, `home = sel mask, new, home`; before such a region is
// entered, every outer variable it may assign is given a home of its own (see prepare_region).
//
// Masks. ctx_ is the stack of mask contexts (functions, loops, loop bodies, branches); the
// innermost one holds the currently active lanes (none: all lanes). break, continue, return and
// discard remove the active lanes from every context up to their target.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "proctex/ir/passes.h"
#include "proctex/ir/program.h"
#include "proctex/lang/detail/ast.h"
#include "proctex/lang/detail/checker.h"
#include "proctex/lang/detail/symbols.h"

namespace proctex::lang::detail {

using ir::Reg;

// More IR instructions than this (after inlining) is an error, not a hang.
inline constexpr std::size_t kMaxInstructions = std::size_t{1} << 21;
struct ProgramTooLarge {};

struct Value {
  Type type;
  std::vector<Reg> regs;
};

struct VarState {
  std::vector<Reg> regs;
  int region = 0;      // the region depth the variable belongs to
  bool owned = false;  // its registers are its own (may be written in place)
  std::string name;
  Type type;
};

// "position.x", "m.5", "weights.2": a name for component i of a variable, for IR readers.
std::string component_name(const std::string& base, const Type& type, std::size_t i);

struct MaskContext {
  enum class Kind : std::uint8_t { Function, Loop, LoopBody, Branch };
  Kind kind;
  std::optional<Reg> mask;  // none: every lane that entered
  bool owned = false;       // mask is this context's own register
  bool dead = false;        // every lane has left: skip the rest of its statements
  const FunctionInfo* function = nullptr;
};

// One component of an assignable place: a variable component, written only where `guard` holds
// (dynamic indexing).
struct Slot {
  std::uint32_t component;
  std::optional<Reg> guard;
};
struct LValue {
  const void* var = nullptr;
  Type type;
  std::vector<std::vector<Slot>> components;  // per value component, its alternatives
};

// What a region may do, from a scan of its tree.
struct Effects {
  std::vector<const void*> writes;  // variables it may assign
  bool returns = false;
  bool breaks = false;
  bool continues = false;
  bool discards = false;
};

class Lowerer {
 public:
  Lowerer(ir::Program& program, const ir::ConstantEvaluator& evaluate) : p_(program), evaluate_(evaluate) {}

  // Building blocks (lower_expr.cpp).
  Reg fresh(ir::Type type, const std::string& name = {});
  Reg constant(ir::Type type, std::uint32_t bits);
  Reg float_constant(float value) { return constant(ir::Type::Float, ir::float_bits(value)); }
  Reg int_constant(std::int32_t value) {
    return constant(ir::Type::Int, static_cast<std::uint32_t>(value));
  }
  Reg bool_constant(bool value) { return constant(ir::Type::Bool, value ? 1u : 0u); }
  Reg op(ir::Op op, ir::Type type, std::vector<Reg> src, SourceLoc loc = {});
  void emit(ir::Op op, std::vector<Reg> dst, std::vector<Reg> src, std::uint32_t imm = 0,
            SourceLoc loc = {});
  ir::Type reg_type(Reg r) const { return p_.regs[r].type; }
  Value zeros(const Type& type);
  void finish();  // puts the constant pool in front of the code

  // Expressions (lower_expr.cpp).
  Value expr(const Expr& e);
  Value convert(const Value& v, const Type& to, SourceLoc loc);
  Value arithmetic(Tok op, const Value& a, const Value& b, const Type& result, SourceLoc loc);
  Value binary(const Expr& e);
  Value logical(const Expr& e);
  Value ternary(const Expr& e);
  Value assign(const Expr& e);
  Value incdec(const Expr& e);
  Value constructor(const Expr& e);
  Value index(const Expr& e);
  std::optional<std::int32_t> constant_index(const Expr& e, const Value& v);
  LValue lvalue(const Expr& e);
  Value read(const LValue& place);
  void write(const LValue& place, Value value, SourceLoc loc);
  void write_component(VarState& var, std::uint32_t component, Reg value,
                       std::optional<Reg> guard, SourceLoc loc);
  Reg reduce(ir::Op op, const std::vector<Reg>& regs, SourceLoc loc);

  // Calls (lower_call.cpp).
  Value call(const Expr& e);
  Value inline_call(const Expr& e);
  Value builtin(const Expr& e);
  Value texture(const Expr& e);  // a texture lookup: one `texture` instruction
  Value noise(const Expr& e, std::vector<Value>& args);
  Value spline(const Expr& e);

  // Statements and control flow (lower_stmt.cpp).
  void statement(const Stmt& s);
  void block(const std::vector<std::unique_ptr<Stmt>>& stmts);
  void declare(const VarSymbol& symbol, const Expr* init);
  void lower_if(const Stmt& s);
  void lower_loop(const Stmt& s);
  void exit_lanes(StmtKind kind, SourceLoc loc);
  void home(VarState& var, SourceLoc loc);
  void own_mask(MaskContext& ctx);
  void prepare_region(const Effects& effects, SourceLoc loc);
  void push_context(MaskContext::Kind kind, std::optional<Reg> mask, bool owned,
                    const FunctionInfo* function = nullptr);
  void pop_context();
  std::optional<Reg> mask() const { return ctx_.empty() ? std::nullopt : ctx_.back().mask; }
  bool dead() const { return !ctx_.empty() && ctx_.back().dead; }
  Reg active_mask(SourceLoc loc);  // the current mask as a register (true where none)

  ir::Program& p_;
  const ir::ConstantEvaluator& evaluate_;  // constant index expressions
  std::unordered_map<const void*, VarState> vars_;
  std::unordered_map<const VarSymbol*, std::uint32_t> texture_slots_;  // sampler uniforms
  std::vector<MaskContext> ctx_;
  int region_ = 0;
  std::optional<Reg> discard_;
  std::vector<ir::Instruction> pool_;
  std::unordered_map<std::uint64_t, Reg> pool_index_;
  std::vector<std::vector<const VarSymbol*>> scopes_;  // locals per open block, to unbind
};

// Scans (prescan.cpp).
void scan_statement(const Stmt& s, Effects& effects, int loop_depth);
void scan_expression(const Expr& e, Effects& effects);
const VarSymbol* root_variable(const Expr& e);

// The whole program (lower_program.cpp). Throws ProgramTooLarge.
ir::Program lower_program(const CheckedProgram& checked, std::string_view source_name,
                          const ir::ConstantEvaluator& evaluate);

}  // namespace proctex::lang::detail
