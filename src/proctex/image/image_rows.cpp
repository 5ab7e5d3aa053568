#include "proctex/image/image_rows.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <string>

#include "proctex/image/detail/exr.h"
#include "proctex/image/detail/png.h"
#include "proctex/image/image_io.h"

namespace proctex::image {
namespace fs = std::filesystem;

namespace {

// Formats that cannot be streamed: read whole by read_image, then handed out by rows.
class WholeImageRows final : public RowReader {
 public:
  explicit WholeImageRows(Image image) : image_(std::move(image)) {
    width_ = image_.width;
    height_ = image_.height;
    channels_ = image_.channels;
  }
  void read(int count, float* out) override {
    const std::size_t row = static_cast<std::size_t>(width_) * static_cast<std::size_t>(channels_);
    if (count < 0 || next_ + count > height_) throw std::logic_error("RowReader::read past the last row");
    std::copy_n(image_.pixels.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(next_) * row),
                static_cast<std::size_t>(count) * row, out);
    next_ += count;
  }

 private:
  Image image_;
  int next_ = 0;
};

std::string lower_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

std::unique_ptr<RowReader> open_rows(const fs::path& path) {
  std::error_code ec;
  const bool regular = fs::is_regular_file(path, ec);
  const std::string ext = lower_extension(path);
  if (regular && ext == ".exr") return detail::open_exr_rows(path);
  if (regular && ext == ".png")
    if (auto rows = detail::open_png_rows(path)) return rows;
  return std::make_unique<WholeImageRows>(read_image(path));  // its errors for the rest
}

}  // namespace proctex::image
