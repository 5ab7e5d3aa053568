// The fractal sums (detail/fractal_step.h) against their definitions: one octave is the basis
// itself, octave i is the basis at p * lacunarity^i weighted by gain^i, a fractional octave count
// blends in the last octave linearly, and the roughness helper gives lacunarity^-beta.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "proctex/noise/noise.h"

namespace proctex::noise {
namespace {

constexpr Fractal kKinds[] = {Fractal::Fbm, Fractal::Turbulence, Fractal::Ridged,
                              Fractal::Hybrid};

std::vector<std::array<float, 4>> random_points(int count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> coord(-100.0f, 100.0f);
  std::vector<std::array<float, 4>> points(static_cast<std::size_t>(count));
  for (auto& p : points) {
    for (float& x : p) x = coord(rng);
  }
  return points;
}

NoiseSpec fractal_spec(Basis basis, Fractal kind, float octaves) {
  NoiseSpec spec;
  spec.basis.basis = basis;
  spec.basis.seed = 9;
  spec.fractal.kind = kind;
  spec.fractal.octaves = octaves;
  return spec;
}

// With one octave, amp = freq = 1 and the sum starts at 0, so fBm adds 1 * n to 0: the basis
// bit for bit, gradient included (exact in floats, so compared with ==).
TEST(Fractal, FbmWithOneOctaveIsTheBasis) {
  constexpr Basis kBases[] = {Basis::White,    Basis::Value,         Basis::ValueLinear,
                              Basis::Gradient, Basis::ValueGradient, Basis::Simplex,
                              Basis::Cellular};
  const auto points = random_points(500, 1);
  for (Basis basis : kBases) {
    for (int dims = basis == Basis::Simplex ? 2 : 1; dims <= 4; ++dims) {
      SCOPED_TRACE(testing::Message() << basis_name(basis) << " " << dims << "D");
      NoiseSpec plain = fractal_spec(basis, Fractal::None, 1.0f);
      const Noise base(plain, dims);
      const Noise fbm(fractal_spec(basis, Fractal::Fbm, 1.0f), dims);
      for (const auto& p : points) {
        float g0[4], g1[4];
        ASSERT_EQ(fbm.evaluate(p.data(), g1), base.evaluate(p.data(), g0));
        for (int a = 0; a < dims; ++a) ASSERT_EQ(g1[a], g0[a]);
      }
    }
  }
}

// The last octave of a fractional count k + t is weighted by t, so the sum is linear in t:
// f(k + t) = f(k) + t (f(k + 1) - f(k)). That holds for every kind, since the state carried to
// later octaves (the ridged and hybrid weights) is never used after the last one.
TEST(Fractal, FractionalOctavesInterpolateLinearly) {
  const auto points = random_points(2000, 2);
  for (Fractal kind : kKinds) {
    for (Basis basis : {Basis::Gradient, Basis::Simplex, Basis::Value, Basis::Cellular}) {
      for (int dims = 2; dims <= 3; ++dims) {
        for (float whole : {1.0f, 2.0f, 5.0f}) {
          SCOPED_TRACE(testing::Message() << fractal_name(kind) << " over " << basis_name(basis)
                                          << " " << dims << "D, " << whole << " octaves");
          const Noise lo(fractal_spec(basis, kind, whole), dims);
          const Noise hi(fractal_spec(basis, kind, whole + 1.0f), dims);
          for (float t : {0.25f, 0.5f, 0.75f}) {
            const Noise mid(fractal_spec(basis, kind, whole + t), dims);
            for (const auto& p : points) {
              float g_lo[4], g_hi[4], g_mid[4];
              const double a = lo.evaluate(p.data(), g_lo);
              const double b = hi.evaluate(p.data(), g_hi);
              ASSERT_NEAR(mid.evaluate(p.data(), g_mid), a + t * (b - a), 1e-6);
              for (int k = 0; k < dims; ++k) {
                // Gradients are larger (amp * freq grows), so relative to their size.
                const double expected = g_lo[k] + t * (static_cast<double>(g_hi[k]) - g_lo[k]);
                ASSERT_NEAR(g_mid[k], expected, 1e-5 * (1.0 + std::fabs(expected)));
              }
            }
          }
        }
      }
    }
  }
}

// Each kind against its formula (Musgrave, Texturing and Modeling, ch. 16; Perlin 1985 for
// turbulence), evaluated here in double from the seed's basis noise. The basis at p * freq is
// computed by the library in float either way, so the sums agree to float rounding.
double reference_fractal(const Noise& basis, const FractalSpec& f, const float* p, int dims) {
  double sum = 0, weight = 1, amp = 1;
  float freq = 1.0f;  // the library keeps freq in float: p * freq must be the same float
  const int count = static_cast<int>(std::ceil(f.octaves));
  for (int i = 0; i < count; ++i) {
    float q[4];
    for (int a = 0; a < dims; ++a) q[a] = p[a] * freq;
    const double n = basis.evaluate(q);
    const double whole = std::floor(f.octaves);
    const double cw = i < static_cast<int>(whole) ? 1.0 : f.octaves - whole;
    switch (f.kind) {
      case Fractal::Fbm:
        sum += cw * amp * n;
        break;
      case Fractal::Turbulence:
        sum += cw * amp * std::fabs(n);
        break;
      case Fractal::Ridged: {
        const double s = (f.offset - std::fabs(n)) * (f.offset - std::fabs(n)) * weight;
        sum += cw * amp * s;
        weight = std::clamp(s * f.ridge_gain, 0.0, 1.0);
        break;
      }
      case Fractal::Hybrid: {
        const double w = std::min(weight, 1.0);
        const double s = (n + f.offset) * amp;
        sum += cw * w * s;
        weight = w * s;
        break;
      }
      case Fractal::None:
        break;
    }
    amp *= f.gain;
    freq *= f.lacunarity;
  }
  return sum;
}

TEST(Fractal, EachKindFollowsItsDefinition) {
  const auto points = random_points(2000, 3);
  for (Fractal kind : kKinds) {
    for (Basis basis : {Basis::Gradient, Basis::Simplex, Basis::Cellular}) {
      for (int dims = 2; dims <= 4; ++dims) {
        SCOPED_TRACE(testing::Message() << fractal_name(kind) << " over " << basis_name(basis)
                                        << " " << dims << "D");
        NoiseSpec spec = fractal_spec(basis, kind, 5.5f);
        spec.fractal.gain = 0.6f;
        spec.fractal.lacunarity = 2.13f;
        spec.fractal.offset = 0.9f;
        const Noise noise(spec, dims);
        const Noise base(fractal_spec(basis, Fractal::None, 1.0f), dims);
        for (const auto& p : points) {
          const double expected = reference_fractal(base, spec.fractal, p.data(), dims);
          ASSERT_NEAR(noise.evaluate(p.data()), expected, 1e-5 * (1.0 + std::fabs(expected)));
        }
      }
    }
  }
}

// The seed's roughness beta: amplitude falls by lacunarity^-beta per octave, so beta = 1 with
// lacunarity 2 halves it (the default gain), beta = 0 keeps it and beta = 2 quarters it.
TEST(Fractal, GainForRoughness) {
  EXPECT_EQ(FractalSpec::gain_for_roughness(1.0f, 2.0f), 0.5f);
  EXPECT_EQ(FractalSpec::gain_for_roughness(0.0f, 1.92f), 1.0f);
  EXPECT_EQ(FractalSpec::gain_for_roughness(2.0f, 2.0f), 0.25f);
  EXPECT_NEAR(FractalSpec::gain_for_roughness(1.0f, kDefaultLacunarity), 1.0 / 1.92, 1e-7);
}

}  // namespace
}  // namespace proctex::noise
