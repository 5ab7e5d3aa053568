#include "proctex/image/detail/npy.h"

#include <bit>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "proctex/base/error.h"

namespace proctex::image::detail {
namespace fs = std::filesystem;

namespace {

constexpr std::string_view kMagic = "\x93NUMPY";

void swap_bytes(char* bytes, std::size_t size) {
  for (std::size_t i = 0; i < size / 2; ++i) std::swap(bytes[i], bytes[size - 1 - i]);
}

// The header dict as NumPy writes it; we accept any spacing, quoting and key order, since other
// writers (and hand-edited files) differ in those.
struct NpyHeader {
  std::string descr;
  bool fortran_order = false;
  bool has_descr = false, has_order = false, has_shape = false;
  std::vector<long long> shape;
};

class HeaderParser {
 public:
  HeaderParser(std::string_view text, const fs::path& path) : text_(text), path_(path) {}

  NpyHeader parse() {
    NpyHeader header;
    expect('{');
    while (!peek_is('}')) {
      const std::string key = parse_string();
      expect(':');
      if (key == "descr") {
        header.descr = parse_string();
        header.has_descr = true;
      } else if (key == "fortran_order") {
        header.fortran_order = parse_bool();
        header.has_order = true;
      } else if (key == "shape") {
        header.shape = parse_shape();
        header.has_shape = true;
      } else {
        fail("unknown header key '" + key + "'");
      }
      if (!peek_is(',')) break;
      expect(',');
    }
    expect('}');
    if (!header.has_descr || !header.has_order || !header.has_shape) {
      fail("header lacks 'descr', 'fortran_order' or 'shape'");
    }
    return header;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw UserError(path_.string() + ": malformed .npy header: " + what);
  }
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool peek_is(char c) {
    skip_space();
    return pos_ < text_.size() && text_[pos_] == c;
  }
  void expect(char c) {
    if (!peek_is(c)) fail(std::string("expected '") + c + "'");
    ++pos_;
  }
  std::string parse_string() {
    skip_space();
    if (pos_ >= text_.size() || (text_[pos_] != '\'' && text_[pos_] != '"')) {
      fail("expected a quoted string");
    }
    const char quote = text_[pos_++];
    const std::size_t end = text_.find(quote, pos_);
    if (end == std::string_view::npos) fail("unterminated string");
    std::string value(text_.substr(pos_, end - pos_));
    pos_ = end + 1;
    return value;
  }
  bool parse_bool() {
    skip_space();
    for (const auto& [word, value] : {std::pair{"True", true}, std::pair{"False", false}}) {
      const std::string_view w = word;
      if (text_.substr(pos_, w.size()) == w) {
        pos_ += w.size();
        return value;
      }
    }
    fail("expected True or False");
  }
  std::vector<long long> parse_shape() {
    std::vector<long long> shape;
    expect('(');
    while (!peek_is(')')) {
      long long value = 0;
      bool any_digit = false;
      while (pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) {
        value = value * 10 + (text_[pos_++] - '0');
        if (value > std::numeric_limits<int>::max()) fail("dimension too large");
        any_digit = true;
      }
      if (!any_digit) fail("expected a dimension in 'shape'");
      shape.push_back(value);
      if (!peek_is(',')) break;
      expect(',');
    }
    expect(')');
    return shape;
  }

  std::string_view text_;
  const fs::path& path_;
  std::size_t pos_ = 0;
};

std::string shape_text(const Image& image) {
  // Appended piece by piece: GCC 12 at -O3 gives a false -Wrestrict for "literal" + string.
  std::string text = "(";
  text += std::to_string(image.height);
  text += ", ";
  text += std::to_string(image.width);
  if (image.channels != 1) {
    text += ", ";
    text += std::to_string(image.channels);
  }
  text += ")";
  return text;
}

}  // namespace

void write_npy(const Image& image, const fs::path& path, const fs::path& shown_path) {
  std::string header =
      "{'descr': '<f4', 'fortran_order': False, 'shape': " + shape_text(image) + ", }";
  // Magic (6) + version (2) + length (2) + header + '\n' is padded to a multiple of 64 so the
  // data is aligned, as NumPy itself does.
  const std::size_t unpadded = kMagic.size() + 4 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header += '\n';
  const auto header_length = static_cast<std::uint16_t>(header.size());

  std::vector<char> bytes(kMagic.begin(), kMagic.end());
  bytes.push_back('\x01');
  bytes.push_back('\x00');
  bytes.push_back(static_cast<char>(header_length & 0xff));
  bytes.push_back(static_cast<char>(header_length >> 8));
  bytes.insert(bytes.end(), header.begin(), header.end());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  // The floats straight from the image (a copy would be as large as the file), little-endian.
  const char* data = reinterpret_cast<const char*>(image.pixels.data());
  const std::size_t data_bytes = image.pixels.size() * sizeof(float);
  if constexpr (std::endian::native == std::endian::little) {
    out.write(data, static_cast<std::streamsize>(data_bytes));
  } else {
    std::vector<char> block(1 << 16);
    for (std::size_t at = 0; at < data_bytes; at += block.size()) {
      const std::size_t n = std::min(block.size(), data_bytes - at);
      std::memcpy(block.data(), data + at, n);
      for (std::size_t i = 0; i < n; i += sizeof(float)) swap_bytes(block.data() + i, sizeof(float));
      out.write(block.data(), static_cast<std::streamsize>(n));
    }
  }
  out.close();
  if (!out) {
    throw UserError(shown_path.string() + ": cannot write: " + std::strerror(errno));
  }
}

Image read_npy(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError(path.string() + ": cannot open: " + std::strerror(errno));
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
  if (in.bad()) throw UserError(path.string() + ": cannot read: " + std::strerror(errno));

  auto fail = [&](const std::string& what) -> UserError {
    return UserError(path.string() + ": not a valid .npy file: " + what);
  };
  if (bytes.size() < 10 || std::string_view(bytes.data(), kMagic.size()) != kMagic) {
    throw fail("missing the \\x93NUMPY magic string");
  }
  const auto byte = [&](std::size_t i) {
    return static_cast<std::size_t>(static_cast<unsigned char>(bytes[i]));
  };
  const std::size_t major = byte(6);
  std::size_t header_start = 0, header_length = 0;
  if (major == 1) {
    header_start = 10;
    header_length = byte(8) | byte(9) << 8;
  } else if ((major == 2 || major == 3) && bytes.size() >= 12) {
    header_start = 12;
    header_length = byte(8) | byte(9) << 8 | byte(10) << 16 | byte(11) << 24;
  } else {
    throw fail("unsupported format version " + std::to_string(major));
  }
  if (header_length > bytes.size() - header_start) throw fail("header runs past end of file");

  const NpyHeader header =
      HeaderParser(std::string_view(bytes.data() + header_start, header_length), path).parse();
  const std::string& descr = header.descr;
  if (descr.size() != 3 || (descr[0] != '<' && descr[0] != '>' && descr[0] != '=') ||
      descr[1] != 'f' || (descr[2] != '4' && descr[2] != '8')) {
    throw fail("element type '" + descr + "' is not float32 or float64");
  }
  if (header.fortran_order) throw fail("Fortran-order arrays are not supported");
  if (header.shape.size() != 2 && header.shape.size() != 3) {
    throw fail("shape has " + std::to_string(header.shape.size()) +
               " dimensions; expected (H, W) or (H, W, C)");
  }
  const int height = static_cast<int>(header.shape[0]);
  const int width = static_cast<int>(header.shape[1]);
  const int channels = header.shape.size() == 3 ? static_cast<int>(header.shape[2]) : 1;
  if (width == 0 || height == 0 || channels == 0) throw fail("array is empty");

  const std::size_t element_size = descr[2] == '4' ? 4 : 8;
  const std::size_t data_start = header_start + header_length;
  const std::size_t available = bytes.size() - data_start;
  // Compare dimension by dimension so a huge shape cannot overflow the product.
  std::size_t needed = element_size;
  for (const long long dim : header.shape) {
    if (needed > available / static_cast<std::size_t>(dim)) throw fail("data is truncated");
    needed *= static_cast<std::size_t>(dim);
  }
  if (needed != available) throw fail("data is truncated or has trailing bytes");

  const bool file_is_big = descr[0] == '>';
  const bool must_swap =
      file_is_big != (std::endian::native == std::endian::big) && descr[0] != '=';
  Image image(width, height, channels);
  const char* data = bytes.data() + data_start;
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    char element[8];
    std::memcpy(element, data + i * element_size, element_size);
    if (must_swap) swap_bytes(element, element_size);
    if (element_size == 4) {
      std::memcpy(&image.pixels[i], element, 4);
    } else {
      double value;
      std::memcpy(&value, element, 8);
      image.pixels[i] = static_cast<float>(value);
    }
  }
  return image;
}

}  // namespace proctex::image::detail
