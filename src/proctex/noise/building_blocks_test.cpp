#include "proctex/noise/building_blocks.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <vector>

#include "proctex/base/error.h"
#include "proctex/noise/building_blocks_batch.h"
#include "proctex/noise/spline.h"

namespace proctex::noise {
namespace {

TEST(BuildingBlocks, GlslSemantics) {
  EXPECT_FLOAT_EQ(mix(2.0f, 4.0f, 0.25f), 2.5f);
  EXPECT_EQ(step(0.5f, 0.49f), 0.0f);
  EXPECT_EQ(step(0.5f, 0.5f), 1.0f);
  EXPECT_EQ(smoothstep(0.0f, 1.0f, -1.0f), 0.0f);
  EXPECT_FLOAT_EQ(smoothstep(0.0f, 1.0f, 0.5f), 0.5f);
  EXPECT_FLOAT_EQ(smoothstep(0.0f, 2.0f, 0.5f), 0.15625f);
  EXPECT_EQ(pulse(0.4f, 0.6f, 0.5f), 1.0f);
  EXPECT_EQ(pulse(0.4f, 0.6f, 0.6f), 0.0f);
  EXPECT_EQ(clamp(5.0f, 0.0f, 1.0f), 1.0f);
  // mod takes the divisor's sign, as GLSL's floor-based mod does (fmod would give -0.5).
  EXPECT_FLOAT_EQ(mod(-0.5f, 2.0f), 1.5f);
  EXPECT_FLOAT_EQ(mod(5.5f, 2.0f), 1.5f);
  EXPECT_FLOAT_EQ(boxstep(1.0f, 3.0f, 2.0f), 0.5f);
}

TEST(BuildingBlocks, PeriodicPulseRepeats) {
  for (float x = -3.0f; x < 3.0f; x += 0.0625f) {
    EXPECT_EQ(periodic_pulse(0.4f, 0.6f, 2.0f, x), periodic_pulse(0.4f, 0.6f, 2.0f, x + 2.0f));
  }
  EXPECT_EQ(periodic_pulse(0.4f, 0.6f, 2.0f, 1.0f), 1.0f);   // 1/2 = 0.5 of the period
  EXPECT_EQ(periodic_pulse(0.4f, 0.6f, 2.0f, 0.25f), 0.0f);
}

TEST(BuildingBlocks, BiasAndGainFixPoints) {
  for (float b : {0.1f, 0.3f, 0.8f}) {
    EXPECT_NEAR(bias(b, 0.5f), b, 1e-6);
    EXPECT_NEAR(bias(b, 0.0f), 0.0f, 1e-6);
    EXPECT_NEAR(bias(b, 1.0f), 1.0f, 1e-6);
    EXPECT_NEAR(gain(b, 0.5f), 0.5f, 1e-6);
  }
  for (float x = 0.0f; x <= 1.0f; x += 0.125f) EXPECT_NEAR(gain(0.5f, x), x, 1e-6);
  EXPECT_NEAR(gammacorrect(2.0f, 0.25f), 0.5f, 1e-6);
}

TEST(BuildingBlocks, FilteredStepIsTheBoxAverageOfStep) {
  // Average of step over [x - w/2, x + w/2] by brute force.
  for (float x : {0.3f, 0.45f, 0.5f, 0.52f, 0.7f}) {
    const float w = 0.1f;
    double sum = 0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) sum += step(0.5f, x - w / 2 + w * (static_cast<float>(i) + 0.5f) / static_cast<float>(n));
    EXPECT_NEAR(filtered_step(0.5f, x, w), sum / n, 1e-4);
    double psum = 0;
    for (int i = 0; i < n; ++i) psum += pulse(0.4f, 0.55f, x - w / 2 + w * (static_cast<float>(i) + 0.5f) / static_cast<float>(n));
    EXPECT_NEAR(filtered_pulse(0.4f, 0.55f, x, w), psum / n, 1e-4);
  }
  EXPECT_EQ(filtered_step(0.5f, 0.6f, 0.0f), 1.0f);  // no width: the plain step
}

TEST(BuildingBlocks, FilteredPeriodicPulseAveragesTheTrain) {
  for (float w : {0.05f, 0.3f, 3.7f}) {
    for (float x : {-1.3f, 0.1f, 0.95f, 2.5f}) {
      double sum = 0;
      const int n = 200000;
      for (int i = 0; i < n; ++i) {
        sum += periodic_pulse(0.4f, 0.6f, 1.0f, x - w / 2 + w * (static_cast<float>(i) + 0.5f) / static_cast<float>(n));
      }
      EXPECT_NEAR(filtered_periodic_pulse(0.4f, 0.6f, 1.0f, x, w), sum / n, 2e-4) << x << " " << w;
    }
  }
  // A filter much wider than the period gives the duty cycle.
  EXPECT_NEAR(filtered_periodic_pulse(0.4f, 0.6f, 1.0f, 0.3f, 1000.0f), 0.2f, 1e-3);
}

TEST(BuildingBlocks, BatchedEqualsScalar) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-2.0f, 2.0f), pos(0.05f, 1.0f);
  const std::size_t n = 1001;
  std::vector<float> a(n), b(n), x(n), w(n), p(n), out(n);
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = pos(rng) * 0.5f;
    b[i] = a[i] + pos(rng) * 0.5f;
    x[i] = u(rng);
    w[i] = pos(rng);
    p[i] = pos(rng) * 3.0f;
  }
  batch::mix(a.data(), b.data(), w.data(), out.data(), n);
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(out[i], mix(a[i], b[i], w[i]));
  batch::smoothstep(a.data(), b.data(), x.data(), out.data(), n);
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(out[i], smoothstep(a[i], b[i], x[i]));
  batch::mod(x.data(), p.data(), out.data(), n);
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(out[i], mod(x[i], p[i]));
  batch::gain(w.data(), a.data(), out.data(), n);
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(out[i], gain(w[i], a[i]));
  batch::filtered_pulse(a.data(), b.data(), x.data(), w.data(), out.data(), n);
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(out[i], filtered_pulse(a[i], b[i], x[i], w[i]));
  batch::filtered_periodic_pulse(a.data(), b.data(), p.data(), x.data(), w.data(), out.data(), n);
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(out[i], filtered_periodic_pulse(a[i], b[i], p[i], x[i], w[i]));
  }
}

TEST(Spline, PassesThroughInteriorKnotsAndIsContinuous) {
  const std::vector<float> knots = {0.0f, 1.0f, 3.0f, 2.0f, 5.0f, 4.0f};
  // 6 knots, 3 spans: x = 0, 1/3, 2/3, 1 hit knots 1..4.
  EXPECT_NEAR(spline(0.0f, knots), 1.0f, 1e-6);
  EXPECT_NEAR(spline(1.0f / 3.0f, knots), 3.0f, 1e-5);
  EXPECT_NEAR(spline(2.0f / 3.0f, knots), 2.0f, 1e-5);
  EXPECT_NEAR(spline(1.0f, knots), 5.0f, 1e-6);
  for (float x = 0.001f; x < 1.0f; x += 0.001f) {
    EXPECT_LT(std::fabs(spline(x, knots) - spline(x - 0.001f, knots)), 0.05f);
  }
  EXPECT_EQ(spline(-1.0f, knots), spline(0.0f, knots));  // clamped
  // NaN (mod(x, 0.0) in a texture, found by the fuzzer) takes the start; so does -inf.
  EXPECT_EQ(spline(std::numeric_limits<float>::quiet_NaN(), knots), spline(0.0f, knots));
  EXPECT_EQ(spline(-std::numeric_limits<float>::infinity(), knots), spline(0.0f, knots));
  EXPECT_EQ(spline(std::numeric_limits<float>::infinity(), knots), spline(1.0f, knots));
  EXPECT_THROW(spline(0.5f, std::vector<float>{1.0f, 2.0f, 3.0f}), UserError);
}

TEST(Spline, ColourSplineIsThePerChannelSpline) {
  const std::vector<Colour> knots = {
      {0.5f, 0.2f, 0.1f}, {0.5f, 0.2f, 0.1f}, {0.8f, 0.6f, 0.3f}, {0.3f, 0.1f, 0.05f},
      {0.3f, 0.1f, 0.05f}};
  for (float x : {0.0f, 0.2f, 0.5f, 0.77f, 1.0f}) {
    const Colour c = spline(x, knots);
    for (std::size_t ch = 0; ch < 3; ++ch) {
      std::vector<float> channel;
      for (const Colour& k : knots) channel.push_back(k[ch]);
      EXPECT_EQ(c[ch], spline(x, channel));
    }
  }
  std::vector<float> xs = {0.1f, 0.6f}, r(2), g(2), b(2);
  spline(xs.data(), 2, knots, r.data(), g.data(), b.data());
  EXPECT_EQ(r[1], spline(0.6f, knots)[0]);
}

}  // namespace
}  // namespace proctex::noise
