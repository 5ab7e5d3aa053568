#pragma once
// One octave of each fractal sum, as an update of a small per-point state. The scalar path and
// the batched kernels call the same step in the same order, so they agree bit for bit.
//
// With n the octave's basis value, g its gradient at p * freq, amp = gain^i and cw the octave's
// weight (1, or the fraction of a partial last octave):
//   fBm (Musgrave):      sum += cw amp n
//   turbulence (Perlin): sum += cw amp |n|
//   ridged (Musgrave, Texturing and Modeling ch. 16):
//       s = (offset - |n|)^2 * weight;  sum += cw amp s;  weight = clamp(s * ridge_gain, 0, 1)
//   hybrid (Musgrave):   w = min(weight, 1);  s = (n + offset) amp;  sum += cw w s;  weight = w s
// The derivative of every step follows by the chain rule (d n(p freq)/dp = freq g).
#include <algorithm>
#include <cmath>

#include "proctex/noise/detail/lattice_math.h"
#include "proctex/noise/noise_spec.h"

namespace proctex::noise::detail {

struct OctaveFactors {
  float amp;     // gain^i
  float freq;    // lacunarity^i
  float weight;  // 1, or the partial octave's fraction
  float offset;
  float ridge_gain;
};

inline namespace PROCTEX_ISA_NAMESPACE {

template <int D>
struct OctaveState {
  float sum = 0.0f;
  float weight = 1.0f;
  float dsum[D] = {};
  float dweight[D] = {};
};



PROCTEX_KERNEL float sign_of(float x) { return x > 0.0f ? 1.0f : (x < 0.0f ? -1.0f : 0.0f); }

template <Fractal K, int D, bool Grad>
PROCTEX_KERNEL void octave_step(const OctaveFactors& o, float n, const float* g, OctaveState<D>& st) {
  const float camp = o.weight * o.amp;
  if constexpr (K == Fractal::Fbm) {
    st.sum += camp * n;
    if constexpr (Grad) {
      for (int a = 0; a < D; ++a) st.dsum[a] += camp * o.freq * g[a];
    }
  } else if constexpr (K == Fractal::Turbulence) {
    st.sum += camp * std::fabs(n);
    if constexpr (Grad) {
      const float s = sign_of(n);
      for (int a = 0; a < D; ++a) st.dsum[a] += camp * o.freq * (s * g[a]);
    }
  } else if constexpr (K == Fractal::Ridged) {
    const float s0 = o.offset - std::fabs(n);
    const float s1 = s0 * s0;
    const float s2 = s1 * st.weight;
    const float w = s2 * o.ridge_gain;
    if constexpr (Grad) {
      const float sn = sign_of(n);
      const bool inside = (w > 0.0f) & (w < 1.0f);
      for (int a = 0; a < D; ++a) {
        const float ds0 = -sn * (o.freq * g[a]);
        const float ds2 = (2.0f * s0 * ds0) * st.weight + s1 * st.dweight[a];
        st.dsum[a] += camp * ds2;
        st.dweight[a] = inside ? o.ridge_gain * ds2 : 0.0f;
      }
    }
    st.sum += camp * s2;
    st.weight = std::min(std::max(w, 0.0f), 1.0f);
  } else if constexpr (K == Fractal::Hybrid) {
    const bool capped = st.weight >= 1.0f;
    const float w = capped ? 1.0f : st.weight;
    const float s = (n + o.offset) * o.amp;
    if constexpr (Grad) {
      for (int a = 0; a < D; ++a) {
        const float dw = capped ? 0.0f : st.dweight[a];
        const float ds = o.amp * (o.freq * g[a]);
        st.dsum[a] += o.weight * (dw * s + w * ds);
        st.dweight[a] = dw * s + w * ds;
      }
    }
    st.sum += o.weight * (w * s);
    st.weight = w * s;
  }
}

}  // namespace PROCTEX_ISA_NAMESPACE
}  // namespace proctex::noise::detail
