// The statistics of each noise over many random points (batched API): values stay inside
// Noise::range() (a guaranteed enclosure, range.cpp), signed noises are centred on 0 and use a
// substantial part of [-1, 1], cellular distances are non-negative, and huge coordinates still
// give finite, varied values.
//
// Every basis x dims x {no fractal, fBm} runs twice: quickly over 2 * 10^4 points and, in the
// RangeSlow suite (ctest label "slow"), over 10^6 points, where rarely reached extremes would
// show a range() that is too tight.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "proctex/noise/lattice.h"
#include "proctex/noise/noise.h"
#include "proctex/noise/noise_test_cases.h"
#include "proctex/noise/sampling.h"

namespace proctex::noise {
namespace {

using test_cases::Case;
using test_cases::dims_name;
using test_cases::name_of;

bool is_signed(Basis b) { return b != Basis::Cellular; }

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (Basis basis : {Basis::White, Basis::Value, Basis::ValueLinear, Basis::Gradient,
                      Basis::ValueGradient, Basis::Simplex, Basis::Cellular}) {
    for (int dims = basis == Basis::Simplex ? 2 : 1; dims <= 4; ++dims) {
      for (Fractal kind : {Fractal::None, Fractal::Fbm}) {
        NoiseSpec spec;
        spec.basis.basis = basis;
        spec.fractal.kind = kind;
        spec.fractal.octaves = 4.0f;
        cases.push_back({name_of(basis) + dims_name(dims) + (kind == Fractal::Fbm ? "Fbm" : ""),
                         spec, dims});
      }
    }
  }
  return cases;
}

// Cellular returns and metrics, and the other fractal kinds, for the range check only.
std::vector<Case> extra_cases() {
  std::vector<Case> cases;
  for (CellReturn cell : test_cases::kCellReturns) {
    for (Metric metric : test_cases::kMetrics) {
      for (int dims = 1; dims <= 4; ++dims) {
        NoiseSpec spec = test_cases::cellular_spec(cell, metric);
        spec.basis.jitter = dims == 3 ? 0.6f : 1.0f;
        cases.push_back({test_cases::cellular_case_name(cell, metric, dims), spec, dims});
      }
    }
  }
  for (int dims = 2; dims <= 3; ++dims) {  // periodic simplex: a slice of a 3D lattice
    NoiseSpec spec;
    spec.basis.basis = Basis::Simplex;
    spec.basis.period = {5, 4, 7, 0};
    cases.push_back({"SimplexPeriodic" + dims_name(dims), spec, dims});
  }
  for (Fractal kind : {Fractal::Turbulence, Fractal::Ridged, Fractal::Hybrid}) {
    for (Basis basis : {Basis::Gradient, Basis::Simplex, Basis::Value, Basis::Cellular}) {
      for (int dims = 2; dims <= 4; ++dims) {
        NoiseSpec spec;
        spec.basis.basis = basis;
        spec.fractal.kind = kind;
        spec.fractal.octaves = 4.5f;
        cases.push_back(
            {name_of(kind) + std::string(basis_name(basis)) + dims_name(dims), spec, dims});
      }
    }
  }
  return cases;
}

// `count` random points with coordinates uniform in [-extent, extent], structure of arrays.
struct Points {
  std::vector<float> axis[4];
  const float* coords[4] = {};
  std::size_t count = 0;
};

Points random_points(std::size_t count, double extent, std::uint32_t seed) {
  Points p;
  p.count = count;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(-extent, extent);
  for (int a = 0; a < 4; ++a) {
    p.axis[a].resize(count);
    for (float& x : p.axis[a]) x = static_cast<float>(coord(rng));
    p.coords[a] = p.axis[a].data();
  }
  return p;
}

// Generated once per size (the slow suite's 10^6 points only when it runs).
const Points& box_points(std::size_t count) {
  if (count == 20000) {
    static const Points small = random_points(count, 1000.0, 1);
    return small;
  }
  static const Points large = random_points(1000000, 1000.0, 2);
  return large;
}

double sum_of_amplitudes(const NoiseSpec& spec) {
  if (spec.fractal.kind == Fractal::None) return 1.0;
  double sum = 0, amp = 1;
  for (int i = 0; i < static_cast<int>(std::ceil(spec.fractal.octaves)); ++i) {
    sum += amp;
    amp *= spec.fractal.gain;
  }
  return sum;
}

// Values inside range(), and finite. Returns their statistics.
ValueStats check_inside_range(const Noise& noise, const Points& points) {
  std::vector<float> out(points.count);
  noise.evaluate(points.count, points.coords, out.data());
  const Range range = noise.range();
  std::size_t outside = 0, first = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const bool ok = std::isfinite(out[i]) && out[i] >= range.lo && out[i] <= range.hi;
    if (!ok && outside++ == 0) first = i;
  }
  EXPECT_EQ(outside, 0u) << "e.g. " << out[first] << " at x = " << points.axis[0][first]
                         << ", y = " << points.axis[1][first] << ", z = " << points.axis[2][first]
                         << ", w = " << points.axis[3][first] << ", range [" << range.lo << ", "
                         << range.hi << "]";
  return value_stats(out.data(), out.size());
}

void check_statistics(const Case& c, std::size_t count) {
  const Noise noise(c.spec, c.dims);
  const ValueStats s = check_inside_range(noise, box_points(count));
  const Basis basis = c.spec.basis.basis;
  if (is_signed(basis)) {
    // Each octave's mean is near 0 (gradient and simplex noise exactly, by symmetry; value and
    // white noise: the mean of the seed's 256 table values, -0.014 for seed 0), so an fBm's
    // mean is within the same bound times the sum of its octave amplitudes.
    EXPECT_LT(std::fabs(s.mean), 0.03 * sum_of_amplitudes(c.spec));
    const bool spans = c.dims <= 3;
    if (spans) {
      EXPECT_GT(s.max, 0.5);
      EXPECT_LT(s.min, -0.5);
    }
  } else {
    EXPECT_GE(s.min, 0.0);  // distances
  }
  EXPECT_GT(s.stddev, 0.05);
  testing::Test::RecordProperty("mean", std::to_string(s.mean));
  testing::Test::RecordProperty("min", std::to_string(s.min));
  testing::Test::RecordProperty("max", std::to_string(s.max));
}

class RangeQuick : public testing::TestWithParam<Case> {};
class RangeSlow : public testing::TestWithParam<Case> {};
class RangeOfOtherKinds : public testing::TestWithParam<Case> {};

TEST_P(RangeQuick, InsideRangeCentredAndSpread) { check_statistics(GetParam(), 20000); }
TEST_P(RangeSlow, InsideRangeCentredAndSpread) { check_statistics(GetParam(), 1000000); }

TEST_P(RangeOfOtherKinds, InsideRange) {
  const Noise noise(GetParam().spec, GetParam().dims);
  const ValueStats s = check_inside_range(noise, box_points(20000));
  EXPECT_GT(s.stddev, 0.01);
}

// Coordinates up to 1e6 in magnitude, where floats are 1/16 apart: the kernels' cell split is
// exact for any float, so values stay finite, inside range() and varied (not collapsed onto
// lattice points, where gradient noise would be 0).
TEST_P(RangeQuick, FiniteAndVariedAtLargeCoordinates) {
  const Case& c = GetParam();
  static const Points points = random_points(20000, 1e6, 3);
  const Noise noise(c.spec, c.dims);
  const ValueStats s = check_inside_range(noise, points);
  EXPECT_GT(s.stddev, 0.05);
}

std::string case_name(const testing::TestParamInfo<Case>& param) { return param.param.name; }

INSTANTIATE_TEST_SUITE_P(Noises, RangeQuick, testing::ValuesIn(all_cases()), case_name);
INSTANTIATE_TEST_SUITE_P(Noises, RangeSlow, testing::ValuesIn(all_cases()), case_name);
INSTANTIATE_TEST_SUITE_P(Noises, RangeOfOtherKinds, testing::ValuesIn(extra_cases()), case_name);

// Value and white noise interpolate or pick the seed's 256 table values. Over one period of x
// and y (256 x 256 cells) with the other coordinates fixed, the hash perm[perm[x] + y] ...
// takes every value equally often (for each x it is a permutation of y), so at cell centres,
// where value noise averages its corners with equal weights, the mean is exactly the mean of
// the table, in every dimension: a seed's bias in its table is the noise's bias.
TEST(ValueNoiseMean, IsTheMeanOfTheSeedsTable) {
  for (std::uint32_t seed : {0u, 1u, 42u}) {
    const auto lattice = lattice_for_seed(seed);
    double table_mean = 0;
    for (float v : lattice->value) table_mean += v;
    table_mean /= 256;
    for (int dims = 1; dims <= 4; ++dims) {
      const std::size_t count = dims == 1 ? 256 : 256 * 256;
      std::vector<float> axis[4];
      const float* coords[4] = {};
      for (int a = 0; a < dims; ++a) {
        axis[a].resize(count);
        for (std::size_t i = 0; i < count; ++i) {
          const std::size_t cell = a == 0 ? i % 256 : a == 1 ? i / 256 : 7 * a;
          axis[a][i] = static_cast<float>(cell) + 0.5f;
        }
        coords[a] = axis[a].data();
      }
      for (Basis basis : {Basis::White, Basis::Value, Basis::ValueLinear}) {
        NoiseSpec spec;
        spec.basis.basis = basis;
        spec.basis.seed = seed;
        std::vector<float> out(count);
        Noise(spec, dims).evaluate(count, coords, out.data());
        const ValueStats s = value_stats(out.data(), count);
        EXPECT_NEAR(s.mean, table_mean, 1e-5)
            << basis_name(basis) << " " << dims << "D, seed " << seed;
      }
    }
    RecordProperty("table_mean_seed_" + std::to_string(seed), std::to_string(table_mean));
  }
}

// The table holds the 256 stratified levels -1 + (2k + 1)/256 in a seed-dependent order, so
// its mean is 0 for every seed (independent uniform draws gave biases up to 0.04).
TEST(ValueNoiseMean, IsNearZeroForEverySeed) {
  for (std::uint32_t seed = 0; seed < 64; ++seed) {
    const auto lattice = lattice_for_seed(seed);
    double table_mean = 0;
    for (float v : lattice->value) table_mean += v;
    EXPECT_LT(std::fabs(table_mean / 256), 1e-6) << "seed " << seed;
  }
}

// The CLI writes a noise to PNG as it is when range().lo >= 0 and maps [-1, 1] to [0, 1]
// otherwise, so unsigned noises must report a lower bound of exactly 0.
TEST(RangeBounds, UnsignedNoisesStartAtExactlyZero) {
  NoiseSpec cellular;
  cellular.basis.basis = Basis::Cellular;
  EXPECT_EQ(Noise(cellular, 2).range().lo, 0.0f);
  NoiseSpec turbulence;
  turbulence.fractal.kind = Fractal::Turbulence;
  EXPECT_EQ(Noise(turbulence, 3).range().lo, 0.0f);
  NoiseSpec ridged;
  ridged.fractal.kind = Fractal::Ridged;
  EXPECT_EQ(Noise(ridged, 3).range().lo, 0.0f);
  EXPECT_LT(Noise(NoiseSpec{}, 3).range().lo, -1.0f);  // Perlin's 3D noise reaches -1.036
}

}  // namespace
}  // namespace proctex::noise
