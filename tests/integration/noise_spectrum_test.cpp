// Spectral properties of single-octave noise (image/spectrum.h): Perlin built gradient noise to
// be band-limited, with its energy near the lattice frequency and little above twice it, which
// is what lets fractal sums control their spectrum octave by octave; and its statistics should
// not depend on direction. White noise (one random value per pixel) is the contrast: a flat
// spectrum with most energy at high frequencies.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "proctex/image/image.h"
#include "proctex/image/spectrum.h"
#include "proctex/noise/noise.h"
#include "proctex/noise/sampling.h"

namespace proctex::noise {
namespace {

constexpr int kSize = 256;
constexpr double kCellsAcross = 16.0;                 // lattice frequency 1/16 cycles per pixel
constexpr double kLatticeFrequency = kCellsAcross / kSize;
constexpr double kStep = kCellsAcross / kSize;  // noise units per pixel
constexpr std::uint32_t kSeeds[] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};

image::Image noise_image(const NoiseSpec& spec, double step, double origin_x = 0.0,
                         double origin_y = 0.0) {
  const Noise noise(spec, 2);
  Slice slice;
  slice.width = slice.height = kSize;
  slice.step = step;
  slice.origin[0] = origin_x;
  slice.origin[1] = origin_y;
  image::Image img(kSize, kSize, 1);
  img.pixels = sample_slice(noise, slice, 1);
  return img;
}

NoiseSpec basis_spec(Basis basis, std::uint32_t seed) {
  NoiseSpec spec;
  spec.basis.basis = basis;
  spec.basis.seed = seed;
  return spec;
}

// A separable Hann window, applied after removing the mean: a non-periodic image has a jump
// between its opposite edges, which the DFT sees as a line of broadband energy along the
// axes; the window tapers it away.
void apply_hann_window(image::Image& img) {
  double mean = 0;
  for (float v : img.pixels) mean += v;
  mean /= static_cast<double>(img.pixels.size());
  auto hann = [](int i, int n) {
    return 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * (i + 0.5) / n);
  };
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const double w = hann(x, img.width) * hann(y, img.height);
      img.at(x, y) = static_cast<float>((img.at(x, y) - mean) * w);
    }
  }
}

// Band limitation: above twice the lattice frequency there is only a small share of the
// energy. Measured over 16 seeds: gradient noise 0.31% to 1.02%, simplex noise (same lattice
// step) 1.00% to 1.22%. Most of that is the jump between the image's opposite edges, which the
// DFT treats as periodic: without it (gradient noise with a period of 16 cells, so that the
// image tiles; simplex noise through a Hann window) the share is 0.011% to 0.017% for gradient
// noise and 0.21% to 0.25% for simplex noise, bounded here by 0.1% and 1%.
TEST(NoiseSpectrum, SingleOctaveIsBandLimited) {
  const double cutoff = 2.0 * kLatticeFrequency;
  double worst_raw[2] = {0, 0}, worst_clean[2] = {0, 0};
  for (std::uint32_t seed : kSeeds) {
    for (int b = 0; b < 2; ++b) {
      SCOPED_TRACE(testing::Message() << (b ? "simplex" : "gradient") << ", seed " << seed);
      const NoiseSpec spec = basis_spec(b ? Basis::Simplex : Basis::Gradient, seed);
      image::Image raw = noise_image(spec, kStep, 0.5 * seed, 3.0 * seed);
      const double above = image::energy_fraction_above(image::power_spectrum(raw), cutoff);
      EXPECT_LT(above, 0.05);
      image::Image clean;
      if (b == 0) {
        NoiseSpec periodic = spec;
        periodic.basis.period = {16, 16, 0, 0};
        clean = noise_image(periodic, kStep);
      } else {
        clean = raw;
        apply_hann_window(clean);
      }
      const double clean_above =
          image::energy_fraction_above(image::power_spectrum(clean), cutoff);
      EXPECT_LT(clean_above, b ? 1e-2 : 1e-3);
      worst_raw[b] = std::max(worst_raw[b], above);
      worst_clean[b] = std::max(worst_clean[b], clean_above);
    }
  }
  RecordProperty("gradient_worst_fraction_above_2f", std::to_string(worst_raw[0]));
  RecordProperty("simplex_worst_fraction_above_2f", std::to_string(worst_raw[1]));
  RecordProperty("tiled_gradient_worst_fraction_above_2f", std::to_string(worst_clean[0]));
  RecordProperty("windowed_simplex_worst_fraction_above_2f", std::to_string(worst_clean[1]));
}

// A band, not a low-pass: the spectrum of (tiled) gradient noise peaks below the lattice
// frequency (measured 0.34 to 0.62 times it) and holds little energy below a quarter of it
// (2.3% to 4.3%).
TEST(NoiseSpectrum, GradientNoiseIsBandPass) {
  for (std::uint32_t seed : kSeeds) {
    NoiseSpec spec = basis_spec(Basis::Gradient, seed);
    spec.basis.period = {16, 16, 0, 0};
    const auto spectrum = image::power_spectrum(noise_image(spec, kStep));
    const auto stats = image::spectrum_stats(spectrum);
    EXPECT_GT(stats.peak_frequency, 0.25 * kLatticeFrequency) << "seed " << seed;
    EXPECT_LT(stats.peak_frequency, 1.0 * kLatticeFrequency) << "seed " << seed;
    EXPECT_LT(1.0 - image::energy_fraction_above(spectrum, 0.25 * kLatticeFrequency), 0.06)
        << "seed " << seed;
  }
}

// Energy by orientation in the band 0.02-0.2 cycles per pixel (around the lattice frequency
// 0.0625), 8 sectors of 22.5 degrees, averaged over 16 seeds (one image holds only 256 cells,
// so single images scatter by +-40%). Gradient noise is sampled with a period of 16 cells, so
// the image tiles and the DFT sees no edge; simplex noise cannot be periodic and is windowed.
// Measured shares, as multiples of 1/8: gradient 0.85 to 1.08, simplex 0.90 to 1.06. Gradient
// noise is consistently weaker along the diagonals (sectors 2 and 6, 45 and 135 degrees, about
// 0.85: its separable fade favours the axes), a known trait of Perlin noise, not a defect.
// The bound is +-25%; a control, the same noise stretched by 1.5 along y, reaches 0.64 to 1.49
// and must fail it, which shows the check can see anisotropy of that size.
std::vector<double> mean_sector_shares(Basis basis, double y_stretch = 1.0) {
  std::vector<double> mean(8, 0.0);
  for (std::uint32_t seed : kSeeds) {
    NoiseSpec spec = basis_spec(basis, seed);
    image::Image img;
    if (basis == Basis::Simplex) {
      img = noise_image(spec, kStep, 0.5 * seed, 3.0 * seed);
      apply_hann_window(img);
    } else if (y_stretch == 1.0) {
      spec.basis.period = {16, 16, 0, 0};
      img = noise_image(spec, kStep);
    } else {
      // The stretched control: y covers 1.5 times the cells, still whole periods.
      spec.basis.period = {16, 24, 0, 0};
      const Noise noise(spec, 2);
      img = image::Image(kSize, kSize, 1);
      for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
          const float p[2] = {static_cast<float>((x + 0.5) * kStep),
                              static_cast<float>((y + 0.5) * kStep * y_stretch)};
          img.at(x, y) = noise.evaluate(p);
        }
      }
    }
    const auto sectors = image::sector_energy(image::power_spectrum(img), 8, 0.02, 0.2);
    for (std::size_t k = 0; k < 8; ++k) mean[k] += 8.0 * sectors[k] / std::size(kSeeds);
  }
  return mean;
}

double largest_deviation(const std::vector<double>& shares) {
  double worst = 0;
  for (double s : shares) worst = std::max(worst, std::fabs(s - 1.0));
  return worst;
}

TEST(NoiseSpectrum, IsIsotropic) {
  for (Basis basis : {Basis::Gradient, Basis::Simplex}) {
    const auto shares = mean_sector_shares(basis);
    for (std::size_t k = 0; k < shares.size(); ++k) {
      EXPECT_NEAR(shares[k], 1.0, 0.25) << basis_name(basis) << ", sector " << k;
    }
    const auto [lo, hi] = std::minmax_element(shares.begin(), shares.end());
    RecordProperty(std::string(basis_name(basis)) + "_sector_shares",
                   std::to_string(*lo) + " to " + std::to_string(*hi) + " times 1/8");
  }
  EXPECT_GT(largest_deviation(mean_sector_shares(Basis::Gradient, 1.5)), 0.25)
      << "the stretched control should look anisotropic";
}

// White noise with one cell per pixel (step 1, pixel centres at cell centres) has a flat
// spectrum: the share above 2/16 is the area outside that disc, about 95% (measured 94.2% to
// 95.4%). Gradient noise at 16 cells across has about 1% there.
TEST(NoiseSpectrum, WhiteNoiseHasFarMoreHighFrequencyEnergyThanGradientNoise) {
  for (std::uint32_t seed : kSeeds) {
    const auto white = image::power_spectrum(noise_image(basis_spec(Basis::White, seed), 1.0));
    const auto gradient = image::power_spectrum(
        noise_image(basis_spec(Basis::Gradient, seed), kStep, 0.5 * seed, 3.0 * seed));
    const double w = image::energy_fraction_above(white, 2.0 * kLatticeFrequency);
    const double g = image::energy_fraction_above(gradient, 2.0 * kLatticeFrequency);
    EXPECT_GT(w, 0.9) << "seed " << seed;
    EXPECT_GT(w, 20.0 * g) << "seed " << seed;
  }
}

}  // namespace
}  // namespace proctex::noise
