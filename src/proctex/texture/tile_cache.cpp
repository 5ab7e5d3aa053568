#include "proctex/texture/tile_cache.h"

#include <cstdlib>
#include <list>
#include <mutex>
#include <string>
#include <unordered_map>
#include <utility>

#include "proctex/base/error.h"

namespace proctex::texture {

namespace {

struct KeyHash {
  std::size_t operator()(const TileCache::Key& k) const {
    std::uint64_t h = k.texture * 0x9E3779B97F4A7C15ull;
    for (int v : {k.level, k.tx, k.ty}) h = (h ^ static_cast<std::uint32_t>(v)) * 0x100000001B3ull;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

}  // namespace

// One part of the cache, by key hash: its own lock, its own recency order (front: most recent).
struct TileCache::Shard {
  struct Entry {
    Key key;
    Tile tile;
    std::size_t bytes;
  };
  std::mutex mutex;
  std::list<Entry> recency;
  std::unordered_map<Key, std::list<Entry>::iterator, KeyHash> index;
  std::size_t bytes = 0;
};

TileCache::TileCache(std::size_t capacity_bytes) : shards_(new Shard[kShards]), capacity_(capacity_bytes) {}

TileCache::~TileCache() { delete[] shards_; }

TileCache::Tile TileCache::get(const Key& key, std::size_t bytes, const std::function<Tile()>& read) {
  Shard& shard = shards_[KeyHash{}(key) % kShards];
  {
    std::lock_guard lock(shard.mutex);
    if (const auto found = shard.index.find(key); found != shard.index.end()) {
      shard.recency.splice(shard.recency.begin(), shard.recency, found->second);
      hits_.fetch_add(1, std::memory_order_relaxed);
      return found->second->tile;
    }
  }
  misses_.fetch_add(1, std::memory_order_relaxed);
  Tile tile = read();
  std::lock_guard lock(shard.mutex);
  if (const auto found = shard.index.find(key); found != shard.index.end()) return found->second->tile;  // read twice
  shard.recency.push_front({key, tile, bytes});
  shard.index.emplace(key, shard.recency.begin());
  shard.bytes += bytes;
  const std::size_t now = held_.fetch_add(bytes) + bytes;
  for (std::size_t peak = peak_.load(); now > peak && !peak_.compare_exchange_weak(peak, now);) {
  }
  // Each shard keeps its share, and at least the tile just read.
  const std::size_t share = capacity_.load() / kShards;
  while (shard.bytes > share && shard.recency.size() > 1) {
    const Shard::Entry& last = shard.recency.back();
    shard.bytes -= last.bytes;
    held_.fetch_sub(last.bytes);
    shard.index.erase(last.key);
    shard.recency.pop_back();
  }
  return tile;
}

void TileCache::set_capacity(std::size_t bytes) { capacity_.store(bytes); }

TileCache::Stats TileCache::stats() const { return {held_.load(), peak_.load(), hits_.load(), misses_.load()}; }

TileCache& TileCache::process() {
  static TileCache cache([] {
    const char* value = std::getenv("PROCTEX_TEXTURE_CACHE_MB");
    if (!value || !*value) return std::size_t{1024} << 20;
    char* end = nullptr;
    const double mib = std::strtod(value, &end);
    if (*end != '\0' || !(mib > 0.0) || mib > 1e9)
      throw UserError(std::string("PROCTEX_TEXTURE_CACHE_MB: expected a positive number of MiB, got '") + value + "'");
    return static_cast<std::size_t>(mib * 1048576.0);
  }());
  return cache;
}

std::uint64_t TileCache::new_texture_id() {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1);
}

}  // namespace proctex::texture
