#pragma once
// Building blocks of the AVX-512 lattice kernels (gradient2_avx512.h, gradient3_avx512.h,
// simplex3_avx512.h): Perlin's permutation as byte permutes, the cell split, and the float
// steps of lattice_math.h and corner_gradients.h, each in the same operation order as the
// scalar code so that the kernels give the same bits. Requires AVX512-VBMI.
#include <immintrin.h>

#include <cstddef>
#include <cstdint>
#include <type_traits>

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

// split16 for the 64 points from `at` of D coordinate arrays: f[a][g] and cell[a][g] hold lane
// group g (points at + 16g ..) of axis a.
template <int D>
PROCTEX_KERNEL void split_batch(const float* const* p, std::size_t at, __m512 (&f)[D][4], __m512i (&cell)[D][4]) {
#pragma GCC unroll 4
  for (int a = 0; a < D; ++a)
#pragma GCC unroll 4
    for (int g = 0; g < 4; ++g) split16(_mm512_loadu_ps(p[a] + at + 16 * g), f[a][g], cell[a][g]);
}

// Packs the low bytes of four 16-lane dword vectors (lanes 16g + i, g = 0..3) into one
// 64-lane byte vector, interleaved: lane 16g + i goes to byte 4i + g. The byte-wise hashing does
// not care about the order, and lane group g's hashes come back as dwords with group_hash<g>, a
// shift, instead of an extract and a widening per corner.
PROCTEX_KERNEL __m512i pack_bytes(const __m512i (&c)[4]) {
  __m512i r = _mm512_mask_blend_epi8(0x2222222222222222ull, c[0], _mm512_slli_epi32(c[1], 8));
  r = _mm512_mask_blend_epi8(0x4444444444444444ull, r, _mm512_slli_epi32(c[2], 16));
  return _mm512_mask_blend_epi8(0x8888888888888888ull, r, _mm512_slli_epi32(c[3], 24));
}

// The hashes of lane group G (lanes 16G .. 16G+15) from a pack_bytes-ordered byte vector, one
// per dword in its low byte; the bytes above are other groups' (the kernels read low bits only).
template <int G>
PROCTEX_KERNEL __m512i group_hash(__m512i h) {
  if constexpr (G == 0) return h;
  return _mm512_srli_epi32(h, 8 * G);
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

// A 256-entry byte table (one byte plane of a float table, Lattice::feature_bytes) looked up
// by 64 byte indices; `high` is the indices' top bits (movepi8_mask), shared by the planes.
PROCTEX_KERNEL __m512i lookup_bytes(const std::uint8_t* table, __m512i index, __mmask64 high) {
  const __m512i lo = _mm512_permutex2var_epi8(_mm512_load_si512(table), index, _mm512_load_si512(table + 64));
  const __m512i hi = _mm512_permutex2var_epi8(_mm512_load_si512(table + 128), index, _mm512_load_si512(table + 192));
  return _mm512_mask_blend_epi8(high, lo, hi);
}

// Four byte planes looked up in pack_bytes order (lane 16g + i at byte 4i + g), put back
// together as the four lane groups' floats: a 4x4 byte transpose per dword, as byte pairs
// (vpermt2b) and then pairs of pairs (vpermt2w).
struct FloatAssembly {
  __m512i pairs_low, pairs_high, words_even, words_odd;
  FloatAssembly() {
    alignas(64) std::uint8_t low[64], high[64];
    for (int j = 0; j < 32; ++j) {
      const int g = j / 16, i = j % 16;
      low[2 * j] = static_cast<std::uint8_t>(4 * i + g);
      low[2 * j + 1] = static_cast<std::uint8_t>(64 + 4 * i + g);
      high[2 * j] = static_cast<std::uint8_t>(4 * i + g + 2);
      high[2 * j + 1] = static_cast<std::uint8_t>(64 + 4 * i + g + 2);
    }
    alignas(64) std::uint16_t even[32], odd[32];
    for (int i = 0; i < 16; ++i) {
      even[2 * i] = static_cast<std::uint16_t>(i);
      even[2 * i + 1] = static_cast<std::uint16_t>(32 + i);
      odd[2 * i] = static_cast<std::uint16_t>(16 + i);
      odd[2 * i + 1] = static_cast<std::uint16_t>(48 + i);
    }
    pairs_low = _mm512_load_si512(low);
    pairs_high = _mm512_load_si512(high);
    words_even = _mm512_load_si512(even);
    words_odd = _mm512_load_si512(odd);
  }
  // planes[b]: byte b (0 the lowest) of each lane's float; out[g]: lane group g's floats.
  PROCTEX_KERNEL void operator()(const __m512i (&planes)[4], __m512 (&out)[4]) const {
    const __m512i u0 = _mm512_permutex2var_epi8(planes[0], pairs_low, planes[1]);   // groups 0, 1: bytes 0, 1
    const __m512i u1 = _mm512_permutex2var_epi8(planes[0], pairs_high, planes[1]);  // groups 2, 3
    const __m512i v0 = _mm512_permutex2var_epi8(planes[2], pairs_low, planes[3]);   // bytes 2, 3
    const __m512i v1 = _mm512_permutex2var_epi8(planes[2], pairs_high, planes[3]);
    out[0] = _mm512_castsi512_ps(_mm512_permutex2var_epi16(u0, words_even, v0));
    out[1] = _mm512_castsi512_ps(_mm512_permutex2var_epi16(u0, words_odd, v0));
    out[2] = _mm512_castsi512_ps(_mm512_permutex2var_epi16(u1, words_even, v1));
    out[3] = _mm512_castsi512_ps(_mm512_permutex2var_epi16(u1, words_odd, v1));
  }
};

// hash_cell<D> of the 2^D corners of each lane's cell (corner k: axis a at the next cell when
// bit a of k is set), from the cells in pack_bytes order: axis by axis, the partial hashes of
// the lower axes' corners, each continued by both cells of the next axis.
template <int D>
PROCTEX_KERNEL void corner_hashes(const PermBytes& perm, const __m512i (&cell)[D][4], __m512i (&hash)[1 << D]) {
  const __m512i one = _mm512_set1_epi8(1);
  const __m512i x = pack_bytes(cell[0]);
  hash[0] = perm(x);
  hash[1] = perm(_mm512_add_epi8(x, one));
  for (int a = 1; a < D; ++a) {
    const __m512i c = pack_bytes(cell[a]), c1 = _mm512_add_epi8(c, one);
    for (int j = (1 << a) - 1; j >= 0; --j) {
      hash[j + (1 << a)] = perm(_mm512_add_epi8(hash[j], c1));
      hash[j] = perm(_mm512_add_epi8(hash[j], c));
    }
  }
}

// Stores lane group G's value times `scale` and, with Grad, its D gradient components times
// `scale` (the kernels' last step: the noise's normalising factor).
template <int G, int D, bool Grad>
PROCTEX_KERNEL void store_scaled(__m512 value, const __m512 (&gradient)[D], float scale, float* out,
                                 float* const* grad) {
  const __m512 factor = _mm512_set1_ps(scale);
  _mm512_storeu_ps(out + 16 * G, _mm512_mul_ps(value, factor));
  if constexpr (Grad) {
    for (int a = 0; a < D; ++a) _mm512_storeu_ps(grad[a] + 16 * G, _mm512_mul_ps(gradient[a], factor));
  }
}

// Runs group(G, grad) for the lane groups G = 0..3 of the batch at `at` (G an integral
// constant, for the templates), with grad pointing at the batch's D gradient outputs when Grad.
template <int D, bool Grad, class Group>
PROCTEX_KERNEL void for_each_group(float* const* grad, std::size_t at, Group&& group) {
  float* g[D] = {};
  if constexpr (Grad) {
    for (int b = 0; b < D; ++b) g[b] = grad[b] + at;
  }
  group(std::integral_constant<int, 0>{}, g);
  group(std::integral_constant<int, 1>{}, g);
  group(std::integral_constant<int, 2>{}, g);
  group(std::integral_constant<int, 3>{}, g);
}

// One lerp step of reduce_corners<D, true> along axis A for the pair (value, hi): the
// gradients are lerped and, along A, gain the fade's derivative times the difference.
template <int A, int D>
PROCTEX_KERNEL void lerp_with_gradient(__m512 s, __m512 ds, __m512& value, __m512 (&g)[D],
                                       __m512 hi, const __m512 (&ghi)[D]) {
  const __m512 lo = value;
#pragma GCC unroll 4
  for (int b = 0; b < D; ++b) {
    const __m512 l = lerp16(s, g[b], ghi[b]);
    g[b] = b == A ? _mm512_add_ps(l, _mm512_mul_ps(ds, _mm512_sub_ps(hi, lo))) : l;
  }
  value = lerp16(s, lo, hi);
}

}  // namespace PROCTEX_ISA_NAMESPACE
}  // namespace proctex::noise::detail

#pragma GCC diagnostic pop
