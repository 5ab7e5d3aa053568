#pragma once
// Reading and writing images. The format is chosen by the file extension (case-insensitive).
//
//   .png             8-bit, 1-4 channels; stores round(255 * clamp(v, 0, 1)) with no transfer
//                    curve (values are written as they are, not sRGB-encoded); NaN stores 0.
//   .exr             32-bit float, any channel count.
//   .npy             float32 little-endian, NumPy format 1.0; shape (H, W) for one channel,
//                    otherwise (H, W, C).
//   .jpg .jpeg .tif .tiff   read only (8- and 16-bit data are scaled to [0, 1]).
//
// Every failure a user can cause (unknown extension, missing or malformed file, unwritable
// directory) is a proctex::UserError whose message starts with the path and says what is wrong.
// Writes go through a temporary file, so a failed write leaves no file behind.
#include <filesystem>
#include <optional>
#include <string>

#include "proctex/image/image.h"

namespace proctex::image {

// How EXR files are compressed (OpenEXR's methods): zip (the default, lossless, blocks of 16
// rows), none, rle, zips (one row per block), piz (lossless wavelet, often the smallest for
// noisy float data), and the lossy pxr24 (24-bit floats), dwaa and dwab.
enum class ExrCompression { zip, none, rle, zips, piz, pxr24, dwaa, dwab };

struct WriteOptions {
  ExrCompression exr_compression = ExrCompression::zip;  // .exr only
};

// The compression named `name` (as above); UserError naming `option` and listing the names.
ExrCompression parse_exr_compression(const std::string& name, const std::string& option = "--compression");

void write_image(const Image& image, const std::filesystem::path& path, const WriteOptions& options = {});

// The UserError write_image would throw for the path's extension, before any work is done.
void check_writable_format(const std::filesystem::path& path);

// Where an image is part of a larger one (a tile of a job split over machines): its top-left
// pixel in the whole, the whole's size, and a note of how the whole becomes a picture (`display`:
// what `proctex merge` applies when it writes PNG; empty: the values as they are).
struct ImagePart {
  int x = 0, y = 0;
  int full_width = 0, full_height = 0;
  std::string display;
};

// Writes `image` as the part `part` of a whole (EXR only): the data window is the part, the
// display window the whole (OpenEXR's own way to store part of an image, which oiiotool and
// other tools understand), `display` in a string attribute proctexDisplay. UserError for
// another extension or a part that does not fit in the whole.
void write_image_part(const Image& image, const ImagePart& part, const std::filesystem::path& path,
                      const WriteOptions& options = {});

// An EXR's data window with its place in the display window (a file written by anything: a
// whole image is a part at (0, 0) of its own size).
struct ReadPart {
  Image image;
  ImagePart part;
};
ReadPart read_image_part(const std::filesystem::path& path);

// Reads PNG (libpng), EXR (OpenEXR) and .npy (float32 or float64, 2-D or 3-D, C order, either
// byte order; format versions 1-3) directly, and JPEG and TIFF through OpenImageIO, loaded on
// first use (detail/oiio_reader.h). Alpha is returned as stored (never premultiplied).
Image read_image(const std::filesystem::path& path);

// The OpenImageIO module read_image loads for JPEG and TIFF (libproctex_image_oiio.so): the first
// companion place that holds it (base/companion_files.h); nothing when there is none.
std::optional<std::filesystem::path> oiio_module_path();

}  // namespace proctex::image
