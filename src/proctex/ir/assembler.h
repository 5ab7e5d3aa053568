#pragma once
// Reads the IR's text form (printer.h) back into a Program, so that IR can be written, kept and
// run without the PTL front end (`proctex run-ir FILE.ir`). Errors name the line and column.
#include <optional>
#include <string_view>
#include <vector>

#include "proctex/base/diagnostic.h"
#include "proctex/ir/program.h"

namespace proctex::ir {

struct AssembleOutput {
  std::optional<Program> program;  // absent when there are errors
  std::vector<Diagnostic> diagnostics;
};

AssembleOutput assemble(std::string_view text);

}  // namespace proctex::ir
