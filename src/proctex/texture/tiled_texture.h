#pragma once
// Image textures larger than memory comfortably holds: tiled, mipmapped OpenEXR files
// (image/tiled_exr.h) whose tiles are read when a look-up needs them and kept in the process's
// tile cache (tile_cache.h), so a render holds only the tiles it touches. proctex keeps its own
// sampler over them rather than OpenImageIO's TextureSystem: look-ups must filter as GL's
// LINEAR_MIPMAP_LINEAR does, texel for texel, for bakes to match `proctex glsl` in a browser.
#include <filesystem>
#include <memory>

#include "proctex/vm/texture_image.h"

namespace proctex::texture {

// The texture of a tiled, mipmapped EXR (one that image::is_mipmapped_exr accepts), in linear
// RGBA. UserError naming the path for any other file; a tile that is damaged or holds non-finite
// values is a UserError when a look-up reads it.
std::shared_ptr<const vm::TextureImage> open_tiled_texture(const std::filesystem::path& path, vm::TextureWrap wrap);

// Writes `source` as a tiled, mipmapped texture at `out` (an .exr, through a temporary file):
// linear RGBA floats, colour decoded from sRGB as load_image_texture decodes it, the levels made
// as vm::make_texture makes them, so that sampling it gives what sampling `source` read whole
// gives, bit for bit. PNG and EXR sources are read a band of rows at a time (image/image_rows.h),
// so they may be larger than memory holds. tile_size is 8 to 1024 texels.
void write_tiled_texture(const std::filesystem::path& source, const std::filesystem::path& out, int tile_size = 64);

}  // namespace proctex::texture
