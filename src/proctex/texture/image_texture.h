#pragma once
// Image files as image textures (`uniform sampler2D tex;`, bound with --set tex=FILE[:WRAP]):
// read, decoded to linear RGBA and given their mip pyramid (vm/texture_image.h).
#include <filesystem>
#include <memory>
#include <string>

#include "proctex/image/image.h"
#include "proctex/vm/texture_image.h"

namespace proctex::texture {

// `path`'s image as a texture. PNG, JPEG and TIFF hold sRGB-encoded colour, which is decoded to
// linear (alpha stays as stored); EXR and NPY hold linear values, kept as they are. Grey becomes
// (g, g, g, 1), grey and alpha (g, g, g, a), RGB (r, g, b, 1). UserError starting with the path
// for a file that cannot be read or has non-finite values. A tiled, mipmapped EXR
// (tiled_texture.h) is read a tile at a time, when look-ups need them.
std::shared_ptr<const vm::TextureImage> load_image_texture(const std::filesystem::path& path, vm::TextureWrap wrap);

// Whether proctex reads `path`'s colour as sRGB-encoded (all but EXR and NPY).
bool is_srgb_image(const std::filesystem::path& path);

// An image in memory as a texture, its colour decoded from sRGB when `srgb`; UserError starting
// with `what` for non-finite values.
std::shared_ptr<const vm::TextureImage> make_image_texture(const image::Image& image, vm::TextureWrap wrap, bool srgb,
                                                           const std::string& what);

// "FILE" or "FILE:repeat|clamp|mirror" (repeat by default, as GL's default wrap).
std::shared_ptr<const vm::TextureImage> load_image_texture(const std::string& binding);

}  // namespace proctex::texture
