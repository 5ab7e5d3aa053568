#pragma once
// Run-time choice of the instruction set for batched kernels (Avx512 means F, DQ, BW, VL and
// VBMI: Ice Lake, Zen 4 and later). The shipped build targets plain
// x86-64; AVX2 and AVX-512 kernels are separate objects chosen here.
#include <string_view>

namespace proctex {

enum class Isa { Generic, Avx2, Avx512 };

std::string_view isa_name(Isa isa);

// The best instruction set this CPU supports.
Isa detect_isa();

// The instruction set kernels use: detect_isa(), unless the environment variable PROCTEX_ISA
// (generic, avx2 or avx512) asks for another one that the CPU supports, or set_active_isa did.
Isa active_isa();

// Forces kernels onto `isa` (clamped to what the CPU supports); used by tests and benchmarks to
// compare instruction sets. Returns the ISA actually selected.
Isa set_active_isa(Isa isa);

}  // namespace proctex
