#pragma once
// Symbols the checker resolves names to, and the scopes it looks them up in.
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "proctex/base/source_loc.h"
#include "proctex/ir/program.h"
#include "proctex/lang/detail/ast.h"
#include "proctex/lang/detail/types.h"

namespace proctex::lang::detail {

struct VarSymbol {
  std::string name;
  Type type;
  Storage storage = Storage::Local;
  ParamDir dir = ParamDir::In;  // Param only
  SourceLoc loc;
  bool global = false;
  bool used = false;         // read somewhere (for the unused-uniform warning)
  bool written = false;      // assigned somewhere
  bool initialised = false;  // locals: has an initializer or was written before (textually)
  bool warned_uninitialised = false;
  std::optional<std::vector<std::uint32_t>> const_value;  // folded value of a const
  const VarDecl* decl = nullptr;
  const Declarator* declarator = nullptr;
  ir::OutputRole role = ir::OutputRole::Other;  // Output only
  bool field = false;  // Input only: a surface field (a float input that is not built in)
};

struct FunctionInfo {
  std::string name;
  Type ret;
  std::vector<Type> params;
  std::vector<ParamDir> dirs;
  SourceLoc loc;
  FunctionDecl* definition = nullptr;
  FunctionDecl* first_declaration = nullptr;
  // Computed by the checker over the call graph (transitively through callees).
  std::vector<FunctionInfo*> calls;
  std::vector<SourceLoc> call_locs;
  std::set<const VarSymbol*> writes_globals;
  bool may_discard = false;

  std::string signature() const;  // "vec3 f(vec3, out float)"
};

// Nested scopes of variables; functions and structs live in the global tables of the checker.
class Scopes {
 public:
  void push() { frames_.emplace_back(); }
  void pop() { frames_.pop_back(); }
  bool is_global() const { return frames_.size() == 1; }
  // The symbol declared for `name` in the innermost scope, if any.
  VarSymbol* find_local(const std::string& name) const {
    const auto& frame = frames_.back();
    auto it = frame.find(name);
    return it == frame.end() ? nullptr : it->second;
  }
  VarSymbol* find(const std::string& name) const {
    for (auto it = frames_.rbegin(); it != frames_.rend(); ++it)
      if (auto found = it->find(name); found != it->end()) return found->second;
    return nullptr;
  }
  void add(VarSymbol* symbol) { frames_.back()[symbol->name] = symbol; }

 private:
  std::vector<std::unordered_map<std::string, VarSymbol*>> frames_;
};

}  // namespace proctex::lang::detail
