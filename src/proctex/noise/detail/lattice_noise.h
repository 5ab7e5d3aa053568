#pragma once
// White, value and gradient noise (and their weighted sum) over the square lattice in 1D-4D.
// Each is one inline function template, shared by the scalar API and the batched kernels.
#include "proctex/noise/detail/basis_params.h"
#include "proctex/noise/detail/corner_gradients.h"
#include "proctex/noise/detail/lattice_math.h"

namespace proctex::noise::detail {
inline namespace PROCTEX_ISA_NAMESPACE {

template <int D, bool Periodic>
PROCTEX_KERNEL void split_point(const BasisParams& bp, const float* p, std::int32_t* c0, std::int32_t* c1,
                        float* f) {
#pragma GCC unroll 4
  for (int a = 0; a < D; ++a) {
    AxisSplit s = Periodic ? split_axis_periodic(p[a], bp.period[a]) : split_axis(p[a]);
    c0[a] = s.cell;
    c1[a] = s.next;
    f[a] = s.fraction;
  }
}

// Corner k of a cell has axis a at c1 when bit a of k is set, else at c0.
template <int D>
PROCTEX_KERNEL std::int32_t corner_hash(const Lattice& lattice, const std::int32_t* c0,
                                const std::int32_t* c1, int k) {
  std::int32_t c[D];
#pragma GCC unroll 4
  for (int a = 0; a < D; ++a) c[a] = ((k >> a) & 1) ? c1[a] : c0[a];
  return hash_cell<D>(lattice, c);
}

// White noise: the random value of the cell containing p. Its gradient is 0 (it is constant
// inside a cell and jumps between cells).
template <int D, bool Grad, bool Periodic>
PROCTEX_KERNEL float white_noise(const BasisParams& bp, const float* p, float* grad) {
  std::int32_t c0[D], c1[D];
  float f[D];
  split_point<D, Periodic>(bp, p, c0, c1, f);
  if constexpr (Grad) {
    for (int a = 0; a < D; ++a) grad[a] = 0.0f;
  }
  return bp.lattice->value[hash_cell<D>(*bp.lattice, c0)];
}

// Value noise: random values at lattice points, interpolated with the cubic fade (Cubic) or
// linearly. Exactly the lattice value at lattice points; a convex mix, so within [-1, 1].
template <int D, bool Grad, bool Periodic, bool Cubic>
PROCTEX_KERNEL float value_noise(const BasisParams& bp, const float* p, float* grad) {
  std::int32_t c0[D], c1[D];
  float f[D], s[D], ds[D];
  split_point<D, Periodic>(bp, p, c0, c1, f);
#pragma GCC unroll 4
  for (int a = 0; a < D; ++a) {
    s[a] = Cubic ? fade_cubic(f[a]) : f[a];
    ds[a] = Cubic ? fade_cubic_derivative(f[a]) : 1.0f;
  }
  constexpr int K = 1 << D;
  float value[K];
  float corner_grad[K][4];
#pragma GCC unroll 16
  for (int k = 0; k < K; ++k) {
    value[k] = bp.lattice->value[corner_hash<D>(*bp.lattice, c0, c1, k)];
    if constexpr (Grad) {
      for (int b = 0; b < D; ++b) corner_grad[k][b] = 0.0f;
    }
  }
  return reduce_corners<D, Grad>(value, corner_grad, s, ds, grad);
}

// Gradient noise (Perlin 2002): each corner contributes g . (p - corner), interpolated with the
// quintic fade. Zero at every lattice point.
template <int D, bool Grad, bool Periodic>
PROCTEX_KERNEL float gradient_noise(const BasisParams& bp, const float* p, float* grad) {
  std::int32_t c0[D], c1[D];
  float f[D], s[D], ds[D];
  split_point<D, Periodic>(bp, p, c0, c1, f);
#pragma GCC unroll 4
  for (int a = 0; a < D; ++a) {
    s[a] = fade_quintic(f[a]);
    ds[a] = fade_quintic_derivative(f[a]);
  }
  constexpr int K = 1 << D;
  float value[K];
  float corner_grad[K][4];
#pragma GCC unroll 16
  for (int k = 0; k < K; ++k) {
    float d[D];
#pragma GCC unroll 4
    for (int a = 0; a < D; ++a) d[a] = ((k >> a) & 1) ? f[a] - 1.0f : f[a];
    value[k] = corner_gradient<D, Grad>(corner_hash<D>(*bp.lattice, c0, c1, k), d, corner_grad[k]);
  }
  const float n = reduce_corners<D, Grad>(value, corner_grad, s, ds, grad);
  constexpr float scale = kGradientScale[D];
  if constexpr (scale != 1.0f) {
    if constexpr (Grad) {
      for (int a = 0; a < D; ++a) grad[a] *= scale;
    }
    return n * scale;
  }
  return n;
}

// Value-gradient noise: (1 - w) value + w gradient, the seed's "weighted sum".
template <int D, bool Grad, bool Periodic>
PROCTEX_KERNEL float value_gradient_noise(const BasisParams& bp, const float* p, float* grad) {
  float gv[4], gg[4];
  const float v = value_noise<D, Grad, Periodic, true>(bp, p, gv);
  const float g = gradient_noise<D, Grad, Periodic>(bp, p, gg);
  const float w = bp.gradient_weight;
  if constexpr (Grad) {
    for (int a = 0; a < D; ++a) grad[a] = (1.0f - w) * gv[a] + w * gg[a];
  }
  return (1.0f - w) * v + w * g;
}

}  // namespace PROCTEX_ISA_NAMESPACE
}  // namespace proctex::noise::detail
