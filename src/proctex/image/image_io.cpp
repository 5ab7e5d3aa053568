#include "proctex/image/image_io.h"

#include <OpenImageIO/imageio.h>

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
#include "proctex/image/detail/npy.h"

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

// OpenImageIO messages may span lines; the CLI reports errors as one line.
std::string one_line(std::string message) {
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  std::string flat;
  for (const char c : message) {
    if (c == '\n') {
      flat += "; ";
    } else {
      flat += c;
    }
  }
  return flat.empty() ? std::string("unknown OpenImageIO error") : flat;
}

void check_consistent(const Image& image) {
  const std::size_t expected = image.pixel_count() * static_cast<std::size_t>(image.channels);
  if (image.width < 0 || image.height < 0 || image.channels < 0 ||
      image.pixels.size() != expected) {
    // A malformed Image is a bug in the caller, not something a user can cause.
    throw std::logic_error("write_image: pixel count does not match width * height * channels");
  }
}

std::vector<std::uint8_t> quantize_to_8bit(const std::vector<float>& pixels) {
  std::vector<std::uint8_t> bytes(pixels.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const float v = std::isnan(pixels[i]) ? 0.0f : std::clamp(pixels[i], 0.0f, 1.0f);
    bytes[i] = static_cast<std::uint8_t>(std::lround(255.0f * v));
  }
  return bytes;
}

void write_with_oiio(const Image& image, const fs::path& temp, const fs::path& shown,
                     OIIO::TypeDesc type, const void* data, const char* format_name) {
  auto fail = [&](const std::string& what) {
    return UserError(shown.string() + ": cannot write " + format_name + ": " + one_line(what));
  };
  auto out = OIIO::ImageOutput::create(temp.string());
  if (!out) throw fail(OIIO::geterror());
  OIIO::ImageSpec spec(image.width, image.height, image.channels, type);
  // Our pixels are never premultiplied; without this the PNG writer divides colour by alpha.
  spec.attribute("oiio:UnassociatedAlpha", 1);
  // Without a DateTime the EXR writer stamps the current time (capDate), and the same image
  // would give different bytes from run to run.
  spec.attribute("DateTime", "");
  if (!out->open(temp.string(), spec)) throw fail(out->geterror());
  if (!out->write_image(type, data)) {
    const std::string message = out->geterror();
    out->close();
    throw fail(message);
  }
  if (!out->close()) throw fail(out->geterror());
}

Image read_with_oiio(const fs::path& path) {
  auto fail = [&](const std::string& what) {
    return UserError(path.string() + ": cannot read image: " + one_line(what));
  };
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path.string(), &config);
  if (!in) throw fail(OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.deep) throw UserError(path.string() + ": deep images are not supported");
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
    throw UserError(path.string() + ": image is empty");
  }
  Image image(spec.width, spec.height, spec.nchannels);
  // Asking for FLOAT makes OpenImageIO scale 8- and 16-bit integer data to [0, 1].
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data())) {
    throw fail(in->geterror());
  }
  in->close();
  return image;
}

}  // namespace

void write_image(const Image& image, const fs::path& path) {
  check_consistent(image);
  const Format format = format_of(path);
  if (format == Format::kJpeg || format == Format::kTiff) {
    throw UserError(path.string() + ": cannot write: only .png, .exr and .npy can be written");
  }
  if (format == Format::kUnknown) {
    throw UserError(path.string() + ": cannot write: " + describe_extension(path) +
                    " (expected .png, .exr or .npy)");
  }
  if (image.pixels.empty()) throw UserError(path.string() + ": cannot write: image is empty");
  if (format == Format::kPng && (image.channels < 1 || image.channels > 4)) {
    throw UserError(path.string() + ": cannot write PNG: it holds 1 to 4 channels, image has " +
                    std::to_string(image.channels));
  }
  write_file_atomically(path, [&](const fs::path& temp) {
    switch (format) {
      case Format::kPng: {
        const std::vector<std::uint8_t> bytes = quantize_to_8bit(image.pixels);
        write_with_oiio(image, temp, path, OIIO::TypeDesc::UINT8, bytes.data(), "PNG");
        break;
      }
      case Format::kExr:
        write_with_oiio(image, temp, path, OIIO::TypeDesc::FLOAT, image.pixels.data(), "EXR");
        break;
      case Format::kNpy:
        detail::write_npy(image, temp, path);
        break;
      default:
        break;  // rejected above
    }
  });
}

Image read_image(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw UserError(path.string() + ": no such file");
  if (fs::is_directory(path, ec)) throw UserError(path.string() + ": is a directory, not an image");
  switch (format_of(path)) {
    case Format::kNpy:
      return detail::read_npy(path);
    case Format::kUnknown:
      throw UserError(path.string() + ": cannot read: " + describe_extension(path) +
                      " (expected .png, .jpg, .tif, .exr or .npy)");
    default:
      return read_with_oiio(path);
  }
}

}  // namespace proctex::image
