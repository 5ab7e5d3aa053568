#pragma once
// The batched executor's per-op loops: each applies its op's lane function (scalar_ops.h) to
// lanes [0, n) of register planes, in a plain loop that the compiler vectorises. A destination
// may be one of the sources (elementwise, so that is safe); planes never partly overlap.
#include <cstddef>
#include <cstdint>

#include "proctex/base/cpu.h"
#include "proctex/ir/ops.h"

namespace proctex::vm::detail {

using BatchKernel = void (*)(std::uint32_t* dst, const std::uint32_t* const* src, std::size_t n);

// The loop for a lane op (scalar_ops.h PROCTEX_VM_LANE_OPS) on an instruction set (AVX-512
// CPUs get the AVX2 loops); nullptr for other ops. Every ISA gives the same bits.
BatchKernel batch_kernel(ir::Op op, Isa isa = active_isa());

// dst[i] = value for i in [0, n).
void fill_plane(std::uint32_t* dst, std::uint32_t value, std::size_t n);

// Fine derivatives over 2x2 quads: lanes [0, n), n a multiple of 4. dst may be src.
void dfdx_quads(std::uint32_t* dst, const std::uint32_t* src, std::size_t n);
void dfdy_quads(std::uint32_t* dst, const std::uint32_t* src, std::size_t n);

// True when some lane of [0, n) is not 0.
bool any_lane(const std::uint32_t* plane, std::size_t n);

}  // namespace proctex::vm::detail
