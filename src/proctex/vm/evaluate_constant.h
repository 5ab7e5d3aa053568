#pragma once
// For the constant folder (an IR pass): what one pure instruction computes on one lane from
// constant sources, with the very functions the executors run, so folding never changes a
// result.
#include <cstdint>
#include <span>

#include "proctex/ir/program.h"

namespace proctex::vm {

// Evaluates `instruction` (of `program`, which holds its noise sites) on source bits `src`
// (one per source operand) into `dst` (one per destination). Returns false, leaving dst
// unspecified, when it cannot: lane-crossing and control ops, operand counts that do not match
// the instruction, or a noise call whose spec is impossible (left for run time to report).
bool evaluate_constant(const ir::Program& program, const ir::Instruction& instruction,
                       std::span<const std::uint32_t> src, std::span<std::uint32_t> dst);

}  // namespace proctex::vm
