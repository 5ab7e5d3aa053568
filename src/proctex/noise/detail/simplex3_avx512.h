#pragma once
// 3D simplex noise for 64 points at a time with AVX-512: the four corners' hashes
// perm[perm[perm[X] + Y] + Z] in byte lanes (lattice_avx512.h), the simplex's corner order from
// six comparisons held in mask registers, and the float arithmetic of simplex_noise<3>
// (simplex_noise.h) operation for operation, so the results are the same bits. Included only by
// the AVX-512 kernel build (which requires AVX512-VBMI).
#include <immintrin.h>

#include <cstddef>

#include "proctex/noise/detail/lattice_avx512.h"
#include "proctex/noise/detail/simplex_noise.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace proctex::noise::detail {
inline namespace PROCTEX_ISA_NAMESPACE {

// One lane group's skewed cell: x0 (the offset from the cell's first corner), the cell's
// coordinates as dwords (low byte: the cell modulo 256), and the steps of corners 1 and 2 per
// axis (corner 3 steps along every axis).
struct Simplex3Group {
  __m512 x0[3];
  __m512i cell[3];
  __mmask16 step1[3], step2[3];
};

PROCTEX_KERNEL Simplex3Group simplex3_split(__m512 px, __m512 py, __m512 pz) {
  Simplex3Group s;
  const __m512 zero = _mm512_setzero_ps();
  const __m512 p[3] = {px, py, pz};
  // sum = ((0 + x) + y) + z and cell_sum likewise, as the scalar loops add them.
  const __m512 sum = _mm512_add_ps(_mm512_add_ps(_mm512_add_ps(zero, px), py), pz);
  const __m512 skew = _mm512_mul_ps(sum, _mm512_set1_ps(kSimplexSkew[3]));
  __m512 cell[3];
  __m512 cell_sum = zero;
#pragma GCC unroll 3
  for (int a = 0; a < 3; ++a) {
    cell[a] = _mm512_roundscale_ps(_mm512_add_ps(p[a], skew), _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
    cell_sum = _mm512_add_ps(cell_sum, cell[a]);
  }
  const __m512 unskew = _mm512_mul_ps(cell_sum, _mm512_set1_ps(kSimplexUnskew[3]));
#pragma GCC unroll 3
  for (int a = 0; a < 3; ++a) {
    s.x0[a] = _mm512_sub_ps(p[a], _mm512_sub_ps(cell[a], unskew));
    // The scalar code's cell - 256 floor(cell / 256) has the same low byte (see split16).
    s.cell[a] = _mm512_cvttps_epi32(cell[a]);
  }
  // rank[a] counts the axes b that come before a: x0[b] > x0[a], or equal with b < a.
  const __mmask16 b1_a0 = _mm512_cmp_ps_mask(s.x0[1], s.x0[0], _CMP_GT_OQ);
  const __mmask16 b2_a0 = _mm512_cmp_ps_mask(s.x0[2], s.x0[0], _CMP_GT_OQ);
  const __mmask16 b0_a1 = _mm512_cmp_ps_mask(s.x0[0], s.x0[1], _CMP_GE_OQ);
  const __mmask16 b2_a1 = _mm512_cmp_ps_mask(s.x0[2], s.x0[1], _CMP_GT_OQ);
  const __mmask16 b0_a2 = _mm512_cmp_ps_mask(s.x0[0], s.x0[2], _CMP_GE_OQ);
  const __mmask16 b1_a2 = _mm512_cmp_ps_mask(s.x0[1], s.x0[2], _CMP_GE_OQ);
  const __mmask16 before[3][2] = {{b1_a0, b2_a0}, {b0_a1, b2_a1}, {b0_a2, b1_a2}};
#pragma GCC unroll 3
  for (int a = 0; a < 3; ++a) {
    // Corner m steps along a when rank[a] < m: rank 0 for m = 1, rank at most 1 for m = 2.
    s.step1[a] = static_cast<__mmask16>(~(before[a][0] | before[a][1]));
    s.step2[a] = static_cast<__mmask16>(~(before[a][0] & before[a][1]));
  }
  return s;
}

// The 64-lane byte mask of four lane groups' 16-lane masks, in pack_bytes order (lane 16g + i
// at byte 4i + g).
PROCTEX_KERNEL __mmask64 pack_masks(const __mmask16 (&m)[4]) {
  __m512i v = _mm512_maskz_set1_epi32(m[0], 1);
  v = _mm512_mask_blend_epi8(0x2222222222222222ull, v, _mm512_maskz_set1_epi32(m[1], 1 << 8));
  v = _mm512_mask_blend_epi8(0x4444444444444444ull, v, _mm512_maskz_set1_epi32(m[2], 1 << 16));
  v = _mm512_mask_blend_epi8(0x8888888888888888ull, v, _mm512_maskz_set1_epi32(m[3], 1 << 24));
  return _mm512_test_epi8_mask(v, v);
}

// add_simplex_corner<3> for one lane group: corner hash h (low bits), offsets d, into n and
// (with Grad) grad.
template <bool Grad>
PROCTEX_KERNEL void simplex3_corner(__m512i h, const __m512 (&d)[3], __m512& n, __m512 (&grad)[3]) {
  // ((0 + d0 d0) + d1 d1) + d2 d2, where 0 + d0 d0 is d0 d0 (a square is never -0).
  const __m512 r2 =
      _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(d[0], d[0]), _mm512_mul_ps(d[1], d[1])), _mm512_mul_ps(d[2], d[2]));
  // std::max(0.5f - r2, 0.0f): (0 > v) ? 0 : v, which keeps a NaN and a -0 as std::max does.
  const __m512 t = _mm512_max_ps(_mm512_setzero_ps(), _mm512_sub_ps(_mm512_set1_ps(0.5f), r2));
  __m512 g[3];
  const __m512 gd = grad16<Grad>(h, d[0], d[1], d[2], g);
  const __m512 t2 = _mm512_mul_ps(t, t);
  const __m512 t4 = _mm512_mul_ps(t2, t2);
  n = _mm512_add_ps(n, _mm512_mul_ps(t4, gd));
  if constexpr (Grad) {
    const __m512 radial = _mm512_mul_ps(_mm512_mul_ps(_mm512_mul_ps(_mm512_set1_ps(8.0f), t2), t), gd);
#pragma GCC unroll 3
    for (int a = 0; a < 3; ++a)
      grad[a] = _mm512_add_ps(grad[a], _mm512_sub_ps(_mm512_mul_ps(t4, g[a]), _mm512_mul_ps(radial, d[a])));
  }
}

// The float half for lanes 16G .. 16G+15, from the corners' hashes H[m] (pack_bytes order).
template <int G, bool Grad>
PROCTEX_KERNEL void simplex3_group(const Simplex3Group& s, const __m512i (&H)[4], float* out, float* const* grad) {
  const __m512 unit = _mm512_set1_ps(1.0f);
  __m512 n = _mm512_setzero_ps();
  __m512 g[3] = {n, n, n};
#pragma GCC unroll 4
  for (int m = 0; m <= 3; ++m) {
    const __m512 shift = _mm512_set1_ps(static_cast<float>(m) * kSimplexUnskew[3]);
    __m512 d[3];
#pragma GCC unroll 3
    for (int a = 0; a < 3; ++a) {
      // x0 - (step ? 1 : 0) + shift; a lane that does not step subtracts +0, which leaves x0
      // as it is (even -0), so only the stepping lanes subtract.
      __m512 stepped = s.x0[a];
      if (m == 1) stepped = _mm512_mask_sub_ps(s.x0[a], s.step1[a], s.x0[a], unit);
      if (m == 2) stepped = _mm512_mask_sub_ps(s.x0[a], s.step2[a], s.x0[a], unit);
      if (m == 3) stepped = _mm512_sub_ps(s.x0[a], unit);
      d[a] = _mm512_add_ps(stepped, shift);
    }
    simplex3_corner<Grad>(group_hash<G>(H[m]), d, n, g);
  }
  store_scaled<G, 3, Grad>(n, g, kSimplexScale[3], out, grad);
}

// Evaluates points [0, n - n % 64) and returns how many it did; the caller does the rest.
template <bool Grad>
inline std::size_t simplex3_avx512(const BasisParams& bp, std::size_t n, const float* px, const float* py,
                                   const float* pz, float* out, float* const* grad) {
  const PermBytes perm(*bp.lattice);
  const __m512i one = _mm512_set1_epi8(1);
  std::size_t done = 0;
  for (; done + 64 <= n; done += 64) {
    Simplex3Group s[4];
    for (int g = 0; g < 4; ++g)
      s[g] = simplex3_split(_mm512_loadu_ps(px + done + 16 * g), _mm512_loadu_ps(py + done + 16 * g),
                            _mm512_loadu_ps(pz + done + 16 * g));
    __m512i C[3];
    __mmask64 step1[3], step2[3];
    for (int a = 0; a < 3; ++a) {
      const __m512i cells[4] = {s[0].cell[a], s[1].cell[a], s[2].cell[a], s[3].cell[a]};
      C[a] = pack_bytes(cells);
      const __mmask16 m1[4] = {s[0].step1[a], s[1].step1[a], s[2].step1[a], s[3].step1[a]};
      const __mmask16 m2[4] = {s[0].step2[a], s[1].step2[a], s[2].step2[a], s[3].step2[a]};
      step1[a] = pack_masks(m1);
      step2[a] = pack_masks(m2);
    }
    // Corner m's cell: the first corner's, plus 1 along the axes it steps along (mod 256).
    __m512i H[4];
    for (int m = 0; m <= 3; ++m) {
      __m512i c[3];
      for (int a = 0; a < 3; ++a) {
        if (m == 0) c[a] = C[a];
        if (m == 1) c[a] = _mm512_mask_add_epi8(C[a], step1[a], C[a], one);
        if (m == 2) c[a] = _mm512_mask_add_epi8(C[a], step2[a], C[a], one);
        if (m == 3) c[a] = _mm512_add_epi8(C[a], one);
      }
      H[m] = perm(_mm512_add_epi8(perm(_mm512_add_epi8(perm(c[0]), c[1])), c[2]));
    }
    for_each_group<3, Grad>(grad, done, [&](auto G, float* const* g) PROCTEX_LAMBDA_KERNEL {
      simplex3_group<G, Grad>(s[G], H, out + done, g);
    });
  }
  return done;
}

}  // namespace PROCTEX_ISA_NAMESPACE
}  // namespace proctex::noise::detail

#pragma GCC diagnostic pop
