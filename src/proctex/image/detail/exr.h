#pragma once
// OpenEXR through the OpenEXR library directly (see png.h for why not OpenImageIO).
#include <filesystem>
#include <memory>
#include <string>
#include <utility>

#include "proctex/image/image.h"
#include "proctex/image/image_io.h"
#include "proctex/image/image_rows.h"

namespace proctex::image::detail {

// Writes 32-bit float channels, compressed as asked (image_io.h), named as OpenImageIO names them: Y for one
// channel, then R, G, B, A, and channel4, channel5, ... beyond four. No capture date is written,
// so the same image gives the same bytes. `path` is where the bytes go (a temporary file);
// `shown_path` is the name used in error messages.
// With `part`, the data window is the part and the display window the whole (image_io.h).
void write_exr(const Image& image, const std::filesystem::path& path, const std::filesystem::path& shown_path,
               ExrCompression compression, const ImagePart* part = nullptr);

// Reads the data window of the first part, every channel converted to float: R, G, B, A first
// (or Y, A), then the others by name (channelN by N). Half and integer channels are converted.
Image read_exr(const std::filesystem::path& path);

// read_exr's image with its data window's place in the display window.
ReadPart read_exr_part(const std::filesystem::path& path);

// The EXR's rows as read_exr gives them, read a band at a time.
std::unique_ptr<RowReader> open_exr_rows(const std::filesystem::path& path);

// Where a channel goes when read: R G B A (or Y A), then channelN by N, then the rest by name
// (sort by this). EXR files list channels alphabetically, which would put alpha first.
std::pair<int, std::string> exr_read_order(const std::string& name);

// OpenEXR's message on one line (they can run over several; errors are reported on one).
std::string openexr_message(std::string message);

}  // namespace proctex::image::detail
