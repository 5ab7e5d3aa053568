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
  std::vector<float> rgba;  // width * height texels, row 0 at v = 0 (the image's bottom row, as GL)
};

struct TextureImage {
  std::vector<TextureLevel> levels;  // levels[0] the image, each next half the size, down to 1x1
  TextureWrap wrap = TextureWrap::Repeat;
};

// The texture of a width x height RGBA image given top row first (image order), with its mip
// pyramid: each level's texel is the mean of the 2x2 texels below it (the last row or column
// of an odd size is folded into its neighbour's), as glGenerateMipmap may do.
std::shared_ptr<const TextureImage> make_texture(int width, int height, const std::vector<float>& rgba_top_down,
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
