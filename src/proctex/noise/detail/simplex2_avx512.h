#pragma once
// 2D simplex noise for 64 points at a time with AVX-512, as simplex3_avx512.h does 3D: the three
// corners' hashes perm[perm[X] + Y] in byte lanes, the triangle's corner order from two
// comparisons, corner gradients from gradient2_avx512.h's register tables, and the float
// arithmetic of simplex_noise<2> (simplex_noise.h) operation for operation, so the results are the
// same bits. Included only by the AVX-512 kernel build (which requires AVX512-VBMI).
#include <immintrin.h>

#include <cstddef>

#include "proctex/noise/detail/gradient2_avx512.h"
#include "proctex/noise/detail/simplex3_avx512.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace proctex::noise::detail {
inline namespace PROCTEX_ISA_NAMESPACE {

// One lane group's skewed cell: x0, the cell as dwords (low byte: modulo 256) and corner 1's step
// per axis (corner 2 steps along both).
struct Simplex2Group {
  __m512 x0[2];
  __m512i cell[2];
  __mmask16 step1[2];
};

PROCTEX_KERNEL Simplex2Group simplex2_split(__m512 px, __m512 py) {
  Simplex2Group s;
  const __m512 zero = _mm512_setzero_ps();
  const __m512 p[2] = {px, py};
  const __m512 sum = _mm512_add_ps(_mm512_add_ps(zero, px), py);
  const __m512 skew = _mm512_mul_ps(sum, _mm512_set1_ps(kSimplexSkew[2]));
  __m512 cell[2];
  for (int a = 0; a < 2; ++a)
    cell[a] = _mm512_roundscale_ps(_mm512_add_ps(p[a], skew), _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
  const __m512 unskew = _mm512_mul_ps(_mm512_add_ps(_mm512_add_ps(zero, cell[0]), cell[1]),
                                      _mm512_set1_ps(kSimplexUnskew[2]));
  for (int a = 0; a < 2; ++a) {
    s.x0[a] = _mm512_sub_ps(p[a], _mm512_sub_ps(cell[a], unskew));
    s.cell[a] = _mm512_cvttps_epi32(cell[a]);
  }
  // rank[0] = x0[1] > x0[0]; rank[1] = x0[0] >= x0[1] (ties by index); corner 1 steps where 0.
  s.step1[0] = static_cast<__mmask16>(~_mm512_cmp_ps_mask(s.x0[1], s.x0[0], _CMP_GT_OQ));
  s.step1[1] = static_cast<__mmask16>(~_mm512_cmp_ps_mask(s.x0[0], s.x0[1], _CMP_GE_OQ));
  return s;
}

template <int G, bool Grad>
PROCTEX_KERNEL void simplex2_group(const Gradient2Table& table, const Simplex2Group& s, const __m512i (&H)[3],
                                   float* out, float* const* grad) {
  const __m512 unit = _mm512_set1_ps(1.0f), zero = _mm512_setzero_ps();
  __m512 n = zero;
  __m512 g[2] = {zero, zero};
#pragma GCC unroll 3
  for (int m = 0; m <= 2; ++m) {
    const __m512 shift = _mm512_set1_ps(static_cast<float>(m) * kSimplexUnskew[2]);
    __m512 d[2];
#pragma GCC unroll 2
    for (int a = 0; a < 2; ++a) {
      __m512 stepped = s.x0[a];  // a lane that does not step subtracts +0: x0 itself
      if (m == 1) stepped = _mm512_mask_sub_ps(s.x0[a], s.step1[a], s.x0[a], unit);
      if (m == 2) stepped = _mm512_sub_ps(s.x0[a], unit);
      d[a] = _mm512_add_ps(stepped, shift);
    }
    // add_simplex_corner<2>: r2 = d0 d0 + d1 d1 (0 + d0 d0 is d0 d0), t = std::max(0.5 - r2, 0).
    const __m512 r2 = _mm512_add_ps(_mm512_mul_ps(d[0], d[0]), _mm512_mul_ps(d[1], d[1]));
    const __m512 t = _mm512_max_ps(zero, _mm512_sub_ps(_mm512_set1_ps(0.5f), r2));
    const __m512i h = group_hash<G>(H[m]);
    const __m512 ax = _mm512_permutexvar_ps(h, table.x), ay = _mm512_permutexvar_ps(h, table.y);
    const __m512 gd = _mm512_add_ps(_mm512_mul_ps(ax, d[0]), _mm512_mul_ps(ay, d[1]));
    const __m512 t2 = _mm512_mul_ps(t, t);
    const __m512 t4 = _mm512_mul_ps(t2, t2);
    n = _mm512_add_ps(n, _mm512_mul_ps(t4, gd));
    if constexpr (Grad) {
      const __m512 radial = _mm512_mul_ps(_mm512_mul_ps(_mm512_mul_ps(_mm512_set1_ps(8.0f), t2), t), gd);
      const __m512 c[2] = {ax, ay};
      for (int a = 0; a < 2; ++a)
        g[a] = _mm512_add_ps(g[a], _mm512_sub_ps(_mm512_mul_ps(t4, c[a]), _mm512_mul_ps(radial, d[a])));
    }
  }
  store_scaled<G, 2, Grad>(n, g, kSimplexScale[2], out, grad);
}

// Evaluates points [0, n - n % 64) and returns how many it did; the caller does the rest.
template <bool Grad>
inline std::size_t simplex2_avx512(const BasisParams& bp, std::size_t n, const float* px, const float* py,
                                   float* out, float* const* grad) {
  const PermBytes perm(*bp.lattice);
  const Gradient2Table table;
  const __m512i one = _mm512_set1_epi8(1);
  std::size_t done = 0;
  for (; done + 64 <= n; done += 64) {
    Simplex2Group s[4];
    for (int g = 0; g < 4; ++g)
      s[g] = simplex2_split(_mm512_loadu_ps(px + done + 16 * g), _mm512_loadu_ps(py + done + 16 * g));
    __m512i C[2];
    __mmask64 step1[2];
    for (int a = 0; a < 2; ++a) {
      const __m512i cells[4] = {s[0].cell[a], s[1].cell[a], s[2].cell[a], s[3].cell[a]};
      C[a] = pack_bytes(cells);
      const __mmask16 m1[4] = {s[0].step1[a], s[1].step1[a], s[2].step1[a], s[3].step1[a]};
      step1[a] = pack_masks(m1);
    }
    const __m512i H[3] = {
        perm(_mm512_add_epi8(perm(C[0]), C[1])),
        perm(_mm512_add_epi8(perm(_mm512_mask_add_epi8(C[0], step1[0], C[0], one)),
                             _mm512_mask_add_epi8(C[1], step1[1], C[1], one))),
        perm(_mm512_add_epi8(perm(_mm512_add_epi8(C[0], one)), _mm512_add_epi8(C[1], one)))};
    for_each_group<2, Grad>(grad, done, [&](auto G, float* const* g) PROCTEX_LAMBDA_KERNEL {
      simplex2_group<G, Grad>(table, s[G], H, out + done, g);
    });
  }
  return done;
}

}  // namespace PROCTEX_ISA_NAMESPACE
}  // namespace proctex::noise::detail

#pragma GCC diagnostic pop
