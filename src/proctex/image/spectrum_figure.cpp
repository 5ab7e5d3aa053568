// The picture behind `proctex spectrum`: log power spectrum beside its radial profile.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "proctex/image/plot.h"
#include "proctex/image/spectrum.h"

namespace proctex::image {

namespace {

constexpr int kMinFigureHeight = 256;
constexpr int kMaxPanelWidth = 2048;
constexpr double kDecadesShown = 10.0;

// log10 power mapped to grey: the maximum is white and the 1st percentile of the non-zero bins
// black (but at most kDecadesShown below the maximum). A percentile rather than the minimum,
// because a few near-empty bins would otherwise squeeze the rest into a flat light grey.
std::vector<float> log_power_grey(const PowerSpectrum& spectrum) {
  std::vector<double> logs;
  logs.reserve(spectrum.power.size());
  for (const double p : spectrum.power) {
    if (p > 0.0) logs.push_back(std::log10(p));
  }
  std::vector<float> grey(spectrum.power.size(), 0.0f);
  if (logs.empty()) return grey;  // constant image
  const double hi = *std::max_element(logs.begin(), logs.end());
  const auto percentile = logs.begin() + static_cast<std::ptrdiff_t>(logs.size() / 100);
  std::nth_element(logs.begin(), percentile, logs.end());
  const double lo = std::max(*percentile, hi - kDecadesShown);
  if (!(hi > lo)) return grey;
  for (std::size_t i = 0; i < grey.size(); ++i) {
    const double p = spectrum.power[i];
    if (p > 0.0) {
      grey[i] = static_cast<float>(std::clamp((std::log10(p) - lo) / (hi - lo), 0.0, 1.0));
    }
  }
  return grey;
}

PlotSeries radial_series(const PowerSpectrum& spectrum) {
  const int bins = std::max(2, std::min(spectrum.width, spectrum.height) / 2 + 1);
  const std::vector<double> profile = radial_profile(spectrum, bins);
  PlotSeries series;
  series.color = {0.1f, 0.2f, 0.7f};
  for (int i = 0; i < bins; ++i) {
    const double p = profile[static_cast<std::size_t>(i)];
    series.x.push_back(static_cast<float>(radial_bin_frequency(i, bins)));
    // Empty or zero rings have no logarithm; NaN leaves a gap in the line.
    series.y.push_back(p > 0.0 ? static_cast<float>(std::log10(p))
                               : std::numeric_limits<float>::quiet_NaN());
  }
  return series;
}

}  // namespace

Image spectrum_figure(const PowerSpectrum& spectrum) {
  const int w = spectrum.width, h = spectrum.height;
  int scale = h < kMinFigureHeight ? (kMinFigureHeight + h - 1) / h : 1;
  scale = std::max(1, std::min(scale, kMaxPanelWidth / std::max(w, 1)));
  const int panel_w = w * scale, panel_h = h * scale;
  const int height = std::max(panel_h, kMinFigureHeight);
  const int plot_w = 3 * height / 2;

  Image figure(panel_w + plot_w, height, 3, 1.0f);
  const std::vector<float> grey = log_power_grey(spectrum);
  const int top = (height - panel_h) / 2;  // centred when a very wide image keeps it short
  for (int y = 0; y < panel_h; ++y) {
    for (int x = 0; x < panel_w; ++x) {
      const float g = grey[static_cast<std::size_t>(y / scale) * static_cast<std::size_t>(w) +
                           static_cast<std::size_t>(x / scale)];
      for (int c = 0; c < 3; ++c) figure.at(x, top + y, c) = g;
    }
  }

  PlotOptions options;
  options.width = plot_w;
  options.height = height;
  options.x_min = 0.0f;
  options.x_max = 0.5f;
  options.title = "radial power spectrum";
  options.x_label = "frequency (cycles/pixel)";
  options.y_label = "log10 power";
  const Image plot = plot_lines({radial_series(spectrum)}, options);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < plot_w; ++x) {
      for (int c = 0; c < 3; ++c) figure.at(panel_w + x, y, c) = plot.at(x, y, c);
    }
  }
  return figure;
}

Image spectrum_figure(const Image& image) { return spectrum_figure(power_spectrum(image, 0)); }

}  // namespace proctex::image
