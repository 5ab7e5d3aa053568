#pragma once
// The film's tiles, and adding finished tiles to the film in tile order.
#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

#include "proctex/render/film.h"

namespace proctex::render::detail {

// Film tiles are kTile pixels square, in row-major order.
inline constexpr int kTile = 32;

struct TileGrid {
  int width, height, columns, rows;
  TileGrid(int w, int h)
      : width(w), height(h), columns((w + kTile - 1) / kTile), rows((h + kTile - 1) / kTile) {}
  std::size_t count() const {
    return static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows);
  }
  int x0(std::size_t t) const {
    return static_cast<int>(t % static_cast<std::size_t>(columns)) * kTile;
  }
  int y0(std::size_t t) const {
    return static_cast<int>(t / static_cast<std::size_t>(columns)) * kTile;
  }
};

// Adds finished tile films to the film in tile order, whatever order they finish in, so each
// pixel's sum is formed in the same order for any thread count; merged buffers are reused.
// A pixel is final once the last tile whose margin reaches it is merged, and is resolved into
// the output images then, while other threads still trace. Safe to call from any thread.
class OrderedMerge {
 public:
  OrderedMerge(const TileGrid& grid, const Filter& filter, int channels, Film& film,
               FilmImages& images);
  // An empty film for tile t (a merged one reused when there is one).
  std::unique_ptr<TileFilm> acquire(std::size_t t);
  // Tile t is done: merges it, and every waiting tile after it, in order.
  void finish(std::size_t t, std::unique_ptr<TileFilm> tile);

 private:
  void resolve_final(std::size_t t);

  const TileGrid& grid_;
  const Filter& filter_;
  int channels_, margin_;
  Film& film_;
  FilmImages& images_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<TileFilm>> waiting_, free_;
  std::size_t next_ = 0;
};

}  // namespace proctex::render::detail
