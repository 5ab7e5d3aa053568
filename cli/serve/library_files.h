#pragma once
// The files of the served directory the editor offers: its textures (.ptl) to open, and its
// images to bind to samplers, which the preview receives as PNG at most kPreviewSide a side.
#include <filesystem>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

namespace proctex::cli::serve {

// [{"path": relative path}, ...], sorted: files under `root` (4 directories deep, 1000 at most)
// whose extension, in lower case, is one of `extensions`.
nlohmann::json list_files(const std::filesystem::path& root, const std::set<std::string>& extensions);

// The extensions of textures the editor opens: PTL, and GLSL shaders pasted from other tools.
const std::set<std::string>& texture_extensions();

// The extensions of images a sampler can be bound to.
const std::set<std::string>& image_extensions();

inline constexpr int kPreviewSide = 2048;

struct PreviewImage {
  std::string png;         // sRGB-encoded 8-bit RGBA, top row first
  int width = 0, height = 0;
  int level = 0;           // the mip level sent: 0 unless the image is over kPreviewSide a side
};

// The image at `path` as a sampler reads it (image texture's decoding; tiled textures too), as
// the PNG a browser uploads as SRGB8_ALPHA8: for 8-bit sources the file's own values. The first
// mip level at most kPreviewSide a side. `work_dir` holds the temporary PNG. UserError when the
// image cannot be read.
PreviewImage preview_image(const std::filesystem::path& path, const std::filesystem::path& work_dir);

}  // namespace proctex::cli::serve
