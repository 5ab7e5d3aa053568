#pragma once
// Shared inline pieces of the lattice noises: splitting a coordinate into a lattice cell and a
// fraction, hashing a cell through the permutation, the interpolation curves, and the
// lerp-reduction over the 2^D corners of a cell that carries the analytic gradient along.
//
// Everything here is branch-free on data and uses only IEEE-exact operations in a fixed order,
// so the scalar functions and the batched kernels (compiled for several instruction sets, with
// -ffp-contract=off) give the same bits.
#include <cstdint>

#include "proctex/noise/lattice.h"

// Every kernel is compiled once per instruction set (kernels_<isa>.cpp) and once for the scalar
// reference; each build's inline functions live in their own inline namespace, so the linker
// never merges an AVX-512 copy with a baseline one.
#ifndef PROCTEX_ISA_NAMESPACE
#define PROCTEX_ISA_NAMESPACE isa_reference
#endif

// Kernels must inline into the batched loops for those loops to vectorise.
#define PROCTEX_KERNEL inline __attribute__((always_inline))
#define PROCTEX_LAMBDA_KERNEL __attribute__((always_inline))

namespace proctex::noise::detail {
inline namespace PROCTEX_ISA_NAMESPACE {

// floor(), exactly. With SSE4.1 and later it is one vector instruction; the x86-64 baseline
// has none, so there it is built from round-to-nearest by adding and subtracting 2^23 (exact for
// |x| < 2^23; larger floats are integers already), which vectorises with SSE2. Zero is returned
// as is so that floor(-0) = -0 as in libm.
PROCTEX_KERNEL float lattice_floor(float x) {
#if defined(__SSE4_1__) || !defined(__x86_64__)
  return __builtin_floorf(x);
#else
  const float magnitude = __builtin_fabsf(x);
  const float shift = __builtin_copysignf(8388608.0f, x);
  const float nearest = (x + shift) - shift;
  const float down = nearest > x ? nearest - 1.0f : nearest;
  return (magnitude < 8388608.0f) & (x != 0.0f) ? down : x;
#endif
}

// The cell of x reduced modulo 256 (the permutation's period) and modulo `period` when periodic,
// the next cell, and the fraction of x in the cell. Exact for every finite float: fl/256 and the
// product are exact, and the difference is an integer in [0, 256) that floats hold exactly.
struct AxisSplit {
  std::int32_t cell;   // permutation index of the cell, in [0, 255]
  std::int32_t next;   // permutation index of the next cell
  float fraction;      // x - floor(x), in [0, 1)
  std::int32_t period_cell;  // the cell modulo the period, before masking (periodic only)
};

PROCTEX_KERNEL AxisSplit split_axis(float x) {
  const float fl = lattice_floor(x);
  const float reduced = fl - 256.0f * lattice_floor(fl * (1.0f / 256.0f));
  // The mask keeps a non-finite x (unspecified result) from indexing outside the tables.
  const std::int32_t cell = static_cast<std::int32_t>(reduced) & 255;
  return {cell, (cell + 1) & 255, x - fl, cell};
}

// Periodic variant: the lattice repeats every `period` cells (period >= 1). Double precision
// keeps the modulo exact for any float coordinate below 2^53.
PROCTEX_KERNEL AxisSplit split_axis_periodic(float x, std::int32_t period) {
  const float fl = lattice_floor(x);
  const double p = static_cast<double>(period);
  const double q = static_cast<double>(fl) / p;
  double qf = static_cast<double>(static_cast<std::int64_t>(q));
  qf = qf > q ? qf - 1.0 : qf;
  std::int32_t cell = static_cast<std::int32_t>(static_cast<double>(fl) - p * qf);
  cell = (cell >= 0) & (cell < period) ? cell : 0;  // only a non-finite x lands outside
  const std::int32_t next = cell + 1 == period ? 0 : cell + 1;
  return {cell & 255, next & 255, x - fl, cell};
}

// Perlin's hash of a lattice point: perm[perm[perm[x] + y] + z] ..., axes in order x, y, z, w.
template <int D>
PROCTEX_KERNEL std::int32_t hash_cell(const Lattice& lattice, const std::int32_t* c) {
  std::int32_t h = lattice.perm[c[0]];
  for (int a = 1; a < D; ++a) h = lattice.perm[h + c[a]];
  return h;
}

// Ken Perlin's quintic fade 6t^5 - 15t^4 + 10t^3 (Improving Noise, 2002), written as in his
// reference, and its derivative 30t^2(t-1)^2.
PROCTEX_KERNEL float fade_quintic(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }
PROCTEX_KERNEL float fade_quintic_derivative(float t) {
  return 30.0f * t * t * (t * (t - 2.0f) + 1.0f);
}
// Cubic Hermite fade 3t^2 - 2t^3 (smoothstep) and its derivative.
PROCTEX_KERNEL float fade_cubic(float t) { return t * t * (3.0f - 2.0f * t); }
PROCTEX_KERNEL float fade_cubic_derivative(float t) { return 6.0f * t * (1.0f - t); }

PROCTEX_KERNEL float lerp(float t, float a, float b) { return a + t * (b - a); }

// Reduces the 2^D corner values of a cell to one value by nested lerps, axis 0 innermost (the
// order of Perlin's reference). When Grad, corner_grad holds each corner's gradient and grad
// receives d(value)/dx: the lerp of the corner gradients plus the fade's derivative times the
// difference along the axis being reduced.
template <int D, bool Grad>
PROCTEX_KERNEL float reduce_corners(float* value, float (*corner_grad)[4], const float* s,
                            const float* ds, float* grad) {
#pragma GCC unroll 4
  for (int a = 0; a < D; ++a) {
    const int count = (1 << D) >> (a + 1);
#pragma GCC unroll 8
    for (int k = 0; k < count; ++k) {
      const float lo = value[2 * k];
      const float hi = value[2 * k + 1];
      if constexpr (Grad) {
#pragma GCC unroll 4
        for (int b = 0; b < D; ++b) {
          float g = lerp(s[a], corner_grad[2 * k][b], corner_grad[2 * k + 1][b]);
          corner_grad[k][b] = b == a ? g + ds[a] * (hi - lo) : g;
        }
      }
      value[k] = lerp(s[a], lo, hi);
    }
  }
  if constexpr (Grad) {
    for (int b = 0; b < D; ++b) grad[b] = corner_grad[0][b];
  }
  return value[0];
}

}  // namespace PROCTEX_ISA_NAMESPACE
}  // namespace proctex::noise::detail
