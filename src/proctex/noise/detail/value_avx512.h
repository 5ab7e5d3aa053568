#pragma once
// Value noise in 2D to 4D for 64 points at a time with AVX-512: the 2^D corners' hashes in byte
// lanes, their values looked up as the four byte planes of the value table
// (Lattice::value_bytes) and put back together, then value_noise's fade and lerps
// (lattice_noise.h, lattice_math.h) operation for operation, so the results are the same bits.
// Without the gradient and not periodic; included only by the AVX-512 kernel build (which
// requires AVX512-VBMI).
#include <immintrin.h>

#include <cstddef>

#include "proctex/noise/detail/lattice_avx512.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace proctex::noise::detail {
inline namespace PROCTEX_ISA_NAMESPACE {

// fade_cubic: t * t * (3 - 2 t), in the same order.
PROCTEX_KERNEL __m512 fade_cubic16(__m512 t) {
  return _mm512_mul_ps(_mm512_mul_ps(t, t), _mm512_sub_ps(_mm512_set1_ps(3.0f), _mm512_mul_ps(_mm512_set1_ps(2.0f), t)));
}

// Evaluates points [0, n - n % 64) of the D coordinate arrays p and returns how many it did.
template <int D, bool Cubic>
inline std::size_t value_avx512(const BasisParams& bp, std::size_t n, const float* const* p, float* out) {
  static_assert(D >= 2 && D <= 4);
  constexpr int K = 1 << D;
  const Lattice& lattice = *bp.lattice;
  const PermBytes perm(lattice);
  const FloatAssembly assemble;
  __m512 corner[K][4];
  std::size_t done = 0;
  for (; done + 64 <= n; done += 64) {
    __m512 f[D][4];
    __m512i cell[D][4];
    split_batch<D>(p, done, f, cell);
    __m512i hash[K];
    corner_hashes<D>(perm, cell, hash);
    for (int k = 0; k < K; ++k) {
      const __mmask64 high = _mm512_movepi8_mask(hash[k]);
      const __m512i planes[4] = {lookup_bytes(lattice.value_bytes[0], hash[k], high),
                                 lookup_bytes(lattice.value_bytes[1], hash[k], high),
                                 lookup_bytes(lattice.value_bytes[2], hash[k], high),
                                 lookup_bytes(lattice.value_bytes[3], hash[k], high)};
      assemble(planes, corner[k]);
    }
    for (int g = 0; g < 4; ++g) {
      __m512 v[K];
      for (int k = 0; k < K; ++k) v[k] = corner[k][g];
      // reduce_corners<D, false>: along axis 0 first, pairs (2k, 2k + 1).
      for (int a = 0; a < D; ++a) {
        const __m512 s = Cubic ? fade_cubic16(f[a][g]) : f[a][g];
        for (int k = 0; k < (K >> (a + 1)); ++k) v[k] = lerp16(s, v[2 * k], v[2 * k + 1]);
      }
      _mm512_storeu_ps(out + done + 16 * g, v[0]);
    }
  }
  return done;
}

}  // namespace PROCTEX_ISA_NAMESPACE
}  // namespace proctex::noise::detail

#pragma GCC diagnostic pop
