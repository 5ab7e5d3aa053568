#include "proctex/image/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "proctex/base/error.h"
#include "proctex/image/detail/bitmap_font.h"

namespace proctex::image {

namespace {

using Rgb = std::array<float, 3>;
constexpr Rgb kInk{0.0f, 0.0f, 0.0f};
constexpr Rgb kZeroLine{0.6f, 0.6f, 0.6f};
constexpr Rgb kLegendBorder{0.5f, 0.5f, 0.5f};
constexpr Rgb kWhite{1.0f, 1.0f, 1.0f};
// A bound on the tick loop, should rounding ever make k += 1 stand still.
constexpr std::size_t kMaxTicks = 100;

struct Ticks {
  std::vector<double> values;
  std::vector<std::string> labels;
  int widest = 0;  // widest label in font pixels
};

// Everything plot_lines derives from the options before drawing.
struct Frame {
  PlotLayout layout;
  Ticks x_ticks, y_ticks;
  int scale = 1;
};

// A "nice" step (1, 2 or 5 times a power of ten) giving about `target` intervals.
double nice_step(double range, int target) {
  const double raw = range / std::max(target, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double normalized = raw / magnitude;
  const double nice = normalized < 1.5   ? 1.0
                      : normalized < 3.0 ? 2.0
                      : normalized < 7.0 ? 5.0
                                         : 10.0;
  return nice * magnitude;
}

Ticks make_ticks(double lo, double hi, int target) {
  Ticks ticks;
  const double step = nice_step(hi - lo, target);
  const double largest = std::max(std::abs(lo), std::abs(hi));
  const bool scientific = largest >= 1e6 || step < 1e-4;
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  for (double k = std::ceil(lo / step - 1e-9);
       k * step <= hi + step * 1e-9 && ticks.values.size() < kMaxTicks; k += 1.0) {
    double value = k * step;
    if (std::abs(value) < step * 1e-9) value = 0.0;  // no "-0.0" labels
    char text[32];
    if (scientific) {
      std::snprintf(text, sizeof text, "%.3g", value);
    } else {
      std::snprintf(text, sizeof text, "%.*f", decimals, value);
    }
    ticks.values.push_back(value);
    ticks.labels.emplace_back(text);
    ticks.widest = std::max(ticks.widest, detail::text_width(ticks.labels.back()));
  }
  return ticks;
}

// Fills the NaN ends of [lo, hi] from the finite data values; y gets headroom so that lines at
// the extremes do not sit on the frame.
void fit_range(float& lo, float& hi, const std::vector<PlotSeries>& series, bool is_y) {
  if (!std::isnan(lo) && !std::isnan(hi)) return;
  float data_lo = INFINITY, data_hi = -INFINITY;
  for (const PlotSeries& s : series) {
    for (const float v : is_y ? s.y : s.x) {
      if (std::isfinite(v)) {
        data_lo = std::min(data_lo, v);
        data_hi = std::max(data_hi, v);
      }
    }
  }
  if (data_lo > data_hi) {
    data_lo = 0.0f;
    data_hi = 1.0f;
  } else if (data_lo == data_hi) {
    data_lo -= 0.5f;
    data_hi += 0.5f;
  } else if (is_y) {
    const float pad = 0.05f * (data_hi - data_lo);
    data_lo -= pad;
    data_hi += pad;
  }
  // A half-given range that the data cannot complete (say y_max below all data) stays empty
  // and is reported by the caller.
  if (std::isnan(lo)) lo = data_lo;
  if (std::isnan(hi)) hi = data_hi;
}

Frame make_frame(const std::vector<PlotSeries>& series, const PlotOptions& options) {
  if (options.width < 64 || options.height < 48) {
    throw UserError("plot: image must be at least 64x48 pixels, got " +
                    std::to_string(options.width) + "x" + std::to_string(options.height));
  }
  Frame frame;
  PlotLayout& layout = frame.layout;
  layout.x_min = options.x_min;
  layout.x_max = options.x_max;
  layout.y_min = options.y_min;
  layout.y_max = options.y_max;
  fit_range(layout.x_min, layout.x_max, series, false);
  fit_range(layout.y_min, layout.y_max, series, true);
  const bool finite =
      std::isfinite(layout.x_max - layout.x_min) && std::isfinite(layout.y_max - layout.y_min);
  if (!finite || !(layout.x_max > layout.x_min) || !(layout.y_max > layout.y_min)) {
    throw UserError("plot: axis ranges must be finite with each max greater than its min");
  }

  const int s = std::clamp(std::min(options.width, options.height) / 200, 1, 4);
  frame.scale = s;
  const int pad = 4 * s, tick = 4 * s, line = detail::kGlyphHeight * s;
  // Vertical margins do not depend on the tick labels, so the y ticks can be chosen first; their
  // label width then fixes the left margin and so the room left for the x ticks.
  layout.top = options.title.empty() ? 2 * pad : line + 2 * pad;
  layout.bottom =
      options.height - (tick + pad + line + pad + (options.x_label.empty() ? 0 : line + pad));
  frame.y_ticks =
      make_ticks(layout.y_min, layout.y_max, std::max(2, (layout.bottom - layout.top) / (30 * s)));
  layout.left =
      pad + (options.y_label.empty() ? 0 : line + pad) + frame.y_ticks.widest * s + pad + tick;
  // Leave room for half of a tick label centred on x_max.
  const int right_margin = std::max(2 * pad, 3 * detail::kGlyphAdvance * s);
  layout.right = options.width - right_margin;
  frame.x_ticks =
      make_ticks(layout.x_min, layout.x_max, std::max(2, (layout.right - layout.left) / (70 * s)));
  if (layout.right - layout.left < 8 || layout.bottom - layout.top < 8) {
    throw UserError("plot: image too small for its labels");
  }
  return frame;
}

class Canvas {
 public:
  explicit Canvas(Image& image) : image_(image) {}

  void blend(int x, int y, const Rgb& color, float alpha) {
    if (x < 0 || y < 0 || x >= image_.width || y >= image_.height || alpha <= 0.0f) return;
    for (int c = 0; c < 3; ++c) {
      float& v = image_.at(x, y, c);
      v += (color[static_cast<std::size_t>(c)] - v) * std::min(alpha, 1.0f);
    }
  }
  void fill(int x0, int y0, int x1, int y1, const Rgb& color) {  // [x0, x1) x [y0, y1)
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) blend(x, y, color, 1.0f);
    }
  }
  // Top-left corner at (x, y). Rotated text reads bottom to top (a y-axis label) and fills a
  // box kGlyphHeight * s wide and text_width * s tall.
  void text(std::string_view text, int x, int y, int s, const Rgb& color, bool rotated = false) {
    const int length = detail::text_width(text) * s;
    for (std::size_t i = 0; i < text.size(); ++i) {
      const detail::Glyph& rows = detail::glyph(text[i]);
      for (int gy = 0; gy < detail::kGlyphHeight; ++gy) {
        for (int gx = 0; gx < detail::kGlyphWidth; ++gx) {
          if (!(rows[static_cast<std::size_t>(gy)] & (0x10 >> gx))) continue;
          const int along = (static_cast<int>(i) * detail::kGlyphAdvance + gx) * s;
          const int across = gy * s;
          for (int dy = 0; dy < s; ++dy) {
            for (int dx = 0; dx < s; ++dx) {
              if (rotated) {
                blend(x + across + dy, y + length - 1 - (along + dx), color, 1.0f);
              } else {
                blend(x + along + dx, y + across + dy, color, 1.0f);
              }
            }
          }
        }
      }
    }
  }

 private:
  Image& image_;
};

struct Point {
  double x, y;
};

// Liang-Barsky clipping of segment a-b to [x0, x1] x [y0, y1]; false when nothing is left. Keeps
// far-off data (say y = 1e30) from producing huge loops or overflowing pixel coordinates.
bool clip_segment(Point& a, Point& b, double x0, double y0, double x1, double y1) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - x0, x1 - a.x, a.y - y0, y1 - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
    } else {
      const double t = q[i] / p[i];
      if (p[i] < 0.0) {
        t0 = std::max(t0, t);
      } else {
        t1 = std::min(t1, t);
      }
    }
  }
  if (t0 > t1) return false;
  const Point start{a.x + t0 * dx, a.y + t0 * dy};
  b = {a.x + t1 * dx, a.y + t1 * dy};
  a = start;
  return true;
}

// Anti-aliasing by distance: a pixel's coverage is how far its centre lies inside a stroke of
// half-width `half_width`, softened over one pixel. Taking the maximum over a series' segments
// (instead of blending each) keeps joints from darkening where segments overlap.
void stroke_series(const PlotSeries& series, const PlotLayout& layout, float half_width,
                   const Rgb& color, Canvas& canvas) {
  const int w = layout.right - layout.left, h = layout.bottom - layout.top;
  std::vector<float> coverage(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0.0f);
  const double reach = half_width + 1.0;
  const std::size_t n = std::min(series.x.size(), series.y.size());
  auto finite = [&](std::size_t i) {
    return std::isfinite(series.x[i]) && std::isfinite(series.y[i]);
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (!finite(i)) continue;
    // A point whose neighbours are missing is drawn as a dot (a zero-length segment).
    const std::size_t j = i + 1 < n && finite(i + 1) ? i + 1 : i;
    if (j == i && i > 0 && finite(i - 1)) continue;
    Point a{layout.pixel_x(series.x[i]), layout.pixel_y(series.y[i])};
    Point b{layout.pixel_x(series.x[j]), layout.pixel_y(series.y[j])};
    if (!clip_segment(a, b, layout.left - reach, layout.top - reach, layout.right + reach,
                      layout.bottom + reach)) {
      continue;
    }
    const int px0 = std::max(layout.left, static_cast<int>(std::floor(std::min(a.x, b.x) - reach)));
    const int px1 = std::min(layout.right, static_cast<int>(std::ceil(std::max(a.x, b.x) + reach)));
    const int py0 = std::max(layout.top, static_cast<int>(std::floor(std::min(a.y, b.y) - reach)));
    const int py1 =
        std::min(layout.bottom, static_cast<int>(std::ceil(std::max(a.y, b.y) + reach)));
    const double dx = b.x - a.x, dy = b.y - a.y, length2 = dx * dx + dy * dy;
    for (int py = py0; py < py1; ++py) {
      for (int px = px0; px < px1; ++px) {
        const double cx = px + 0.5 - a.x, cy = py + 0.5 - a.y;
        const double t = length2 > 0.0 ? std::clamp((cx * dx + cy * dy) / length2, 0.0, 1.0) : 0.0;
        const double distance = std::hypot(cx - t * dx, cy - t * dy);
        const auto cover = static_cast<float>(std::clamp(half_width + 0.5 - distance, 0.0, 1.0));
        float& slot =
            coverage[static_cast<std::size_t>(py - layout.top) * static_cast<std::size_t>(w) +
                     static_cast<std::size_t>(px - layout.left)];
        slot = std::max(slot, cover);
      }
    }
  }
  for (int py = 0; py < h; ++py) {
    for (int px = 0; px < w; ++px) {
      canvas.blend(layout.left + px, layout.top + py, color,
                   coverage[static_cast<std::size_t>(py) * static_cast<std::size_t>(w) +
                            static_cast<std::size_t>(px)]);
    }
  }
}

void draw_axes(const Frame& frame, const PlotOptions& options, Canvas& canvas) {
  const PlotLayout& l = frame.layout;
  const int s = frame.scale, tick = 4 * s, pad = 4 * s, line = detail::kGlyphHeight * s;
  // The frame sits on the pixels just outside the data area.
  canvas.fill(l.left - 1, l.top - 1, l.right + 1, l.top, kInk);
  canvas.fill(l.left - 1, l.bottom, l.right + 1, l.bottom + 1, kInk);
  canvas.fill(l.left - 1, l.top, l.left, l.bottom, kInk);
  canvas.fill(l.right, l.top, l.right + 1, l.bottom, kInk);
  for (std::size_t i = 0; i < frame.x_ticks.values.size(); ++i) {
    const int x =
        static_cast<int>(std::floor(l.pixel_x(static_cast<float>(frame.x_ticks.values[i]))));
    const int x_px = std::min(x, l.right);
    canvas.fill(x_px, l.bottom + 1, x_px + 1, l.bottom + 1 + tick, kInk);
    const std::string& label = frame.x_ticks.labels[i];
    canvas.text(label, x_px - detail::text_width(label) * s / 2, l.bottom + 1 + tick + pad, s,
                kInk);
  }
  for (std::size_t i = 0; i < frame.y_ticks.values.size(); ++i) {
    const int y =
        static_cast<int>(std::floor(l.pixel_y(static_cast<float>(frame.y_ticks.values[i]))));
    const int y_px = std::min(y, l.bottom - 1);
    canvas.fill(l.left - 1 - tick, y_px, l.left - 1, y_px + 1, kInk);
    const std::string& label = frame.y_ticks.labels[i];
    canvas.text(label, l.left - 1 - tick - pad - detail::text_width(label) * s, y_px - line / 2, s,
                kInk);
  }
  const int centre_x = (l.left + l.right) / 2;
  if (!options.title.empty()) {
    canvas.text(options.title, centre_x - detail::text_width(options.title) * s / 2, pad, s, kInk);
  }
  if (!options.x_label.empty()) {
    canvas.text(options.x_label, centre_x - detail::text_width(options.x_label) * s / 2,
                options.height - pad - line, s, kInk);
  }
  if (!options.y_label.empty()) {
    const int length = detail::text_width(options.y_label) * s;
    canvas.text(options.y_label, pad, (l.top + l.bottom) / 2 - length / 2, s, kInk, true);
  }
}

void draw_legend(const std::vector<PlotSeries>& series, const Frame& frame, Canvas& canvas) {
  const int s = frame.scale, pad = 4 * s, line = detail::kGlyphHeight * s, sample = 16 * s;
  int widest = 0, rows = 0;
  for (const PlotSeries& item : series) {
    if (item.label.empty()) continue;
    widest = std::max(widest, detail::text_width(item.label) * s);
    ++rows;
  }
  if (rows == 0) return;
  const PlotLayout& l = frame.layout;
  const int box_w = pad + sample + pad + widest + pad, box_h = pad + rows * (line + pad);
  const int x0 = l.right - pad - box_w, y0 = l.top + pad;
  canvas.fill(x0, y0, x0 + box_w, y0 + box_h, kLegendBorder);
  canvas.fill(x0 + 1, y0 + 1, x0 + box_w - 1, y0 + box_h - 1, kWhite);
  int y = y0 + pad;
  for (const PlotSeries& item : series) {
    if (item.label.empty()) continue;
    const int thickness = std::max(1, (3 * s) / 2);
    canvas.fill(x0 + pad, y + line / 2 - thickness / 2, x0 + pad + sample,
                y + line / 2 - thickness / 2 + thickness, item.color);
    canvas.text(item.label, x0 + pad + sample + pad, y, s, kInk);
    y += line + pad;
  }
}

}  // namespace

PlotLayout plot_layout(const std::vector<PlotSeries>& series, const PlotOptions& options) {
  return make_frame(series, options).layout;
}

Image plot_lines(const std::vector<PlotSeries>& series, const PlotOptions& options) {
  const Frame frame = make_frame(series, options);
  const PlotLayout& l = frame.layout;
  Image image(options.width, options.height, 3, 1.0f);
  Canvas canvas(image);
  if (l.y_min < 0.0f && l.y_max > 0.0f) {
    const int zero = std::min(static_cast<int>(std::floor(l.pixel_y(0.0f))), l.bottom - 1);
    canvas.fill(l.left, zero, l.right, zero + 1, kZeroLine);
  }
  const float half_width = 0.75f * static_cast<float>(frame.scale);
  for (const PlotSeries& item : series) stroke_series(item, l, half_width, item.color, canvas);
  draw_axes(frame, options, canvas);
  draw_legend(series, frame, canvas);
  return image;
}

}  // namespace proctex::image
