// 3D gradient noise with seed 0 against Ken Perlin's reference ImprovedNoise (2002), which this
// test re-implements in double precision from the published algorithm.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "proctex/noise/lattice.h"
#include "proctex/noise/noise.h"

namespace proctex::noise {
namespace {

double fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }
double lerp(double t, double a, double b) { return a + t * (b - a); }
double grad(int hash, double x, double y, double z) {
  int h = hash & 15;
  double u = h < 8 ? x : y, v = h < 4 ? y : h == 12 || h == 14 ? x : z;
  return ((h & 1) == 0 ? u : -u) + ((h & 2) == 0 ? v : -v);
}

double reference_noise(double x, double y, double z) {
  int p[512];
  for (int i = 0; i < 512; ++i) p[i] = kPerlinPermutation[i & 255];
  int X = static_cast<int>(std::floor(x)) & 255, Y = static_cast<int>(std::floor(y)) & 255,
      Z = static_cast<int>(std::floor(z)) & 255;
  x -= std::floor(x);
  y -= std::floor(y);
  z -= std::floor(z);
  double u = fade(x), v = fade(y), w = fade(z);
  int A = p[X] + Y, AA = p[A] + Z, AB = p[A + 1] + Z, B = p[X + 1] + Y, BA = p[B] + Z,
      BB = p[B + 1] + Z;
  return lerp(w,
              lerp(v, lerp(u, grad(p[AA], x, y, z), grad(p[BA], x - 1, y, z)),
                   lerp(u, grad(p[AB], x, y - 1, z), grad(p[BB], x - 1, y - 1, z))),
              lerp(v, lerp(u, grad(p[AA + 1], x, y, z - 1), grad(p[BA + 1], x - 1, y, z - 1)),
                   lerp(u, grad(p[AB + 1], x, y - 1, z - 1),
                        grad(p[BB + 1], x - 1, y - 1, z - 1))));
}

TEST(PerlinReference, KnownValueFromTheIssue) {
  EXPECT_NEAR(perlin_noise(3.14f, 42.0f, 7.0f), 0.136919958784, 1e-5);
  EXPECT_NEAR(reference_noise(3.14, 42, 7), 0.136919958784, 1e-3);  // double vs float input
}

TEST(PerlinReference, MatchesReferenceAtHundredThousandFloatPoints) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> coord(-300.0f, 300.0f);
  Noise noise(NoiseSpec{}, 3);
  double worst = 0;
  for (int i = 0; i < 100000; ++i) {
    const float p[3] = {coord(rng), coord(rng), coord(rng)};
    const double ours = noise.evaluate(p);
    const double ref = reference_noise(p[0], p[1], p[2]);
    worst = std::max(worst, std::fabs(ours - ref));
  }
  EXPECT_LT(worst, 1e-5);
}

}  // namespace
}  // namespace proctex::noise
