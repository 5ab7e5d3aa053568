#pragma once
// Values of constant expressions (array sizes, const initialisers, uniform defaults): the
// expression is lowered into a scratch program and each of its instructions is evaluated by the
// VM's own lane functions (the evaluator compile() is given: vm::evaluate_constant), so constants
// mean exactly what the same expression computes at run time. There is no second table of what
// each operation computes.
#include <cstdint>
#include <optional>
#include <vector>

#include "proctex/ir/passes.h"
#include "proctex/lang/detail/ast.h"

namespace proctex::lang::detail {

// The bits of each scalar component of the checked expression `e`; nullopt when it is not
// constant after all (it uses an operation the folder does not evaluate).
std::optional<std::vector<std::uint32_t>> evaluate_constant(const Expr& e, const ir::ConstantEvaluator& evaluate);

}  // namespace proctex::lang::detail
