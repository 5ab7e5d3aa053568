#include "proctex/vm/texture_image.h"

#include <algorithm>
#include <cmath>

namespace proctex::vm {

namespace {

// A texel index wrapped into [0, size).
int wrap_index(int i, int size, TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::Clamp: return std::clamp(i, 0, size - 1);
    case TextureWrap::Mirror: {
      const int period = 2 * size;
      int m = i % period;
      if (m < 0) m += period;
      return m < size ? m : period - 1 - m;
    }
    case TextureWrap::Repeat: break;
  }
  const int m = i % size;
  return m < 0 ? m + size : m;
}

const float* texel(const TextureLevel& level, int x, int y) {
  return &level.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(level.width) + static_cast<std::size_t>(x)) * 4];
}

// The texels of one level, held or tiled. The pointer read() returns is good until the next
// read(): a look-up's texels mostly share a tile, which is then fetched once.
class LevelTexels {
 public:
  LevelTexels(const TextureImage& texture, int level)
      : level_(texture.levels[static_cast<std::size_t>(level)]), tiles_(texture.tiles.get()), index_(level) {}
  const TextureLevel& level() const { return level_; }

  const float* read(int x, int y) {
    if (!tiles_ || !level_.rgba.empty()) return texel(level_, x, y);
    const int row = level_.height - 1 - y;  // GL's rows go up, the tiles' down
    const int tw = tiles_->tile_width(), th = tiles_->tile_height();
    const int tx = x / tw, ty = row / th;
    if (!held_ || tx != held_x_ || ty != held_y_) {
      held_ = tiles_->tile(index_, tx, ty);
      held_x_ = tx;
      held_y_ = ty;
    }
    return &held_[(static_cast<std::size_t>(row - ty * th) * static_cast<std::size_t>(tw) + static_cast<std::size_t>(x - tx * tw)) * 4];
  }

 private:
  const TextureLevel& level_;
  const TexelTiles* tiles_;
  int index_;
  TexelTiles::Tile held_;
  int held_x_ = -1, held_y_ = -1;
};

TextureLevel half_of(const TextureLevel& fine) {
  TextureLevel coarse;
  coarse.width = std::max(1, fine.width / 2);
  coarse.height = std::max(1, fine.height / 2);
  coarse.rgba.assign(static_cast<std::size_t>(coarse.width) * static_cast<std::size_t>(coarse.height) * 4, 0.0f);
  // Each fine texel adds to the coarse texel it falls in (an odd size's last row or column to the
  // last coarse one), and each coarse texel is the mean of what fell in it.
  std::vector<float> count(static_cast<std::size_t>(coarse.width) * static_cast<std::size_t>(coarse.height), 0.0f);
  for (int y = 0; y < fine.height; ++y)
    for (int x = 0; x < fine.width; ++x) {
      const std::size_t c = static_cast<std::size_t>(std::min(y / 2, coarse.height - 1)) * static_cast<std::size_t>(coarse.width) +
                            static_cast<std::size_t>(std::min(x / 2, coarse.width - 1));
      const float* t = texel(fine, x, y);
      for (int k = 0; k < 4; ++k) coarse.rgba[c * 4 + static_cast<std::size_t>(k)] += t[k];
      count[c] += 1.0f;
    }
  for (std::size_t c = 0; c < count.size(); ++c)
    for (int k = 0; k < 4; ++k) coarse.rgba[c * 4 + static_cast<std::size_t>(k)] /= count[c];
  return coarse;
}

}  // namespace

std::optional<TextureWrap> parse_texture_wrap(std::string_view name) {
  if (name == "repeat") return TextureWrap::Repeat;
  if (name == "clamp") return TextureWrap::Clamp;
  if (name == "mirror") return TextureWrap::Mirror;
  return std::nullopt;
}

std::shared_ptr<const TextureImage> make_texture(int width, int height, const std::vector<float>& rgba_top_down,
                                                 TextureWrap wrap) {
  auto texture = std::make_shared<TextureImage>();
  texture->wrap = wrap;
  TextureLevel base;
  base.width = width;
  base.height = height;
  base.rgba.resize(rgba_top_down.size());
  // GL's texture rows go up from v = 0, an image's rows down from the top.
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y)
    std::copy_n(&rgba_top_down[static_cast<std::size_t>(height - 1 - y) * row], row, &base.rgba[static_cast<std::size_t>(y) * row]);
  texture->levels.push_back(std::move(base));
  while (texture->levels.back().width > 1 || texture->levels.back().height > 1)
    texture->levels.push_back(half_of(texture->levels.back()));
  return texture;
}

std::shared_ptr<const TextureImage> make_tiled_texture(int width, int height, std::shared_ptr<const TexelTiles> tiles,
                                                       TextureWrap wrap) {
  auto texture = std::make_shared<TextureImage>();
  texture->wrap = wrap;
  texture->tiles = std::move(tiles);
  TextureLevel level;
  level.width = width;
  level.height = height;
  texture->levels.push_back(level);
  while (level.width > 1 || level.height > 1) {
    level.width = std::max(1, level.width / 2);
    level.height = std::max(1, level.height / 2);
    texture->levels.push_back(level);
  }
  return texture;
}

std::array<float, 4> sample_level(const TextureImage& texture, int level_index, float u, float v) {
  LevelTexels texels(texture, std::clamp(level_index, 0, static_cast<int>(texture.levels.size()) - 1));
  const TextureLevel& level = texels.level();
  // GL: texel centres at (i + 0.5) / size; the four texels around (u, v) and their weights.
  const float x = u * static_cast<float>(level.width) - 0.5f, y = v * static_cast<float>(level.height) - 0.5f;
  if (!std::isfinite(x) || !std::isfinite(y)) return {0.0f, 0.0f, 0.0f, 0.0f};
  const float fx = std::floor(x), fy = std::floor(y);
  const float ax = x - fx, ay = y - fy;
  // Coordinates far outside the texture: wrapped in doubles' range before the int conversion.
  const auto index = [](float f) { return static_cast<int>(std::clamp(f, -1e9f, 1e9f)); };
  const int x0 = index(fx), y0 = index(fy);
  const int xs[2] = {wrap_index(x0, level.width, texture.wrap), wrap_index(x0 + 1, level.width, texture.wrap)};
  const int ys[2] = {wrap_index(y0, level.height, texture.wrap), wrap_index(y0 + 1, level.height, texture.wrap)};
  std::array<float, 4> out{};
  const float wx[2] = {1.0f - ax, ax}, wy[2] = {1.0f - ay, ay};
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const float* t = texels.read(xs[i], ys[j]);
      const float w = wx[i] * wy[j];
      for (int k = 0; k < 4; ++k) out[static_cast<std::size_t>(k)] += w * t[k];
    }
  return out;
}

float level_of_detail(const TextureImage& texture, float dudx, float dvdx, float dudy, float dvdy) {
  const float w = static_cast<float>(texture.levels[0].width), h = static_cast<float>(texture.levels[0].height);
  const float along_x = std::hypot(dudx * w, dvdx * h), along_y = std::hypot(dudy * w, dvdy * h);
  const float rho = std::max(along_x, along_y);
  return rho > 0.0f ? std::log2(rho) : -1e30f;
}

std::array<float, 4> sample(const TextureImage& texture, float u, float v, float lod) {
  const float last = static_cast<float>(texture.levels.size() - 1);
  if (!(lod > 0.0f)) return sample_level(texture, 0, u, v);  // magnification (and NaN)
  if (lod >= last) return sample_level(texture, static_cast<int>(last), u, v);
  const float base = std::floor(lod), t = lod - base;
  const std::array<float, 4> a = sample_level(texture, static_cast<int>(base), u, v);
  const std::array<float, 4> b = sample_level(texture, static_cast<int>(base) + 1, u, v);
  std::array<float, 4> out{};
  for (std::size_t k = 0; k < 4; ++k) out[k] = a[k] + t * (b[k] - a[k]);
  return out;
}

std::array<float, 4> fetch(const TextureImage& texture, int x, int y, int level_index) {
  if (level_index < 0 || level_index >= static_cast<int>(texture.levels.size())) return {0.0f, 0.0f, 0.0f, 0.0f};
  LevelTexels texels(texture, level_index);
  const TextureLevel& level = texels.level();
  if (x < 0 || y < 0 || x >= level.width || y >= level.height) return {0.0f, 0.0f, 0.0f, 0.0f};
  const float* t = texels.read(x, y);
  return {t[0], t[1], t[2], t[3]};
}

}  // namespace proctex::vm
