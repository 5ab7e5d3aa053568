#include "proctex/image/detail/exr.h"

#include <ImfChannelList.h>
#include <ImfCompression.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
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

}  // namespace

std::pair<int, std::string> exr_read_order(const std::string& name) {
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

std::string openexr_message(std::string message) {
  std::replace(message.begin(), message.end(), '\n', ' ');
  return message.empty() ? std::string("unknown OpenEXR error") : message;
}

namespace {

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

void write_exr(const Image& image, const fs::path& path, const fs::path& shown_path, ExrCompression compression,
               const ImagePart* part) {
  try {
    const int x0 = part ? part->x : 0, y0 = part ? part->y : 0;
    const Imath::Box2i data(Imath::V2i(x0, y0), Imath::V2i(x0 + image.width - 1, y0 + image.height - 1));
    const Imath::Box2i display =
        part ? Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(part->full_width - 1, part->full_height - 1)) : data;
    Imf::Header header(display, data);
    if (part && !part->display.empty()) header.insert("proctexDisplay", Imf::StringAttribute(part->display));
    header.compression() = openexr_compression(compression);
    const std::size_t x_stride = sizeof(float) * static_cast<std::size_t>(image.channels);
    const std::size_t y_stride = x_stride * static_cast<std::size_t>(image.width);
    // The slices are addressed by absolute pixel coordinates (as in read_exr).
    const std::ptrdiff_t origin = static_cast<std::ptrdiff_t>(x0) * static_cast<std::ptrdiff_t>(x_stride) +
                                  static_cast<std::ptrdiff_t>(y0) * static_cast<std::ptrdiff_t>(y_stride);
    Imf::FrameBuffer frame;
    for (int c = 0; c < image.channels; ++c) {
      const std::string name = channel_name(c, image.channels);
      header.channels().insert(name, Imf::Channel(Imf::FLOAT));
      // OpenEXR takes a non-const base pointer for reading and writing alike; it only reads here.
      char* base = reinterpret_cast<char*>(const_cast<float*>(image.pixels.data() + c)) - origin;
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
    throw UserError(shown_path.string() + ": cannot write EXR: " + openexr_message(e.what()));
  }
}

ReadPart read_exr_part(const fs::path& path) {
  ReadPart out;
  out.image = read_exr(path);
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i data = file.header().dataWindow(), display = file.header().displayWindow();
    const long long full_width = static_cast<long long>(display.max.x) - display.min.x + 1;
    const long long full_height = static_cast<long long>(display.max.y) - display.min.y + 1;
    const long long x = static_cast<long long>(data.min.x) - display.min.x, y = static_cast<long long>(data.min.y) - display.min.y;
    if (x < 0 || y < 0 || x + out.image.width > full_width || y + out.image.height > full_height ||
        full_width > (1LL << 30) || full_height > (1LL << 30))
      throw UserError(path.string() + ": its data window is not inside its display window");
    out.part = {static_cast<int>(x), static_cast<int>(y), static_cast<int>(full_width), static_cast<int>(full_height), ""};
    if (const auto* note = file.header().findTypedAttribute<Imf::StringAttribute>("proctexDisplay")) out.part.display = note->value();
  } catch (const UserError&) {
    throw;
  } catch (const std::exception& e) {
    throw UserError(path.string() + ": cannot read image: " + openexr_message(e.what()));
  }
  return out;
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
              [](const std::string& a, const std::string& b) { return exr_read_order(a) < exr_read_order(b); });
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
    throw UserError(path.string() + ": cannot read image: " + openexr_message(e.what()));
  }
}

}  // namespace proctex::image::detail

namespace proctex::image::detail {

namespace {

// An EXR read a band of scanlines at a time (tiled files too: OpenEXR reads their level 0 by
// scanlines), channels in read_exr's order.
class ExrRows final : public RowReader {
 public:
  explicit ExrRows(const fs::path& path) : path_(path), file_(path.c_str()) {
    window_ = file_.header().dataWindow();
    for (auto it = file_.header().channels().begin(); it != file_.header().channels().end(); ++it) names_.emplace_back(it.name());
    std::sort(names_.begin(), names_.end(),
              [](const std::string& a, const std::string& b) { return exr_read_order(a) < exr_read_order(b); });
    const long long width = static_cast<long long>(window_.max.x) - window_.min.x + 1;
    const long long height = static_cast<long long>(window_.max.y) - window_.min.y + 1;
    if (width <= 0 || height <= 0 || names_.empty()) throw UserError(path.string() + ": image is empty");
    if (width > kMaxStreamedSide || height > kMaxStreamedSide || names_.size() > 64)
      throw UserError(path.string() + ": cannot read image: it is too large (" + std::to_string(width) + "x" +
                      std::to_string(height) + ")");
    width_ = static_cast<int>(width);
    height_ = static_cast<int>(height);
    channels_ = static_cast<int>(names_.size());
  }

  void read(int count, float* out) override {
    try {
      const std::size_t x_stride = sizeof(float) * names_.size();
      const std::size_t y_stride = x_stride * static_cast<std::size_t>(width_);
      const int y0 = window_.min.y + next_;
      // Absolute pixel (min.x, y0) lands at out.
      const std::ptrdiff_t origin = static_cast<std::ptrdiff_t>(window_.min.x) * static_cast<std::ptrdiff_t>(x_stride) +
                                    static_cast<std::ptrdiff_t>(y0) * static_cast<std::ptrdiff_t>(y_stride);
      Imf::FrameBuffer frame;
      for (std::size_t c = 0; c < names_.size(); ++c)
        frame.insert(names_[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(out + c) - origin, x_stride, y_stride));
      file_.setFrameBuffer(frame);
      file_.readPixels(y0, y0 + count - 1);
      next_ += count;
    } catch (const std::exception& e) {
      throw UserError(path_.string() + ": cannot read image: " + openexr_message(e.what()));
    }
  }

 private:
  fs::path path_;
  Imf::InputFile file_;
  Imath::Box2i window_;
  std::vector<std::string> names_;
  int next_ = 0;
};

}  // namespace

std::unique_ptr<RowReader> open_exr_rows(const fs::path& path) {
  try {
    return std::make_unique<ExrRows>(path);
  } catch (const UserError&) {
    throw;
  } catch (const std::exception& e) {
    throw UserError(path.string() + ": cannot read image: " + openexr_message(e.what()));
  }
}

}  // namespace proctex::image::detail
