#include "proctex/render/detail/tile_merge.h"

#include <algorithm>
#include <cmath>

namespace proctex::render::detail {

OrderedMerge::OrderedMerge(const TileGrid& grid, const Filter& filter, int channels, Film& film,
                           FilmImages& images)
    : grid_(grid), filter_(filter), channels_(channels),
      margin_(static_cast<int>(std::ceil(filter.radius()))), film_(film), images_(images),
      waiting_(grid.count()) {}

std::unique_ptr<TileFilm> OrderedMerge::acquire(std::size_t t) {
  const int x0 = grid_.x0(t), y0 = grid_.y0(t);
  const int x1 = std::min(x0 + kTile, grid_.width), y1 = std::min(y0 + kTile, grid_.height);
  std::unique_ptr<TileFilm> tile;
  {
    std::lock_guard lock(mutex_);
    if (!free_.empty()) {
      tile = std::move(free_.back());
      free_.pop_back();
    }
  }
  if (!tile) return std::make_unique<TileFilm>(x0, y0, x1, y1, filter_, channels_);
  tile->reset(x0, y0, x1, y1);
  return tile;
}

void OrderedMerge::finish(std::size_t t, std::unique_ptr<TileFilm> tile) {
  std::lock_guard lock(mutex_);
  waiting_[t] = std::move(tile);
  while (next_ < waiting_.size() && waiting_[next_]) {
    film_.merge(*waiting_[next_]);
    resolve_final(next_);
    free_.push_back(std::move(waiting_[next_]));
    ++next_;
  }
}

// Pixel x's last tile column is min((x + margin) / kTile, columns - 1); the pixels whose last
// tile is t are a kTile square shifted by the margin, reaching the image's edge in the last row
// and column.
void OrderedMerge::resolve_final(std::size_t t) {
  const int column = static_cast<int>(t % static_cast<std::size_t>(grid_.columns));
  const int row = static_cast<int>(t / static_cast<std::size_t>(grid_.columns));
  const int x0 = std::max(0, column * kTile - margin_);
  const int y0 = std::max(0, row * kTile - margin_);
  const int x1 = column == grid_.columns - 1 ? grid_.width
                                             : std::min(grid_.width, (column + 1) * kTile - margin_);
  const int y1 = row == grid_.rows - 1 ? grid_.height
                                       : std::min(grid_.height, (row + 1) * kTile - margin_);
  if (x0 < x1 && y0 < y1) film_.resolve(x0, y0, x1, y1, images_);
}

}  // namespace proctex::render::detail
