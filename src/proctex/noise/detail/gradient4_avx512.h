#pragma once
// 4D gradient noise for 64 points at a time with AVX-512: the 16 corners' hashes in byte lanes,
// each corner's gradient (one of the 4-cube's 32 edge directions, corner_gradient_4d) from four
// 32-entry register tables indexed by the hash's low 5 bits (vpermt2ps: the same +-1 and +0 the
// reference builds from bits), and the float arithmetic of gradient_noise<4> (lattice_noise.h)
// operation for operation, so the results are the same bits. Included only by the AVX-512
// kernel build (which requires AVX512-VBMI).
#include <immintrin.h>

#include <cstddef>
#include <type_traits>

#include "proctex/noise/detail/lattice_avx512.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace proctex::noise::detail {
inline namespace PROCTEX_ISA_NAMESPACE {

// corner_gradient_4d's vector for each of the 32 low-5-bit hashes, per axis as two halves of
// 16 floats: bits 3-4 pick the zero axis, bits 0-2 in order the signs of the other three.
struct Gradient4Table {
  __m512 lo[4], hi[4];
  Gradient4Table() {
    alignas(64) float table[4][32];
    for (int h = 0; h < 32; ++h) {
      const int zero = (h >> 3) & 3;
      for (int a = 0; a < 4; ++a) {
        const int bit = a - (a > zero ? 1 : 0);
        table[a][h] = a == zero ? 0.0f : (((h >> bit) & 1) ? -1.0f : 1.0f);
      }
    }
    for (int a = 0; a < 4; ++a) {
      lo[a] = _mm512_load_ps(table[a]);
      hi[a] = _mm512_load_ps(table[a] + 16);
    }
  }
};

// The float half for lanes 16G .. 16G+15 of a 64-point batch, from the 16 corner hashes H.
template <int G, bool Grad>
PROCTEX_KERNEL void gradient4_group(const Gradient4Table& table, const __m512 (&f)[4][4], const __m512i (&H)[16],
                                    float* out, float* const* grad) {
  const __m512 unit = _mm512_set1_ps(1.0f);
  __m512 d0[4], d1[4], s[4], ds[4];
  for (int a = 0; a < 4; ++a) {
    d0[a] = f[a][G];
    d1[a] = _mm512_sub_ps(f[a][G], unit);
    s[a] = fade16(f[a][G]);
    if constexpr (Grad) ds[a] = dfade16(f[a][G]);
  }
  __m512 v[16];
  __m512 cg[16][4];
#pragma GCC unroll 16
  for (int k = 0; k < 16; ++k) {
    const __m512i h = group_hash<G>(H[k]);
    // sum = 0; sum += c[a] * d[a] for a = 0..3, as the reference (0 + c0 d0 keeps -0 from +0).
    __m512 sum = _mm512_setzero_ps();
#pragma GCC unroll 4
    for (int a = 0; a < 4; ++a) {
      const __m512 c = _mm512_permutex2var_ps(table.lo[a], h, table.hi[a]);
      sum = _mm512_add_ps(sum, _mm512_mul_ps(c, ((k >> a) & 1) ? d1[a] : d0[a]));
      if constexpr (Grad) cg[k][a] = c;
    }
    v[k] = sum;
  }
  if constexpr (!Grad) {
    // reduce_corners<4, false>: along axis 0 first, pairs (2k, 2k + 1).
#pragma GCC unroll 4
    for (int a = 0; a < 4; ++a)
#pragma GCC unroll 8
      for (int k = 0; k < (16 >> (a + 1)); ++k) v[k] = lerp16(s[a], v[2 * k], v[2 * k + 1]);
    store_scaled<G, 4, Grad>(v[0], cg[0], kGradientScale[4], out, grad);
  } else {
    // reduce_corners<4, true>, pair by pair, as gradient3_group does in 3D.
    const auto step = [&](auto axis) {
      constexpr int A = decltype(axis)::value;
      for (int k = 0; k < (16 >> (A + 1)); ++k) {
        v[k] = v[2 * k];
        for (int b = 0; b < 4; ++b) cg[k][b] = cg[2 * k][b];
        lerp_with_gradient<A>(s[A], ds[A], v[k], cg[k], v[2 * k + 1], cg[2 * k + 1]);
      }
    };
    step(std::integral_constant<int, 0>{});
    step(std::integral_constant<int, 1>{});
    step(std::integral_constant<int, 2>{});
    step(std::integral_constant<int, 3>{});
    store_scaled<G, 4, Grad>(v[0], cg[0], kGradientScale[4], out, grad);
  }
}

// Evaluates points [0, n - n % 64) and returns how many it did; the caller does the rest.
template <bool Grad>
inline std::size_t gradient4_avx512(const BasisParams& bp, std::size_t n, const float* const* p, float* out,
                                    float* const* grad) {
  const PermBytes perm(*bp.lattice);
  const Gradient4Table table;
  std::size_t done = 0;
  for (; done + 64 <= n; done += 64) {
    __m512 f[4][4];
    __m512i cell[4][4];
    split_batch<4>(p, done, f, cell);
    __m512i H[16];
    corner_hashes<4>(perm, cell, H);
    for_each_group<4, Grad>(grad, done, [&](auto G, float* const* g) PROCTEX_LAMBDA_KERNEL {
      gradient4_group<G, Grad>(table, f, H, out + done, g);
    });
  }
  return done;
}

}  // namespace PROCTEX_ISA_NAMESPACE
}  // namespace proctex::noise::detail

#pragma GCC diagnostic pop
