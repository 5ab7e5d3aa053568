#pragma once
// Power spectra of images, for checking what frequencies a noise or texture contains: radial
// profile, peak frequency and bandwidth, energy above a cut-off, and energy by orientation.
// Frequencies are in cycles per pixel; radial frequency is sqrt(fx^2 + fy^2).
#include <cstddef>
#include <vector>

#include "proctex/image/image.h"

namespace proctex::image {

// |DFT|^2 of one channel after subtracting its mean, divided by (width * height)^2 so that the
// bins sum to the channel's variance. Centred: bin (u, v) holds frequency
// ((u - width/2) / width, (v - height/2) / height); DC sits at (width/2, height/2). v counts rows
// downward, like the image.
struct PowerSpectrum {
  int width = 0, height = 0;
  std::vector<double> power;  // row-major, width * height

  double at(int u, int v) const {
    return power[static_cast<std::size_t>(v) * static_cast<std::size_t>(width) +
                 static_cast<std::size_t>(u)];
  }
  double frequency_x(int u) const { return static_cast<double>(u - width / 2) / width; }
  double frequency_y(int v) const { return static_cast<double>(v - height / 2) / height; }
};

// Throws proctex::UserError for an empty image or a channel it does not have.
// Hann: the image is multiplied by sin^2(pi (x + 0.5) / w) sin^2(pi (y + 0.5) / h) first (and
// the power rescaled by the window's mean square), which removes the cross that the jump
// between opposite edges of a non-tiling image adds to the spectrum.
enum class Window { None, Hann };

PowerSpectrum power_spectrum(const Image& image, int channel = 0, Window window = Window::None);

// Mean power in `bins` (>= 2) rings spanning radial frequencies 0 to 0.5: ring i holds the
// frequencies nearest to radial_bin_frequency(i, bins) = i * 0.5 / (bins - 1). Ring centres
// thus lie on the frequency grid when bins = min(width, height) / 2 + 1 for a square image. DC
// and the corners beyond 0.5 are left out; an empty ring reads 0.
std::vector<double> radial_profile(const PowerSpectrum& spectrum, int bins);
double radial_bin_frequency(int bin, int bins);

struct SpectrumStats {
  double peak_frequency = 0.0;  // radial-profile maximum, refined by a parabola through 3 rings
  double bandwidth = 0.0;       // power-weighted standard deviation of radial frequency
};

// Uses min(width, height) / 2 + 1 rings for the peak and every non-DC bin (corners included)
// for the bandwidth. A constant image gives zeros.
SpectrumStats spectrum_stats(const PowerSpectrum& spectrum);

// Share of the non-DC energy at radial frequency strictly above `cycles_per_pixel`; 0 for a
// constant image.
double energy_fraction_above(const PowerSpectrum& spectrum, double cycles_per_pixel);

// Share of the energy with min_freq <= radial frequency <= max_freq (DC excluded) in each of
// `sectors` (>= 1) orientation sectors over [0, pi). Sector k is centred on angle k * pi / sectors
// measured from the +fx axis, so axis-aligned patterns fall mid-sector. Shares sum to 1, or are
// all 0 when the band holds no energy beyond FFT round-off (under 1e-10 of the non-DC total).
// Equal shares mean an isotropic spectrum.
std::vector<double> sector_energy(const PowerSpectrum& spectrum, int sectors, double min_freq,
                                  double max_freq);

// An RGB figure: the log power spectrum (grey from its 1st percentile, at most 10 decades down,
// to its maximum; DC at the centre) on the left and the radial profile (log10 power against
// frequency) on the right. The spectrum is enlarged by an integer factor s = ceil(256 / height) (1
// for heights >= 256, limited so the panel stays within 2048 pixels wide) and the figure is H =
// max(height * s, 256) tall and width * s + 3 * H / 2 wide.
Image spectrum_figure(const PowerSpectrum& spectrum);
Image spectrum_figure(const Image& image);  // of channel 0

}  // namespace proctex::image
