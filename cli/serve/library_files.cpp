#include "cli/serve/library_files.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <fstream>

#include "cli/serve/confined_path.h"
#include "proctex/base/srgb.h"
#include "proctex/image/image_io.h"
#include "proctex/texture/image_texture.h"

namespace proctex::cli::serve {

namespace fs = std::filesystem;

nlohmann::json list_files(const fs::path& root, const std::set<std::string>& extensions) {
  nlohmann::json list = nlohmann::json::array();
  std::error_code ec;
  fs::recursive_directory_iterator it(root, fs::directory_options::skip_permission_denied, ec), end;
  for (int seen = 0; !ec && it != end && seen < 10000; it.increment(ec), ++seen) {
    if (it.depth() > 4) it.disable_recursion_pending();
    std::string ext = it->path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (!it->is_regular_file(ec) || !extensions.count(ext)) continue;
    // Named as found under the root; a link that leads out of it is not offered (nor served).
    const std::string relative = it->path().lexically_relative(root).generic_string();
    std::string why;
    if (confine(root, relative, why)) list.push_back({{"path", relative}});
    if (list.size() >= 1000) break;
  }
  std::sort(list.begin(), list.end(), [](const auto& a, const auto& b) { return a["path"] < b["path"]; });
  return list;
}

const std::set<std::string>& texture_extensions() {
  static const std::set<std::string> extensions = {".ptl", ".frag", ".glsl"};
  return extensions;
}

const std::set<std::string>& image_extensions() {
  static const std::set<std::string> extensions = {".png", ".jpg", ".jpeg", ".tif", ".tiff", ".exr", ".npy"};
  return extensions;
}

PreviewImage preview_image(const fs::path& path, const fs::path& work_dir) {
  const auto texture = texture::load_image_texture(path, vm::TextureWrap::Repeat);
  PreviewImage out;
  while (out.level + 1 < static_cast<int>(texture->levels.size()) &&
         std::max(texture->levels[static_cast<std::size_t>(out.level)].width,
                  texture->levels[static_cast<std::size_t>(out.level)].height) > kPreviewSide)
    ++out.level;
  out.width = texture->levels[static_cast<std::size_t>(out.level)].width;
  out.height = texture->levels[static_cast<std::size_t>(out.level)].height;
  image::Image encoded(out.width, out.height, 4);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      // texelFetch counts rows from the bottom; the PNG's first row is the top.
      const std::array<float, 4> t = vm::fetch(*texture, x, out.height - 1 - y, out.level);
      for (int c = 0; c < 4; ++c) encoded.at(x, y, c) = c < 3 ? encode_srgb(t[static_cast<std::size_t>(c)]) : t[3];
    }
  static std::atomic<unsigned> counter{0};
  const fs::path file = work_dir / ("preview" + std::to_string(counter++) + ".png");
  image::write_image(encoded, file);
  std::ifstream in(file, std::ios::binary);
  out.png.assign(std::istreambuf_iterator<char>(in), {});
  std::error_code ec;
  fs::remove(file, ec);
  return out;
}

}  // namespace proctex::cli::serve
