#include "proctex/vm/detail/batch_kernels.h"

#include <cstring>

#include "proctex/vm/detail/scalar_ops.h"

namespace proctex::vm::detail {
namespace {

// One loop per arity; the source pointers are copied into locals so that the compiler knows
// that stores to dst cannot change them.
template <auto F>
void lane_loop(std::uint32_t* dst, const std::uint32_t* const* src, std::size_t n) {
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

}  // namespace

BatchKernel batch_kernel(ir::Op op) {
  switch (op) {
#define PROCTEX_VM_KERNEL_CASE(id, fn) \
  case ir::Op::id:                     \
    return &lane_loop<&lane::fn>;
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
