#pragma once
// Facts about a program's registers that the executors rely on, derived once per Executable.
#include <cstdint>
#include <vector>

#include "proctex/ir/program.h"

namespace proctex::vm::detail {

// RegisterInfo::uniform checked against the code: a register stays uniform only if it is not a
// varying input or a surface field and every instruction that writes it reads uniform registers
// only (and writes only uniform ones). So a missing or stale mark costs speed, never correctness.
std::vector<std::uint8_t> effective_uniform(const ir::Program& program);

// Registers that some path from the entry may read before any write (inputs, fields and
// parameters count as written at the entry). label_pc[id] is the pc of label `id`.
std::vector<ir::Reg> maybe_read_unassigned(const ir::Program& program,
                                           const std::vector<std::uint32_t>& label_pc);

// A plane index for every register with needs_plane[r] (kNoPlane elsewhere), registers that
// are never live at the same time sharing one, so that the planes stay in the L1 cache.
// `loaded` registers are written before the first instruction (inputs, fields, parameters,
// zeroed ones). Two registers of one instruction never share (a destination never overlaps another
// register's source). Returns the number of planes in *plane_count.
std::vector<std::uint32_t> assign_planes(const ir::Program& program,
                                         const std::vector<std::uint32_t>& label_pc,
                                         const std::vector<std::uint8_t>& needs_plane,
                                         const std::vector<ir::Reg>& loaded,
                                         std::uint32_t* plane_count);

}  // namespace proctex::vm::detail
