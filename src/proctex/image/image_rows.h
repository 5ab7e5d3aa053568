#pragma once
// Reading an image a band of rows at a time, top row first, so that images larger than
// read_image takes whole (2^28 samples, detail/read_limits.h) can be converted without holding
// them: PNG (not interlaced) and EXR are streamed; other formats, and interlaced PNG, are read
// whole within read_image's limits. Values are those read_image returns.
#include <filesystem>
#include <memory>

namespace proctex::image {

class RowReader {
 public:
  virtual ~RowReader() = default;
  int width() const { return width_; }
  int height() const { return height_; }
  int channels() const { return channels_; }
  // The next `count` rows into `out` (count * width * channels floats, interleaved). UserError
  // naming the file when it is damaged; reading past the last row is a logic error.
  virtual void read(int count, float* out) = 0;

 protected:
  int width_ = 0, height_ = 0, channels_ = 0;
};

// The streamed sides are at most 2^18 texels (a row of 4 channels is 4 MiB of floats).
std::unique_ptr<RowReader> open_rows(const std::filesystem::path& path);

}  // namespace proctex::image
