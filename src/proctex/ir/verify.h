#pragma once
// Checks that a Program is well formed before anything executes it: register indices and types
// against the op table, operand counts of noise and spline, labels defined once and every
// referenced label defined, loop ids, and the input, parameter and output tables. An IR file
// written by hand (`proctex run-ir`) goes through this, so the messages are for people.
#include <vector>

#include "proctex/base/diagnostic.h"
#include "proctex/ir/program.h"

namespace proctex::ir {

std::vector<Diagnostic> verify(const Program& program);

}  // namespace proctex::ir
