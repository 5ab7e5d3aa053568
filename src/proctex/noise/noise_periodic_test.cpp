// Periodic (tileable) noise: with BasisSpec::period P, f(p + P_a e_a) = f(p) along every
// periodic axis. The coordinates used are dyadic (k / 1024), so p + P is exact in float and the
// lattice kernels see exactly the same fraction; then the equality must hold bit for bit
// (values and gradients). Simplex noise skews by non-dyadic factors and repeats to float
// precision. Also: the noise stays continuous where the lattice wraps, a tileable image has
// seamless edges, and the specs the library cannot honour are rejected with UserError.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "proctex/base/error.h"
#include "proctex/noise/noise.h"
#include "proctex/noise/noise_test_cases.h"
#include "proctex/noise/sampling.h"

namespace proctex::noise {
namespace {

using test_cases::dims_name;
using test_cases::name_of;

struct Case : test_cases::Case {
  bool exact = true;  // false for simplex noise, see below
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

// Odd and even periods, period 1, one above the permutation's 256, and (in the last set) an
// axis left non-periodic.
constexpr std::array<std::int32_t, 4> kPeriods[] = {{3, 4, 5, 7}, {1, 300, 2, 6}, {6, 0, 3, 0}};

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (Basis basis : {Basis::White, Basis::Value, Basis::ValueLinear, Basis::Gradient,
                      Basis::ValueGradient, Basis::Cellular}) {
    for (int dims = 1; dims <= 4; ++dims) {
      for (std::size_t set = 0; set < std::size(kPeriods); ++set) {
        NoiseSpec spec;
        spec.basis.basis = basis;
        spec.basis.seed = 17;
        spec.basis.period = kPeriods[set];
        cases.push_back({name_of(basis) + dims_name(dims) + "Periods" + std::to_string(set),
                         spec, dims});
      }
    }
  }
  // Simplex noise (2D and 3D) maps a period Q onto a lattice period P = 3 round(Q / 3) by
  // scaling the axis by P / Q, then skews by (x + y + z) / 3 and unskews by 1/6: factors that
  // floats do not hold exactly, so p and p + Q round differently and the noise repeats to
  // float precision, not bit for bit. Periods with scale 1 (3, 6, 9), a dyadic scale (4, 8)
  // and other scales (5: 6/5, 7: 6/7, 10: 9/10).
  constexpr std::array<std::int32_t, 4> kSimplexPeriods[] = {{3, 4, 8, 0}, {5, 7, 10, 0},
                                                             {6, 0, 9, 0}};
  for (int dims = 2; dims <= 3; ++dims) {
    for (std::size_t set = 0; set < std::size(kSimplexPeriods); ++set) {
      NoiseSpec spec;
      spec.basis.basis = Basis::Simplex;
      spec.basis.seed = 18;
      spec.basis.period = kSimplexPeriods[set];
      cases.push_back({"Simplex" + dims_name(dims) + "Periods" + std::to_string(set),
                       spec, dims, false});
    }
  }
  // Cellular returns and metrics.
  for (CellReturn cell : {CellReturn::F2MinusF1, CellReturn::CellId}) {
    for (Metric metric : {Metric::Manhattan, Metric::Chebyshev}) {
      NoiseSpec spec = test_cases::cellular_spec(cell, metric);
      spec.basis.period = kPeriods[0];
      cases.push_back({std::string("Cellular3D") + (cell == CellReturn::CellId ? "Id" : "F2F1") +
                           (metric == Metric::Manhattan ? "Manhattan" : "Chebyshev"),
                       spec, 3});
    }
  }
  // Fractals with lacunarity 2: octave i has frequency 2^i and period P 2^i, so P still
  // repeats it. Fractional octaves included.
  for (Fractal kind : test_cases::kFractalKinds) {
    for (Basis basis : {Basis::Gradient, Basis::Value, Basis::Cellular, Basis::Simplex}) {
      for (int dims = basis == Basis::Simplex ? 2 : 1; dims <= (basis == Basis::Simplex ? 3 : 4);
           ++dims) {
        NoiseSpec spec;
        spec.basis.basis = basis;
        spec.basis.period = kPeriods[0];
        spec.fractal = {kind, 4.5f, 2.0f};
        cases.push_back({name_of(kind) + std::string(basis_name(basis)) + dims_name(dims), spec,
                         dims, basis != Basis::Simplex});
      }
    }
  }
  // Lacunarity 3 is an integer too.
  NoiseSpec triple;
  triple.basis.period = {2, 3, 4, 5};
  triple.fractal = {Fractal::Fbm, 4.0f, 3.0f};
  cases.push_back({"FbmLacunarity3Gradient3D", triple, 3});
  return cases;
}

// Dyadic points k / 1024 in [-2 P, 2 P] per axis (non-periodic axes: [-64, 64]).
std::vector<std::array<float, 4>> dyadic_points(const NoiseSpec& spec, int count,
                                                std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<std::array<float, 4>> points(static_cast<std::size_t>(count));
  for (auto& p : points) {
    for (int a = 0; a < 4; ++a) {
      const int extent = 2 * 1024 * (spec.basis.period[a] > 0 ? spec.basis.period[a] : 32);
      p[static_cast<std::size_t>(a)] =
          static_cast<float>(std::uniform_int_distribution<int>(-extent, extent)(rng)) / 1024.0f;
    }
  }
  return points;
}

class Periodic : public testing::TestWithParam<Case> {};

TEST_P(Periodic, RepeatsAfterItsPeriod) {
  const Case& c = GetParam();
  const Noise noise(c.spec, c.dims);
  const auto& period = c.spec.basis.period;
  for (const auto& p : dyadic_points(c.spec, 1000, 7)) {
    float g[4];
    const float value = noise.evaluate(p.data(), g);
    // One period up and down along each periodic axis, three periods, and all axes at once.
    for (int a = 0; a <= c.dims; ++a) {
      if (a < c.dims && period[static_cast<std::size_t>(a)] == 0) continue;
      for (int times : {1, -1, 3}) {
        auto q = p;
        for (int b = 0; b < c.dims; ++b) {
          if (a == c.dims || b == a) {
            q[static_cast<std::size_t>(b)] +=
                static_cast<float>(times * period[static_cast<std::size_t>(b)]);
          }
        }
        float gq[4];
        const float shifted = noise.evaluate(q.data(), gq);
        if (c.exact) {
          ASSERT_EQ(shifted, value)
              << "x = " << p[0] << ", shifted " << times << " periods along axis " << a;
          for (int b = 0; b < c.dims; ++b) ASSERT_EQ(gq[b], g[b]) << "gradient " << b;
        } else {
          // Coordinates up to 3 * 2 * 10 * 2^4 (top octave) = 960: ulps of 6e-5 there, and
          // gradients up to ~20, bound the difference by about 1e-3 in the worst case.
          ASSERT_NEAR(shifted, value, 1e-3)
              << "x = " << p[0] << ", shifted " << times << " periods along axis " << a;
          // Where the derivative jumps (|n| = 0 in turbulence and ridged noise, the clamps of
          // ridged and hybrid noise) a rounding difference can land on the other side of the
          // crease, so gradients are compared for smooth noises only.
          const Fractal kind = c.spec.fractal.kind;
          if (kind != Fractal::None && kind != Fractal::Fbm) continue;
          for (int b = 0; b < c.dims; ++b) {
            ASSERT_NEAR(gq[b], g[b], 1e-2 * (1.0 + std::fabs(g[b]))) << "gradient " << b;
          }
        }
      }
    }
  }
}

// Continuity where the lattice wraps: walks in small steps across x_a = 0 and x_a = P_a (and
// 256 for the period 300, where the permutation's own wrap lies inside the period), checking
// every step against a Lipschitz bound. White noise and cell ids are piecewise constant, so
// only the continuous returns are walked.
class PeriodicContinuity : public testing::TestWithParam<Case> {};

std::vector<Case> continuous_cases() {
  std::vector<Case> cases;
  for (const Case& c : all_cases()) {
    const bool piecewise_constant =
        c.spec.basis.basis == Basis::White ||
        (c.spec.basis.basis == Basis::Cellular && c.spec.basis.cell == CellReturn::CellId);
    if (!piecewise_constant) cases.push_back(c);
  }
  return cases;
}

TEST_P(PeriodicContinuity, IsContinuousAcrossTheWrap) {
  const Case& c = GetParam();
  const Noise noise(c.spec, c.dims);
  // As in noise_continuity_gradient_test.cpp: 16 per octave, times amp * freq (= 1 for each
  // octave here: gain 1/2, lacunarity 2), which also covers the measured ridged gradients.
  const double lipschitz =
      16.0 * (c.spec.fractal.kind == Fractal::None ? 1.0 : std::ceil(c.spec.fractal.octaves));
  constexpr float kStep = 1.0f / 1024.0f;
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> coord(0.0f, 1.0f);
  for (int a = 0; a < c.dims; ++a) {
    const std::int32_t period = c.spec.basis.period[static_cast<std::size_t>(a)];
    if (period == 0) continue;
    std::vector<float> crossings = {0.0f, static_cast<float>(period)};
    if (period > 256) crossings.push_back(256.0f);
    for (float at : crossings) {
      std::array<float, 4> p;
      for (float& x : p) x = std::round(coord(rng) * 1024.0f * 5.0f) / 1024.0f;
      float prev = 0.0f;
      for (int k = -200; k <= 200; ++k) {
        p[static_cast<std::size_t>(a)] = at + static_cast<float>(k) * kStep;
        const float v = noise.evaluate(p.data());
        if (k > -200) {
          ASSERT_LE(std::fabs(static_cast<double>(v) - prev), lipschitz * kStep)
              << "axis " << a << " near " << at << ", x_a = " << p[static_cast<std::size_t>(a)]
              << ": " << prev << " then " << v;
        }
        prev = v;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Noises, Periodic, testing::ValuesIn(all_cases()),
                         [](const testing::TestParamInfo<Case>& param) {
                           return param.param.name;
                         });
INSTANTIATE_TEST_SUITE_P(Noises, PeriodicContinuity, testing::ValuesIn(continuous_cases()),
                         [](const testing::TestParamInfo<Case>& param) {
                           return param.param.name;
                         });

// A warp with a period stays periodic when period * warp frequency is an integer; q = p +
// A w(p F) is then shifted by exactly P only up to the rounding of the sum, so the values agree
// to float precision rather than bit for bit.
TEST(PeriodicWarp, RepeatsAfterItsPeriod) {
  for (float frequency : {1.0f, 0.5f}) {
    NoiseSpec spec;
    spec.basis.period = {4, 6, 8, 2};
    spec.fractal = {Fractal::Fbm, 3.0f, 2.0f};
    spec.warp = {0.5f, frequency};
    for (int dims = 1; dims <= 4; ++dims) {
      const Noise noise(spec, dims);
      for (const auto& p : dyadic_points(spec, 500, 9)) {
        const float value = noise.evaluate(p.data());
        for (int a = 0; a < dims; ++a) {
          auto q = p;
          const auto axis = static_cast<std::size_t>(a);
          q[axis] += static_cast<float>(spec.basis.period[axis]);
          ASSERT_NEAR(noise.evaluate(q.data()), value, 1e-4) << dims << "D, axis " << a;
        }
      }
    }
  }
}

// A tileable image: the slice's width and height cover whole periods (width * step = P_x,
// height * step = P_y), so the pixel one step beyond the right edge is the leftmost pixel of
// its row, and the one beyond the top is the bottom pixel of its column: compared exactly by
// evaluating the noise there. The seam then looks like any other pair of neighbours.
TEST(TileableSlice, HasSeamlessEdges) {
  NoiseSpec gradient, fbm, cellular, value3d;
  gradient.basis.period = {4, 3, 0, 0};
  fbm.basis.period = {4, 3, 0, 0};
  fbm.fractal = {Fractal::Fbm, 5.0f, 2.0f};
  cellular.basis.basis = Basis::Cellular;
  cellular.basis.period = {4, 3, 0, 0};
  value3d.basis.basis = Basis::Value;
  value3d.basis.period = {4, 3, 5, 0};
  const std::pair<NoiseSpec, int> noises[] = {
      {gradient, 2}, {fbm, 2}, {cellular, 2}, {value3d, 3}};
  for (const auto& [spec, dims] : noises) {
    SCOPED_TRACE(testing::Message() << basis_name(spec.basis.basis) << " "
                                    << fractal_name(spec.fractal.kind) << " " << dims << "D");
    const Noise noise(spec, dims);
    Slice slice;
    slice.width = 128;
    slice.height = 96;
    slice.step = 1.0 / 32.0;  // 128 px = 4 cells, 96 px = 3 cells
    slice.origin[0] = -1.25;
    slice.origin[1] = 2.5;
    slice.origin[2] = 0.375;
    const std::vector<float> image = sample_slice(noise, slice, 1);
    const int w = slice.width, h = slice.height;
    auto pixel = [&](int i, int j) { return image[static_cast<std::size_t>(j * w + i)]; };
    double seam = 0, interior = 0;
    for (int j = 0; j < h; ++j) {
      // Beyond the right edge: x = origin + (w + 0.5) step, the same y as row j.
      const float p[3] = {static_cast<float>(slice.origin[0] + (w + 0.5) * slice.step),
                          static_cast<float>(slice.origin[1] + (h - j - 0.5) * slice.step),
                          static_cast<float>(slice.origin[2])};
      ASSERT_EQ(noise.evaluate(p), pixel(0, j)) << "row " << j;
      seam = std::max(seam, std::fabs(static_cast<double>(pixel(w - 1, j)) - pixel(0, j)));
      for (int i = 1; i < w; ++i) {
        const double step = std::fabs(static_cast<double>(pixel(i, j)) - pixel(i - 1, j));
        interior = std::max(interior, step);
      }
    }
    for (int i = 0; i < w; ++i) {
      // Above the top row (j = -1): y = origin + (h + 0.5) step, one period above the bottom row.
      const float p[3] = {static_cast<float>(slice.origin[0] + (i + 0.5) * slice.step),
                          static_cast<float>(slice.origin[1] + (h + 0.5) * slice.step),
                          static_cast<float>(slice.origin[2])};
      ASSERT_EQ(noise.evaluate(p), pixel(i, h - 1)) << "column " << i;
      seam = std::max(seam, std::fabs(static_cast<double>(pixel(i, 0)) - pixel(i, h - 1)));
    }
    EXPECT_LE(seam, 1.5 * interior);
  }
}

// Specs the library cannot honour are rejected when the Noise is built, as UserError.
TEST(InvalidSpec, ThrowsUserError) {
  auto expect_rejected = [](NoiseSpec spec, int dims, const char* why) {
    EXPECT_THROW({ const Noise noise(spec, dims); }, UserError) << why;
  };
  NoiseSpec s;
  s.basis.basis = Basis::Simplex;
  s.basis.period = {4, 4, 4, 4};
  expect_rejected(s, 4, "periodic simplex 4D (2D and 3D are supported)");
  s = {};
  s.basis.basis = Basis::Simplex;
  expect_rejected(s, 1, "1D simplex");
  s = {};
  s.basis.period = {4, 4, 0, 0};
  s.fractal.kind = Fractal::Fbm;
  s.fractal.lacunarity = 1.92f;
  expect_rejected(s, 2, "periodic fbm with a non-integer lacunarity");
  s = {};
  s.basis.basis = Basis::Cellular;
  s.basis.jitter = 2.0f;
  expect_rejected(s, 2, "jitter 2");
  s.basis.jitter = -0.1f;
  expect_rejected(s, 2, "jitter -0.1");
  s = {};
  s.fractal.kind = Fractal::Fbm;
  s.fractal.octaves = 40.0f;
  expect_rejected(s, 2, "octaves 40");
  s.fractal.octaves = 0.0f;
  expect_rejected(s, 2, "octaves 0");
  s.fractal.octaves = NAN;
  expect_rejected(s, 2, "octaves NaN");
  s = {};
  expect_rejected(s, 5, "dims 5");
  expect_rejected(s, 0, "dims 0");
  s.basis.period = {-1, 0, 0, 0};
  expect_rejected(s, 2, "negative period");
  s = {};
  s.basis.basis = Basis::ValueGradient;
  s.basis.gradient_weight = 1.5f;
  expect_rejected(s, 2, "gradient weight 1.5");
  s = {};
  s.basis.period = {4, 4, 0, 0};
  s.warp = {0.5f, 0.3f};
  expect_rejected(s, 2, "periodic warp with period * frequency 1.2");

  // And their valid neighbours are accepted.
  s = {};
  s.basis.basis = Basis::Simplex;
  s.basis.period = {4, 4, 4, 4};
  EXPECT_NO_THROW({ const Noise noise(s, 3); });
  s = {};
  s.basis.period = {4, 4, 0, 0};
  s.fractal = {Fractal::Fbm, 6.0f, 2.0f};
  EXPECT_NO_THROW({ const Noise noise(s, 2); });
  s = {};
  s.basis.basis = Basis::Cellular;
  s.basis.jitter = 0.0f;
  EXPECT_NO_THROW({ const Noise noise(s, 4); });
  s = {};
  s.fractal.kind = Fractal::Fbm;
  s.fractal.octaves = 32.0f;
  EXPECT_NO_THROW({ const Noise noise(s, 1); });
}

}  // namespace
}  // namespace proctex::noise
