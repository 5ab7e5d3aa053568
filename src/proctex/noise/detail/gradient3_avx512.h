#pragma once
// 3D gradient noise for 64 points at a time with AVX-512: the lattice hashes are computed in
// byte lanes, where Perlin's 256-entry permutation is four registers and a look-up is two
// byte permutes (vpermi2b) and a blend, instead of 14 gathers per point. The float arithmetic
// repeats gradient_noise<3> (lattice_noise.h) operation for operation, so the results are the
// same bits. Included only by the AVX-512 kernel build (which requires AVX512-VBMI).
#include <immintrin.h>

#include <cstddef>

#include "proctex/noise/detail/lattice_avx512.h"

// GCC 12 reports its own intrinsics' undefined-register idiom as maybe-uninitialized.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace proctex::noise::detail {
inline namespace PROCTEX_ISA_NAMESPACE {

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
    const __m512i h = group_hash<G>(H[k]);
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
    const float* const axis[3] = {px, py, pz};
    split_batch<3>(axis, done, f, cell);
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
    for_each_group<3, Grad>(grad, done, [&](auto G, float* const* g) PROCTEX_LAMBDA_KERNEL {
      gradient3_group<G, Grad>(f, H, out + done, g);
    });
  }
  return done;
}

}  // namespace PROCTEX_ISA_NAMESPACE
}  // namespace proctex::noise::detail

#pragma GCC diagnostic pop
