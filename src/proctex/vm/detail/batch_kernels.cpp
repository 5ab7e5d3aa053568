#include "proctex/vm/detail/batch_kernels.h"

#include <cstring>

#include "proctex/vm/detail/scalar_ops.h"

namespace proctex::vm::detail {
namespace {

// One loop per arity; the source pointers are copied into locals so that the compiler knows
// that stores to dst cannot change them. Always inlined into the per-ISA entry points below,
// so that each is vectorised for its instruction set.
template <auto F>
[[gnu::always_inline]] inline void lane_loop_body(std::uint32_t* dst,
                                                  const std::uint32_t* const* src,
                                                  std::size_t n) {
  using L = Lane<F>;
  if constexpr (L::arity == 1) {
    const std::uint32_t* a = src[0];
    for (std::size_t i = 0; i < n; ++i) dst[i] = L::apply(a[i]);
  } else if constexpr (L::arity == 2) {
    const std::uint32_t *a = src[0], *b = src[1];
    for (std::size_t i = 0; i < n; ++i) dst[i] = L::apply(a[i], b[i]);
  } else if constexpr (L::arity == 3) {
    const std::uint32_t *a = src[0], *b = src[1], *c = src[2];
    for (std::size_t i = 0; i < n; ++i) dst[i] = L::apply(a[i], b[i], c[i]);
  } else {
    static_assert(L::arity == 4);
    const std::uint32_t *a = src[0], *b = src[1], *c = src[2], *d = src[3];
    for (std::size_t i = 0; i < n; ++i) dst[i] = L::apply(a[i], b[i], c[i], d[i]);
  }
}

template <auto F>
void lane_loop(std::uint32_t* dst, const std::uint32_t* const* src, std::size_t n) {
  lane_loop_body<F>(dst, src, n);
}

// The same loop compiled for AVX2 through GCC's target attribute (not per-file -mavx2 flags):
// the inline helpers it calls are inlined into it, and any out-of-line copy of them stays
// baseline x86-64 code, so no AVX2 instruction can leak into code that runs on older CPUs.
// Every op involved is exactly rounded (no FMA: -ffp-contract=off), so the bits do not change.
template <auto F>
[[gnu::target("avx2")]] void lane_loop_avx2(std::uint32_t* dst, const std::uint32_t* const* src,
                                            std::size_t n) {
  lane_loop_body<F>(dst, src, n);
}

}  // namespace

BatchKernel batch_kernel(ir::Op op, Isa isa) {
  const bool avx2 = isa != Isa::Generic;
  switch (op) {
#define PROCTEX_VM_KERNEL_CASE(id, fn) \
  case ir::Op::id:                     \
    return avx2 ? &lane_loop_avx2<&lane::fn> : &lane_loop<&lane::fn>;
    PROCTEX_VM_LANE_OPS(PROCTEX_VM_KERNEL_CASE)
#undef PROCTEX_VM_KERNEL_CASE
    default:
      return nullptr;
  }
}

void fill_plane(std::uint32_t* dst, std::uint32_t value, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) dst[i] = value;
}

void dfdx_quads(std::uint32_t* dst, const std::uint32_t* src, std::size_t n) {
  for (std::size_t q = 0; q < n; q += 4) {
    float v[4], d[4];
    std::memcpy(v, src + q, sizeof v);
    quad_dfdx(v, d);
    std::memcpy(dst + q, d, sizeof d);
  }
}

void dfdy_quads(std::uint32_t* dst, const std::uint32_t* src, std::size_t n) {
  for (std::size_t q = 0; q < n; q += 4) {
    float v[4], d[4];
    std::memcpy(v, src + q, sizeof v);
    quad_dfdy(v, d);
    std::memcpy(dst + q, d, sizeof d);
  }
}

bool any_lane(const std::uint32_t* plane, std::size_t n) {
  std::uint32_t any = 0;
  for (std::size_t i = 0; i < n; ++i) any |= plane[i];
  return any != 0;
}

}  // namespace proctex::vm::detail
