#pragma once
// The PTL compiler: source text to an unoptimised IR program (see docs/ptl.md for the language
// and ir/program.h for the IR). Constant folding, dead-code removal and uniform marking are
// separate IR passes.
#include <optional>
#include <string_view>
#include <vector>

#include "proctex/base/diagnostic.h"
#include "proctex/ir/passes.h"
#include "proctex/ir/program.h"

namespace proctex::lang {

struct CompileOptions {
  bool warnings = true;  // report warnings (unused uniforms, reads before writes)
};

struct CompileOutput {
  std::optional<ir::Program> program;   // absent when there are errors
  std::vector<Diagnostic> diagnostics;  // every error and warning of the run, in source order
};

// Never throws for a bad program and never crashes or hangs on any input. `evaluate` computes
// constant expressions (array sizes, const initialisers, uniform defaults, constant indices) one
// instruction at a time: pass vm::evaluate_constant, the function the IR's constant folder uses,
// so that a `const` means what the same expression computes at run time.
CompileOutput compile(std::string_view source, std::string_view file_name, const ir::ConstantEvaluator& evaluate,
                      const CompileOptions& options = {});

}  // namespace proctex::lang
