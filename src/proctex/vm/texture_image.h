#pragma once
// Image textures as the VM samples them (`uniform sampler2D tex;` and texture(tex, uv) in PTL):
// linear RGBA float texels in a mip pyramid, sampled as OpenGL ES 3.00 specifies for
// LINEAR_MIPMAP_LINEAR (section 3.8.10): bilinear within a level, linear between the two levels
// around the level of detail, which comes from the coordinates' screen derivatives.
#include <array>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

namespace proctex::vm {

enum class TextureWrap { Repeat, Clamp, Mirror };

// "repeat", "clamp", "mirror"; nothing for any other name.
std::optional<TextureWrap> parse_texture_wrap(std::string_view name);

struct TextureLevel {
  int width = 0, height = 0;
  std::vector<float> rgba;  // width * height texels, row 0 at v = 0 (the image's bottom row, as GL); empty when tiled
};

// The texels of a texture too large to hold whole, read a tile at a time when a look-up needs
// one (texture/tiled_texture.h keeps the tiles in a cache of bounded size). Tiles are
// tile_width x tile_height RGBA texels in the file's orientation: row 0 at the top of the level.
class TexelTiles {
 public:
  using Tile = std::shared_ptr<const float[]>;
  TexelTiles(int tile_width, int tile_height) : tile_width_(tile_width), tile_height_(tile_height) {}
  virtual ~TexelTiles() = default;
  int tile_width() const { return tile_width_; }
  int tile_height() const { return tile_height_; }
  // Tile (tx, ty) of `level` (tx from the left, ty from the top), held as long as the pointer is.
  virtual Tile tile(int level, int tx, int ty) const = 0;

 private:
  int tile_width_, tile_height_;
};

struct TextureImage {
  std::vector<TextureLevel> levels;  // levels[0] the image, each next half the size, down to 1x1
  TextureWrap wrap = TextureWrap::Repeat;
  std::shared_ptr<const TexelTiles> tiles;  // the texels when the levels hold none
};

// The texture of a width x height RGBA image given top row first (image order), with its mip
// pyramid: each level's texel is the mean of the 2x2 texels below it (the last row or column
// of an odd size is folded into its neighbour's), as glGenerateMipmap may do.
std::shared_ptr<const TextureImage> make_texture(int width, int height, const std::vector<float>& rgba_top_down,
                                                 TextureWrap wrap);

// The texture of `tiles`' texels, levels as make_texture makes them from a width x height image.
std::shared_ptr<const TextureImage> make_tiled_texture(int width, int height, std::shared_ptr<const TexelTiles> tiles,
                                                       TextureWrap wrap);

// Bilinear filtering of level `level` at (u, v) in [0, 1] texture coordinates (wrapped).
std::array<float, 4> sample_level(const TextureImage& texture, int level, float u, float v);

// The level of detail for coordinate derivatives along x and y (per pixel, in [0, 1] units):
// log2 of the larger of the two footprints in level-0 texels, as GL's scale factor rho.
float level_of_detail(const TextureImage& texture, float dudx, float dvdx, float dudy, float dvdy);

// LINEAR_MIPMAP_LINEAR at level of detail `lod`: at or below 0 (magnification) level 0
// bilinear; else between levels floor(lod) and floor(lod) + 1, clamped to the last level.
std::array<float, 4> sample(const TextureImage& texture, float u, float v, float lod);

// texelFetch: the texel (x, y) of `level`, x and y from the bottom left; (0, 0, 0, 0) outside it
// (GL leaves that undefined).
std::array<float, 4> fetch(const TextureImage& texture, int x, int y, int level);

}  // namespace proctex::vm
