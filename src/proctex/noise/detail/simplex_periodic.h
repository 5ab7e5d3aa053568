#pragma once
// Periodic simplex noise in 2D and 3D. The 3D simplex lattice (skew F = 1/3) is mapped onto
// itself by a translation of P along an axis exactly when P is a multiple of 3 (the lattice
// vector is (4P/3, P/3, P/3) in skewed coordinates), so the noise repeats if each lattice point
// is hashed by its position modulo the period box: 6 x its unskewed coordinates (integers, as
// G = 1/6) reduced modulo 6P. A requested period Q becomes the lattice period P = 3 round(Q/3)
// by scaling that axis by P/Q (within [0.75, 1.5], or 3 for Q = 1; the period stays exactly Q). 2D periodic simplex noise is the
// z = 0 slice of the 3D one. The arithmetic follows simplex_noise<3> (simplex_noise.h).
#include <algorithm>
#include <cstdint>

#include "proctex/noise/detail/basis_params.h"
#include "proctex/noise/detail/corner_gradients.h"
#include "proctex/noise/detail/lattice_math.h"
#include "proctex/noise/detail/simplex_noise.h"

namespace proctex::noise::detail {
inline namespace PROCTEX_ISA_NAMESPACE {

// n mod m in [0, m) for |n| < 2^31 through double arithmetic, which vectorises.
PROCTEX_KERNEL std::int32_t wrap_index(std::int32_t n, std::int32_t m) {
  const double q = static_cast<double>(n) / static_cast<double>(m);
  const double fq = __builtin_floor(q);
  return static_cast<std::int32_t>(static_cast<double>(n) - static_cast<double>(m) * fq);
}

// Folds a coordinate of the period box (up to 6 * 768 * 2^k) into a permutation index.
PROCTEX_KERNEL std::int32_t fold_index(std::int32_t r) { return (r + (r >> 8) * 151) & 255; }

template <bool Grad>
PROCTEX_KERNEL float simplex_periodic3(const BasisParams& bp, const float* p_in, float* grad) {
  constexpr float F = kSimplexSkew[3];
  constexpr float G = kSimplexUnskew[3];
  float p[3];
#pragma GCC unroll 3
  for (int a = 0; a < 3; ++a) p[a] = p_in[a] * bp.simplex_scale[a];
  const float skew = (p[0] + p[1] + p[2]) * F;
  float cell[3];
  std::int32_t ci[3];
#pragma GCC unroll 3
  for (int a = 0; a < 3; ++a) {
    cell[a] = lattice_floor(p[a] + skew);
    ci[a] = static_cast<std::int32_t>(cell[a]);
  }
  const float unskew = (cell[0] + cell[1] + cell[2]) * G;
  float x0[3];
#pragma GCC unroll 3
  for (int a = 0; a < 3; ++a) x0[a] = p[a] - (cell[a] - unskew);
  int rank[3];
#pragma GCC unroll 3
  for (int a = 0; a < 3; ++a) {
    int r = 0;
#pragma GCC unroll 3
    for (int b = 0; b < 3; ++b) {
      if (b != a) r += ((x0[b] > x0[a]) | ((x0[b] == x0[a]) & (b < a))) ? 1 : 0;
    }
    rank[a] = r;
  }
  float n = 0.0f;
  float g3[3] = {0.0f, 0.0f, 0.0f};
#pragma GCC unroll 4
  for (int m = 0; m <= 3; ++m) {
    const float corner_shift = static_cast<float>(m) * G;
    float d[3];
    std::int32_t lattice_point[3];
    float r2 = 0.0f;
#pragma GCC unroll 3
    for (int a = 0; a < 3; ++a) {
      const bool step = rank[a] < m;
      d[a] = x0[a] - (step ? 1.0f : 0.0f) + corner_shift;
      lattice_point[a] = ci[a] + (step ? 1 : 0);
      r2 += d[a] * d[a];
    }
    const std::int32_t sum = lattice_point[0] + lattice_point[1] + lattice_point[2];
    std::int32_t c[3];
#pragma GCC unroll 3
    for (int a = 0; a < 3; ++a) {
      c[a] = fold_index(wrap_index(6 * lattice_point[a] - sum, 6 * bp.simplex_period[a]));
    }
    add_simplex_corner<3, Grad>(hash_cell<3>(*bp.lattice, c), d, r2, n, g3);
  }
  constexpr float scale = kSimplexScale[3];
  if constexpr (Grad) {
    for (int a = 0; a < 3; ++a) grad[a] = g3[a] * scale * bp.simplex_scale[a];
  }
  return n * scale;
}

template <int D, bool Grad>
PROCTEX_KERNEL float simplex_periodic(const BasisParams& bp, const float* p, float* grad) {
  static_assert(D == 2 || D == 3);
  if constexpr (D == 3) {
    return simplex_periodic3<Grad>(bp, p, grad);
  } else {
    const float p3[3] = {p[0], p[1], 0.0f};
    float g3[3];
    const float n = simplex_periodic3<Grad>(bp, p3, g3);
    if constexpr (Grad) {
      grad[0] = g3[0];
      grad[1] = g3[1];
    }
    return n;
  }
}

}  // namespace PROCTEX_ISA_NAMESPACE
}  // namespace proctex::noise::detail
