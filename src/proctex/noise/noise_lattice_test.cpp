// Properties that follow directly from how the lattice noises are built from the per-seed tables
// (lattice.h): gradient noise vanishes at lattice points, value noise interpolates the table
// value of the lattice point, white noise is the table value of the cell, and different seeds
// give independent noises. The hash is re-implemented here from its description (Perlin's chain
// perm[perm[x] + y] ..., each coordinate reduced mod 256) rather than taken from the kernels, so
// the test pins the documented construction, not just self-consistency.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "proctex/noise/lattice.h"
#include "proctex/noise/noise.h"

namespace proctex::noise {
namespace {

constexpr std::uint32_t kSeeds[] = {0, 1, 2, 12345, 0xdeadbeefu};

NoiseSpec basis_spec(Basis basis, std::uint32_t seed) {
  NoiseSpec spec;
  spec.basis.basis = basis;
  spec.basis.seed = seed;
  return spec;
}

// Perlin's hash of the integer lattice point c: perm[perm[perm[x] + y] + z] ..., with every
// coordinate taken mod 256 (c & 255 is floor-mod for negative two's-complement integers too).
int lattice_hash(const Lattice& lattice, const int* c, int dims) {
  int h = lattice.perm[c[0] & 255];
  for (int a = 1; a < dims; ++a) h = lattice.perm[h + (c[a] & 255)];
  return h;
}

// Random integer lattice points, including negative ones and ones beyond the 256 wrap.
std::vector<std::array<int, 4>> lattice_points(int count, std::uint32_t rng_seed) {
  std::mt19937 rng(rng_seed);
  std::uniform_int_distribution<int> coord(-1000, 1000);
  std::vector<std::array<int, 4>> points(static_cast<std::size_t>(count));
  for (auto& p : points) {
    for (int& c : p) c = coord(rng);
  }
  points[0] = {0, 0, 0, 0};
  points[1] = {-1, -1, -1, -1};
  points[2] = {255, 256, -256, 511};
  return points;
}

void to_float(const std::array<int, 4>& c, float* p) {
  for (int a = 0; a < 4; ++a) p[a] = static_cast<float>(c[a]);
}

TEST(LatticeTables, HoldADoubledPermutationAndValuesInRange) {
  for (std::uint32_t seed : kSeeds) {
    SCOPED_TRACE(seed);
    const auto lattice = lattice_for_seed(seed);
    ASSERT_EQ(lattice->seed, seed);
    std::vector<int> sorted(lattice->perm, lattice->perm + 256);
    std::sort(sorted.begin(), sorted.end());
    for (int i = 0; i < 256; ++i) ASSERT_EQ(sorted[static_cast<std::size_t>(i)], i);
    for (int i = 0; i < 256; ++i) ASSERT_EQ(lattice->perm[i + 256], lattice->perm[i]);
    for (float v : lattice->value) {
      ASSERT_GE(v, -1.0f);
      ASSERT_LE(v, 1.0f);
    }
    for (const auto& axis : lattice->feature) {
      for (float f : axis) {
        ASSERT_GE(f, 0.0f);
        ASSERT_LT(f, 1.0f);
      }
    }
    // Cached: the same tables come back, so the seed's noise never changes within a run.
    EXPECT_EQ(lattice_for_seed(seed).get(), lattice.get());
  }
  // Seed 0 is Perlin's published permutation (what makes 3D seed-0 gradient noise his noise).
  const auto zero = lattice_for_seed(0);
  for (int i = 0; i < 256; ++i) ASSERT_EQ(zero->perm[i], kPerlinPermutation[i]);
  // Other seeds shuffle independently.
  const auto one = lattice_for_seed(1), two = lattice_for_seed(2);
  EXPECT_FALSE(std::equal(one->perm, one->perm + 256, two->perm));
  EXPECT_FALSE(std::equal(one->perm, one->perm + 256, zero->perm));
}

// Every corner contributes g . (p - corner), which is 0 at its own corner, and the fade curves
// put all the weight on corner 0 when the fraction is 0; so the value is exactly 0 (not merely
// small) and the test compares with ==.
TEST(GradientNoise, IsZeroAtEveryLatticePoint) {
  const auto points = lattice_points(2000, 11);
  for (std::uint32_t seed : kSeeds) {
    for (int dims = 1; dims <= 4; ++dims) {
      SCOPED_TRACE(testing::Message() << "seed " << seed << ", " << dims << "D");
      const Noise noise(basis_spec(Basis::Gradient, seed), dims);
      for (const auto& c : points) {
        float p[4];
        to_float(c, p);
        ASSERT_EQ(noise.evaluate(p), 0.0f) << c[0] << " " << c[1] << " " << c[2] << " " << c[3];
      }
    }
  }
}

// At a lattice point the fraction is 0, so both the cubic and the linear interpolation return
// corner 0's table value exactly; white noise returns its cell's (= corner 0's) value; and
// value-gradient noise is (1 - w) times the value plus w times gradient noise's 0.
TEST(ValueNoise, EqualsTheTableValueAtLatticePoints) {
  const auto points = lattice_points(2000, 12);
  for (std::uint32_t seed : kSeeds) {
    const auto lattice = lattice_for_seed(seed);
    for (int dims = 1; dims <= 4; ++dims) {
      SCOPED_TRACE(testing::Message() << "seed " << seed << ", " << dims << "D");
      const Noise value(basis_spec(Basis::Value, seed), dims);
      const Noise linear(basis_spec(Basis::ValueLinear, seed), dims);
      const Noise white(basis_spec(Basis::White, seed), dims);
      NoiseSpec vg_spec = basis_spec(Basis::ValueGradient, seed);
      vg_spec.basis.gradient_weight = 0.25f;
      const Noise value_gradient(vg_spec, dims);
      for (const auto& c : points) {
        float p[4];
        to_float(c, p);
        const float expected = lattice->value[lattice_hash(*lattice, c.data(), dims)];
        ASSERT_EQ(value.evaluate(p), expected);
        ASSERT_EQ(linear.evaluate(p), expected);
        ASSERT_EQ(white.evaluate(p), expected);
        ASSERT_EQ(value_gradient.evaluate(p), (1.0f - 0.25f) * expected);
      }
    }
  }
}

// White noise is the table value of the cell floor(p): the same everywhere inside a cell, and
// different between most neighbouring cells.
TEST(WhiteNoise, IsConstantWithinEachCell) {
  std::mt19937 rng(13);
  std::uniform_int_distribution<int> cell(-600, 600);
  std::uniform_real_distribution<float> inside(0.0f, 1.0f);
  for (std::uint32_t seed : kSeeds) {
    const auto lattice = lattice_for_seed(seed);
    for (int dims = 1; dims <= 4; ++dims) {
      SCOPED_TRACE(testing::Message() << "seed " << seed << ", " << dims << "D");
      const Noise white(basis_spec(Basis::White, seed), dims);
      int changed = 0, cells = 0;
      for (int k = 0; k < 300; ++k) {
        std::array<int, 4> c;
        for (int& x : c) x = cell(rng);
        const float expected = lattice->value[lattice_hash(*lattice, c.data(), dims)];
        for (int s = 0; s < 8; ++s) {
          float p[4];
          for (int a = 0; a < 4; ++a) {
            // Stay strictly inside: 1 - 2^-24 would round c + f up to c + 1 for |c| >= 1.
            p[a] = static_cast<float>(c[a]) + std::min(inside(rng), 0.999f);
          }
          float g[4] = {1, 1, 1, 1};
          ASSERT_EQ(white.evaluate(p, g), expected);
          for (int a = 0; a < dims; ++a) ASSERT_EQ(g[a], 0.0f);  // flat inside the cell
        }
        // The neighbour along x usually holds another value.
        std::array<int, 4> next = c;
        next[0] += 1;
        ++cells;
        changed += lattice->value[lattice_hash(*lattice, next.data(), dims)] != expected;
      }
      EXPECT_GT(changed, cells * 9 / 10);
    }
  }
}

double correlation(const std::vector<float>& x, const std::vector<float>& y) {
  const double n = static_cast<double>(x.size());
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n;
  const double my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxy / std::sqrt(sxx * syy);
}

// Two seeds must give independent noises, not shifted or sign-flipped copies of one another.
// 10^4 points spread over a box of many cells are nearly independent samples, so the sample
// correlation of independent noises has a standard deviation near 0.01, and |r| < 0.1 is a ten
// sigma bound. 1D noise repeats every 256 cells, so only about 256 cells' worth of independent
// values exist; there the standard deviation is near 1/sqrt(256) and the bound is 0.25.
TEST(Seeds, GiveUncorrelatedNoises) {
  constexpr std::uint32_t kPairs[][2] = {{0, 1}, {1, 2}, {12345, 12346}, {7, 0xdeadbeefu}};
  constexpr Basis kBases[] = {Basis::White,         Basis::Value,   Basis::ValueLinear,
                              Basis::Gradient,      Basis::Simplex, Basis::ValueGradient,
                              Basis::Cellular};
  std::mt19937 rng(14);
  std::uniform_real_distribution<float> coord(-500.0f, 500.0f);
  constexpr std::size_t kCount = 10000;
  std::vector<float> points[4];
  for (auto& axis : points) {
    axis.resize(kCount);
    for (float& x : axis) x = coord(rng);
  }
  const float* coords[4] = {points[0].data(), points[1].data(), points[2].data(),
                            points[3].data()};
  double worst = 0;
  for (Basis basis : kBases) {
    for (int dims = 1; dims <= 4; ++dims) {
      if (basis == Basis::Simplex && dims == 1) continue;
      for (const auto& pair : kPairs) {
        SCOPED_TRACE(testing::Message() << basis_name(basis) << " " << dims << "D, seeds "
                                        << pair[0] << " and " << pair[1]);
        std::vector<float> a(kCount), b(kCount);
        Noise(basis_spec(basis, pair[0]), dims).evaluate(kCount, coords, a.data());
        Noise(basis_spec(basis, pair[1]), dims).evaluate(kCount, coords, b.data());
        const double r = correlation(a, b);
        EXPECT_LT(std::fabs(r), dims == 1 ? 0.25 : 0.1);
        if (dims > 1) worst = std::max(worst, std::fabs(r));
      }
    }
  }
  RecordProperty("worst_abs_correlation_2d_to_4d", std::to_string(worst));
}

// Seed 0's 3D gradient noise is Perlin's reference noise; perlin_noise() must be that same
// function, bit for bit (perlin_reference_test.cpp checks it against the published algorithm).
TEST(Seed0Gradient3D, EqualsPerlinNoise) {
  NoiseSpec spec;  // defaults: gradient, seed 0, no fractal, no warp
  spec.basis.seed = 0;
  const Noise noise(spec, 3);
  std::mt19937 rng(15);
  std::uniform_real_distribution<float> coord(-1000.0f, 1000.0f);
  for (int i = 0; i < 10000; ++i) {
    const float p[3] = {coord(rng), coord(rng), coord(rng)};
    ASSERT_EQ(noise.evaluate(p), perlin_noise(p[0], p[1], p[2]))
        << p[0] << " " << p[1] << " " << p[2];
  }
}

}  // namespace
}  // namespace proctex::noise
