#pragma once
// The IR's optimisation passes, one file and one function each, and the pipeline that runs them
// in order (optimize). Each pass keeps the program's meaning on every active lane.
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "proctex/base/diagnostic.h"
#include "proctex/ir/program.h"

namespace proctex::ir {

// Evaluates one pure instruction on constant source bits; false when it cannot. The VM supplies
// it (vm::evaluate_constant), so folding computes exactly what execution would.
using ConstantEvaluator = std::function<bool(const Program&, const Instruction&,
                                             std::span<const std::uint32_t> src,
                                             std::span<std::uint32_t> dst)>;

// Replaces pure instructions whose sources are all known constants by `const` instructions, and
// branches on constant masks by a jump or nothing. A register is a known constant when it is
// written exactly once, by a constant or a folded instruction. Returns how many it rewrote.
int fold_constants(Program& program, const ConstantEvaluator& evaluate);

// Removes code after an unconditional jump up to the next label that something jumps to, jumps
// to the label right after them, labels nothing jumps to, and pure instructions whose results
// nothing reads (outputs and the discard register count as read). Returns how many it removed.
int remove_dead_code(Program& program);

// Sets RegisterInfo::uniform: a register is uniform when every instruction that writes it reads
// only uniform registers (parameters, constants, uniform inputs such as time). Varying inputs,
// surface fields, and everything computed from them, are varying.
void mark_uniform(Program& program);

// After mark_uniform: the configuration operands of noise calls (seed, octaves, lacunarity, ...,
// periods) must be uniform; one error per offending call, at its source position.
std::vector<Diagnostic> check_uniform_operands(const Program& program);

struct OptimizeOptions {
  bool fold = true;
  bool remove_dead = true;
  // When set, receives the program's text after each step, with the step's name.
  std::function<void(const std::string& step, const Program&)> dump;
};

// fold_constants and remove_dead_code until nothing changes, then mark_uniform and
// check_uniform_operands. Returns the diagnostics of the last.
std::vector<Diagnostic> optimize(Program& program, const ConstantEvaluator& evaluate,
                                 const OptimizeOptions& options = {});

}  // namespace proctex::ir
