#pragma once
// The pseudo-random gradient at a lattice corner, chosen by the corner's hash, dotted with the
// offset d from the corner. Each returns g.d and, when Grad, writes g (the corner's contribution
// to the noise's analytic gradient). All selections are arithmetic, so they vectorise.
#include <bit>
#include <cstdint>

#include "proctex/noise/detail/lattice_math.h"

namespace proctex::noise::detail {
inline namespace PROCTEX_ISA_NAMESPACE {

template <int D, bool Grad>
PROCTEX_KERNEL float corner_gradient(std::int32_t h, const float* d, float* g);

// 1D: 16 slopes +-1/8 ... +-1.
template <>
PROCTEX_KERNEL float corner_gradient<1, false>(std::int32_t h, const float* d, float*) {
  const float slope = static_cast<float>((h & 7) + 1) * 0.125f;
  return (h & 8) ? -slope * d[0] : slope * d[0];
}
template <>
PROCTEX_KERNEL float corner_gradient<1, true>(std::int32_t h, const float* d, float* g) {
  const float slope = static_cast<float>((h & 7) + 1) * 0.125f;
  g[0] = (h & 8) ? -slope : slope;
  return (h & 8) ? -slope * d[0] : slope * d[0];
}

// 2D: eight unit vectors 45 degrees apart, k = h & 7 at angle 45k degrees. Bit 2 of k negates
// (adds 180 degrees); m = k & 3 picks (1,0), (s,s), (0,1), (-s,s) with s = 1/sqrt(2). Written
// with bit operations only, which vectorise (equality tests would become scalar bit tests).
template <bool Grad>
PROCTEX_KERNEL float corner_gradient_2d(std::int32_t h, const float* d, float* g) {
  constexpr float s = 0.70710678118654752f;
  const int m = h & 3;
  const bool diagonal = (m & 1) != 0;
  const float upper = static_cast<float>(m >> 1);  // m = 2 or 3
  const float ax = diagonal ? ((m & 2) ? -s : s) : 1.0f - upper;
  const float ay = diagonal ? s : upper;
  const bool flip = (h & 4) != 0;
  const float gx = flip ? -ax : ax;
  const float gy = flip ? -ay : ay;
  if constexpr (Grad) {
    g[0] = gx;
    g[1] = gy;
  }
  return gx * d[0] + gy * d[1];
}
template <>
PROCTEX_KERNEL float corner_gradient<2, false>(std::int32_t h, const float* d, float* g) {
  return corner_gradient_2d<false>(h, d, g);
}
template <>
PROCTEX_KERNEL float corner_gradient<2, true>(std::int32_t h, const float* d, float* g) {
  return corner_gradient_2d<true>(h, d, g);
}

// 3D: Ken Perlin's grad() from his reference ImprovedNoise (2002): the 12 cube-edge directions,
// with 4 of them repeated to fill 16 hash values. Written exactly as the reference computes it.
template <bool Grad>
PROCTEX_KERNEL float corner_gradient_3d(std::int32_t h, const float* d, float* g) {
  h &= 15;
  const bool u_is_x = h < 8;
  const bool v_is_y = h < 4;
  const bool v_is_x = (!v_is_y) & ((h == 12) | (h == 14));
  const float u = u_is_x ? d[0] : d[1];
  const float v = v_is_y ? d[1] : (v_is_x ? d[0] : d[2]);
  const bool neg_u = (h & 1) != 0;
  const bool neg_v = (h & 2) != 0;
  if constexpr (Grad) {
    const float su = neg_u ? -1.0f : 1.0f;
    const float sv = neg_v ? -1.0f : 1.0f;
    g[0] = (u_is_x ? su : 0.0f) + (v_is_x ? sv : 0.0f);
    g[1] = (u_is_x ? 0.0f : su) + (v_is_y ? sv : 0.0f);
    g[2] = ((!v_is_y) & (!v_is_x)) ? sv : 0.0f;
  }
  return (neg_u ? -u : u) + (neg_v ? -v : v);
}
template <>
PROCTEX_KERNEL float corner_gradient<3, false>(std::int32_t h, const float* d, float* g) {
  return corner_gradient_3d<false>(h, d, g);
}
template <>
PROCTEX_KERNEL float corner_gradient<3, true>(std::int32_t h, const float* d, float* g) {
  return corner_gradient_3d<true>(h, d, g);
}

// 4D: the 32 edge directions of the 4-cube (one component 0, the others +-1), as in Perlin's
// 4D extension: bits 3-4 pick the zero axis, bits 0-2 the signs of the other three.
template <bool Grad>
PROCTEX_KERNEL float corner_gradient_4d(std::int32_t h, const float* d, float* g) {
  // Bits 3-4 pick the zero axis z; sign bits 0-2 go, in order, to the other axes. Built from
  // integer bit operations on the float's representation: compiler-visible comparisons here
  // turn into a switch that blocks if-conversion and with it vectorisation.
  const std::int32_t z = (h >> 3) & 3;
  float c[4];
#pragma GCC unroll 4
  for (int a = 0; a < 4; ++a) {
    const std::int32_t diff = z - a;
    const std::int32_t nonzero = (diff | -diff) >> 31;  // -1 when a != z, else 0
    const std::int32_t after = (diff >> 31) & 1;        // 1 when a > z
    const std::int32_t sign = (h >> (a - after)) & 1;
    c[a] = std::bit_cast<float>(((sign << 31) | 0x3f800000) & nonzero);  // +-1 or +0
  }
  float sum = 0.0f;
#pragma GCC unroll 4
  for (int a = 0; a < 4; ++a) {
    if constexpr (Grad) g[a] = c[a];
    sum += c[a] * d[a];
  }
  return sum;
}
template <>
PROCTEX_KERNEL float corner_gradient<4, false>(std::int32_t h, const float* d, float* g) {
  return corner_gradient_4d<false>(h, d, g);
}
template <>
PROCTEX_KERNEL float corner_gradient<4, true>(std::int32_t h, const float* d, float* g) {
  return corner_gradient_4d<true>(h, d, g);
}

}  // namespace PROCTEX_ISA_NAMESPACE
}  // namespace proctex::noise::detail
