#pragma once
// Structured control flow from the IR's labels and branches. GLSL has no goto, so the emitter
// needs the IR's jumps as `if`, `for (;;)` and `break`. The front end makes only nested shapes
// (lang/detail/lower_stmt.cpp):
//   if:    br_none m, L ... label L                       ->  if (m) { ... }
//   loop:  label T ... br_none m, E ... jmp T; label E    ->  for (;;) { ... if (!m) break; ... }
// and the optimiser may leave a forward `jmp L` over code that never runs (a branch on a
// constant mask). Anything else is an internal error, reported rather than emitted wrong.
#include <cstddef>
#include <vector>

#include "proctex/ir/program.h"

namespace proctex::glsl::detail {

enum class Step {
  Plain,        // not control flow: emit the instruction
  Nothing,      // a label or jump with no text of its own
  OpenLoop,     // label T, the top of a loop
  CloseLoop,    // jmp T, the loop's back edge
  BreakUnless,  // br_none m, E to the innermost loop's exit: if (!m) break;
  BreakIf,      // br_any m, E to the innermost loop's exit: if (m) break;
  OpenIf,       // br_none m, L forward within the enclosing construct: if (m) {
  CloseIf,      // label L that ends an OpenIf
  Dead,         // code after a forward jmp, up to its label: never runs
};

// One step per instruction of `program.code`. Throws GlslError for a shape it cannot structure.
std::vector<Step> structure(const ir::Program& program);

}  // namespace proctex::glsl::detail
