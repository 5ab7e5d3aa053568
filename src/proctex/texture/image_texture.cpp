#include "proctex/texture/image_texture.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <vector>

#include "proctex/base/error.h"
#include "proctex/image/image_io.h"
#include "proctex/image/tiled_exr.h"
#include "proctex/texture/detail/texel_decode.h"
#include "proctex/texture/tiled_texture.h"

namespace proctex::texture {

namespace {

bool is_linear_format(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".exr" || ext == ".npy";
}

}  // namespace

std::shared_ptr<const vm::TextureImage> make_image_texture(const image::Image& image, vm::TextureWrap wrap, bool srgb,
                                                           const std::string& what) {
  const std::size_t pixels = image.pixel_count();
  const int c = image.channels;
  std::vector<float> rgba(pixels * 4);
  for (std::size_t i = 0; i < pixels; ++i)
    if (!detail::decode_texel(&image.pixels[i * static_cast<std::size_t>(c)], c, srgb, &rgba[i * 4]))
      throw UserError(what + ": the image has non-finite values");
  return vm::make_texture(image.width, image.height, rgba, wrap);
}

bool is_srgb_image(const std::filesystem::path& path) { return !is_linear_format(path); }

std::shared_ptr<const vm::TextureImage> load_image_texture(const std::filesystem::path& path, vm::TextureWrap wrap) {
  if (image::is_mipmapped_exr(path)) return open_tiled_texture(path, wrap);
  image::Image image;
  try {
    image = image::read_image(path);
  } catch (const UserError& e) {
    // Images over what is read whole are what tiled textures are for.
    const std::string message = e.what();
    if (message.find("too large") == std::string::npos) throw;
    throw UserError(message + "; make it a tiled texture, read a tile at a time: proctex maketx " + path.string() +
                    " -o TILED.exr");
  }
  return make_image_texture(image, wrap, is_srgb_image(path), path.string());
}

std::shared_ptr<const vm::TextureImage> load_image_texture(const std::string& binding) {
  std::string path = binding;
  vm::TextureWrap wrap = vm::TextureWrap::Repeat;
  if (const std::size_t colon = binding.rfind(':'); colon != std::string::npos) {
    if (const auto parsed = vm::parse_texture_wrap(std::string_view(binding).substr(colon + 1))) {
      wrap = *parsed;
      path = binding.substr(0, colon);
    }
  }
  if (path.empty()) throw UserError("expected IMAGE or IMAGE:repeat|clamp|mirror");
  return load_image_texture(std::filesystem::path(path), wrap);
}

}  // namespace proctex::texture
