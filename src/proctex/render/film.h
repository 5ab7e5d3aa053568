#pragma once
// Reconstruction filters and the film samples are splatted onto. Each tile splats into its own
// buffer (the tile plus a margin of the filter's radius); tiles are then added to the film in a
// fixed order, so the image does not depend on which thread rendered which tile.
#include <optional>
#include <string>
#include <vector>

#include "proctex/base/page_buffer.h"
#include "proctex/image/image.h"
#include "proctex/render/scene.h"

namespace proctex::render {

// Filter weight at offset (dx, dy) pixels from a pixel centre, and the radius beyond which it is
// 0. Box: radius 0.5. Gaussian: radius 1.5, alpha 2, minus its value at the radius. Mitchell-
// Netravali (B = C = 1/3): radius 2, separable.
struct Filter {
  explicit Filter(Settings::Filter kind);
  float radius() const { return radius_; }
  float weight(float dx, float dy) const { return weight_1d(dx) * weight_1d(dy); }
  // Every filter here is separable: weight(dx, dy) = weight_1d(dx) weight_1d(dy).
  float weight_1d(float d) const;

 private:
  Settings::Filter kind_;
  float radius_;
};

// Channels per sample: colour (3), then the AOVs normal (3), depth (1), albedo (3). A film keeps
// the first 3 only, or all of them when the AOVs are asked for.
inline constexpr int kFilmChannels = 10;
inline constexpr int kColorChannels = 3;

struct Sample {
  float x, y;               // film position in pixels
  bool on_film;             // false for rays that only complete a 2x2 quad at the image edge
  float value[kFilmChannels];
};

class TileFilm {
 public:
  TileFilm(int x0, int y0, int x1, int y1, const Filter& filter, int channels);
  // Covers another tile, zeroed, keeping the storage (a fresh buffer per tile costs page faults).
  void reset(int x0, int y0, int x1, int y1);
  void add(const Sample& s);
  // add() for each sample on the film, with the box filter's common case in one tight loop.
  void add_all(const std::vector<Sample>& samples);
  int x0() const { return x0_; }
  int y0() const { return y0_; }
  int width() const { return w_; }
  int height() const { return h_; }
  const std::vector<float>& sums() const { return sums_; }      // channels() per pixel
  int channels() const { return channels_; }
  const std::vector<float>& weights() const { return weights_; }

 private:
  const Filter& filter_;
  int channels_;
  int x0_, y0_, w_, h_;  // covered pixels, margin included
  std::vector<float> sums_, weights_;
};

// The images a film resolves into: colour, and with the AOVs normal, depth and albedo.
struct FilmImages {
  image::Image color, normal, depth, albedo;
  // Images of the film's size, zero-filled; the AOVs only when `aovs`.
  static FilmImages allocate(int width, int height, bool aovs);
};

class Film {
 public:
  Film(int width, int height, int channels);
  void merge(const TileFilm& tile);
  // Divides the sums of pixels [x0, x1) x [y0, y1) by their filter weights into `out`, made by
  // FilmImages::allocate for this film (with the AOVs when the film keeps them).
  void resolve(int x0, int y0, int x1, int y1, FilmImages& out) const;

 private:
  int width_, height_, channels_;
  // In fresh pages (see page_buffer.h): a film is written once and is tens of megabytes.
  PageBuffer<float> sums_, weights_;
};

// Linear RGB to sRGB-encoded values (IEC 61966-2-1), for 8-bit output.
image::Image to_srgb(const image::Image& linear);

// Linear RGB to the picture Settings asks for: exposure, tone map (scene.h), then sRGB.
image::Image to_display(const image::Image& linear, const Settings& settings);

// How to_display makes the picture, as text kept with parts of an image (image::ImagePart's
// display): "render exposure=E tone_map=clamp|reinhard", E printed so that it reads back exactly.
std::string display_note(const Settings& settings);
// The settings a display_note names (exposure and tone map; the rest default); nothing for
// other text.
std::optional<Settings> display_settings(const std::string& note);

}  // namespace proctex::render
