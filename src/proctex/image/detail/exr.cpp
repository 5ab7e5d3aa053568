#include "proctex/image/detail/exr.h"

#include <ImfChannelList.h>
#include <ImfCompression.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfThreading.h>

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <limits>
#include <string>
#include <vector>

#include "proctex/base/error.h"
#include "proctex/base/parallel.h"
#include "proctex/image/detail/read_limits.h"

namespace proctex::image::detail {
namespace fs = std::filesystem;

namespace {

std::string channel_name(int c, int channels) {
  if (channels == 1) return "Y";
  static const char* kNames[] = {"R", "G", "B", "A"};
  return c < 4 ? kNames[c] : "channel" + std::to_string(c);
}

// Where a channel goes when read: R G B A (or Y A), then channelN by N, then the rest by name. EXR files list channels alphabetically, which would put alpha first.
std::pair<int, std::string> read_order(const std::string& name) {
  // Y shares R's place, so that a grey file with alpha reads Y, A.
  static const char* kFirst[] = {"R", "G", "B", "A"};
  for (int i = 0; i < 4; ++i)
    if (name == kFirst[i]) return {i, ""};
  if (name == "Y") return {0, "Y"};
  if (name.rfind("channel", 0) == 0 && name.size() > 7 &&
      name.find_first_not_of("0123456789", 7) == std::string::npos)
    return {5 + std::min(std::atoi(name.c_str() + 7), 1 << 20), ""};
  return {std::numeric_limits<int>::max(), name};
}

// OpenEXR's messages can run over several lines; errors are reported on one.
std::string one_line(std::string message) {
  std::replace(message.begin(), message.end(), '\n', ' ');
  return message.empty() ? std::string("unknown OpenEXR error") : message;
}

Imf::Compression openexr_compression(ExrCompression c) {
  switch (c) {
    case ExrCompression::none: return Imf::NO_COMPRESSION;
    case ExrCompression::rle: return Imf::RLE_COMPRESSION;
    case ExrCompression::zips: return Imf::ZIPS_COMPRESSION;
    case ExrCompression::zip: return Imf::ZIP_COMPRESSION;
    case ExrCompression::piz: return Imf::PIZ_COMPRESSION;
    case ExrCompression::pxr24: return Imf::PXR24_COMPRESSION;
    case ExrCompression::dwaa: return Imf::DWAA_COMPRESSION;
    case ExrCompression::dwab: return Imf::DWAB_COMPRESSION;
  }
  return Imf::ZIP_COMPRESSION;
}

}  // namespace

void write_exr(const Image& image, const fs::path& path, const fs::path& shown_path, ExrCompression compression) {
  try {
    Imf::Header header(image.width, image.height);
    header.compression() = openexr_compression(compression);
    const std::size_t x_stride = sizeof(float) * static_cast<std::size_t>(image.channels);
    const std::size_t y_stride = x_stride * static_cast<std::size_t>(image.width);
    Imf::FrameBuffer frame;
    for (int c = 0; c < image.channels; ++c) {
      const std::string name = channel_name(c, image.channels);
      header.channels().insert(name, Imf::Channel(Imf::FLOAT));
      // OpenEXR takes a non-const base pointer for reading and writing alike; it only reads here.
      char* base = reinterpret_cast<char*>(const_cast<float*>(image.pixels.data() + c));
      frame.insert(name, Imf::Slice(Imf::FLOAT, base, x_stride, y_stride));
    }
    // ZIP compresses blocks of 16 rows independently: OpenEXR's thread pool does them on every
    // core (single-threaded, compression took three times as long as baking the image).
    static const int threads = [] {
      Imf::setGlobalThreadCount(hardware_threads());
      return hardware_threads();
    }();
    Imf::OutputFile file(path.c_str(), header, threads);
    file.setFrameBuffer(frame);
    file.writePixels(image.height);
  } catch (const std::exception& e) {
    throw UserError(shown_path.string() + ": cannot write EXR: " + one_line(e.what()));
  }
}

Image read_exr(const fs::path& path) {
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    const long long width = static_cast<long long>(window.max.x) - window.min.x + 1;
    const long long height = static_cast<long long>(window.max.y) - window.min.y + 1;
    std::vector<std::string> names;
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it)
      names.emplace_back(it.name());
    std::sort(names.begin(), names.end(),
              [](const std::string& a, const std::string& b) { return read_order(a) < read_order(b); });
    if (width <= 0 || height <= 0 || names.empty())
      throw UserError(path.string() + ": image is empty");
    if (!readable_size(static_cast<std::uint64_t>(width), static_cast<std::uint64_t>(height), names.size()))
      throw UserError(path.string() + ": cannot read image: it is too large (" +
                      std::to_string(width) + "x" + std::to_string(height) + ")");
    Image image(static_cast<int>(width), static_cast<int>(height), static_cast<int>(names.size()));
    const std::size_t x_stride = sizeof(float) * names.size();
    const std::size_t y_stride = x_stride * static_cast<std::size_t>(width);
    // The slices are addressed by absolute pixel coordinates: shift the base by the window's
    // origin, so that pixel (min.x, min.y) lands at the start of the image.
    const std::ptrdiff_t origin = static_cast<std::ptrdiff_t>(window.min.x) * static_cast<std::ptrdiff_t>(x_stride) +
                                  static_cast<std::ptrdiff_t>(window.min.y) * static_cast<std::ptrdiff_t>(y_stride);
    Imf::FrameBuffer frame;
    for (std::size_t c = 0; c < names.size(); ++c) {
      char* base = reinterpret_cast<char*>(image.pixels.data() + c) - origin;
      frame.insert(names[c], Imf::Slice(Imf::FLOAT, base, x_stride, y_stride));
    }
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    return image;
  } catch (const UserError&) {
    throw;
  } catch (const std::exception& e) {
    throw UserError(path.string() + ": cannot read image: " + one_line(e.what()));
  }
}

}  // namespace proctex::image::detail
