#pragma once
// The tiles of tiled image textures (vm::TexelTiles) that are in memory: at most a set number of
// bytes of them, shared by every texture of the process; the least recently used go first.
// A tile in use stays alive while a look-up holds it, even once let go by the cache.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>

#include "proctex/vm/texture_image.h"

namespace proctex::texture {

class TileCache {
 public:
  using Tile = vm::TexelTiles::Tile;
  struct Key {
    std::uint64_t texture = 0;
    int level = 0, tx = 0, ty = 0;
    bool operator==(const Key&) const = default;
  };
  struct Stats {
    std::size_t held_bytes = 0, peak_bytes = 0;
    std::uint64_t hits = 0, misses = 0;
  };

  explicit TileCache(std::size_t capacity_bytes);
  ~TileCache();
  TileCache(const TileCache&) = delete;
  TileCache& operator=(const TileCache&) = delete;

  // The tile for `key`; when it is not held, `read()` makes it (`bytes` bytes), outside any lock,
  // so that threads reading different tiles do not wait for each other.
  Tile get(const Key& key, std::size_t bytes, const std::function<Tile()>& read);

  void set_capacity(std::size_t bytes);
  std::size_t capacity() const { return capacity_.load(); }
  Stats stats() const;

  // The process's cache: PROCTEX_TEXTURE_CACHE_MB MiB (1024 by default). UserError naming the
  // variable when it is not a positive number.
  static TileCache& process();
  // A key's `texture` for a newly opened texture.
  static std::uint64_t new_texture_id();

 private:
  struct Shard;
  static constexpr std::size_t kShards = 16;
  Shard* shards_;
  std::atomic<std::size_t> capacity_;
  std::atomic<std::size_t> held_{0}, peak_{0};
  std::atomic<std::uint64_t> hits_{0}, misses_{0};
};

}  // namespace proctex::texture
