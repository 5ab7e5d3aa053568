// Noise::range(): a guaranteed enclosure of a noise's values, by interval arithmetic over the
// fractal's octave steps starting from each basis' bound.
#include <algorithm>
#include <cmath>

#include "proctex/noise/detail/noise_impl.h"
#include "proctex/noise/noise.h"

namespace proctex::noise {
namespace {

struct Interval {
  double lo, hi;
};

Interval operator+(Interval a, Interval b) { return {a.lo + b.lo, a.hi + b.hi}; }
Interval operator*(Interval a, Interval b) {
  const double c[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  return {*std::min_element(c, c + 4), *std::max_element(c, c + 4)};
}
Interval scaled(Interval a, double s) { return Interval{s, s} * a; }
Interval absolute(Interval a) {
  if (a.lo >= 0) return a;
  if (a.hi <= 0) return {-a.hi, -a.lo};
  return {0, std::max(-a.lo, a.hi)};
}
Interval square(Interval a) {
  const Interval m = absolute(a);
  return {m.lo * m.lo, m.hi * m.hi};
}
Interval clamp01(Interval a) {
  return {std::clamp(a.lo, 0.0, 1.0), std::clamp(a.hi, 0.0, 1.0)};
}

// Bounds of each basis. Cellular: a point's own cell holds a feature point within 0.5 + j/2 of it
// per axis, which bounds F1; a neighbouring cell (on the nearer side along one axis) holds one
// within 1 + j/2 along that axis, which bounds F2.
Interval basis_bound(const BasisSpec& b, int dims) {
  const double d = dims;
  const double near = 0.5 + 0.5 * b.jitter;
  const double far = 1.0 + 0.5 * b.jitter;
  switch (b.basis) {
    case Basis::White:
    case Basis::Value:
    case Basis::ValueLinear:
    case Basis::Simplex:
      return {-1, 1};
    case Basis::Gradient:
    case Basis::ValueGradient: {
      const double m = dims == 3 ? detail::kGradient3dMax : 1.0;
      return {-m, m};
    }
    case Basis::Cellular: {
      double f1 = 0, f2 = 0;
      switch (b.metric) {
        case Metric::Euclidean:
          f1 = near * std::sqrt(d);
          f2 = std::sqrt(far * far + (d - 1) * near * near);
          break;
        case Metric::Manhattan:
          f1 = near * d;
          f2 = far + (d - 1) * near;
          break;
        case Metric::Chebyshev:
          f1 = near;
          f2 = far;
          break;
      }
      switch (b.cell) {
        case CellReturn::F1:
          return {0, f1};
        case CellReturn::F2:
        case CellReturn::F2MinusF1:
          return {0, f2};
        case CellReturn::CellId:
          return {0, 1};
      }
    }
  }
  return {-1, 1};
}

}  // namespace

Range Noise::range() const {
  const detail::NoiseImpl& impl = *impl_;
  const FractalSpec& f = impl.spec.fractal;
  const Interval n = basis_bound(impl.spec.basis, impl.dims);
  Interval sum{0, 0}, weight{1, 1};
  if (f.kind == Fractal::None) sum = n;
  for (const detail::OctaveFactors& o : impl.factors) {
    const double cw = static_cast<double>(o.weight) * o.amp;
    switch (f.kind) {
      case Fractal::None:
        break;
      case Fractal::Fbm:
        sum = sum + scaled(n, cw);
        break;
      case Fractal::Turbulence:
        sum = sum + scaled(absolute(n), cw);
        break;
      case Fractal::Ridged: {
        const Interval s0 = Interval{o.offset, o.offset} + scaled(absolute(n), -1.0);
        const Interval s2 = square(s0) * weight;
        sum = sum + scaled(s2, cw);
        weight = clamp01(scaled(s2, o.ridge_gain));
        break;
      }
      case Fractal::Hybrid: {
        const Interval w{std::min(weight.lo, 1.0), std::min(weight.hi, 1.0)};
        const Interval s = scaled(n + Interval{o.offset, o.offset}, o.amp);
        sum = sum + scaled(w * s, o.weight);
        weight = w * s;
        break;
      }
    }
  }
  // Widen by a few float ulps for rounding in the float evaluation; a bound of exactly 0 stays
  // (those noises are sums of non-negative terms, which float keeps non-negative), so callers
  // can tell unsigned noises by lo >= 0.
  const double pad = 1e-5 * std::max(1.0, std::max(std::fabs(sum.lo), std::fabs(sum.hi)));
  return {static_cast<float>(sum.lo == 0.0 ? 0.0 : sum.lo - pad),
          static_cast<float>(sum.hi == 0.0 ? 0.0 : sum.hi + pad)};
}

}  // namespace proctex::noise
