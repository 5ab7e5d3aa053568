#pragma once
// Line graphs of 1-D signals (noise profiles, spectra) in the style of lecture figures: white
// background, a framed data area with numeric ticks, a grey zero line, anti-aliased lines, an
// optional title, axis labels and legend. Text uses a built-in 5x7 bitmap font, drawn at an
// integer scale of min(width, height) / 200 (at least 1, at most 4).
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "proctex/image/image.h"

namespace proctex::image {

struct PlotSeries {
  std::vector<float> x, y;                       // same length; a non-finite point breaks the line
  std::array<float, 3> color{0.0f, 0.0f, 0.0f};  // RGB in [0, 1]
  std::string label;                             // listed in the legend when non-empty
};

struct PlotOptions {
  int width = 800, height = 400;  // whole image, in pixels
  // Axis ranges. NaN (the default) fits the data: x exactly, y with 5% headroom each side.
  float x_min = std::numeric_limits<float>::quiet_NaN();
  float x_max = std::numeric_limits<float>::quiet_NaN();
  float y_min = std::numeric_limits<float>::quiet_NaN();
  float y_max = std::numeric_limits<float>::quiet_NaN();
  std::string title, x_label, y_label;
};

// Where the data area lies in the image and which ranges it shows. Pixel coordinates are
// continuous: pixel (i, j) covers [i, i+1) x [j, j+1), so the data area is columns [left, right)
// and rows [top, bottom); x_min maps to `left`, y_max to `top`.
struct PlotLayout {
  int left = 0, top = 0, right = 0, bottom = 0;
  float x_min = 0, x_max = 1, y_min = 0, y_max = 1;

  float pixel_x(float x) const {
    return static_cast<float>(left) +
           (x - x_min) / (x_max - x_min) * static_cast<float>(right - left);
  }
  float pixel_y(float y) const {
    return static_cast<float>(bottom) -
           (y - y_min) / (y_max - y_min) * static_cast<float>(bottom - top);
  }
};

// The layout plot_lines uses for these inputs. Throws proctex::UserError when the image is
// smaller than 64x48 or a range is empty (max <= min).
PlotLayout plot_layout(const std::vector<PlotSeries>& series, const PlotOptions& options);

// An RGB image of options.width x options.height.
Image plot_lines(const std::vector<PlotSeries>& series, const PlotOptions& options);

}  // namespace proctex::image
