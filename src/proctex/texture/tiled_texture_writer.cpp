// write_tiled_texture: the source's rows go, top first, through one LevelWriter per mip level.
// Each cuts its rows into tiles and averages them into the next level's rows, in the same order
// of additions as vm::make_texture's pyramid, so the levels agree bit for bit.
#include <algorithm>
#include <string>
#include <vector>

#include "proctex/base/atomic_file.h"
#include "proctex/base/error.h"
#include "proctex/image/image_rows.h"
#include "proctex/image/tiled_exr.h"
#include "proctex/texture/detail/texel_decode.h"
#include "proctex/texture/image_texture.h"
#include "proctex/texture/tiled_texture.h"

namespace proctex::texture {

namespace {

class LevelWriter {
 public:
  LevelWriter(image::TiledExrWriter& out, int level) : out_(out), level_(level) {
    const image::TiledLayout& layout = out.layout();
    width_ = layout.level_width(level);
    height_ = layout.level_height(level);
    tile_ = layout.tile_width;
    strip_.assign(static_cast<std::size_t>(tile_) * static_cast<std::size_t>(width_) * 4, 0.0f);
    if (level + 1 < layout.levels) {
      next_ = std::make_unique<LevelWriter>(out, level + 1);
      coarse_width_ = layout.level_width(level + 1);
      coarse_height_ = layout.level_height(level + 1);
    }
  }

  // The level's next row (width RGBA texels), top first.
  void push_row(const float* rgba) {
    const int row = rows_++;
    const std::size_t row_floats = static_cast<std::size_t>(width_) * 4;
    std::copy_n(rgba, row_floats, strip_.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(row % tile_) * row_floats));
    if (row % tile_ == tile_ - 1 || row == height_ - 1) write_strip(row / tile_);
    if (!next_) return;
    // GL's row y (from the bottom) falls in coarse row min(y / 2, last): an odd height's top row
    // joins the two below it, as vm::make_texture folds it.
    const int y = height_ - 1 - row;
    const int coarse = std::min(y / 2, coarse_height_ - 1);
    if (!group_.empty() && coarse != group_coarse_) emit_coarse_row();
    group_.emplace_back(rgba, rgba + row_floats);
    group_coarse_ = coarse;
    if (row == height_ - 1) emit_coarse_row();
  }

 private:
  void write_strip(int ty) { out_.write_tile_row(level_, ty, strip_.data()); }

  // The coarse row of the rows gathered, each coarse texel the mean of the fine texels that fall
  // in it, added up as make_texture adds them: rows from the bottom up, texels left to right.
  void emit_coarse_row() {
    std::vector<float> sum(static_cast<std::size_t>(coarse_width_) * 4, 0.0f), count(static_cast<std::size_t>(coarse_width_), 0.0f);
    for (auto row = group_.rbegin(); row != group_.rend(); ++row)
      for (int x = 0; x < width_; ++x) {
        const std::size_t c = static_cast<std::size_t>(std::min(x / 2, coarse_width_ - 1));
        for (std::size_t k = 0; k < 4; ++k) sum[c * 4 + k] += (*row)[static_cast<std::size_t>(x) * 4 + k];
        count[c] += 1.0f;
      }
    for (std::size_t c = 0; c < count.size(); ++c)
      for (std::size_t k = 0; k < 4; ++k) sum[c * 4 + k] /= count[c];
    group_.clear();
    next_->push_row(sum.data());
  }

  image::TiledExrWriter& out_;
  int level_, width_ = 0, height_ = 0, tile_ = 0, rows_ = 0;
  std::vector<float> strip_;  // the rows of the tile row being filled
  std::unique_ptr<LevelWriter> next_;
  int coarse_width_ = 0, coarse_height_ = 0;
  std::vector<std::vector<float>> group_;  // the rows of one coarse row, top first
  int group_coarse_ = -1;
};

}  // namespace

void write_tiled_texture(const std::filesystem::path& source, const std::filesystem::path& out, int tile_size) {
  if (tile_size < 8 || tile_size > 1024) throw UserError("--tile: expected 8 to 1024 texels, got " + std::to_string(tile_size));
  std::unique_ptr<image::RowReader> rows = image::open_rows(source);
  const bool srgb = is_srgb_image(source);
  write_file_atomically(out, [&](const std::filesystem::path& temp) {
    image::TiledExrWriter writer(temp, out, rows->width(), rows->height(), tile_size);
    LevelWriter levels(writer, 0);
    const int band = tile_size;
    const std::size_t row_samples = static_cast<std::size_t>(rows->width()) * static_cast<std::size_t>(rows->channels());
    std::vector<float> pixels(row_samples * static_cast<std::size_t>(band));
    std::vector<float> texels(static_cast<std::size_t>(rows->width()) * 4);
    for (int y = 0; y < rows->height(); y += band) {
      const int count = std::min(band, rows->height() - y);
      rows->read(count, pixels.data());
      for (int r = 0; r < count; ++r) {
        const float* row = &pixels[static_cast<std::size_t>(r) * row_samples];
        for (int x = 0; x < rows->width(); ++x)
          if (!detail::decode_texel(row + static_cast<std::size_t>(x) * static_cast<std::size_t>(rows->channels()),
                                    rows->channels(), srgb, &texels[static_cast<std::size_t>(x) * 4]))
            throw UserError(source.string() + ": the image has non-finite values (row " + std::to_string(y + r) + ")");
        levels.push_row(texels.data());
      }
    }
  });
}

}  // namespace proctex::texture
