#pragma once
// The 3^D cell search of 2D and 3D cellular noise (cellular_noise.h's visit_cell over the block
// around each point) for 64 points at a time with AVX-512. First, per batch, the 9 or 27 cells'
// hashes in byte lanes and their feature points' offsets, each float looked up as four byte
// planes (Lattice::feature_bytes) and put back together; then, per lane group of 16, the
// distances and the running nearest and second nearest in registers, in the reference's order
// and arithmetic, so that every lane ends with the same bits as the scalar search. The caller
// finishes the lanes (finish_search) as it does the others. Without the gradient and not
// periodic; included only by the AVX-512 kernel build (which requires AVX512-VBMI).
#include <immintrin.h>

#include <cstddef>
#include <cstdint>

#include "proctex/noise/detail/cellular_noise.h"
#include "proctex/noise/detail/lattice_avx512.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace proctex::noise::detail {
inline namespace PROCTEX_ISA_NAMESPACE {

// The batch's 3^D cells: hashes (pack_bytes order) and feature offsets feature[cell][axis][group].
template <int D>
struct CellularBatch {
  static constexpr int kCells = kSearchCells<1, D>;
  __m512i hash[kCells];
  __m512 feature[kCells][D][4];
};

template <Metric M, int D>
PROCTEX_KERNEL __m512 cell_distance16(const __m512 (&v)[D]) {
  const __m512 magnitude = _mm512_castsi512_ps(_mm512_set1_epi32(0x7fffffff));
  // r = 0, then per axis r += v v, r += |v| or r = std::max(r, |v|), where 0 + v0 v0 is v0 v0 and
  // 0 + |v0| is |v0| (neither is ever -0), and the max is (|v| > r) ? |v| : r, which skips a NaN
  // as std::max does.
  __m512 r = M == Metric::Chebyshev ? _mm512_max_ps(_mm512_and_ps(v[0], magnitude), _mm512_setzero_ps())
             : M == Metric::Euclidean ? _mm512_mul_ps(v[0], v[0])
                                      : _mm512_and_ps(v[0], magnitude);
#pragma GCC unroll 3
  for (int a = 1; a < D; ++a) {
    if constexpr (M == Metric::Euclidean) r = _mm512_add_ps(r, _mm512_mul_ps(v[a], v[a]));
    if constexpr (M == Metric::Manhattan) r = _mm512_add_ps(r, _mm512_and_ps(v[a], magnitude));
    if constexpr (M == Metric::Chebyshev) r = _mm512_max_ps(_mm512_and_ps(v[a], magnitude), r);
  }
  return r;
}

// The search for lane group G of the batch: the running state as visit_cell keeps it (Second:
// the second nearest too; Id: the nearest cell's hash too), stored for the finish.
template <int G, int D, Metric M, bool Second, bool Id>
PROCTEX_KERNEL void cellular_group(const BasisParams& bp, const CellularBatch<D>& batch, const __m512 (&f)[D][4],
                                    float* best1_out, float* best2_out, std::int32_t* hash1_out) {
  const __m512 jitter = _mm512_set1_ps(bp.jitter), half = _mm512_set1_ps(0.5f);
  __m512 best1 = _mm512_set1_ps(3.0e38f), best2 = best1;
  __m512i hash1 = _mm512_setzero_si512();
#pragma GCC unroll 27
  for (int index = 0; index < CellularBatch<D>::kCells; ++index) {
    int offset[D];
    search_offset<1, D>(index, offset);
    __m512 v[D];
#pragma GCC unroll 3
    for (int a = 0; a < D; ++a) {
      // centre + jitter (feature - 0.5) - f, the reference's order.
      const __m512 centre = _mm512_set1_ps(static_cast<float>(offset[a]) + 0.5f);
      v[a] = _mm512_sub_ps(
          _mm512_add_ps(centre, _mm512_mul_ps(jitter, _mm512_sub_ps(batch.feature[index][a][G], half))), f[a][G]);
    }
    const __m512 dist = cell_distance16<M, D>(v);
    if constexpr (Second || Id) {
      const __mmask16 nearest = _mm512_cmp_ps_mask(dist, best1, _CMP_LT_OQ);
      if constexpr (Second) {
        const __mmask16 second = _mm512_cmp_ps_mask(dist, best2, _CMP_LT_OQ);
        best2 = _mm512_mask_blend_ps(nearest, _mm512_mask_blend_ps(second, best2, dist), best1);
      }
      if constexpr (Id) {
        const __m512i h = _mm512_and_si512(group_hash<G>(batch.hash[index]), _mm512_set1_epi32(255));
        hash1 = _mm512_mask_blend_epi32(nearest, hash1, h);
      }
      best1 = _mm512_mask_blend_ps(nearest, best1, dist);
    } else {
      best1 = _mm512_min_ps(dist, best1);  // dist < best1 ? dist : best1, as visit_cell
    }
  }
  _mm512_storeu_ps(best1_out + 16 * G, best1);
  if constexpr (Second) _mm512_storeu_ps(best2_out + 16 * G, best2);
  if constexpr (Id) _mm512_storeu_si512(hash1_out + 16 * G, hash1);
}

// Searches points [0, n - n % 64) of the D coordinate arrays p and returns how many it did:
// best1, best2 (when Second) and hash1 (when Id) as visit_cell leaves them after the 3^D cells.
template <int D, Metric M, bool Second, bool Id>
inline std::size_t cellular_search_avx512(const BasisParams& bp, std::size_t n, const float* const* p, float* best1,
                                          float* best2, std::int32_t* hash1) {
  static_assert(D == 2 || D == 3);
  const Lattice& lattice = *bp.lattice;
  const PermBytes perm(lattice);
  const FloatAssembly assemble;
  CellularBatch<D> batch;
  std::size_t done = 0;
  for (; done + 64 <= n; done += 64) {
    __m512 f[D][4];
    __m512i cell[D][4];
    split_batch<D>(p, done, f, cell);
    // Each axis's cells one before, at and after the point's (mod 256).
    __m512i steps[D][3];
    for (int a = 0; a < D; ++a) {
      const __m512i c = pack_bytes(cell[a]);
      for (int d = 0; d < 3; ++d) steps[a][d] = _mm512_add_epi8(c, _mm512_set1_epi8(static_cast<char>(d - 1)));
    }
    // perm[perm[x] + y] (2D), perm[perm[perm[x] + y] + z] (3D), the shared parts once.
    __m512i x[3];
    for (int dx = 0; dx < 3; ++dx) x[dx] = perm(steps[0][dx]);
    __m512i xy[3][3];
    for (int dx = 0; dx < 3; ++dx)
      for (int dy = 0; dy < 3; ++dy) xy[dx][dy] = perm(_mm512_add_epi8(x[dx], steps[1][dy]));
    for (int index = 0; index < CellularBatch<D>::kCells; ++index) {
      const int dx = index % 3, dy = index / 3 % 3, dz = index / 9;
      const __m512i h = D == 2 ? xy[dx][dy] : perm(_mm512_add_epi8(xy[dx][dy], steps[D - 1][dz]));
      batch.hash[index] = h;
      const __mmask64 high = _mm512_movepi8_mask(h);
      for (int a = 0; a < D; ++a) {
        const __m512i planes[4] = {lookup_bytes(lattice.feature_bytes[a][0], h, high),
                                   lookup_bytes(lattice.feature_bytes[a][1], h, high),
                                   lookup_bytes(lattice.feature_bytes[a][2], h, high),
                                   lookup_bytes(lattice.feature_bytes[a][3], h, high)};
        assemble(planes, batch.feature[index][a]);
      }
    }
    cellular_group<0, D, M, Second, Id>(bp, batch, f, best1 + done, best2 + done, hash1 + done);
    cellular_group<1, D, M, Second, Id>(bp, batch, f, best1 + done, best2 + done, hash1 + done);
    cellular_group<2, D, M, Second, Id>(bp, batch, f, best1 + done, best2 + done, hash1 + done);
    cellular_group<3, D, M, Second, Id>(bp, batch, f, best1 + done, best2 + done, hash1 + done);
  }
  return done;
}

}  // namespace PROCTEX_ISA_NAMESPACE
}  // namespace proctex::noise::detail

#pragma GCC diagnostic pop
