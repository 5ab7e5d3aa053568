#pragma once
// 2D gradient noise for 64 points at a time with AVX-512, as gradient3_avx512.h does 3D: the
// corner hashes perm[perm[X] + Y] in byte lanes (two byte permutes and a blend per look-up), the
// corner's gradient from two 16-entry register tables indexed by the hash (vpermps), and the
// float arithmetic of gradient_noise<2> (lattice_noise.h) operation for operation, so the results
// are the same bits. Included only by the AVX-512 kernel build (which requires AVX512-VBMI).
#include <immintrin.h>

#include <cstddef>

#include "proctex/noise/detail/lattice_avx512.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace proctex::noise::detail {
inline namespace PROCTEX_ISA_NAMESPACE {

// corner_gradient_2d's vectors for k = h & 7 (45k degrees), repeated so that the table's index
// is the hash's low 4 bits; the zero components keep the reference's signs (+0, and -0 where it
// negates +0).
struct Gradient2Table {
  __m512 x, y;
  Gradient2Table() {
    constexpr float s = 0.70710678118654752f;
    x = _mm512_setr_ps(1.0f, s, 0.0f, -s, -1.0f, -s, -0.0f, s, 1.0f, s, 0.0f, -s, -1.0f, -s, -0.0f, s);
    y = _mm512_setr_ps(0.0f, s, 1.0f, s, -0.0f, -s, -1.0f, -s, 0.0f, s, 1.0f, s, -0.0f, -s, -1.0f, -s);
  }
};

// The float half for lanes 16G .. 16G+15 of a 64-point batch, from the corner hashes H (corner
// k: bit 0 x + 1, bit 1 y + 1).
template <int G, bool Grad>
PROCTEX_KERNEL void gradient2_group(const Gradient2Table& table, const __m512 (&f)[2][4], const __m512i (&H)[4],
                                    float* out, float* const* grad) {
  const __m512 unit = _mm512_set1_ps(1.0f);
  const __m512 fx = f[0][G], fy = f[1][G];
  const __m512 gx = _mm512_sub_ps(fx, unit), gy = _mm512_sub_ps(fy, unit);
  __m512 v[4];
  __m512 cg[4][2];
#pragma GCC unroll 4
  for (int k = 0; k < 4; ++k) {
    const __m512i h = group_hash<G>(H[k]);
    const __m512 ax = _mm512_permutexvar_ps(h, table.x), ay = _mm512_permutexvar_ps(h, table.y);
    v[k] = _mm512_add_ps(_mm512_mul_ps(ax, (k & 1) ? gx : fx), _mm512_mul_ps(ay, (k & 2) ? gy : fy));
    cg[k][0] = ax;
    cg[k][1] = ay;
  }
  const __m512 sx = fade16(fx), sy = fade16(fy);
  if constexpr (!Grad) {
    const __m512 x0 = lerp16(sx, v[0], v[1]), x1 = lerp16(sx, v[2], v[3]);
    store_scaled<G, 2, Grad>(lerp16(sy, x0, x1), cg[0], kGradientScale[2], out, grad);
  } else {
    const __m512 dsx = dfade16(fx), dsy = dfade16(fy);
    // reduce_corners<2, true>: pairs (0,1) (2,3) along x, then along y.
    lerp_with_gradient<0>(sx, dsx, v[0], cg[0], v[1], cg[1]);
    lerp_with_gradient<0>(sx, dsx, v[2], cg[2], v[3], cg[3]);
    lerp_with_gradient<1>(sy, dsy, v[0], cg[0], v[2], cg[2]);
    store_scaled<G, 2, Grad>(v[0], cg[0], kGradientScale[2], out, grad);
  }
}

// Evaluates points [0, n - n % 64) and returns how many it did; the caller does the rest.
// With Grad, grad[0..1] receive the analytic gradient as gradient_noise<2, true> computes it.
template <bool Grad>
inline std::size_t gradient2_avx512(const BasisParams& bp, std::size_t n, const float* px, const float* py,
                                    float* out, float* const* grad) {
  const PermBytes perm(*bp.lattice);
  const Gradient2Table table;
  const __m512i one = _mm512_set1_epi8(1);
  std::size_t done = 0;
  for (; done + 64 <= n; done += 64) {
    __m512 f[2][4];
    __m512i cell[2][4];
    const float* const axis[2] = {px, py};
    split_batch<2>(axis, done, f, cell);
    const __m512i X0 = pack_bytes(cell[0]), Y0 = pack_bytes(cell[1]);
    const __m512i Y1 = _mm512_add_epi8(Y0, one);
    const __m512i A0 = perm(X0), A1 = perm(_mm512_add_epi8(X0, one));
    const __m512i H[4] = {perm(_mm512_add_epi8(A0, Y0)), perm(_mm512_add_epi8(A1, Y0)), perm(_mm512_add_epi8(A0, Y1)),
                          perm(_mm512_add_epi8(A1, Y1))};
    for_each_group<2, Grad>(grad, done, [&](auto G, float* const* g) PROCTEX_LAMBDA_KERNEL {
      gradient2_group<G, Grad>(table, f, H, out + done, g);
    });
  }
  return done;
}

}  // namespace PROCTEX_ISA_NAMESPACE
}  // namespace proctex::noise::detail

#pragma GCC diagnostic pop
