#include "proctex/image/spectrum.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <new>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "proctex/base/error.h"

namespace proctex::image {

namespace {

// FFTW's planner keeps global state; creating or destroying plans from two threads at once is
// undefined (FFTW manual, "Thread safety"). Executing a plan is safe.
std::mutex& fftw_planner_mutex() {
  static std::mutex mutex;
  return mutex;
}

struct FftwFree {
  void operator()(fftwf_complex* p) const { fftwf_free(p); }
};
using FftwBuffer = std::unique_ptr<fftwf_complex[], FftwFree>;

FftwBuffer allocate(std::size_t count) {
  auto* p = static_cast<fftwf_complex*>(fftwf_malloc(sizeof(fftwf_complex) * count));
  if (p == nullptr) throw std::bad_alloc();
  return FftwBuffer(p);
}

double radial_frequency(const PowerSpectrum& spectrum, int u, int v) {
  return std::hypot(spectrum.frequency_x(u), spectrum.frequency_y(v));
}

// Single-precision FFT round-off leaves power of about 1e-14 of the total in every bin; a band
// holding less than this share of the energy is treated as empty rather than split into
// meaningless shares.
constexpr double kRoundoffFloor = 1e-10;

bool is_dc(const PowerSpectrum& spectrum, int u, int v) {
  return u == spectrum.width / 2 && v == spectrum.height / 2;
}

// Calls fn(u, v, radial_frequency, power) for every bin except DC.
template <typename Fn>
void for_each_non_dc(const PowerSpectrum& spectrum, Fn&& fn) {
  for (int v = 0; v < spectrum.height; ++v) {
    for (int u = 0; u < spectrum.width; ++u) {
      if (!is_dc(spectrum, u, v)) fn(u, v, radial_frequency(spectrum, u, v), spectrum.at(u, v));
    }
  }
}

double non_dc_energy(const PowerSpectrum& spectrum) {
  double total = 0.0;
  for_each_non_dc(spectrum, [&](int, int, double, double p) { total += p; });
  return total;
}

}  // namespace

PowerSpectrum power_spectrum(const Image& image, int channel, Window window) {
  if (image.width <= 0 || image.height <= 0) {
    throw UserError("power spectrum: image is empty");
  }
  if (channel < 0 || channel >= image.channels) {
    throw UserError("power spectrum: no channel " + std::to_string(channel) + " in a " +
                    std::to_string(image.channels) + "-channel image");
  }
  const int w = image.width, h = image.height;
  const std::size_t n = image.pixel_count();
  FftwBuffer in = allocate(n), out = allocate(n);
  fftwf_plan plan;
  {
    std::lock_guard lock(fftw_planner_mutex());
    plan = fftwf_plan_dft_2d(h, w, in.get(), out.get(), FFTW_FORWARD, FFTW_ESTIMATE);
  }
  if (plan == nullptr) throw std::runtime_error("power spectrum: FFTW could not make a plan");

  double mean = 0.0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) mean += image.at(x, y, channel);
  }
  mean /= static_cast<double>(n);
  auto hann = [](int i, int size) {
    const double s = std::sin(std::numbers::pi * (i + 0.5) / size);
    return s * s;
  };
  std::vector<double> wx(static_cast<std::size_t>(w), 1.0), wy(static_cast<std::size_t>(h), 1.0);
  double mean_square = 1.0;
  if (window == Window::Hann) {
    double sx = 0, sy = 0;
    for (std::size_t x = 0; x < wx.size(); ++x) {
      wx[x] = hann(static_cast<int>(x), w);
      sx += wx[x] * wx[x];
    }
    for (std::size_t y = 0; y < wy.size(); ++y) {
      wy[y] = hann(static_cast<int>(y), h);
      sy += wy[y] * wy[y];
    }
    mean_square = (sx / w) * (sy / h);
    // The level c that leaves (image - c) * window without a DC term: the window-weighted mean.
    // The plain mean would leave the window's own low-frequency shape in the lowest bins.
    double weighted = 0.0, weight = 0.0;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const double k = wx[static_cast<std::size_t>(x)] * wy[static_cast<std::size_t>(y)];
        weighted += k * image.at(x, y, channel);
        weight += k;
      }
    }
    mean = weighted / weight;
  }
  // Filled after planning: only FFTW_ESTIMATE promises not to touch the arrays while planning,
  // and filling afterwards does not depend on that.
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i =
          static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
      in[i][0] = static_cast<float>((image.at(x, y, channel) - mean) *
                                    wx[static_cast<std::size_t>(x)] *
                                    wy[static_cast<std::size_t>(y)]);
      in[i][1] = 0.0f;
    }
  }
  fftwf_execute(plan);
  {
    std::lock_guard lock(fftw_planner_mutex());
    fftwf_destroy_plan(plan);
  }

  PowerSpectrum spectrum;
  spectrum.width = w;
  spectrum.height = h;
  spectrum.power.resize(n);
  const double norm = 1.0 / (static_cast<double>(n) * static_cast<double>(n) * mean_square);
  for (int v = 0; v < h; ++v) {
    const int fy = ((v - h / 2) % h + h) % h;  // FFT row holding this frequency
    for (int u = 0; u < w; ++u) {
      const int fx = ((u - w / 2) % w + w) % w;
      const fftwf_complex& c = out[static_cast<std::size_t>(fy) * static_cast<std::size_t>(w) +
                                   static_cast<std::size_t>(fx)];
      const double re = c[0], im = c[1];
      spectrum.power[static_cast<std::size_t>(v) * static_cast<std::size_t>(w) +
                     static_cast<std::size_t>(u)] = (re * re + im * im) * norm;
    }
  }
  return spectrum;
}

double radial_bin_frequency(int bin, int bins) {
  return 0.5 * static_cast<double>(bin) / static_cast<double>(bins - 1);
}

std::vector<double> radial_profile(const PowerSpectrum& spectrum, int bins) {
  if (bins < 2) throw UserError("radial profile: needs at least 2 bins");
  std::vector<double> sum(static_cast<std::size_t>(bins), 0.0);
  std::vector<long> count(static_cast<std::size_t>(bins), 0);
  const double step = radial_bin_frequency(1, bins);
  for_each_non_dc(spectrum, [&](int, int, double f, double p) {
    const long ring = std::lround(f / step);
    if (ring >= bins) return;  // beyond 0.5: only part of that ring exists
    sum[static_cast<std::size_t>(ring)] += p;
    ++count[static_cast<std::size_t>(ring)];
  });
  for (std::size_t i = 0; i < sum.size(); ++i) {
    if (count[i] > 0) sum[i] /= static_cast<double>(count[i]);
  }
  return sum;
}

SpectrumStats spectrum_stats(const PowerSpectrum& spectrum) {
  SpectrumStats stats;
  double total = 0.0, first = 0.0, second = 0.0;
  for_each_non_dc(spectrum, [&](int, int, double f, double p) {
    total += p;
    first += p * f;
    second += p * f * f;
  });
  if (!(total > 0.0)) return stats;
  const double mean = first / total;
  stats.bandwidth = std::sqrt(std::max(0.0, second / total - mean * mean));

  const int bins = std::max(2, std::min(spectrum.width, spectrum.height) / 2 + 1);
  const std::vector<double> profile = radial_profile(spectrum, bins);
  std::size_t peak = 0;
  for (std::size_t i = 1; i < profile.size(); ++i) {
    if (profile[i] > profile[peak]) peak = i;
  }
  double offset = 0.0;
  if (peak > 0 && peak + 1 < profile.size()) {
    // Vertex of the parabola through the peak ring and its neighbours.
    const double left = profile[peak - 1], mid = profile[peak], right = profile[peak + 1];
    const double curvature = left - 2.0 * mid + right;
    if (curvature < 0.0) offset = std::clamp(0.5 * (left - right) / curvature, -0.5, 0.5);
  }
  stats.peak_frequency = (static_cast<double>(peak) + offset) * radial_bin_frequency(1, bins);
  return stats;
}

double energy_fraction_above(const PowerSpectrum& spectrum, double cycles_per_pixel) {
  double total = 0.0, above = 0.0;
  for_each_non_dc(spectrum, [&](int, int, double f, double p) {
    total += p;
    if (f > cycles_per_pixel) above += p;
  });
  return total > 0.0 ? above / total : 0.0;
}

std::vector<double> sector_energy(const PowerSpectrum& spectrum, int sectors, double min_freq,
                                  double max_freq) {
  if (sectors < 1) throw UserError("sector energy: needs at least 1 sector");
  std::vector<double> energy(static_cast<std::size_t>(sectors), 0.0);
  const double width = std::numbers::pi / sectors;
  double total = 0.0;
  for_each_non_dc(spectrum, [&](int u, int v, double f, double p) {
    if (f < min_freq || f > max_freq) return;
    // A real image's spectrum is point-symmetric, so angles fold onto [0, pi).
    double angle = std::atan2(spectrum.frequency_y(v), spectrum.frequency_x(u));
    if (angle < 0.0) angle += std::numbers::pi;
    const long sector = std::lround(angle / width) % sectors;
    energy[static_cast<std::size_t>(sector)] += p;
    total += p;
  });
  if (total > kRoundoffFloor * non_dc_energy(spectrum)) {
    for (double& e : energy) e /= total;
  } else {
    std::fill(energy.begin(), energy.end(), 0.0);
  }
  return energy;
}

}  // namespace proctex::image
