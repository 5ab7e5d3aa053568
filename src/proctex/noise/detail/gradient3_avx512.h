#pragma once
// 3D gradient noise for 64 points at a time with AVX-512: the lattice hashes are computed in
// byte lanes, where Perlin's 256-entry permutation is four registers and a look-up is two
// byte permutes (vpermi2b) and a blend, instead of 14 gathers per point. The float arithmetic
// repeats gradient_noise<3> (lattice_noise.h) operation for operation, so the results are the
// same bits. Included only by the AVX-512 kernel build (which requires AVX512-VBMI).
#include <immintrin.h>

#include <cstddef>

#include "proctex/noise/detail/basis_params.h"

// GCC 12 reports its own intrinsics' undefined-register idiom as maybe-uninitialized.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace proctex::noise::detail {
inline namespace PROCTEX_ISA_NAMESPACE {

struct PermBytes {
  __m512i t0, t1, t2, t3;
  explicit PermBytes(const Lattice& l)
      : t0(_mm512_load_si512(l.perm_bytes)), t1(_mm512_load_si512(l.perm_bytes + 64)),
        t2(_mm512_load_si512(l.perm_bytes + 128)), t3(_mm512_load_si512(l.perm_bytes + 192)) {}
  // perm[i] for 64 byte indices: bits 0-6 pick within a 128-byte half, bit 7 picks the half.
  __m512i operator()(__m512i i) const {
    const __m512i lo = _mm512_permutex2var_epi8(t0, i, t1);
    const __m512i hi = _mm512_permutex2var_epi8(t2, i, t3);
    return _mm512_mask_blend_epi8(_mm512_movepi8_mask(i), lo, hi);
  }
};

// split_axis() for 16 lanes: the fraction, and the cell as dwords whose low byte is the cell
// modulo 256. Truncating floor(x) to int32 keeps the low byte exact: below 2^31 the conversion
// is exact and two's complement low bytes are residues mod 256; from 2^31 on floats are
// multiples of 256 (residue 0) and the conversion's 0x80000000 has low byte 0 too.
PROCTEX_KERNEL void split16(__m512 x, __m512& fraction, __m512i& cell) {
  const __m512 fl = _mm512_roundscale_ps(x, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
  cell = _mm512_cvttps_epi32(fl);
  fraction = _mm512_sub_ps(x, fl);
}

// Packs the low bytes of four 16-lane dword vectors into one 64-lane byte vector.
PROCTEX_KERNEL __m512i pack_bytes(const __m512i (&c)[4]) {
  __m512i r = _mm512_zextsi128_si512(_mm512_cvtepi32_epi8(c[0]));
  r = _mm512_inserti32x4(r, _mm512_cvtepi32_epi8(c[1]), 1);
  r = _mm512_inserti32x4(r, _mm512_cvtepi32_epi8(c[2]), 2);
  return _mm512_inserti32x4(r, _mm512_cvtepi32_epi8(c[3]), 3);
}

// fade_quintic: t * t * t * (t * (t * 6 - 15) + 10), in the same order.
PROCTEX_KERNEL __m512 fade16(__m512 t) {
  const __m512 inner = _mm512_add_ps(
      _mm512_mul_ps(t, _mm512_sub_ps(_mm512_mul_ps(t, _mm512_set1_ps(6.0f)), _mm512_set1_ps(15.0f))),
      _mm512_set1_ps(10.0f));
  return _mm512_mul_ps(_mm512_mul_ps(_mm512_mul_ps(t, t), t), inner);
}

// fade_quintic_derivative: 30 t t (t (t - 2) + 1), in the same order.
PROCTEX_KERNEL __m512 dfade16(__m512 t) {
  const __m512 inner = _mm512_add_ps(_mm512_mul_ps(t, _mm512_sub_ps(t, _mm512_set1_ps(2.0f))),
                                     _mm512_set1_ps(1.0f));
  return _mm512_mul_ps(_mm512_mul_ps(_mm512_mul_ps(_mm512_set1_ps(30.0f), t), t), inner);
}

PROCTEX_KERNEL __m512 lerp16(__m512 t, __m512 a, __m512 b) {
  return _mm512_add_ps(a, _mm512_mul_ps(t, _mm512_sub_ps(b, a)));
}

// corner_gradient_3d for 16 lanes with hashes h (dwords): the same selections (h & 15 < 8: u is
// x; < 4: v is y; 12 or 14: v is x), the same exact sign flips and one addition; with Grad, the
// corner's gradient vector g as the reference builds it from +-1 and 0.
template <bool Grad>
PROCTEX_KERNEL __m512 grad16(__m512i h, __m512 x, __m512 y, __m512 z, __m512* g) {
  const __mmask16 u_is_x = _mm512_testn_epi32_mask(h, _mm512_set1_epi32(8));
  const __mmask16 v_is_y = _mm512_testn_epi32_mask(h, _mm512_set1_epi32(12));
  const __mmask16 v_is_x =
      _mm512_cmpeq_epi32_mask(_mm512_and_si512(h, _mm512_set1_epi32(13)), _mm512_set1_epi32(12));
  const __mmask16 neg_u = _mm512_test_epi32_mask(h, _mm512_set1_epi32(1));
  const __mmask16 neg_v = _mm512_test_epi32_mask(h, _mm512_set1_epi32(2));
  const __m512 u = _mm512_mask_blend_ps(u_is_x, y, x);
  const __m512 v = _mm512_mask_blend_ps(v_is_y, _mm512_mask_blend_ps(v_is_x, z, x), y);
  const __m512 sign = _mm512_set1_ps(-0.0f);
  const __m512 su = _mm512_mask_xor_ps(u, neg_u, u, sign);
  const __m512 sv = _mm512_mask_xor_ps(v, neg_v, v, sign);
  if constexpr (Grad) {
    const __m512 one = _mm512_set1_ps(1.0f), minus = _mm512_set1_ps(-1.0f);
    const __m512 gu = _mm512_mask_blend_ps(neg_u, one, minus);
    const __m512 gv = _mm512_mask_blend_ps(neg_v, one, minus);
    g[0] = _mm512_add_ps(_mm512_maskz_mov_ps(u_is_x, gu), _mm512_maskz_mov_ps(v_is_x, gv));
    g[1] = _mm512_add_ps(_mm512_maskz_mov_ps(static_cast<__mmask16>(~u_is_x), gu),
                         _mm512_maskz_mov_ps(v_is_y, gv));
    g[2] = _mm512_maskz_mov_ps(static_cast<__mmask16>(~(v_is_y | v_is_x)), gv);
  }
  return _mm512_add_ps(su, sv);
}

// One lerp step of reduce_corners<3, true> along axis A for the pair (lo, hi): the gradients
// are lerped and, along A, gain the fade's derivative times the difference.
template <int A>
PROCTEX_KERNEL void lerp_with_gradient(__m512 s, __m512 ds, __m512& value, __m512 (&g)[3],
                                       __m512 hi, const __m512 (&ghi)[3]) {
  const __m512 lo = value;
#pragma GCC unroll 3
  for (int b = 0; b < 3; ++b) {
    const __m512 l = lerp16(s, g[b], ghi[b]);
    g[b] = b == A ? _mm512_add_ps(l, _mm512_mul_ps(ds, _mm512_sub_ps(hi, lo))) : l;
  }
  value = lerp16(s, lo, hi);
}

// The float half for lanes 16G .. 16G+15 of a 64-point batch, from the corner hashes H.
template <int G, bool Grad>
PROCTEX_KERNEL void gradient3_group(const __m512 (&f)[3][4], const __m512i (&H)[8], float* out,
                                    float* const* grad) {
  const __m512 unit = _mm512_set1_ps(1.0f);
  const __m512 fx = f[0][G], fy = f[1][G], fz = f[2][G];
  const __m512 gx = _mm512_sub_ps(fx, unit), gy = _mm512_sub_ps(fy, unit),
               gz = _mm512_sub_ps(fz, unit);
  __m512 v[8];
  __m512 cg[8][3];
#pragma GCC unroll 8
  for (int k = 0; k < 8; ++k) {
    const __m512i h = _mm512_cvtepu8_epi32(_mm512_extracti32x4_epi32(H[k], G));
    v[k] = grad16<Grad>(h, (k & 1) ? gx : fx, (k & 2) ? gy : fy, (k & 4) ? gz : fz, cg[k]);
  }
  const __m512 sx = fade16(fx), sy = fade16(fy), sz = fade16(fz);
  if constexpr (!Grad) {
    const __m512 x00 = lerp16(sx, v[0], v[1]), x10 = lerp16(sx, v[2], v[3]),
                 x01 = lerp16(sx, v[4], v[5]), x11 = lerp16(sx, v[6], v[7]);
    const __m512 y0 = lerp16(sy, x00, x10), y1 = lerp16(sy, x01, x11);
    _mm512_storeu_ps(out + 16 * G, lerp16(sz, y0, y1));
  } else {
    const __m512 dsx = dfade16(fx), dsy = dfade16(fy), dsz = dfade16(fz);
    // reduce_corners<3, true>: pairs (0,1) (2,3) (4,5) (6,7) along x, then along y, then z.
#pragma GCC unroll 4
    for (int k = 0; k < 4; ++k) {
      v[k] = v[2 * k];
      cg[k][0] = cg[2 * k][0], cg[k][1] = cg[2 * k][1], cg[k][2] = cg[2 * k][2];
      lerp_with_gradient<0>(sx, dsx, v[k], cg[k], v[2 * k + 1], cg[2 * k + 1]);
    }
#pragma GCC unroll 2
    for (int k = 0; k < 2; ++k) {
      v[k] = v[2 * k];
      cg[k][0] = cg[2 * k][0], cg[k][1] = cg[2 * k][1], cg[k][2] = cg[2 * k][2];
      lerp_with_gradient<1>(sy, dsy, v[k], cg[k], v[2 * k + 1], cg[2 * k + 1]);
    }
    lerp_with_gradient<2>(sz, dsz, v[0], cg[0], v[1], cg[1]);
    _mm512_storeu_ps(out + 16 * G, v[0]);
    for (int b = 0; b < 3; ++b) _mm512_storeu_ps(grad[b] + 16 * G, cg[0][b]);
  }
}

// Evaluates points [0, n - n % 64) and returns how many it did; the caller does the rest.
// With Grad, grad[0..2] receive the analytic gradient as gradient_noise<3, true> computes it.
template <bool Grad>
inline std::size_t gradient3_avx512(const BasisParams& bp, std::size_t n, const float* px,
                                    const float* py, const float* pz, float* out,
                                    float* const* grad) {
  const PermBytes perm(*bp.lattice);
  const __m512i one = _mm512_set1_epi8(1);
  std::size_t done = 0;
  for (; done + 64 <= n; done += 64) {
    __m512 f[3][4];
    __m512i cell[3][4];
    const float* axis[3] = {px, py, pz};
    for (int a = 0; a < 3; ++a) {
      for (int g = 0; g < 4; ++g) split16(_mm512_loadu_ps(axis[a] + done + 16 * g), f[a][g], cell[a][g]);
    }
    const __m512i X0 = pack_bytes(cell[0]), Y0 = pack_bytes(cell[1]), Z0 = pack_bytes(cell[2]);
    const __m512i X1 = _mm512_add_epi8(X0, one), Y1 = _mm512_add_epi8(Y0, one),
                  Z1 = _mm512_add_epi8(Z0, one);
    // hash of corner k (bit 0: x + 1, bit 1: y + 1, bit 2: z + 1) = perm[perm[perm[X] + Y] + Z].
    const __m512i A[2] = {perm(X0), perm(X1)};
    __m512i H[8];
    for (int j = 0; j < 2; ++j) {
      for (int i = 0; i < 2; ++i) {
        const __m512i B = perm(_mm512_add_epi8(A[i], j ? Y1 : Y0));
        H[i + 2 * j] = perm(_mm512_add_epi8(B, Z0));
        H[i + 2 * j + 4] = perm(_mm512_add_epi8(B, Z1));
      }
    }
    float* g[3] = {nullptr, nullptr, nullptr};
    if constexpr (Grad) {
      for (int b = 0; b < 3; ++b) g[b] = grad[b] + done;
    }
    gradient3_group<0, Grad>(f, H, out + done, g);
    gradient3_group<1, Grad>(f, H, out + done, g);
    gradient3_group<2, Grad>(f, H, out + done, g);
    gradient3_group<3, Grad>(f, H, out + done, g);
  }
  return done;
}

}  // namespace PROCTEX_ISA_NAMESPACE
}  // namespace proctex::noise::detail

#pragma GCC diagnostic pop
