#include "proctex/image/image_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "proctex/base/atomic_file.h"
#include "proctex/base/error.h"
#include "proctex/base/parallel.h"
#include "proctex/image/detail/exr.h"
#include "proctex/image/detail/npy.h"
#include "proctex/image/detail/oiio_reader.h"
#include "proctex/image/detail/png.h"

namespace proctex::image {
namespace fs = std::filesystem;

namespace {

enum class Format { kPng, kExr, kNpy, kJpeg, kTiff, kUnknown };

Format format_of(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".png") return Format::kPng;
  if (ext == ".exr") return Format::kExr;
  if (ext == ".npy") return Format::kNpy;
  if (ext == ".jpg" || ext == ".jpeg") return Format::kJpeg;
  if (ext == ".tif" || ext == ".tiff") return Format::kTiff;
  return Format::kUnknown;
}

std::string describe_extension(const fs::path& path) {
  return path.extension().empty() ? std::string("has no extension")
                                  : "has unsupported extension '" + path.extension().string() + "'";
}

void check_consistent(const Image& image) {
  const std::size_t expected = image.pixel_count() * static_cast<std::size_t>(image.channels);
  if (image.width < 0 || image.height < 0 || image.channels < 0 ||
      image.pixels.size() != expected) {
    // A malformed Image is a bug in the caller, not something a user can cause.
    throw std::logic_error("write_image: pixel count does not match width * height * channels");
  }
}

// 255 v rounded half away from zero, as std::lround does, but without a library call so that it
// vectorises: for x >= 0, x - trunc(x) is exact. NaN is 0.
std::vector<std::uint8_t> quantize_to_8bit(const std::vector<float>& pixels) {
  std::vector<std::uint8_t> bytes(pixels.size());
  parallel_for_chunks(pixels.size(), std::size_t{1} << 20, 0, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const float p = pixels[i];
      const float x = 255.0f * (p >= 0.0f ? std::min(p, 1.0f) : 0.0f);  // NaN fails p >= 0
      const int whole = static_cast<int>(x);
      bytes[i] = static_cast<std::uint8_t>(whole + (x - static_cast<float>(whole) >= 0.5f ? 1 : 0));
    }
  });
  return bytes;
}

}  // namespace

void check_writable_format(const fs::path& path) {
  const Format format = format_of(path);
  if (format == Format::kJpeg || format == Format::kTiff) {
    throw UserError(path.string() + ": cannot write: only .png, .exr and .npy can be written");
  }
  if (format == Format::kUnknown) {
    throw UserError(path.string() + ": cannot write: " + describe_extension(path) +
                    " (expected .png, .exr or .npy)");
  }
}

ExrCompression parse_exr_compression(const std::string& name, const std::string& option) {
  static const std::pair<const char*, ExrCompression> kNames[] = {
      {"zip", ExrCompression::zip},   {"none", ExrCompression::none},   {"rle", ExrCompression::rle},
      {"zips", ExrCompression::zips}, {"piz", ExrCompression::piz},     {"pxr24", ExrCompression::pxr24},
      {"dwaa", ExrCompression::dwaa}, {"dwab", ExrCompression::dwab}};
  std::string names;
  for (const auto& [text, value] : kNames) {
    if (name == text) return value;
    names += (names.empty() ? "" : "|") + std::string(text);
  }
  throw UserError(option + " " + name + ": give " + names);
}

void write_image(const Image& image, const fs::path& path, const WriteOptions& options) {
  check_consistent(image);
  check_writable_format(path);
  const Format format = format_of(path);
  if (image.pixels.empty()) throw UserError(path.string() + ": cannot write: image is empty");
  if (format == Format::kPng && (image.channels < 1 || image.channels > 4)) {
    throw UserError(path.string() + ": cannot write PNG: it holds 1 to 4 channels, image has " +
                    std::to_string(image.channels));
  }
  write_file_atomically(path, [&](const fs::path& temp) {
    switch (format) {
      case Format::kPng:
        detail::write_png(quantize_to_8bit(image.pixels), image.width, image.height,
                          image.channels, temp, path);
        break;
      case Format::kExr:
        detail::write_exr(image, temp, path, options.exr_compression);
        break;
      case Format::kNpy:
        detail::write_npy(image, temp, path);
        break;
      default:
        break;  // rejected above
    }
  });
}

void write_image_part(const Image& image, const ImagePart& part, const fs::path& path, const WriteOptions& options) {
  check_consistent(image);
  if (format_of(path) != Format::kExr)
    throw UserError(path.string() + ": cannot write: a part of an image is written as EXR (.exr), whose windows place it");
  if (image.pixels.empty()) throw UserError(path.string() + ": cannot write: image is empty");
  if (part.x < 0 || part.y < 0 || part.x + image.width > part.full_width || part.y + image.height > part.full_height)
    throw UserError(path.string() + ": cannot write: the part " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                    " at (" + std::to_string(part.x) + ", " + std::to_string(part.y) + ") is not inside the whole " +
                    std::to_string(part.full_width) + "x" + std::to_string(part.full_height));
  write_file_atomically(path, [&](const fs::path& temp) { detail::write_exr(image, temp, path, options.exr_compression, &part); });
}

ReadPart read_image_part(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw UserError(path.string() + ": no such file");
  if (format_of(path) != Format::kExr) throw UserError(path.string() + ": not an EXR file, so not a part of an image");
  return detail::read_exr_part(path);
}

Image read_image(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw UserError(path.string() + ": no such file");
  if (fs::is_directory(path, ec)) throw UserError(path.string() + ": is a directory, not an image");
  switch (format_of(path)) {
    case Format::kNpy:
      return detail::read_npy(path);
    case Format::kPng:
      return detail::read_png(path);
    case Format::kExr:
      return detail::read_exr(path);
    case Format::kUnknown:
      throw UserError(path.string() + ": cannot read: " + describe_extension(path) +
                      " (expected .png, .jpg, .tif, .exr or .npy)");
    default:
      return detail::read_with_oiio(path);
  }
}

}  // namespace proctex::image
