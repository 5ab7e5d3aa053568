#pragma once
// 4D simplex noise for 64 points at a time with AVX-512, as simplex3_avx512.h does 3D: the five
// corners' hashes in byte lanes, the simplex's corner order from twelve comparisons held in mask
// registers, corner gradients from gradient4_avx512.h's register tables, and the float
// arithmetic of simplex_noise<4> (simplex_noise.h) operation for operation, so the results are the
// same bits. Included only by the AVX-512 kernel build (which requires AVX512-VBMI).
#include <immintrin.h>

#include <cstddef>

#include "proctex/noise/detail/gradient4_avx512.h"
#include "proctex/noise/detail/simplex3_avx512.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace proctex::noise::detail {
inline namespace PROCTEX_ISA_NAMESPACE {

// One lane group's skewed cell: x0, the cell as dwords, and the steps of corners 1 to 3 per axis
// (corner 4 steps along every axis).
struct Simplex4Group {
  __m512 x0[4];
  __m512i cell[4];
  __mmask16 step[3][4];  // step[m - 1][a]
};

PROCTEX_KERNEL Simplex4Group simplex4_split(const __m512 (&p)[4]) {
  Simplex4Group s;
  const __m512 zero = _mm512_setzero_ps();
  __m512 sum = zero;
  for (int a = 0; a < 4; ++a) sum = _mm512_add_ps(sum, p[a]);
  const __m512 skew = _mm512_mul_ps(sum, _mm512_set1_ps(kSimplexSkew[4]));
  __m512 cell[4];
  __m512 cell_sum = zero;
  for (int a = 0; a < 4; ++a) {
    cell[a] = _mm512_roundscale_ps(_mm512_add_ps(p[a], skew), _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
    cell_sum = _mm512_add_ps(cell_sum, cell[a]);
  }
  const __m512 unskew = _mm512_mul_ps(cell_sum, _mm512_set1_ps(kSimplexUnskew[4]));
  for (int a = 0; a < 4; ++a) {
    s.x0[a] = _mm512_sub_ps(p[a], _mm512_sub_ps(cell[a], unskew));
    s.cell[a] = _mm512_cvttps_epi32(cell[a]);
  }
  // before[a][j]: the j-th other axis b comes before a (x0[b] > x0[a], or equal with b < a).
  for (int a = 0; a < 4; ++a) {
    __mmask16 before[3];
    int j = 0;
    for (int b = 0; b < 4; ++b) {
      if (b == a) continue;
      // The predicate must be a constant expression for clang: one call per predicate.
      before[j++] = b < a ? _mm512_cmp_ps_mask(s.x0[b], s.x0[a], _CMP_GE_OQ)
                          : _mm512_cmp_ps_mask(s.x0[b], s.x0[a], _CMP_GT_OQ);
    }
    const __mmask16 any = before[0] | before[1] | before[2];
    const __mmask16 two = (before[0] & before[1]) | (before[0] & before[2]) | (before[1] & before[2]);
    const __mmask16 all = before[0] & before[1] & before[2];
    s.step[0][a] = static_cast<__mmask16>(~any);  // rank 0
    s.step[1][a] = static_cast<__mmask16>(~two);  // rank at most 1
    s.step[2][a] = static_cast<__mmask16>(~all);  // rank at most 2
  }
  return s;
}

template <int G, bool Grad>
PROCTEX_KERNEL void simplex4_group(const Gradient4Table& table, const Simplex4Group& s, const __m512i (&H)[5],
                                   float* out, float* const* grad) {
  const __m512 unit = _mm512_set1_ps(1.0f), zero = _mm512_setzero_ps();
  __m512 n = zero;
  __m512 g[4] = {zero, zero, zero, zero};
#pragma GCC unroll 5
  for (int m = 0; m <= 4; ++m) {
    const __m512 shift = _mm512_set1_ps(static_cast<float>(m) * kSimplexUnskew[4]);
    __m512 d[4];
    for (int a = 0; a < 4; ++a) {
      __m512 stepped = s.x0[a];  // a lane that does not step subtracts +0: x0 itself
      if (m >= 1 && m <= 3) stepped = _mm512_mask_sub_ps(s.x0[a], s.step[m - 1][a], s.x0[a], unit);
      if (m == 4) stepped = _mm512_sub_ps(s.x0[a], unit);
      d[a] = _mm512_add_ps(stepped, shift);
    }
    // r2 = ((d0 d0 + d1 d1) + d2 d2) + d3 d3 (0 + d0 d0 is d0 d0), t = std::max(0.5 - r2, 0).
    __m512 r2 = _mm512_mul_ps(d[0], d[0]);
    for (int a = 1; a < 4; ++a) r2 = _mm512_add_ps(r2, _mm512_mul_ps(d[a], d[a]));
    const __m512 t = _mm512_max_ps(zero, _mm512_sub_ps(_mm512_set1_ps(0.5f), r2));
    const __m512i h = group_hash<G>(H[m]);
    __m512 c[4];
    __m512 gd = zero;
    for (int a = 0; a < 4; ++a) {
      c[a] = _mm512_permutex2var_ps(table.lo[a], h, table.hi[a]);
      gd = _mm512_add_ps(gd, _mm512_mul_ps(c[a], d[a]));
    }
    const __m512 t2 = _mm512_mul_ps(t, t);
    const __m512 t4 = _mm512_mul_ps(t2, t2);
    n = _mm512_add_ps(n, _mm512_mul_ps(t4, gd));
    if constexpr (Grad) {
      const __m512 radial = _mm512_mul_ps(_mm512_mul_ps(_mm512_mul_ps(_mm512_set1_ps(8.0f), t2), t), gd);
      for (int a = 0; a < 4; ++a)
        g[a] = _mm512_add_ps(g[a], _mm512_sub_ps(_mm512_mul_ps(t4, c[a]), _mm512_mul_ps(radial, d[a])));
    }
  }
  store_scaled<G, 4, Grad>(n, g, kSimplexScale[4], out, grad);
}

// Evaluates points [0, n - n % 64) and returns how many it did; the caller does the rest.
template <bool Grad>
inline std::size_t simplex4_avx512(const BasisParams& bp, std::size_t n, const float* const* p, float* out,
                                   float* const* grad) {
  const PermBytes perm(*bp.lattice);
  const Gradient4Table table;
  const __m512i one = _mm512_set1_epi8(1);
  std::size_t done = 0;
  for (; done + 64 <= n; done += 64) {
    Simplex4Group s[4];
    for (int g = 0; g < 4; ++g) {
      const __m512 point[4] = {_mm512_loadu_ps(p[0] + done + 16 * g), _mm512_loadu_ps(p[1] + done + 16 * g),
                               _mm512_loadu_ps(p[2] + done + 16 * g), _mm512_loadu_ps(p[3] + done + 16 * g)};
      s[g] = simplex4_split(point);
    }
    __m512i C[4];
    __mmask64 step[3][4];
    for (int a = 0; a < 4; ++a) {
      const __m512i cells[4] = {s[0].cell[a], s[1].cell[a], s[2].cell[a], s[3].cell[a]};
      C[a] = pack_bytes(cells);
      for (int m = 0; m < 3; ++m) {
        const __mmask16 masks[4] = {s[0].step[m][a], s[1].step[m][a], s[2].step[m][a], s[3].step[m][a]};
        step[m][a] = pack_masks(masks);
      }
    }
    // Corner m's cell: the first corner's, plus 1 along the axes it steps along (mod 256).
    __m512i H[5];
    for (int m = 0; m <= 4; ++m) {
      __m512i c[4];
      for (int a = 0; a < 4; ++a) {
        c[a] = C[a];
        if (m >= 1 && m <= 3) c[a] = _mm512_mask_add_epi8(C[a], step[m - 1][a], C[a], one);
        if (m == 4) c[a] = _mm512_add_epi8(C[a], one);
      }
      __m512i h = perm(c[0]);
      for (int a = 1; a < 4; ++a) h = perm(_mm512_add_epi8(h, c[a]));
      H[m] = h;
    }
    for_each_group<4, Grad>(grad, done, [&](auto G, float* const* g) PROCTEX_LAMBDA_KERNEL {
      simplex4_group<G, Grad>(table, s[G], H, out + done, g);
    });
  }
  return done;
}

}  // namespace PROCTEX_ISA_NAMESPACE
}  // namespace proctex::noise::detail

#pragma GCC diagnostic pop
