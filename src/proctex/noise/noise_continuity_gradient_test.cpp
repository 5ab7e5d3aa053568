// Continuity and the analytic gradient (Noise::evaluate(p, gradient)) of every continuous noise:
// each basis except white noise and cellular cell ids (both piecewise constant), the fractal
// sums over gradient and simplex noise, and domain warp.
//
// (a) Continuity: |n(q) - n(p)| <= L |q - p| for nearby p, q, with L a generous Lipschitz
//     bound. Checked on random pairs (half of them straddling a lattice face, where the
//     kernels switch cells) and along straight walks of 10^4 small steps, which cross many cell
//     and simplex faces; a discontinuity shows as one step much larger than L * step.
// (b) Gradient: each component against the central difference (n(p + h) - n(p - h)) / (2h),
//     h = 1e-3, within 1e-2 (1 + |g|). The difference has truncation error h^2/6 |n'''|
//     (largest in a fractal's top octave, where n''' grows as frequency^3) and rounding error
//     about eps |n| / h = 6e-5; the worst measured over the smooth noises is 4.5e-3, so the
//     smooth ones must agree at every point. Where the derivative jumps (creases: cellular
//     Voronoi boundaries, |n| in turbulence and ridged, the clamps in ridged and hybrid) a
//     difference that straddles a crease disagrees. Such a point is accepted only when the
//     difference lies within the range of the analytic derivative over [p - h, p + h] (it is
//     that derivative's mean, since n is continuous), i.e. when a jump is really there; a
//     wrong gradient fails this check almost everywhere. Value-linear noise has kinks at every
//     lattice face; its differences that straddle a face are skipped and it must agree at
//     every other point.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "proctex/noise/noise.h"
#include "proctex/noise/noise_test_cases.h"

namespace proctex::noise {
namespace {

using test_cases::dims_name;
using test_cases::name_of;

struct Case : test_cases::Case {
  bool creased = false;         // the derivative jumps across creases (see the header)
  bool kinks_at_faces = false;  // value-linear: skip differences that straddle a lattice face
  double lipschitz = 16.0;
};

// Generous Lipschitz bounds, several times the largest difference quotients measured (4000
// random pairs per case): 2.8 for the lattice bases, 6.8 for simplex noise, 1 to 4 for the
// cellular distances (1 per distance in the Euclidean and Chebyshev metrics, up to sqrt(D) in
// the Manhattan metric, twice that for F2 - F1); up to 21 for fBm and 28 for ridged noise over
// simplex noise, 12 for warped simplex noise.
constexpr double kBasisLipschitz = 16.0;

// Sum of amp * freq over the octaves: the chain rule's factor for fBm and turbulence (4.6 for
// the 4.5 octaves used). Ridged and hybrid also carry weights and squares; a factor of 4 covers
// them (measured: ridged 28, against fBm's 21 over the same simplex basis).
double fractal_factor(const FractalSpec& f) {
  double sum = 0, amp = 1, freq = 1;
  for (int i = 0; i < static_cast<int>(std::ceil(f.octaves)); ++i) {
    sum += amp * freq;
    amp *= f.gain;
    freq *= f.lacunarity;
  }
  const bool multifractal = f.kind == Fractal::Ridged || f.kind == Fractal::Hybrid;
  return multifractal ? 4.0 * sum : sum;
}

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  auto add = [&](std::string name, NoiseSpec spec, int dims, bool creased, bool kinks = false) {
    Case c{std::move(name), spec, dims, creased, kinks, kBasisLipschitz};
    if (spec.fractal.kind != Fractal::None) c.lipschitz *= fractal_factor(spec.fractal);
    if (spec.warp.amplitude != 0.0f) {
      // Chain rule through q = p + A w(p F): |dq/dp| <= 1 + A F |grad w|, |grad w| < 4.
      c.lipschitz *= 1.0 + spec.warp.amplitude * spec.warp.frequency * 4.0;
    }
    cases.push_back(c);
  };
  for (Basis basis :
       {Basis::Value, Basis::ValueLinear, Basis::Gradient, Basis::ValueGradient, Basis::Simplex}) {
    for (int dims = basis == Basis::Simplex ? 2 : 1; dims <= 4; ++dims) {
      NoiseSpec spec;
      spec.basis.basis = basis;
      spec.basis.seed = 3;
      add(name_of(basis) + dims_name(dims), spec, dims, false, basis == Basis::ValueLinear);
    }
  }
  // Periodic simplex noise scales each axis by lattice period / requested period (6/5, 3/4,
  // 6/7 here), which the gradient must carry.
  for (int dims = 2; dims <= 3; ++dims) {
    NoiseSpec spec;
    spec.basis.basis = Basis::Simplex;
    spec.basis.period = {5, 4, 7, 0};
    add("SimplexPeriodic" + dims_name(dims), spec, dims, false);
  }
  // Cell ids are piecewise constant (PiecewiseConstantNoise below).
  for (CellReturn cell : {CellReturn::F1, CellReturn::F2, CellReturn::F2MinusF1}) {
    for (Metric metric : test_cases::kMetrics) {
      for (int dims = 1; dims <= 4; ++dims) {
        NoiseSpec spec = test_cases::cellular_spec(cell, metric);
        spec.basis.seed = 4;
        add(test_cases::cellular_case_name(cell, metric, dims), spec, dims, true);
      }
    }
  }
  for (Fractal kind : test_cases::kFractalKinds) {
    for (Basis basis : {Basis::Gradient, Basis::Simplex}) {
      for (int dims = basis == Basis::Simplex ? 2 : 1; dims <= 4; ++dims) {
        NoiseSpec spec;
        spec.basis.basis = basis;
        spec.basis.seed = 5;
        spec.fractal.kind = kind;
        spec.fractal.octaves = 4.5f;  // a partial last octave has its own weight in the chain rule
        add(name_of(kind) + std::string(name_of(basis)) + dims_name(dims), spec, dims,
            kind != Fractal::Fbm);
      }
    }
  }
  // Domain warp, --warp amplitude 0.5 frequency 1: the chain rule through the warp field.
  for (Basis basis : {Basis::Gradient, Basis::Simplex}) {
    for (int dims = basis == Basis::Simplex ? 2 : 1; dims <= 4; ++dims) {
      NoiseSpec spec;
      spec.basis.basis = basis;
      spec.basis.seed = 6;
      spec.warp = {0.5f, 1.0f};
      add(std::string("Warp") + name_of(basis) + dims_name(dims), spec, dims, false);
    }
  }
  NoiseSpec warped_fbm;
  warped_fbm.fractal.kind = Fractal::Fbm;
  warped_fbm.fractal.octaves = 4.5f;
  warped_fbm.warp = {0.5f, 1.0f};
  add("WarpFbmGradient3D", warped_fbm, 3, false);
  return cases;
}

// gtest prints a failing parameter with this instead of its bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class ContinuityAndGradient : public testing::TestWithParam<Case> {};

constexpr float kH = 1e-3f;
// The worst relative error measured over the smooth cases is 4.5e-3 (fBm over simplex noise,
// whose top octave at frequency 13.6 has the largest third derivative), 2e-3 or less for the
// bases; 1e-2 leaves a margin of two while any wrong factor or sign in a gradient gives O(1).
constexpr double kTolerance = 1e-2;

double norm(const double* v, int dims) {
  double s = 0;
  for (int a = 0; a < dims; ++a) s += v[a] * v[a];
  return std::sqrt(s);
}

void random_direction(std::mt19937& rng, int dims, double* dir) {
  std::normal_distribution<double> normal;
  double n = 0;
  do {
    for (int a = 0; a < dims; ++a) dir[a] = normal(rng);
    n = norm(dir, dims);
  } while (n < 1e-3);
  for (int a = 0; a < dims; ++a) dir[a] /= n;
}

// Distance between two float points, computed from the floats actually evaluated.
double distance(const float* p, const float* q, int dims) {
  double d[4];
  for (int a = 0; a < dims; ++a) d[a] = static_cast<double>(q[a]) - p[a];
  return norm(d, dims);
}

TEST_P(ContinuityAndGradient, IsLipschitzOnRandomPairs) {
  const Case& c = GetParam();
  const Noise noise(c.spec, c.dims);
  std::mt19937 rng(101);
  std::uniform_real_distribution<double> coord(-200.0, 200.0);
  std::uniform_int_distribution<int> axis(0, c.dims - 1);
  constexpr double kStep = 1e-3;
  double worst_ratio = 0;
  for (int i = 0; i < 4000; ++i) {
    double p[4], dir[4];
    for (int a = 0; a < c.dims; ++a) p[a] = coord(rng);
    random_direction(rng, c.dims, dir);
    // Every other pair straddles a lattice face: p and q lie on opposite sides of x_a = k.
    if (i % 2 == 1) {
      const int a = axis(rng);
      p[a] = std::round(p[a]) - 0.5 * kStep * dir[a];
    }
    float pf[4], qf[4];
    for (int a = 0; a < c.dims; ++a) {
      pf[a] = static_cast<float>(p[a]);
      qf[a] = static_cast<float>(p[a] + kStep * dir[a]);
    }
    const double d = distance(pf, qf, c.dims);
    const double jump = std::fabs(static_cast<double>(noise.evaluate(qf)) - noise.evaluate(pf));
    worst_ratio = std::max(worst_ratio, jump / d);
    ASSERT_LE(jump, c.lipschitz * d) << "at point " << i << " (x = " << pf[0] << ")";
  }
  RecordProperty("largest_difference_quotient", std::to_string(worst_ratio));
}

TEST_P(ContinuityAndGradient, IsLipschitzAlongWalks) {
  const Case& c = GetParam();
  const Noise noise(c.spec, c.dims);
  std::mt19937 rng(102);
  std::uniform_real_distribution<double> coord(-100.0, 100.0);
  constexpr int kSteps = 10000;
  constexpr double kStep = 1e-3;  // 10 cells per walk: about 10 D lattice faces crossed
  for (int walk = 0; walk < 3; ++walk) {
    double start[4], dir[4];
    for (int a = 0; a < c.dims; ++a) start[a] = coord(rng);
    random_direction(rng, c.dims, dir);
    std::vector<float> axis[4];
    for (int a = 0; a < c.dims; ++a) {
      axis[a].resize(kSteps);
      for (int k = 0; k < kSteps; ++k) {
        axis[a][static_cast<std::size_t>(k)] = static_cast<float>(start[a] + k * kStep * dir[a]);
      }
    }
    const float* coords[4] = {};
    for (int a = 0; a < c.dims; ++a) coords[a] = axis[a].data();
    std::vector<float> values(kSteps);
    noise.evaluate(kSteps, coords, values.data());
    for (std::size_t k = 1; k < values.size(); ++k) {
      float p[4], q[4];
      for (int a = 0; a < c.dims; ++a) {
        p[a] = axis[a][k - 1];
        q[a] = axis[a][k];
      }
      const double jump = std::fabs(static_cast<double>(values[k]) - values[k - 1]);
      ASSERT_LE(jump, c.lipschitz * distance(p, q, c.dims) + 1e-6)
          << "walk " << walk << " step " << k << " at x = " << q[0];
    }
  }
}

// The central difference of axis a at p, dividing by the step the floats really took.
double central_difference(const Noise& noise, const float* p, int dims, int a, float h) {
  float hi[4], lo[4];
  std::copy(p, p + dims, hi);
  std::copy(p, p + dims, lo);
  hi[a] = p[a] + h;
  lo[a] = p[a] - h;
  return (static_cast<double>(noise.evaluate(hi)) - noise.evaluate(lo)) /
         (static_cast<double>(hi[a]) - lo[a]);
}

// Whether `fd` lies within the range of the analytic derivative along axis a over
// [p - h, p + h] (sampled at 9 points), widened by tol.
bool within_derivative_range(const Noise& noise, const float* p, int dims, int a, float h,
                             double fd, double tol) {
  float q[4], g[4];
  std::copy(p, p + dims, q);
  double g_min = 1e30, g_max = -1e30;
  // Fine sampling: the second-nearest feature can change over a small part of the interval
  // (in 4D many features are nearly equidistant), and a coarse grid would miss that segment.
  for (int k = 0; k <= 256; ++k) {
    q[a] = (p[a] - h) + static_cast<float>(k) * (h / 128.0f);
    noise.evaluate(q, g);
    g_min = std::min(g_min, static_cast<double>(g[a]));
    g_max = std::max(g_max, static_cast<double>(g[a]));
  }
  return fd >= g_min - tol && fd <= g_max + tol;
}

TEST_P(ContinuityAndGradient, AnalyticGradientMatchesCentralDifferences) {
  const Case& c = GetParam();
  const Noise noise(c.spec, c.dims);
  std::mt19937 rng(103);
  std::uniform_real_distribution<float> coord(-16.0f, 16.0f);
  constexpr int kPoints = 3000;
  int disagree = 0, skipped = 0;
  double worst = 0;  // largest error / (1 + |g|) among the points that agree
  double largest_gradient = 0;
  for (int i = 0; i < kPoints; ++i) {
    float p[4], g[4];
    for (int a = 0; a < c.dims; ++a) p[a] = coord(rng);
    const float value = noise.evaluate(p, g);
    ASSERT_EQ(value, noise.evaluate(p));  // asking for the gradient does not change the value
    double gd[4];
    for (int a = 0; a < c.dims; ++a) gd[a] = g[a];
    const double gnorm = norm(gd, c.dims);
    const double tol = kTolerance * (1.0 + gnorm);
    largest_gradient = std::max(largest_gradient, gnorm);
    bool straddles_face = false, bad = false, explained = true;
    double err = 0;
    for (int a = 0; a < c.dims; ++a) {
      straddles_face |= std::floor(p[a] + kH) != std::floor(p[a] - kH);
      const double fd = central_difference(noise, p, c.dims, a, kH);
      const double e = std::fabs(fd - gd[a]);
      err = std::max(err, e);
      if (e > tol) {
        bad = true;
        // n(p + h) - n(p - h) is the integral of the derivative over the interval, even across
        // a crease, so the difference lies between the smallest and largest derivative there.
        // Near a crease those differ by the jump; a wrong gradient shows as a difference
        // outside the range.
        explained &= within_derivative_range(noise, p, c.dims, a, kH, fd, tol);
      }
    }
    if (c.kinks_at_faces && straddles_face) {
      ++skipped;
      continue;
    }
    if (!bad) {
      worst = std::max(worst, err / (1.0 + gnorm));
      continue;
    }
    ++disagree;
    if (!c.creased || !explained) {
      ADD_FAILURE() << "point " << i << " (x = " << p[0] << "): error " << err << " with |g| = "
                    << gnorm << (explained ? " at a crease" : "");
    }
  }
  const int checked = kPoints - skipped;
  EXPECT_LT(skipped, kPoints / 50);
  if (c.creased) {
    // Creases have measure zero, but a difference of width 2h straddles one with probability
    // about 2h D times the crease density, and turbulence and ridged noise crease at every zero
    // of every octave (up to frequency 13.6 here): measured 3% to 13% of points for those, up
    // to 4.5% for cellular noise (Manhattan and Chebyshev distances also crease on planes
    // through each feature point), 0.5% for hybrid. Every one of them was checked above to
    // straddle a jump of the derivative; this bound only catches a crease everywhere.
    EXPECT_LE(disagree, checked / 5) << disagree << " of " << checked << " points disagree";
  }
  RecordProperty("max_relative_error", std::to_string(worst));
  RecordProperty("points_at_creases", disagree);
  RecordProperty("largest_gradient_norm", std::to_string(largest_gradient));
}

INSTANTIATE_TEST_SUITE_P(Noises, ContinuityAndGradient, testing::ValuesIn(all_cases()),
                         [](const testing::TestParamInfo<Case>& param) {
                           return param.param.name;
                         });

// White noise and cellular cell ids are piecewise constant: their gradient is 0 everywhere.
TEST(PiecewiseConstantNoise, HasZeroGradient) {
  std::mt19937 rng(104);
  std::uniform_real_distribution<float> coord(-50.0f, 50.0f);
  for (int dims = 1; dims <= 4; ++dims) {
    NoiseSpec white, id;
    white.basis.basis = Basis::White;
    id.basis.basis = Basis::Cellular;
    id.basis.cell = CellReturn::CellId;
    for (const NoiseSpec& spec : {white, id}) {
      const Noise noise(spec, dims);
      for (int i = 0; i < 1000; ++i) {
        float p[4], g[4] = {1, 1, 1, 1};
        for (float& x : p) x = coord(rng);
        noise.evaluate(p, g);
        for (int a = 0; a < dims; ++a) ASSERT_EQ(g[a], 0.0f);
      }
    }
  }
}

}  // namespace
}  // namespace proctex::noise
