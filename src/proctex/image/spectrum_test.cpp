#include "proctex/image/spectrum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>
#include <random>
#include <thread>
#include <vector>

#include "proctex/base/error.h"

namespace proctex::image {
namespace {

// sin(2 pi (fx x + fy y)) with frequencies in cycles per pixel, plus an offset the spectrum must
// ignore.
Image sine(int w, int h, double fx, double fy, float offset = 0.0f) {
  Image image(w, h, 1);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      image.at(x, y) =
          offset + static_cast<float>(std::sin(2.0 * std::numbers::pi * (fx * x + fy * y)));
    }
  }
  return image;
}

Image white_noise(int w, int h, unsigned seed) {
  Image image(w, h, 1);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  for (float& v : image.pixels) v = uniform(rng);
  return image;
}

TEST(PowerSpectrum, IsCentredAndSumsToVariance) {
  const PowerSpectrum s = power_spectrum(sine(64, 32, 8.0 / 64, 0.0, 3.0f));
  ASSERT_EQ(s.width, 64);
  ASSERT_EQ(s.height, 32);
  EXPECT_NEAR(s.frequency_x(32 + 8), 8.0 / 64, 1e-12);
  EXPECT_NEAR(s.at(32, 16), 0.0, 1e-9) << "mean is removed";
  EXPECT_NEAR(s.at(32 + 8, 16), 0.25, 1e-4);  // amplitude-1 sine: variance 0.5, split in two
  EXPECT_NEAR(s.at(32 - 8, 16), 0.25, 1e-4);
  EXPECT_NEAR(std::accumulate(s.power.begin(), s.power.end(), 0.0), 0.5, 1e-4);
}

TEST(PowerSpectrum, RejectsMissingChannelAndEmptyImage) {
  EXPECT_THROW(power_spectrum(Image(4, 4, 1), 1), UserError);
  EXPECT_THROW(power_spectrum(Image()), UserError);
}

TEST(SpectrumStats, PeakOfSineIsItsFrequency) {
  struct Case {
    int w, h;
    double fx, fy;
  };
  const Case cases[] = {{128, 128, 10.0 / 128, 0.0},
                        {128, 128, 0.1, 0.0},
                        {128, 128, 6.0 / 128, 8.0 / 128},
                        {96, 64, 0.0, 8.0 / 64},
                        {65, 65, 0.2, 0.0}};
  for (const Case& c : cases) {
    const SpectrumStats stats = spectrum_stats(power_spectrum(sine(c.w, c.h, c.fx, c.fy)));
    const double bin = 1.0 / std::min(c.w, c.h);
    EXPECT_NEAR(stats.peak_frequency, std::hypot(c.fx, c.fy), bin) << c.w << "x" << c.h;
  }
  const SpectrumStats on_grid = spectrum_stats(power_spectrum(sine(128, 128, 10.0 / 128, 0.0)));
  EXPECT_NEAR(on_grid.peak_frequency, 10.0 / 128, 1e-6);
  EXPECT_LT(on_grid.bandwidth, 1e-3);
}

TEST(SpectrumStats, ConstantImageGivesZeros) {
  const SpectrumStats stats = spectrum_stats(power_spectrum(Image(16, 16, 1, 0.5f)));
  EXPECT_EQ(stats.peak_frequency, 0.0);
  EXPECT_EQ(stats.bandwidth, 0.0);
  EXPECT_EQ(energy_fraction_above(power_spectrum(Image(16, 16, 1, 0.5f)), 0.1), 0.0);
}

TEST(RadialProfile, WhiteNoiseIsRoughlyFlat) {
  const PowerSpectrum s = power_spectrum(white_noise(128, 128, 7));
  const std::vector<double> profile = radial_profile(s, 65);
  const double expected = (1.0 / 12.0) / (128.0 * 128.0);  // variance spread over every bin
  for (std::size_t i = 8; i < profile.size(); ++i) {
    EXPECT_NEAR(profile[i] / expected, 1.0, 0.5) << "ring " << i;
  }
  double low = 0.0, high = 0.0;
  for (std::size_t i = 2; i < 33; ++i) low += profile[i];
  for (std::size_t i = 33; i < 64; ++i) high += profile[i];
  EXPECT_NEAR(low / high, 1.0, 0.1);
  EXPECT_EQ(profile[0], 0.0) << "ring 0 holds only DC, which is left out";
}

TEST(RadialProfile, RejectsTooFewBins) {
  EXPECT_THROW(radial_profile(power_spectrum(Image(8, 8, 1)), 1), UserError);
}

TEST(SectorEnergy, WhiteNoiseIsIsotropic) {
  const std::vector<double> shares =
      sector_energy(power_spectrum(white_noise(128, 128, 11)), 4, 0.05, 0.5);
  ASSERT_EQ(shares.size(), 4u);
  for (const double share : shares) EXPECT_NEAR(share, 0.25, 0.03);
}

TEST(SectorEnergy, AxisAlignedSinesFillOneSector) {
  const std::vector<double> along_x =
      sector_energy(power_spectrum(sine(64, 64, 0.125, 0.0)), 4, 0.0, 0.5);
  EXPECT_GT(along_x[0], 0.99);
  const std::vector<double> along_y =
      sector_energy(power_spectrum(sine(64, 64, 0.0, 0.125)), 4, 0.0, 0.5);
  EXPECT_GT(along_y[2], 0.99);
  const std::vector<double> outside =
      sector_energy(power_spectrum(sine(64, 64, 0.0, 0.125)), 4, 0.2, 0.5);
  EXPECT_EQ(outside, std::vector<double>(4, 0.0));
}

TEST(EnergyFractionAbove, SeparatesLowAndHighFrequencies) {
  EXPECT_LT(energy_fraction_above(power_spectrum(sine(128, 128, 4.0 / 128, 0.0)), 0.1), 1e-6);
  EXPECT_GT(energy_fraction_above(power_spectrum(sine(128, 128, 40.0 / 128, 0.0)), 0.1), 0.999999);
  EXPECT_NEAR(energy_fraction_above(power_spectrum(white_noise(64, 64, 3)), 0.0), 1.0, 1e-12);
}

TEST(PowerSpectrum, HannWindowRemovesTheEdgeCross) {
  // A sine of a non-whole number of periods does not tile: without a window the jump between
  // the left and right edges spreads energy far from its frequency; with Hann almost none.
  const Image img = sine(128, 128, 4.5 / 128, 0.0, 3.0f);
  const double raw = energy_fraction_above(power_spectrum(img), 0.15);
  const double windowed = energy_fraction_above(power_spectrum(img, 0, Window::Hann), 0.15);
  EXPECT_GT(raw, 1e-4);  // measured 5.6e-4
  EXPECT_LT(windowed, 1e-5);
  // The peak stays at the sine's frequency, and the offset does not leak into the lowest bins.
  EXPECT_NEAR(spectrum_stats(power_spectrum(img, 0, Window::Hann)).peak_frequency, 4.5 / 128,
              0.5 / 128);
  // The window's mean-square normalisation keeps the total power near the variance (0.5).
  const PowerSpectrum hann = power_spectrum(img, 0, Window::Hann);
  EXPECT_NEAR(std::accumulate(hann.power.begin(), hann.power.end(), 0.0), 0.5, 0.05);
}

TEST(PowerSpectrum, ConcurrentCallsAgree) {
  const Image image = white_noise(48, 40, 5);
  const PowerSpectrum reference = power_spectrum(image);
  std::vector<int> mismatches(4, 0);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < mismatches.size(); ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 20; ++i) mismatches[t] += power_spectrum(image).power != reference.power;
    });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(mismatches, std::vector<int>(4, 0));
}

TEST(SpectrumFigure, PlacesSpectrumBesideProfile) {
  const Image figure = spectrum_figure(sine(128, 128, 10.0 / 128, 0.0));
  EXPECT_EQ(figure.width, 2 * 128 + 384);
  EXPECT_EQ(figure.height, 256);
  EXPECT_EQ(figure.channels, 3);
  // The sine's two bins are white (enlarged 2x); DC and most other bins are dark.
  EXPECT_EQ(figure.at(2 * (64 + 10), 2 * 64, 0), 1.0f);
  EXPECT_EQ(figure.at(2 * (64 - 10) + 1, 2 * 64 + 1, 1), 1.0f);
  EXPECT_EQ(figure.at(2 * 64, 2 * 64, 0), 0.0f);
  // The plot on the right has a white background.
  EXPECT_EQ(figure.at(figure.width - 1, 0, 0), 1.0f);

  const Image large = spectrum_figure(white_noise(300, 280, 1));
  EXPECT_EQ(large.width, 300 + 420);
  EXPECT_EQ(large.height, 280);
}

}  // namespace
}  // namespace proctex::image
