#include "proctex/render/film.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "proctex/base/srgb.h"

namespace proctex::render {
namespace {

float gaussian(float d, float radius) {
  constexpr float kAlpha = 2.0f;
  return std::max(0.0f, std::exp(-kAlpha * d * d) - std::exp(-kAlpha * radius * radius));
}

// Mitchell and Netravali (1988), B = C = 1/3, on |x| in [0, 2].
float mitchell(float x) {
  constexpr float b = 1.0f / 3.0f, c = 1.0f / 3.0f;
  x = std::abs(x);
  if (x < 1.0f)
    return ((12 - 9 * b - 6 * c) * x * x * x + (-18 + 12 * b + 6 * c) * x * x + (6 - 2 * b)) / 6.0f;
  if (x < 2.0f)
    return ((-b - 6 * c) * x * x * x + (6 * b + 30 * c) * x * x + (-12 * b - 48 * c) * x +
            (8 * b + 24 * c)) / 6.0f;
  return 0.0f;
}

}  // namespace

Filter::Filter(Settings::Filter kind) : kind_(kind) {
  radius_ = kind == Settings::Filter::Box ? 0.5f : kind == Settings::Filter::Gaussian ? 1.5f : 2.0f;
}

float Filter::weight_1d(float d) const {
  switch (kind_) {
    case Settings::Filter::Box:
      return std::abs(d) <= 0.5f ? 1.0f : 0.0f;
    case Settings::Filter::Gaussian:
      return gaussian(d, radius_);
    case Settings::Filter::Mitchell:
      return mitchell(d);
  }
  return 0.0f;
}

TileFilm::TileFilm(int x0, int y0, int x1, int y1, const Filter& filter, int channels)
    : filter_(filter), channels_(channels) {
  reset(x0, y0, x1, y1);
}

void TileFilm::reset(int x0, int y0, int x1, int y1) {
  const int margin = static_cast<int>(std::ceil(filter_.radius()));
  x0_ = x0 - margin;
  y0_ = y0 - margin;
  w_ = x1 - x0 + 2 * margin;
  h_ = y1 - y0 + 2 * margin;
  sums_.assign(static_cast<std::size_t>(w_) * h_ * static_cast<std::size_t>(channels_), 0.0f);
  weights_.assign(static_cast<std::size_t>(w_) * h_, 0.0f);
}

void TileFilm::add(const Sample& s) {
  if (filter_.radius() <= 0.5f) {  // box: the sample's own pixel only
    const int px = static_cast<int>(std::floor(s.x)), py = static_cast<int>(std::floor(s.y));
    if (px < x0_ || py < y0_ || px >= x0_ + w_ || py >= y0_ + h_) return;
    const std::size_t i = static_cast<std::size_t>(py - y0_) * w_ + static_cast<std::size_t>(px - x0_);
    weights_[i] += 1.0f;
    for (int c = 0; c < channels_; ++c) sums_[i * channels_ + c] += s.value[c];
    return;
  }
  const float r = filter_.radius();
  const int px0 = static_cast<int>(std::ceil(s.x - 0.5f - r)), px1 = static_cast<int>(std::floor(s.x - 0.5f + r));
  const int py0 = static_cast<int>(std::ceil(s.y - 0.5f - r)), py1 = static_cast<int>(std::floor(s.y - 0.5f + r));
  // Separable: the weights along each axis once, then their products.
  constexpr int kMaxTaps = 6;
  const int xa = std::max(px0, x0_), xb = std::min({px1, x0_ + w_ - 1, xa + kMaxTaps - 1});
  const int ya = std::max(py0, y0_), yb = std::min({py1, y0_ + h_ - 1, ya + kMaxTaps - 1});
  float wx[kMaxTaps], wy[kMaxTaps];
  for (int px = xa; px <= xb; ++px) wx[px - xa] = filter_.weight_1d(static_cast<float>(px) + 0.5f - s.x);
  for (int py = ya; py <= yb; ++py) wy[py - ya] = filter_.weight_1d(static_cast<float>(py) + 0.5f - s.y);
  for (int py = ya; py <= yb; ++py) {
    for (int px = xa; px <= xb; ++px) {
      const float w = wx[px - xa] * wy[py - ya];
      if (w == 0.0f) continue;
      const std::size_t i = static_cast<std::size_t>(py - y0_) * w_ + static_cast<std::size_t>(px - x0_);
      weights_[i] += w;
      for (int c = 0; c < channels_; ++c) sums_[i * channels_ + c] += w * s.value[c];
    }
  }
}

void TileFilm::add_all(const std::vector<Sample>& samples) {
  if (filter_.radius() > 0.5f || channels_ != kColorChannels) {
    for (const Sample& s : samples)
      if (s.on_film) add(s);
    return;
  }
  // Box filter, colour only: each sample lands in its own pixel (film positions are >= 0, so
  // truncation is floor).
  for (const Sample& s : samples) {
    if (!s.on_film) continue;
    const int px = static_cast<int>(s.x) - x0_, py = static_cast<int>(s.y) - y0_;
    if (px < 0 || py < 0 || px >= w_ || py >= h_) continue;
    const std::size_t i = static_cast<std::size_t>(py) * static_cast<std::size_t>(w_) +
                          static_cast<std::size_t>(px);
    weights_[i] += 1.0f;
    float* sum = sums_.data() + i * kColorChannels;
    sum[0] += s.value[0];
    sum[1] += s.value[1];
    sum[2] += s.value[2];
  }
}

void Film::merge(const TileFilm& tile) {
  for (int ty = 0; ty < tile.height(); ++ty) {
    const int y = tile.y0() + ty;
    if (y < 0 || y >= height_) continue;
    for (int tx = 0; tx < tile.width(); ++tx) {
      const int x = tile.x0() + tx;
      if (x < 0 || x >= width_) continue;
      const std::size_t from = static_cast<std::size_t>(ty) * tile.width() + tx;
      const std::size_t to = static_cast<std::size_t>(y) * width_ + x;
      weights_[to] += tile.weights()[from];
      for (int c = 0; c < channels_; ++c)
        sums_[to * channels_ + c] += tile.sums()[from * channels_ + c];
    }
  }
}

FilmImages FilmImages::allocate(int width, int height, bool aovs) {
  FilmImages out;
  out.color = image::Image(width, height, 3);
  if (aovs) {
    out.normal = image::Image(width, height, 3);
    out.depth = image::Image(width, height, 1);
    out.albedo = image::Image(width, height, 3);
  }
  return out;
}

Film::Film(int width, int height, int channels)
    : width_(width), height_(height), channels_(channels),
      sums_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
            static_cast<std::size_t>(channels)),
      weights_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {}

void Film::resolve(int x0, int y0, int x1, int y1, FilmImages& out) const {
  struct Target {
    image::Image* image;
    int first;
  };
  const Target targets[] = {{&out.color, 0}, {&out.normal, 3}, {&out.depth, 6}, {&out.albedo, 7}};
  for (const Target& t : targets) {
    if (t.image->pixels.empty() || t.first + t.image->channels > channels_) continue;
    const int count = t.image->channels;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                              static_cast<std::size_t>(x);
        const float w = weights_[i];
        const float* sum = sums_.data() + i * static_cast<std::size_t>(channels_) +
                           static_cast<std::size_t>(t.first);
        float* pixel = t.image->pixels.data() + i * static_cast<std::size_t>(count);
        for (int c = 0; c < count; ++c) pixel[c] = w > 0.0f ? sum[c] / w : 0.0f;
      }
    }
  }
}

image::Image to_display(const image::Image& linear, const Settings& settings) {
  image::Image out = linear;  // the one copy: everything else is done in place
  const float gain = std::exp2(settings.exposure);
  const bool reinhard = settings.tone_map == Settings::ToneMap::Reinhard && out.channels >= 3;
  const auto channels = static_cast<std::size_t>(out.channels);
  for (std::size_t i = 0; i < out.pixel_count(); ++i) {
    float* p = out.pixels.data() + i * channels;
    for (std::size_t c = 0; c < channels; ++c) p[c] *= gain;
    if (reinhard) {
      // Rec. 709 luminance; the colour is scaled as its luminance is, so the hue stays.
      const float luminance = 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
      if (luminance > 0.0f)
        for (std::size_t c = 0; c < 3; ++c) p[c] /= 1.0f + luminance;
    }
    for (std::size_t c = 0; c < channels; ++c) p[c] = encode_srgb(p[c]);
  }
  return out;
}

image::Image to_srgb(const image::Image& linear) { return to_display(linear, Settings{}); }

std::string display_note(const Settings& settings) {
  char text[96];
  std::snprintf(text, sizeof text, "render exposure=%.9g tone_map=%s", static_cast<double>(settings.exposure),
                settings.tone_map == Settings::ToneMap::Reinhard ? "reinhard" : "clamp");
  return text;
}

std::optional<Settings> display_settings(const std::string& note) {
  float exposure = 0.0f;
  char tone_map[16] = {};
  int used = 0;
  if (std::sscanf(note.c_str(), "render exposure=%f tone_map=%15s%n", &exposure, tone_map, &used) != 2 ||
      used != static_cast<int>(note.size()) || !std::isfinite(exposure))
    return std::nullopt;
  Settings settings;
  settings.exposure = exposure;
  if (std::string(tone_map) == "reinhard") settings.tone_map = Settings::ToneMap::Reinhard;
  else if (std::string(tone_map) != "clamp") return std::nullopt;
  return settings;
}

}  // namespace proctex::render
