#pragma once
// PNG through libpng directly. proctex used to go through OpenImageIO for every format, but
// loading OpenImageIO and the 260 libraries Debian builds it with cost 0.36 s at every start of
// the program, more than rendering a 1024x1024 image; PNG and EXR are the formats proctex writes.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "proctex/image/image.h"
#include "proctex/image/image_rows.h"

namespace proctex::image::detail {

// Writes 8-bit samples (width * height * channels, row-major, interleaved; 1 to 4 channels:
// grey, grey and alpha, RGB, RGBA) with no transfer curve. `path` is where the bytes go (a
// temporary file); `shown_path` is the name used in error messages.
void write_png(const std::vector<std::uint8_t>& samples, int width, int height, int channels,
               const std::filesystem::path& path, const std::filesystem::path& shown_path);

// Reads any PNG: palettes and grey levels under 8 bits are expanded, a transparency chunk becomes
// an alpha channel, and 8- and 16-bit samples are scaled to [0, 1] as stored (no gamma applied).
Image read_png(const std::filesystem::path& path);

// The PNG's rows as read_png gives them, read a few at a time; nothing for an interlaced PNG,
// whose rows are only known once every pass is read.
std::unique_ptr<RowReader> open_png_rows(const std::filesystem::path& path);

}  // namespace proctex::image::detail
