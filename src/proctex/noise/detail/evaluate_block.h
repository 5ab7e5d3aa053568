#pragma once
// The batched kernels: the same arithmetic as evaluate_point.h, one operation over a block of up
// to kBlock points at a time, in structure-of-arrays buffers the compiler can vectorise. This
// header is compiled once per instruction set (kernels_*.cpp).
#include <algorithm>
#include <cstddef>

#include "proctex/noise/detail/evaluate_point.h"
#if defined(PROCTEX_ISA_AVX512)
#include "proctex/noise/detail/gradient2_avx512.h"
#include "proctex/noise/detail/gradient3_avx512.h"
#include "proctex/noise/detail/gradient4_avx512.h"
#include "proctex/noise/detail/cellular_avx512.h"
#include "proctex/noise/detail/simplex2_avx512.h"
#include "proctex/noise/detail/simplex3_avx512.h"
#include "proctex/noise/detail/simplex4_avx512.h"
#include "proctex/noise/detail/value_avx512.h"
#endif

namespace proctex::noise::detail {
inline namespace PROCTEX_ISA_NAMESPACE {

template <int D>
struct Lanes {
  float v[D][kBlock];
};

template <int D, bool Grad, class PointFn>
PROCTEX_KERNEL void for_each_lane(std::size_t begin, std::size_t n, const Lanes<D>& in,
                                  float* __restrict out, Lanes<D>& grad, PointFn fn) {
  for (std::size_t i = begin; i < n; ++i) {
    float p[D], g[D];
#pragma GCC unroll 4
    for (int a = 0; a < D; ++a) p[a] = in.v[a][i];
    out[i] = fn(p, g);
    if constexpr (Grad) {
#pragma GCC unroll 4
      for (int a = 0; a < D; ++a) grad.v[a][i] = g[a];
    }
  }
}

template <int D, bool Grad, bool Periodic, Metric M>
inline void cellular_block(const BasisParams& bp, std::size_t n, const Lanes<D>& in,
                           float* __restrict out, Lanes<D>& grad) {
  // Pass 1 searches the 3^D cells around every lane, one cell offset at a time over all lanes
  // (the lane loop vectorises); pass 2 finishes each lane; pass 3 redoes the rare lanes whose
  // answer could lie further out, with the scalar path's own code.
  std::int32_t cell[D][kBlock];
  Lanes<D> frac, v1, v2;
  float best1[kBlock], best2[kBlock];
  std::int32_t hash1[kBlock];
  int exact[kBlock];
  for (std::size_t i = 0; i < n; ++i) {
    float p[D], f[D];
    std::int32_t c0[D];
    for (int a = 0; a < D; ++a) p[a] = in.v[a][i];
    cellular_split<D, Periodic>(bp, p, c0, f);
    const CellSearch<D> s;
    for (int a = 0; a < D; ++a) {
      cell[a][i] = c0[a];
      frac.v[a][i] = f[a];
      v1.v[a][i] = s.v1[a];
      v2.v[a][i] = s.v2[a];
    }
    best1[i] = s.best1;
    best2[i] = s.best2;
    hash1[i] = s.hash1;
  }
  auto load = [&](std::size_t i, CellSearch<D>& s, std::int32_t* c0, float* f)
                  PROCTEX_LAMBDA_KERNEL {
    for (int a = 0; a < D; ++a) {
      c0[a] = cell[a][i];
      f[a] = frac.v[a][i];
      s.v1[a] = v1.v[a][i];
      s.v2[a] = v2.v[a][i];
    }
    s.best1 = best1[i];
    s.best2 = best2[i];
    s.hash1 = hash1[i];
  };
  std::size_t searched = 0;  // lanes whose search a hand-written kernel did
#if defined(PROCTEX_ISA_AVX512)
  if constexpr ((D == 2 || D == 3) && !Grad && !Periodic) {
    const CellReturn mode = bp.cell;
    const float* coords[D];
    for (int a = 0; a < D; ++a) coords[a] = in.v[a];
    if (mode == CellReturn::F1)
      searched = cellular_search_avx512<D, M, false, false>(bp, n, coords, best1, best2, hash1);
    else if (mode == CellReturn::CellId)
      searched = cellular_search_avx512<D, M, false, true>(bp, n, coords, best1, best2, hash1);
    else
      searched = cellular_search_avx512<D, M, true, false>(bp, n, coords, best1, best2, hash1);
  }
#endif
  for (int index = 0; index < kSearchCells<1, D>; ++index) {
    int offset[D];
    search_offset<1, D>(index, offset);
    for (std::size_t i = searched; i < n; ++i) {
      CellSearch<D> s;
      std::int32_t c0[D];
      float f[D];
      load(i, s, c0, f);
      visit_cell<D, Periodic, M>(bp, c0, f, offset, s);
      for (int a = 0; a < D; ++a) {
        v1.v[a][i] = s.v1[a];
        v2.v[a][i] = s.v2[a];
      }
      best1[i] = s.best1;
      best2[i] = s.best2;
      hash1[i] = s.hash1;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    CellSearch<D> s;
    std::int32_t c0[D];
    float f[D], g[D];
    load(i, s, c0, f);
    bool ok = true;
    out[i] = finish_search<D, Grad, M, 1>(bp, f, s, g, &ok);
    exact[i] = ok ? 1 : 0;
    if constexpr (Grad) {
      for (int a = 0; a < D; ++a) grad.v[a][i] = g[a];
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (exact[i]) continue;
    float p[D], g[D];
    for (int a = 0; a < D; ++a) p[a] = in.v[a][i];
    bool ok = true;
    out[i] = cellular_noise<D, Grad, Periodic, M, 2>(bp, p, g, &ok);
    if constexpr (Grad) {
      for (int a = 0; a < D; ++a) grad.v[a][i] = g[a];
    }
  }
}

template <int D, bool Grad, bool Periodic>
inline void basis_block_fixed(const BasisParams& bp, Basis basis, std::size_t n,
                              const Lanes<D>& in, float* __restrict out, Lanes<D>& grad) {
  switch (basis) {
    case Basis::White:
      return for_each_lane<D, Grad>(0, n, in, out, grad, [&](const float* p, float* g) PROCTEX_LAMBDA_KERNEL {
        return white_noise<D, Grad, Periodic>(bp, p, g);
      });
    case Basis::Value:
    case Basis::ValueLinear: {
      const bool cubic = basis == Basis::Value;
      std::size_t done = 0;
#if defined(PROCTEX_ISA_AVX512)
      if constexpr (D >= 2 && !Grad && !Periodic) {
        const float* coords[D];
        for (int a = 0; a < D; ++a) coords[a] = in.v[a];
        done = cubic ? value_avx512<D, true>(bp, n, coords, out) : value_avx512<D, false>(bp, n, coords, out);
      }
#endif
      if (cubic)
        return for_each_lane<D, Grad>(done, n, in, out, grad, [&](const float* p, float* g) PROCTEX_LAMBDA_KERNEL {
          return value_noise<D, Grad, Periodic, true>(bp, p, g);
        });
      return for_each_lane<D, Grad>(done, n, in, out, grad, [&](const float* p, float* g) PROCTEX_LAMBDA_KERNEL {
        return value_noise<D, Grad, Periodic, false>(bp, p, g);
      });
    }
    case Basis::Gradient: {
      std::size_t done = 0;
#if defined(PROCTEX_ISA_AVX512)
      if constexpr (D == 2 && !Periodic) {
        float* g[2] = {grad.v[0], grad.v[1]};
        done = gradient2_avx512<Grad>(bp, n, in.v[0], in.v[1], out, g);
      }
      if constexpr (D == 3 && !Periodic) {
        float* g[3] = {grad.v[0], grad.v[1], grad.v[2]};
        done = gradient3_avx512<Grad>(bp, n, in.v[0], in.v[1], in.v[2], out, g);
      }
      if constexpr (D == 4 && !Periodic) {
        float* g[4] = {grad.v[0], grad.v[1], grad.v[2], grad.v[3]};
        const float* const p[4] = {in.v[0], in.v[1], in.v[2], in.v[3]};
        done = gradient4_avx512<Grad>(bp, n, p, out, g);
      }
#endif
      return for_each_lane<D, Grad>(done, n, in, out, grad, [&](const float* p, float* g) PROCTEX_LAMBDA_KERNEL {
        return gradient_noise<D, Grad, Periodic>(bp, p, g);
      });
    }
    case Basis::ValueGradient:
      return for_each_lane<D, Grad>(0, n, in, out, grad, [&](const float* p, float* g) PROCTEX_LAMBDA_KERNEL {
        return value_gradient_noise<D, Grad, Periodic>(bp, p, g);
      });
    case Basis::Simplex:
      if constexpr (D >= 2 && !Periodic) {
        std::size_t done = 0;
#if defined(PROCTEX_ISA_AVX512)
        if constexpr (D == 2) {
          float* g[2] = {grad.v[0], grad.v[1]};
          done = simplex2_avx512<Grad>(bp, n, in.v[0], in.v[1], out, g);
        }
        if constexpr (D == 3) {
          float* g[3] = {grad.v[0], grad.v[1], grad.v[2]};
          done = simplex3_avx512<Grad>(bp, n, in.v[0], in.v[1], in.v[2], out, g);
        }
        if constexpr (D == 4) {
          float* g[4] = {grad.v[0], grad.v[1], grad.v[2], grad.v[3]};
          const float* const p[4] = {in.v[0], in.v[1], in.v[2], in.v[3]};
          done = simplex4_avx512<Grad>(bp, n, p, out, g);
        }
#endif
        return for_each_lane<D, Grad>(done, n, in, out, grad, [&](const float* p, float* g) PROCTEX_LAMBDA_KERNEL {
          return simplex_noise<D, Grad>(bp, p, g);
        });
      }
      if constexpr ((D == 2 || D == 3) && Periodic) {
        return for_each_lane<D, Grad>(0, n, in, out, grad, [&](const float* p, float* g) PROCTEX_LAMBDA_KERNEL {
          return simplex_periodic<D, Grad>(bp, p, g);
        });
      }
      return;
    case Basis::Cellular:
      switch (bp.metric) {
        case Metric::Euclidean:
          return cellular_block<D, Grad, Periodic, Metric::Euclidean>(bp, n, in, out, grad);
        case Metric::Manhattan:
          return cellular_block<D, Grad, Periodic, Metric::Manhattan>(bp, n, in, out, grad);
        case Metric::Chebyshev:
          return cellular_block<D, Grad, Periodic, Metric::Chebyshev>(bp, n, in, out, grad);
      }
  }
}

template <int D, bool Grad>
inline void basis_block(const BasisParams& bp, Basis basis, std::size_t n, const Lanes<D>& in,
                        float* __restrict out, Lanes<D>& grad) {
  if (bp.periodic) {
    basis_block_fixed<D, Grad, true>(bp, basis, n, in, out, grad);
  } else {
    basis_block_fixed<D, Grad, false>(bp, basis, n, in, out, grad);
  }
}

template <Fractal K, int D, bool Grad>
inline void fractal_block(const NoiseImpl& impl, std::size_t n, const Lanes<D>& in,
                          float* __restrict out, Lanes<D>& grad) {
  float sum[kBlock], weight[kBlock];
  Lanes<D> dsum, dweight, scaled, g;
  float octave_value[kBlock];
  for (std::size_t i = 0; i < n; ++i) {
    sum[i] = 0.0f;
    weight[i] = 1.0f;
    for (int a = 0; a < D; ++a) dsum.v[a][i] = dweight.v[a][i] = 0.0f;
  }
  for (std::size_t k = 0; k < impl.octave.size(); ++k) {
    const OctaveFactors o = impl.factors[k];
    for (int a = 0; a < D; ++a) {
      for (std::size_t i = 0; i < n; ++i) scaled.v[a][i] = in.v[a][i] * o.freq;
    }
    basis_block<D, Grad>(impl.octave[k], impl.spec.basis.basis, n, scaled, octave_value, g);
    for (std::size_t i = 0; i < n; ++i) {
      OctaveState<D> st;
      st.sum = sum[i];
      st.weight = weight[i];
      float gi[D];
      for (int a = 0; a < D; ++a) {
        st.dsum[a] = dsum.v[a][i];
        st.dweight[a] = dweight.v[a][i];
        gi[a] = Grad ? g.v[a][i] : 0.0f;
      }
      octave_step<K, D, Grad>(o, octave_value[i], gi, st);
      sum[i] = st.sum;
      weight[i] = st.weight;
      for (int a = 0; a < D; ++a) {
        dsum.v[a][i] = st.dsum[a];
        dweight.v[a][i] = st.dweight[a];
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = sum[i];
    if constexpr (Grad) {
      for (int a = 0; a < D; ++a) grad.v[a][i] = dsum.v[a][i];
    }
  }
}

template <int D, bool Grad>
inline void unwarped_block(const NoiseImpl& impl, std::size_t n, const Lanes<D>& in,
                           float* __restrict out, Lanes<D>& grad) {
  switch (impl.spec.fractal.kind) {
    case Fractal::None:
      return basis_block<D, Grad>(impl.basis, impl.spec.basis.basis, n, in, out, grad);
    case Fractal::Fbm:
      return fractal_block<Fractal::Fbm, D, Grad>(impl, n, in, out, grad);
    case Fractal::Turbulence:
      return fractal_block<Fractal::Turbulence, D, Grad>(impl, n, in, out, grad);
    case Fractal::Ridged:
      return fractal_block<Fractal::Ridged, D, Grad>(impl, n, in, out, grad);
    case Fractal::Hybrid:
      return fractal_block<Fractal::Hybrid, D, Grad>(impl, n, in, out, grad);
  }
}

template <int D, bool Grad>
inline void evaluate_block(const NoiseImpl& impl, std::size_t n, const Lanes<D>& in,
                           float* __restrict out, Lanes<D>& grad) {
  if (!impl.warped) return unwarped_block<D, Grad>(impl, n, in, out, grad);
  const float amplitude = impl.spec.warp.amplitude;
  const float frequency = impl.spec.warp.frequency;
  Lanes<D> wp, q, gq;
  Lanes<D> gw[D];
  for (int a = 0; a < D; ++a) {
    for (std::size_t i = 0; i < n; ++i) wp.v[a][i] = in.v[a][i] * frequency;
  }
  float w[kBlock];
  for (int a = 0; a < D; ++a) {
    basis_block<D, Grad>(impl.warp[a], Basis::Gradient, n, wp, w, gw[a]);
    for (std::size_t i = 0; i < n; ++i) q.v[a][i] = in.v[a][i] + amplitude * w[i];
  }
  unwarped_block<D, Grad>(impl, n, q, out, gq);
  if constexpr (Grad) {
    const float af = amplitude * frequency;
    for (int b = 0; b < D; ++b) {
      for (std::size_t i = 0; i < n; ++i) {
        float s = gq.v[b][i];
        for (int a = 0; a < D; ++a) s += gq.v[a][i] * (af * gw[a].v[b][i]);
        grad.v[b][i] = s;
      }
    }
  }
}

// Evaluates `count` points given as D coordinate arrays, block by block.
template <int D>
inline void evaluate_batch(const NoiseImpl& impl, std::size_t count, const float* const* coords,
                           float* out, float* const* gradient) {
  Lanes<D> in, grad;
  for (std::size_t start = 0; start < count; start += kBlock) {
    const std::size_t n = std::min(kBlock, count - start);
    for (int a = 0; a < D; ++a) std::copy_n(coords[a] + start, n, in.v[a]);
    if (gradient) {
      evaluate_block<D, true>(impl, n, in, out + start, grad);
      for (int a = 0; a < D; ++a) std::copy_n(grad.v[a], n, gradient[a] + start);
    } else {
      evaluate_block<D, false>(impl, n, in, out + start, grad);
    }
  }
}

}  // namespace PROCTEX_ISA_NAMESPACE
}  // namespace proctex::noise::detail
