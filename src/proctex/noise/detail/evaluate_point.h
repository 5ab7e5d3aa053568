#pragma once
// The scalar reference: one point through basis, fractal and warp. The batched kernels
// (evaluate_block.h) perform exactly these operations in the same order.
#include "proctex/noise/detail/cellular_noise.h"
#include "proctex/noise/detail/fractal_step.h"
#include "proctex/noise/detail/lattice_noise.h"
#include "proctex/noise/detail/noise_impl.h"
#include "proctex/noise/detail/simplex_noise.h"
#include "proctex/noise/detail/simplex_periodic.h"

namespace proctex::noise::detail {
inline namespace PROCTEX_ISA_NAMESPACE {

template <int D, bool Grad, bool Periodic>
inline float basis_point_fixed(const BasisParams& bp, Basis basis, const float* p, float* g) {
  switch (basis) {
    case Basis::White:
      return white_noise<D, Grad, Periodic>(bp, p, g);
    case Basis::Value:
      return value_noise<D, Grad, Periodic, true>(bp, p, g);
    case Basis::ValueLinear:
      return value_noise<D, Grad, Periodic, false>(bp, p, g);
    case Basis::Gradient:
      return gradient_noise<D, Grad, Periodic>(bp, p, g);
    case Basis::ValueGradient:
      return value_gradient_noise<D, Grad, Periodic>(bp, p, g);
    case Basis::Simplex:
      if constexpr (D >= 2 && !Periodic) return simplex_noise<D, Grad>(bp, p, g);
      if constexpr ((D == 2 || D == 3) && Periodic) return simplex_periodic<D, Grad>(bp, p, g);
      return 0.0f;  // rejected when the Noise is compiled
    case Basis::Cellular:
      switch (bp.metric) {
        case Metric::Euclidean:
          return cellular_noise_exact<D, Grad, Periodic, Metric::Euclidean>(bp, p, g);
        case Metric::Manhattan:
          return cellular_noise_exact<D, Grad, Periodic, Metric::Manhattan>(bp, p, g);
        case Metric::Chebyshev:
          return cellular_noise_exact<D, Grad, Periodic, Metric::Chebyshev>(bp, p, g);
      }
  }
  return 0.0f;
}

template <int D, bool Grad>
inline float basis_point(const BasisParams& bp, Basis basis, const float* p, float* g) {
  return bp.periodic ? basis_point_fixed<D, Grad, true>(bp, basis, p, g)
                     : basis_point_fixed<D, Grad, false>(bp, basis, p, g);
}

template <Fractal K, int D, bool Grad>
inline float fractal_point(const NoiseImpl& impl, const float* p, float* grad) {
  OctaveState<D> st;
  for (std::size_t i = 0; i < impl.octave.size(); ++i) {
    const OctaveFactors& o = impl.factors[i];
    float q[D], g[D];
    for (int a = 0; a < D; ++a) q[a] = p[a] * o.freq;
    const float n = basis_point<D, Grad>(impl.octave[i], impl.spec.basis.basis, q, g);
    octave_step<K, D, Grad>(o, n, g, st);
  }
  if constexpr (Grad) {
    for (int a = 0; a < D; ++a) grad[a] = st.dsum[a];
  }
  return st.sum;
}

template <int D, bool Grad>
inline float unwarped_point(const NoiseImpl& impl, const float* p, float* grad) {
  switch (impl.spec.fractal.kind) {
    case Fractal::None:
      return basis_point<D, Grad>(impl.basis, impl.spec.basis.basis, p, grad);
    case Fractal::Fbm:
      return fractal_point<Fractal::Fbm, D, Grad>(impl, p, grad);
    case Fractal::Turbulence:
      return fractal_point<Fractal::Turbulence, D, Grad>(impl, p, grad);
    case Fractal::Ridged:
      return fractal_point<Fractal::Ridged, D, Grad>(impl, p, grad);
    case Fractal::Hybrid:
      return fractal_point<Fractal::Hybrid, D, Grad>(impl, p, grad);
  }
  return 0.0f;
}

// Domain perturbation: q = p + A w(p F), w a vector of gradient noises. By the chain rule
// grad_b = g_b + sum_a g_a (A F dw_a/dx_b), g the gradient at q.
template <int D, bool Grad>
inline float evaluate_point(const NoiseImpl& impl, const float* p, float* grad) {
  if (!impl.warped) return unwarped_point<D, Grad>(impl, p, grad);
  const float amplitude = impl.spec.warp.amplitude;
  const float frequency = impl.spec.warp.frequency;
  float wp[D], q[D], gw[D][D];
  for (int a = 0; a < D; ++a) wp[a] = p[a] * frequency;
  for (int a = 0; a < D; ++a) {
    const BasisParams& wb = impl.warp[a];
    const float w = wb.periodic ? gradient_noise<D, Grad, true>(wb, wp, gw[a])
                                : gradient_noise<D, Grad, false>(wb, wp, gw[a]);
    q[a] = p[a] + amplitude * w;
  }
  float gq[D];
  const float n = unwarped_point<D, Grad>(impl, q, gq);
  if constexpr (Grad) {
    const float af = amplitude * frequency;
    for (int b = 0; b < D; ++b) {
      float s = gq[b];
      for (int a = 0; a < D; ++a) s += gq[a] * (af * gw[a][b]);
      grad[b] = s;
    }
  }
  return n;
}

}  // namespace PROCTEX_ISA_NAMESPACE
}  // namespace proctex::noise::detail
