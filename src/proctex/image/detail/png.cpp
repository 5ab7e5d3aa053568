#include "proctex/image/detail/png.h"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

#include "proctex/base/error.h"
#include "proctex/image/detail/png_encode.h"
#include "proctex/image/detail/read_limits.h"

namespace proctex::image::detail {
namespace fs = std::filesystem;

namespace {

// libpng reports errors through a callback that must not return; it jumps back to the setjmp
// in the function that called libpng. The message is kept here on the way.
struct PngError {
  char message[256] = "unknown libpng error";
};

[[noreturn]] void on_error(png_structp png, png_const_charp message) {
  auto* error = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(error->message, sizeof error->message, "%s", message ? message : "unknown error");
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}  // nothing is printed from inside a library

struct File {
  explicit File(const fs::path& path, const char* mode) : handle(std::fopen(path.c_str(), mode)) {}
  ~File() {
    if (handle) std::fclose(handle);
  }
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  std::FILE* handle;
};

// What a read produces. It lives outside the function that calls setjmp, so that nothing the
// jump skips over owns memory.
struct Decoded {
  png_uint_32 width = 0, height = 0;
  int channels = 0, depth = 0;
  std::vector<png_byte> samples;
  std::vector<png_bytep> rows;
};


bool decode(std::FILE* file, Decoded& out, PngError& error) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, on_error, on_warning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, file);
  png_read_info(png, info);
  const int color = png_get_color_type(png, info);
  if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8)
    png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (png_get_bit_depth(png, info) == 16) png_set_swap(png);  // to the machine's byte order
  png_read_update_info(png, info);
  out.width = png_get_image_width(png, info);
  out.height = png_get_image_height(png, info);
  out.channels = png_get_channels(png, info);
  out.depth = png_get_bit_depth(png, info);
  if (!readable_size(out.width, out.height, static_cast<std::uint64_t>(out.channels))) {
    std::snprintf(error.message, sizeof error.message, "the image is %ux%u, too large to read",
                  out.width, out.height);
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  const std::size_t row_bytes = png_get_rowbytes(png, info);
  out.samples.resize(row_bytes * out.height);
  out.rows.resize(out.height);
  for (png_uint_32 y = 0; y < out.height; ++y) out.rows[y] = out.samples.data() + y * row_bytes;
  png_read_image(png, out.rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

void write_png(const std::vector<std::uint8_t>& samples, int width, int height, int channels,
               const fs::path& path, const fs::path& shown_path) {
  auto fail = [&](const std::string& what) {
    return UserError(shown_path.string() + ": cannot write PNG: " + what);
  };
  const std::vector<std::uint8_t> bytes = encode_png(samples.data(), width, height, channels);
  File file(path, "wb");
  if (!file.handle) throw fail(std::strerror(errno));
  const bool flushed = std::fwrite(bytes.data(), 1, bytes.size(), file.handle) == bytes.size() &&
                       std::fflush(file.handle) == 0 && !std::ferror(file.handle);
  if (!flushed) throw fail(std::strerror(errno));
}

Image read_png(const fs::path& path) {
  auto fail = [&](const std::string& what) {
    return UserError(path.string() + ": cannot read image: " + what);
  };
  File file(path, "rb");
  if (!file.handle) throw fail(std::strerror(errno));
  png_byte signature[8] = {};
  if (std::fread(signature, 1, sizeof signature, file.handle) != sizeof signature ||
      png_sig_cmp(signature, 0, sizeof signature) != 0)
    throw fail("not a PNG file (its first bytes are not the PNG signature)");
  std::rewind(file.handle);
  Decoded decoded;
  PngError error;
  if (!decode(file.handle, decoded, error)) {
    // libpng's own reader says only "Read Error" when the file ends early.
    if (std::strcmp(error.message, "Read Error") == 0) throw fail("the file ends early (cut short?)");
    throw fail(error.message);
  }
  Image image(static_cast<int>(decoded.width), static_cast<int>(decoded.height), decoded.channels);
  const std::size_t count = image.pixels.size();
  if (decoded.depth == 16) {
    for (std::size_t i = 0; i < count; ++i) {
      std::uint16_t v;
      std::memcpy(&v, decoded.samples.data() + 2 * i, sizeof v);
      image.pixels[i] = static_cast<float>(v) / 65535.0f;
    }
  } else {
    for (std::size_t i = 0; i < count; ++i)
      image.pixels[i] = static_cast<float>(decoded.samples[i]) / 255.0f;
  }
  return image;
}

}  // namespace proctex::image::detail

namespace proctex::image::detail {

namespace {

// A PNG read row by row: libpng's state lives here, and every call into libpng is made under
// its own setjmp in a function that owns nothing the jump would skip.
class PngRows final : public RowReader {
 public:
  PngRows(const fs::path& path, std::FILE* file) : path_(path), file_(file) {}
  ~PngRows() override {
    if (png_) png_destroy_read_struct(&png_, &info_, nullptr);
    if (file_) std::fclose(file_);
  }
  PngRows(const PngRows&) = delete;
  PngRows& operator=(const PngRows&) = delete;

  // False (with error_ set) when the header is bad; `interlaced` when rows cannot be streamed.
  bool start(bool& interlaced) {
    png_ = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error_, on_error, on_warning);
    if (!png_) return false;
    info_ = png_create_info_struct(png_);
    if (!info_) return false;
    if (setjmp(png_jmpbuf(png_))) return false;
    png_init_io(png_, file_);
    png_read_info(png_, info_);
    interlaced = png_get_interlace_type(png_, info_) != PNG_INTERLACE_NONE;
    const int color = png_get_color_type(png_, info_);
    if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png_);
    if (color == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png_, info_) < 8) png_set_expand_gray_1_2_4_to_8(png_);
    if (png_get_valid(png_, info_, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png_);
    if (png_get_bit_depth(png_, info_) == 16) png_set_swap(png_);
    png_read_update_info(png_, info_);
    width_ = static_cast<int>(std::min<png_uint_32>(png_get_image_width(png_, info_), 1u << 30));
    height_ = static_cast<int>(std::min<png_uint_32>(png_get_image_height(png_, info_), 1u << 30));
    channels_ = png_get_channels(png_, info_);
    depth_ = png_get_bit_depth(png_, info_);
    row_.resize(png_get_rowbytes(png_, info_));
    return true;
  }

  void read(int count, float* out) override {
    for (int r = 0; r < count; ++r) {
      if (!read_row()) {
        if (std::strcmp(error_.message, "Read Error") == 0) throw fail("the file ends early (cut short?)");
        throw fail(error_.message);
      }
      const std::size_t samples = static_cast<std::size_t>(width_) * static_cast<std::size_t>(channels_);
      float* row = out + static_cast<std::size_t>(r) * samples;
      for (std::size_t i = 0; i < samples; ++i) {
        if (depth_ == 16) {
          std::uint16_t v;
          std::memcpy(&v, row_.data() + 2 * i, sizeof v);
          row[i] = static_cast<float>(v) / 65535.0f;
        } else {
          row[i] = static_cast<float>(row_[i]) / 255.0f;
        }
      }
    }
  }

  UserError fail(const std::string& what) const { return UserError(path_.string() + ": cannot read image: " + what); }
  const char* message() const { return error_.message; }

 private:
  bool read_row() {
    if (setjmp(png_jmpbuf(png_))) return false;
    png_read_row(png_, row_.data(), nullptr);
    return true;
  }

  fs::path path_;
  std::FILE* file_;
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
  PngError error_;
  int depth_ = 8;
  std::vector<png_byte> row_;
};

}  // namespace

std::unique_ptr<RowReader> open_png_rows(const fs::path& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) throw UserError(path.string() + ": cannot read image: " + std::strerror(errno));
  auto rows = std::make_unique<PngRows>(path, file);
  png_byte signature[8] = {};
  if (std::fread(signature, 1, sizeof signature, file) != sizeof signature || png_sig_cmp(signature, 0, sizeof signature) != 0)
    throw rows->fail("not a PNG file (its first bytes are not the PNG signature)");
  std::rewind(file);
  bool interlaced = false;
  if (!rows->start(interlaced)) throw rows->fail(rows->message());
  if (interlaced) return nullptr;
  if (rows->width() > kMaxStreamedSide || rows->height() > kMaxStreamedSide)
    throw rows->fail("the image is " + std::to_string(rows->width()) + "x" + std::to_string(rows->height()) + ", too large to read");
  return rows;
}

}  // namespace proctex::image::detail
