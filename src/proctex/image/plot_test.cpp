#include "proctex/image/plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "proctex/base/error.h"
#include "proctex/image/detail/bitmap_font.h"

namespace proctex::image {
namespace {

PlotOptions unit_options() {
  PlotOptions options;
  options.x_min = 0.0f;
  options.x_max = 1.0f;
  options.y_min = 0.0f;
  options.y_max = 1.0f;
  return options;
}

PlotSeries line(float x0, float y0, float x1, float y1) {
  PlotSeries series;
  series.x = {x0, x1};
  series.y = {y0, y1};
  return series;
}

float grey(const Image& image, int x, int y) {
  return (image.at(x, y, 0) + image.at(x, y, 1) + image.at(x, y, 2)) / 3.0f;
}

bool any_dark(const Image& image, int x0, int y0, int x1, int y1) {
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      if (grey(image, x, y) < 0.5f) return true;
    }
  }
  return false;
}

TEST(PlotLines, HasRequestedSizeAndWhiteBackground) {
  PlotOptions options = unit_options();
  options.width = 320;
  options.height = 200;
  const Image image = plot_lines({}, options);
  EXPECT_EQ(image.width, 320);
  EXPECT_EQ(image.height, 200);
  EXPECT_EQ(image.channels, 3);
  EXPECT_EQ(grey(image, 319, 0), 1.0f);
  EXPECT_EQ(grey(image, 319, 199), 1.0f);
}

TEST(PlotLines, HorizontalLineDarkensExpectedRow) {
  const PlotOptions options = unit_options();
  const Image image = plot_lines({line(0.0f, 0.5f, 1.0f, 0.5f)}, options);
  const PlotLayout layout = plot_layout({}, options);
  const int row = static_cast<int>(std::floor(layout.pixel_y(0.5f)));
  const int column = (layout.left + layout.right) / 2;
  EXPECT_LT(grey(image, column, row), 0.3f);
  EXPECT_EQ(grey(image, column, row - 4), 1.0f);
  EXPECT_EQ(grey(image, column, row + 4), 1.0f);
}

TEST(PlotLines, DrawsFrameTicksAndTickLabels) {
  const PlotOptions options = unit_options();
  const Image image = plot_lines({}, options);
  const PlotLayout l = plot_layout({}, options);
  for (int y = l.top; y < l.bottom; y += 7) EXPECT_LT(grey(image, l.left - 1, y), 0.1f);
  for (int x = l.left; x < l.right; x += 7) EXPECT_LT(grey(image, x, l.bottom), 0.1f);
  EXPECT_TRUE(any_dark(image, 0, l.top, l.left - 2, l.bottom)) << "y tick labels";
  EXPECT_TRUE(any_dark(image, l.left, l.bottom + 2, l.right, image.height)) << "x tick labels";
  // The data area itself stays empty without series (y range [0, 1] has no zero line inside).
  EXPECT_FALSE(any_dark(image, l.left, l.top, l.right, l.bottom));
}

TEST(PlotLines, DrawsZeroLineWhenRangeSpansZero) {
  PlotOptions options = unit_options();
  options.y_min = -1.0f;
  const Image image = plot_lines({}, options);
  const PlotLayout l = plot_layout({}, options);
  const int row = static_cast<int>(std::floor(l.pixel_y(0.0f)));
  EXPECT_NEAR(grey(image, (l.left + l.right) / 2, row), 0.6f, 1e-6f);
}

TEST(PlotLines, SlopedLineIsAntiAliasedAndClipped) {
  const PlotOptions options = unit_options();
  const PlotSeries far_off = line(0.5f, 0.5f, 0.6f, 1e30f);  // must not hang or overflow
  const Image image = plot_lines({line(0.0f, 0.0f, 1.0f, 0.3f), far_off}, options);
  const PlotLayout l = plot_layout({}, options);
  int partial = 0;
  for (int y = l.top; y < l.bottom; ++y) {
    for (int x = l.left; x < l.right; ++x) {
      const float g = grey(image, x, y);
      if (g > 0.1f && g < 0.9f) ++partial;
    }
  }
  EXPECT_GT(partial, 100);
  // Nothing is drawn above the frame, though the second line heads far upward.
  EXPECT_FALSE(any_dark(image, l.left, 0, l.right, l.top - 1));
}

TEST(PlotLines, FitsRangesToDataWhenNotGiven) {
  PlotSeries series = line(2.0f, -3.0f, 4.0f, 5.0f);
  const PlotLayout l = plot_layout({series}, PlotOptions{});
  EXPECT_EQ(l.x_min, 2.0f);
  EXPECT_EQ(l.x_max, 4.0f);
  EXPECT_LT(l.y_min, -3.0f);
  EXPECT_GT(l.y_max, 5.0f);
}

TEST(PlotLines, DrawsTitleAxisLabelsAndLegend) {
  PlotOptions options = unit_options();
  PlotSeries series = line(0.0f, 0.2f, 1.0f, 0.2f);
  series.color = {1.0f, 0.0f, 0.0f};
  series.label = "value noise";
  const Image bare = plot_lines({line(0.0f, 0.2f, 1.0f, 0.2f)}, options);
  options.title = "Noise";
  options.x_label = "position x";
  options.y_label = "noise(x)";
  const Image labelled = plot_lines({series}, options);
  const PlotLayout l = plot_layout({series}, options);
  // Above the data area (the top y tick label reaches a little into that margin, left of it).
  const PlotLayout bare_layout = plot_layout({}, unit_options());
  EXPECT_FALSE(any_dark(bare, bare_layout.left, 0, bare.width, bare_layout.top - 2));
  EXPECT_TRUE(any_dark(labelled, l.left, 0, labelled.width, l.top - 2)) << "title";
  EXPECT_TRUE(any_dark(labelled, 0, l.top, 12, l.bottom)) << "rotated y label";
  // The legend's red sample sits in the upper right of the data area, far from the line.
  bool red = false;
  for (int y = l.top; y < (l.top + l.bottom) / 2; ++y) {
    for (int x = (l.left + l.right) / 2; x < l.right; ++x) {
      red = red || (labelled.at(x, y, 0) > 0.9f && labelled.at(x, y, 1) < 0.1f);
    }
  }
  EXPECT_TRUE(red);
}

TEST(PlotLines, RejectsTinyImagesAndEmptyRanges) {
  PlotOptions options = unit_options();
  options.width = 20;
  EXPECT_THROW(plot_lines({}, options), UserError);
  options = unit_options();
  options.x_max = options.x_min;
  EXPECT_THROW(plot_lines({}, options), UserError);
}

TEST(BitmapFont, EveryCharacterPlotsNeedHasItsOwnGlyph) {
  const std::string characters =
      "0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ-+=.,:()[]/_%^*'<>!|";
  std::set<detail::Glyph> seen;
  for (const char c : characters) {
    EXPECT_NE(detail::glyph(c), detail::glyph('?')) << c;
    EXPECT_TRUE(seen.insert(detail::glyph(c)).second) << "duplicate glyph for " << c;
  }
  EXPECT_EQ(detail::glyph('~'), detail::glyph('?'));
  EXPECT_EQ(detail::text_width("ab"), 11);
}

}  // namespace
}  // namespace proctex::image
