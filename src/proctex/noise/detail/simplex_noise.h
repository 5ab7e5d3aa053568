#pragma once
// Simplex noise (Perlin 2001; the formulation of Gustavson, "Simplex noise demystified", 2005,
// with the kernel radius^2 0.5 of his 2012 correction, which avoids discontinuities in 3D and 4D).
// Written once for D = 2..4: the simplex containing p is found by skewing, then ranking the
// coordinates of p in its skewed cell.
#include <algorithm>

#include "proctex/noise/detail/basis_params.h"
#include "proctex/noise/detail/corner_gradients.h"
#include "proctex/noise/detail/lattice_math.h"

namespace proctex::noise::detail {
inline namespace PROCTEX_ISA_NAMESPACE {

// Skew F = (sqrt(D+1) - 1) / D and unskew G = (1 - 1/sqrt(D+1)) / D factors.
inline constexpr float kSimplexSkew[5] = {0.0f, 0.0f, 0.36602540378443865f, 1.0f / 3.0f,
                                          0.30901699437494742f};
inline constexpr float kSimplexUnskew[5] = {0.0f, 0.0f, 0.21132486540518712f, 1.0f / 6.0f,
                                            0.13819660112501052f};

// One simplex corner's contribution (0.5 - r^2)^4 (g . d) at offset d (|d|^2 = r2) from the
// corner with hash h, added to n, and its derivative t^4 g - 8 t^3 (g . d) d added to grad.
template <int D, bool Grad>
PROCTEX_KERNEL void add_simplex_corner(std::int32_t h, const float* d, float r2, float& n,
                                       float* grad) {
  const float t = std::max(0.5f - r2, 0.0f);
  float g[4];
  const float gd = corner_gradient<D, Grad>(h, d, g);
  const float t2 = t * t;
  const float t4 = t2 * t2;
  n += t4 * gd;
  if constexpr (Grad) {
    const float radial = 8.0f * t2 * t * gd;
#pragma GCC unroll 4
    for (int a = 0; a < D; ++a) grad[a] += t4 * g[a] - radial * d[a];
  }
}

template <int D, bool Grad>
PROCTEX_KERNEL float simplex_noise(const BasisParams& bp, const float* p, float* grad) {
  constexpr float F = kSimplexSkew[D];
  constexpr float G = kSimplexUnskew[D];
  float sum = 0.0f;
#pragma GCC unroll 4
  for (int a = 0; a < D; ++a) sum += p[a];
  const float skew = sum * F;
  float cell[D];
  float cell_sum = 0.0f;
#pragma GCC unroll 4
  for (int a = 0; a < D; ++a) {
    cell[a] = lattice_floor(p[a] + skew);
    cell_sum += cell[a];
  }
  const float unskew = cell_sum * G;
  float x0[D];
  std::int32_t c0[D];
#pragma GCC unroll 4
  for (int a = 0; a < D; ++a) {
    x0[a] = p[a] - (cell[a] - unskew);
    c0[a] = static_cast<std::int32_t>(cell[a] - 256.0f * lattice_floor(cell[a] * (1.0f / 256.0f)));
  }
  // rank[a]: how many axes have a larger x0 (ties by index). The corner m of the simplex steps
  // +1 along the m axes of largest x0.
  int rank[D];
#pragma GCC unroll 4
  for (int a = 0; a < D; ++a) {
    int r = 0;
#pragma GCC unroll 4
    for (int b = 0; b < D; ++b) {
      if (b != a) r += ((x0[b] > x0[a]) | ((x0[b] == x0[a]) & (b < a))) ? 1 : 0;
    }
    rank[a] = r;
  }
  float n = 0.0f;
  if constexpr (Grad) {
    for (int a = 0; a < D; ++a) grad[a] = 0.0f;
  }
#pragma GCC unroll 5
  for (int m = 0; m <= D; ++m) {
    const float corner_shift = static_cast<float>(m) * G;
    float d[D];
    std::int32_t c[D];
    float r2 = 0.0f;
#pragma GCC unroll 4
    for (int a = 0; a < D; ++a) {
      const bool step = rank[a] < m;
      d[a] = x0[a] - (step ? 1.0f : 0.0f) + corner_shift;
      c[a] = (c0[a] + (step ? 1 : 0)) & 255;
      r2 += d[a] * d[a];
    }
    add_simplex_corner<D, Grad>(hash_cell<D>(*bp.lattice, c), d, r2, n, grad);
  }
  constexpr float scale = kSimplexScale[D];
  if constexpr (Grad) {
    for (int a = 0; a < D; ++a) grad[a] *= scale;
  }
  return n * scale;
}

}  // namespace PROCTEX_ISA_NAMESPACE
}  // namespace proctex::noise::detail
