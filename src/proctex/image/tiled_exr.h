#pragma once
// Tiled, mipmapped OpenEXR files: the layout texture tools write (OpenImageIO's maketx, proctex
// maketx), in which a renderer reads only the tiles it touches. The levels are OpenGL's mip
// chain: each half the last, rounded down, to 1x1 (OpenEXR's MIPMAP_LEVELS, ROUND_DOWN).
// Tiles are in the file's orientation, row 0 at the top.
#include <algorithm>
#include <filesystem>
#include <memory>

namespace proctex::image {

struct TiledLayout {
  int width = 0, height = 0;  // level 0
  int tile_width = 0, tile_height = 0;
  int levels = 0;

  int level_width(int level) const { return std::max(1, width >> level); }
  int level_height(int level) const { return std::max(1, height >> level); }
  int tiles_x(int level) const { return (level_width(level) + tile_width - 1) / tile_width; }
  int tiles_y(int level) const { return (level_height(level) + tile_height - 1) / tile_height; }
};

// Whether `path` is an EXR stored in tiles with a mip chain rounded down (what TiledExrReader
// reads); false for anything else, unreadable files included.
bool is_mipmapped_exr(const std::filesystem::path& path);

class TiledExrReader {
 public:
  // UserError naming the path unless it is such a file, with tiles of at most 4096 texels a side.
  explicit TiledExrReader(const std::filesystem::path& path);
  ~TiledExrReader();
  TiledExrReader(const TiledExrReader&) = delete;
  TiledExrReader& operator=(const TiledExrReader&) = delete;

  const TiledLayout& layout() const;
  const std::filesystem::path& path() const;

  // Tile (tx, ty) of `level` as RGBA floats, tile_width x tile_height texels with stride
  // tile_width (those past the level's edge are 0). Grey (Y) reads as (Y, Y, Y, A); a missing
  // alpha is 1. Safe to call from several threads; UserError naming the file for a damaged tile.
  void read_tile(int level, int tx, int ty, float* rgba) const;

 private:
  struct File;
  std::unique_ptr<File> file_;
};

class TiledExrWriter {
 public:
  // A tiled, mipmapped RGBA float EXR (ZIP compressed) of tile_size x tile_size tiles at `path`
  // (give it a temporary path: base/atomic_file.h). UserError naming `shown_path` on failure.
  TiledExrWriter(const std::filesystem::path& path, const std::filesystem::path& shown_path, int width, int height,
                 int tile_size);
  ~TiledExrWriter();
  TiledExrWriter(const TiledExrWriter&) = delete;
  TiledExrWriter& operator=(const TiledExrWriter&) = delete;

  const TiledLayout& layout() const { return layout_; }

  // One tile, `rgba` laid out as read_tile gives it. Tiles may come in any order; the file is
  // complete once every tile of every level is written.
  void write_tile(int level, int tx, int ty, const float* rgba);

  // Tile row `ty` of `level` at once, from `rows` rows of the level's width RGBA texels (row 0
  // the tile row's top): OpenEXR compresses the tiles on all cores.
  void write_tile_row(int level, int ty, const float* rows);

 private:
  struct File;
  std::unique_ptr<File> file_;
  TiledLayout layout_;
};

}  // namespace proctex::image
