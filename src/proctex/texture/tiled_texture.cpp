#include "proctex/texture/tiled_texture.h"

#include <array>
#include <cmath>
#include <string>

#include "proctex/base/error.h"
#include "proctex/image/tiled_exr.h"
#include "proctex/texture/tile_cache.h"

namespace proctex::texture {

namespace {

// A tiled EXR's tiles, through the process's cache.
class CachedExrTiles final : public vm::TexelTiles {
 public:
  explicit CachedExrTiles(std::unique_ptr<image::TiledExrReader> reader)
      : TexelTiles(reader->layout().tile_width, reader->layout().tile_height),
        reader_(std::move(reader)),
        id_(TileCache::new_texture_id()),
        cache_(TileCache::process()) {}

  Tile tile(int level, int tx, int ty) const override {
    // Each thread remembers its last tiles, so that most look-ups take no lock. This holds at
    // most kRemembered tiles per thread beyond the cache's capacity.
    struct Remembered {
      std::uint64_t texture = 0;
      int level = 0, tx = 0, ty = 0;
      Tile tile;
    };
    static thread_local std::array<Remembered, kRemembered> remembered;
    Remembered& slot = remembered[(static_cast<std::size_t>(tx) * 7919u + static_cast<std::size_t>(ty) * 104729u +
                                   static_cast<std::size_t>(level) * 31u + id_) % kRemembered];
    if (slot.tile && slot.texture == id_ && slot.level == level && slot.tx == tx && slot.ty == ty) return slot.tile;
    slot = {id_, level, tx, ty, cached_tile(level, tx, ty)};
    return slot.tile;
  }

 private:
  static constexpr std::size_t kRemembered = 32;

  Tile cached_tile(int level, int tx, int ty) const {
    const std::size_t texels = static_cast<std::size_t>(tile_width()) * static_cast<std::size_t>(tile_height());
    return cache_.get({id_, level, tx, ty}, texels * 4 * sizeof(float), [&] {
      std::shared_ptr<float[]> rgba(new float[texels * 4]);
      reader_->read_tile(level, tx, ty, rgba.get());
      for (std::size_t i = 0; i < texels * 4; ++i)
        if (!std::isfinite(rgba[i]))
          throw UserError(reader_->path().string() + ": tile (" + std::to_string(tx) + ", " + std::to_string(ty) +
                          ") of level " + std::to_string(level) + " has non-finite values");
      return Tile(std::move(rgba));
    });
  }

  std::unique_ptr<image::TiledExrReader> reader_;
  std::uint64_t id_;
  TileCache& cache_;
};

}  // namespace

std::shared_ptr<const vm::TextureImage> open_tiled_texture(const std::filesystem::path& path, vm::TextureWrap wrap) {
  auto reader = std::make_unique<image::TiledExrReader>(path);
  const image::TiledLayout layout = reader->layout();
  auto texture = vm::make_tiled_texture(layout.width, layout.height, std::make_shared<CachedExrTiles>(std::move(reader)), wrap);
  if (static_cast<int>(texture->levels.size()) != layout.levels)
    throw UserError(path.string() + ": cannot read tiled texture: it has " + std::to_string(layout.levels) +
                    " levels, not the " + std::to_string(texture->levels.size()) + " of a full mip chain");
  return texture;
}

}  // namespace proctex::texture
