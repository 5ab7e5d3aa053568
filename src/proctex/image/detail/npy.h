#pragma once
// The NumPy .npy format, read and written without NumPy: a magic string, a version, a Python
// dict literal describing dtype, order and shape, then the raw array.
// Format description: numpy.lib.format (NEP 1).
#include <filesystem>

#include "proctex/image/image.h"

namespace proctex::image::detail {

// Writes float32 little-endian, format 1.0, shape (H, W) or (H, W, C). `path` is where the bytes
// go (a temporary file); `shown_path` is the name used in error messages.
void write_npy(const Image& image, const std::filesystem::path& path,
               const std::filesystem::path& shown_path);

Image read_npy(const std::filesystem::path& path);

}  // namespace proctex::image::detail
