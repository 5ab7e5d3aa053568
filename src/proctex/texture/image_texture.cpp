#include "proctex/texture/image_texture.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <vector>

#include "proctex/base/error.h"
#include "proctex/base/srgb.h"
#include "proctex/image/image_io.h"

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
  for (std::size_t i = 0; i < pixels; ++i) {
    const float* p = &image.pixels[i * static_cast<std::size_t>(c)];
    float out[4] = {p[0], p[0], p[0], 1.0f};
    if (c >= 3) out[1] = p[1], out[2] = p[2];
    if (c == 2) out[3] = p[1];
    if (c >= 4) out[3] = p[3];
    for (int k = 0; k < 4; ++k) {
      if (!std::isfinite(out[k])) throw UserError(what + ": the image has non-finite values");
      // Colour is decoded from sRGB; alpha is linear in every format.
      rgba[i * 4 + static_cast<std::size_t>(k)] = srgb && k < 3 ? decode_srgb(out[k]) : out[k];
    }
  }
  return vm::make_texture(image.width, image.height, rgba, wrap);
}

std::shared_ptr<const vm::TextureImage> load_image_texture(const std::filesystem::path& path, vm::TextureWrap wrap) {
  return make_image_texture(image::read_image(path), wrap, !is_linear_format(path), path.string());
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
