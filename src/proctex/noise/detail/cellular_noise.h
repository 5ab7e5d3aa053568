#pragma once
// Cellular noise (Worley, "A cellular texture basis function", SIGGRAPH 1996): one feature point
// per lattice cell, jittered from the cell centre; F1 and F2 are the distances from p to the
// nearest and second-nearest feature points.
//
// The kernel searches the (2R+1)^D cells around p. Feature points outside that block are at
// least R + 0.5 - jitter/2 + (distance from p to its cell's nearest face) away in every metric,
// so the answer is exact when the wanted distance is within that bound; `exact` reports whether
// it is, and the caller repeats the rare inexact points with R = 2.
#include <algorithm>
#include <cmath>

#include "proctex/noise/detail/basis_params.h"
#include "proctex/noise/detail/lattice_math.h"
#include "proctex/noise/detail/lattice_noise.h"

namespace proctex::noise::detail {
inline namespace PROCTEX_ISA_NAMESPACE {

template <Metric M, int D>
PROCTEX_KERNEL float metric_distance(const float* v) {
  float r = 0.0f;
#pragma GCC unroll 4
  for (int a = 0; a < D; ++a) {
    if constexpr (M == Metric::Euclidean) r += v[a] * v[a];
    if constexpr (M == Metric::Manhattan) r += std::fabs(v[a]);
    if constexpr (M == Metric::Chebyshev) r = std::max(r, std::fabs(v[a]));
  }
  return r;  // squared for Euclidean
}

// d(distance)/dp for the feature at offset v = feature - p with distance `dist`.
template <Metric M, int D>
PROCTEX_KERNEL void metric_gradient(const float* v, float dist, float* g) {
  if constexpr (M == Metric::Euclidean) {
    const float inv = dist > 0.0f ? -1.0f / dist : 0.0f;
    for (int a = 0; a < D; ++a) g[a] = v[a] * inv;
  } else if constexpr (M == Metric::Manhattan) {
    for (int a = 0; a < D; ++a) g[a] = v[a] > 0.0f ? -1.0f : (v[a] < 0.0f ? 1.0f : 0.0f);
  } else {
    int arg = 0;
    for (int a = 1; a < D; ++a) arg = std::fabs(v[a]) > std::fabs(v[arg]) ? a : arg;
    for (int a = 0; a < D; ++a) {
      g[a] = a != arg ? 0.0f : (v[a] > 0.0f ? -1.0f : (v[a] < 0.0f ? 1.0f : 0.0f));
    }
  }
}

// The permutation index of the cell `offset` cells from `c` (c in [0, period)), wrapped
// modulo the period first, so that neighbours across the period's edge are the right cells.
PROCTEX_KERNEL std::int32_t wrap_cell(std::int32_t c, int offset, std::int32_t period) {
  std::int32_t n = (c + offset) % period;
  n = n < 0 ? n + period : n;
  return n & 255;
}

// The cell of p for the cellular search: its permutation index, or its index within the
// period when periodic (wrap_cell wraps and masks it per neighbour).
template <int D, bool Periodic>
PROCTEX_KERNEL void cellular_split(const BasisParams& bp, const float* p, std::int32_t* c0,
                                   float* f) {
#pragma GCC unroll 4
  for (int a = 0; a < D; ++a) {
    const AxisSplit s = Periodic ? split_axis_periodic(p[a], bp.period[a]) : split_axis(p[a]);
    c0[a] = Periodic ? s.period_cell : s.cell;
    f[a] = s.fraction;
  }
}

// The running search state of one point: the two smallest distances (squared for Euclidean),
// the offsets to their feature points, and the nearest cell's hash.
template <int D>
struct CellSearch {
  float best1 = 3.0e38f, best2 = 3.0e38f;
  float v1[D] = {}, v2[D] = {};
  std::int32_t hash1 = 0;
};

template <int R, int D>
inline constexpr int kSearchCells = D == 1 ? 2 * R + 1
                                    : D == 2 ? (2 * R + 1) * (2 * R + 1)
                                    : D == 3 ? (2 * R + 1) * (2 * R + 1) * (2 * R + 1)
                                             : (2 * R + 1) * (2 * R + 1) * (2 * R + 1) * (2 * R + 1);

// Cell offset number `index` of the (2R+1)^D block, axis 0 fastest.
template <int R, int D>
PROCTEX_KERNEL void search_offset(int index, int* offset) {
  for (int a = 0; a < D; ++a) {
    offset[a] = index % (2 * R + 1) - R;
    index /= 2 * R + 1;
  }
}

// Visits the cell at `offset` from the point's cell c0 (fraction f) and updates the search.
template <int D, bool Periodic, Metric M>
PROCTEX_KERNEL void visit_cell(const BasisParams& bp, const std::int32_t* c0, const float* f,
                               const int* offset, CellSearch<D>& s) {
  const Lattice& lattice = *bp.lattice;
  std::int32_t c[D];
#pragma GCC unroll 4
  for (int a = 0; a < D; ++a) {
    c[a] = Periodic ? wrap_cell(c0[a], offset[a], bp.period[a]) : (c0[a] + offset[a]) & 255;
  }
  const std::int32_t h = hash_cell<D>(lattice, c);
  float v[D];
#pragma GCC unroll 4
  for (int a = 0; a < D; ++a) {
    const float centre = static_cast<float>(offset[a]) + 0.5f;
    v[a] = centre + bp.jitter * (lattice.feature[a][h] - 0.5f) - f[a];
  }
  const float dist = metric_distance<M, D>(v);
  const bool nearest = dist < s.best1;
  const bool second = dist < s.best2;
#pragma GCC unroll 4
  for (int a = 0; a < D; ++a) {
    s.v2[a] = nearest ? s.v1[a] : (second ? v[a] : s.v2[a]);
    s.v1[a] = nearest ? v[a] : s.v1[a];
  }
  s.best2 = nearest ? s.best1 : (second ? dist : s.best2);
  s.best1 = nearest ? dist : s.best1;
  s.hash1 = nearest ? h : s.hash1;
}

// The requested value (and gradient) from a finished search, and whether a (2R+1)^D search is
// provably enough for it.
template <int D, bool Grad, Metric M, int R>
PROCTEX_KERNEL float finish_search(const BasisParams& bp, const float* f, const CellSearch<D>& s,
                                   float* grad, bool* exact) {
  float f1 = s.best1, f2 = s.best2;
  if constexpr (M == Metric::Euclidean) {
    f1 = std::sqrt(s.best1);
    f2 = std::sqrt(s.best2);
  }
  float face = 1.0f;
  for (int a = 0; a < D; ++a) face = std::min(face, std::min(f[a], 1.0f - f[a]));
  const float bound = static_cast<float>(R) + 0.5f - 0.5f * bp.jitter + face;
  const CellReturn mode = bp.cell;
  const float needed = (mode == CellReturn::F1) | (mode == CellReturn::CellId) ? f1 : f2;
  *exact = needed <= bound;
  if constexpr (Grad) {
    float g1[D], g2[D];
    metric_gradient<M, D>(s.v1, f1, g1);
    metric_gradient<M, D>(s.v2, f2, g2);
    for (int a = 0; a < D; ++a) {
      grad[a] = mode == CellReturn::F1 ? g1[a]
                : mode == CellReturn::F2 ? g2[a]
                : mode == CellReturn::F2MinusF1 ? g2[a] - g1[a]
                                                : 0.0f;
    }
  }
  const float id = (bp.lattice->value[s.hash1] + 1.0f) * 0.5f;
  return mode == CellReturn::F1 ? f1
         : mode == CellReturn::F2 ? f2
         : mode == CellReturn::F2MinusF1 ? f2 - f1
                                         : id;
}

template <int D, bool Grad, bool Periodic, Metric M, int R>
PROCTEX_KERNEL float cellular_noise(const BasisParams& bp, const float* p, float* grad, bool* exact) {
  std::int32_t c0[D];
  float f[D];
  cellular_split<D, Periodic>(bp, p, c0, f);
  CellSearch<D> s;
  for (int index = 0; index < kSearchCells<R, D>; ++index) {
    int offset[D];
    search_offset<R, D>(index, offset);
    visit_cell<D, Periodic, M>(bp, c0, f, offset, s);
  }
  return finish_search<D, Grad, M, R>(bp, f, s, grad, exact);
}

// Exact cellular noise for one point: the 3^D search, widened to 5^D when needed.
template <int D, bool Grad, bool Periodic, Metric M>
PROCTEX_KERNEL float cellular_noise_exact(const BasisParams& bp, const float* p, float* grad) {
  bool exact = true;
  float n = cellular_noise<D, Grad, Periodic, M, 1>(bp, p, grad, &exact);
  if (!exact) n = cellular_noise<D, Grad, Periodic, M, 2>(bp, p, grad, &exact);
  return n;
}

}  // namespace PROCTEX_ISA_NAMESPACE
}  // namespace proctex::noise::detail
