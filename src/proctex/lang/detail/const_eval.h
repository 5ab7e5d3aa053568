#pragma once
// Values of constant expressions (array sizes, const initialisers, uniform defaults): the
// expression is lowered into a scratch program and that straight-line code is interpreted, so
// constants mean exactly what the same expression computes at run time.
#include <cstdint>
#include <optional>
#include <vector>

#include "proctex/lang/detail/ast.h"

namespace proctex::lang::detail {

// The bits of each scalar component of the checked expression `e`; nullopt when it is not
// constant after all (it uses an operation the folder does not evaluate).
std::optional<std::vector<std::uint32_t>> evaluate_constant(const Expr& e);

}  // namespace proctex::lang::detail
