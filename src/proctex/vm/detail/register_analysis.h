#pragma once
// Facts about a program's registers that the executors rely on, derived once per Executable.
#include <cstdint>
#include <vector>

#include "proctex/ir/program.h"

namespace proctex::vm::detail {

// RegisterInfo::uniform checked against the code: a register stays uniform only if it is not a
// varying input and every instruction that writes it reads uniform registers only (and writes
// only uniform ones). So a missing or stale mark costs speed, never correctness.
std::vector<std::uint8_t> effective_uniform(const ir::Program& program);

// Registers that some path from the entry may read before any write (inputs and parameters
// count as written at the entry). label_pc[id] is the pc of label `id`.
std::vector<ir::Reg> maybe_read_unassigned(const ir::Program& program,
                                           const std::vector<std::uint32_t>& label_pc);

}  // namespace proctex::vm::detail
