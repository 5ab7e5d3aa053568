// Tiled textures: a texture made by write_tiled_texture and read a tile at a time samples as the
// same image read whole, bit for bit, at every level, wrap and mode, whatever the cache's
// capacity; the tile cache keeps to its capacity; bad files are errors naming them.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "proctex/base/error.h"
#include "proctex/image/image_io.h"
#include "proctex/image/image_rows.h"
#include "proctex/image/tiled_exr.h"
#include "proctex/texture/image_texture.h"
#include "proctex/texture/tile_cache.h"
#include "proctex/texture/tiled_texture.h"

namespace proctex::texture {
namespace {
namespace fs = std::filesystem;

class TiledTexture : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("proctex_tiled_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A width x height image of `channels` channels with smooth and sharp detail, written as `name`.
  fs::path write_source(const std::string& name, int width, int height, int channels) {
    image::Image image(width, height, channels);
    std::mt19937 random(static_cast<unsigned>(width * 131 + height + channels));
    std::uniform_real_distribution<float> noise(0.0f, 1.0f);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        for (int c = 0; c < channels; ++c)
          image.at(x, y, c) = std::round(255.0f * (0.5f * noise(random) + 0.25f * (1.0f + std::sin(0.3f * static_cast<float>(x + 2 * c) + 0.1f * static_cast<float>(y))))) / 255.0f;
    const fs::path path = dir_ / name;
    image::write_image(image, path);
    return path;
  }

  fs::path dir_;
};

void expect_same_bits(const std::array<float, 4>& a, const std::array<float, 4>& b, const std::string& where) {
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof a), 0)
      << where << ": (" << a[0] << ", " << a[1] << ", " << a[2] << ", " << a[3] << ") vs (" << b[0] << ", " << b[1] << ", "
      << b[2] << ", " << b[3] << ")";
}

// Every texel of every level by texelFetch, and filtered look-ups all over and around the
// texture at levels of detail from magnification to past the last level.
void expect_same_texture(const vm::TextureImage& whole, const vm::TextureImage& tiled) {
  ASSERT_EQ(whole.levels.size(), tiled.levels.size());
  for (std::size_t l = 0; l < whole.levels.size(); ++l) {
    ASSERT_EQ(whole.levels[l].width, tiled.levels[l].width);
    ASSERT_EQ(whole.levels[l].height, tiled.levels[l].height);
    for (int y = 0; y < whole.levels[l].height; ++y)
      for (int x = 0; x < whole.levels[l].width; ++x)
        expect_same_bits(vm::fetch(whole, x, y, static_cast<int>(l)), vm::fetch(tiled, x, y, static_cast<int>(l)),
                         "texel (" + std::to_string(x) + ", " + std::to_string(y) + ") of level " + std::to_string(l));
  }
  std::mt19937 random(7);
  std::uniform_real_distribution<float> coordinate(-2.5f, 2.5f), lod(-1.0f, static_cast<float>(whole.levels.size()) + 1.0f);
  for (int i = 0; i < 3000; ++i) {
    const float u = coordinate(random), v = coordinate(random), level = lod(random);
    expect_same_bits(vm::sample(whole, u, v, level), vm::sample(tiled, u, v, level),
                     "sample (" + std::to_string(u) + ", " + std::to_string(v) + ") at lod " + std::to_string(level));
  }
}

TEST_F(TiledTexture, SamplesAsTheImageReadWholeBitForBit) {
  // Odd sizes fold a row or column into their neighbour at several levels; tiles do not divide them.
  struct Case {
    int width, height, channels, tile;
    const char* name;
  };
  for (const Case& c : {Case{37, 23, 4, 8, "rgba.png"}, Case{90, 82, 3, 16, "rgb.png"}, Case{5, 61, 1, 8, "grey.png"},
                        Case{19, 9, 2, 8, "grey_alpha.png"}, Case{33, 17, 3, 8, "linear.exr"}}) {
    SCOPED_TRACE(c.name);
    const fs::path source = write_source(c.name, c.width, c.height, c.channels);
    const fs::path tiled_path = dir_ / (std::string(c.name) + ".tx.exr");
    write_tiled_texture(source, tiled_path, c.tile);
    ASSERT_TRUE(image::is_mipmapped_exr(tiled_path));
    EXPECT_FALSE(image::is_mipmapped_exr(source));
    for (const vm::TextureWrap wrap : {vm::TextureWrap::Repeat, vm::TextureWrap::Clamp, vm::TextureWrap::Mirror}) {
      const auto whole = load_image_texture(source, wrap);
      const auto tiled = load_image_texture(tiled_path, wrap);
      ASSERT_TRUE(tiled->tiles);
      EXPECT_TRUE(tiled->levels[0].rgba.empty());
      expect_same_texture(*whole, *tiled);
    }
  }
}

TEST_F(TiledTexture, AnyCacheCapacityGivesTheSameTexelsAndTheCacheKeepsToIt) {
  const fs::path source = write_source("big.png", 300, 200, 3);
  const fs::path tiled_path = dir_ / "big.tx.exr";
  write_tiled_texture(source, tiled_path, 8);
  TileCache& cache = TileCache::process();
  const std::size_t before = cache.capacity();
  const std::size_t tile_bytes = 8 * 8 * 4 * sizeof(float);
  cache.set_capacity(64 * tile_bytes);  // 4 tiles per shard, of 1300 in the texture
  const auto whole = load_image_texture(source, vm::TextureWrap::Repeat);
  const auto tiled = load_image_texture(tiled_path, vm::TextureWrap::Repeat);
  expect_same_texture(*whole, *tiled);
  const TileCache::Stats stats = cache.stats();
  EXPECT_GT(stats.misses, 1300u);  // tiles were let go and read again
  EXPECT_LE(stats.held_bytes, 64 * tile_bytes + 16 * tile_bytes);
  cache.set_capacity(before);
}

TEST_F(TiledTexture, CacheReadsATileOnceWhileItFits) {
  TileCache cache(std::size_t{1} << 20);
  int reads = 0;
  auto read = [&] {
    ++reads;
    return TileCache::Tile(std::shared_ptr<float[]>(new float[4]{1, 2, 3, 4}));
  };
  const TileCache::Tile first = cache.get({1, 0, 2, 3}, 16, read);
  const TileCache::Tile again = cache.get({1, 0, 2, 3}, 16, read);
  EXPECT_EQ(first.get(), again.get());
  EXPECT_EQ(reads, 1);
  cache.get({2, 0, 2, 3}, 16, read);  // another texture's tile at the same place
  EXPECT_EQ(reads, 2);
  EXPECT_EQ(cache.stats().hits, 1u);
  EXPECT_EQ(cache.stats().held_bytes, 32u);
  // With no capacity each shard keeps only the tile it read last, and a tile in use stays valid.
  TileCache tiny(0);
  const TileCache::Tile held = tiny.get({1, 0, 0, 0}, 16, read);
  for (int i = 1; i < 100; ++i) tiny.get({1, 0, i, 0}, 16, read);
  EXPECT_LE(tiny.stats().held_bytes, 16u * 16u);
  EXPECT_EQ(held[3], 4.0f);
}

TEST_F(TiledTexture, RowsReadByBandsEqualTheImageReadWhole) {
  for (const char* name : {"rows.png", "rows.exr"}) {
    const fs::path path = write_source(name, 41, 29, 3);
    const image::Image whole = image::read_image(path);
    auto rows = image::open_rows(path);
    ASSERT_EQ(rows->width(), 41);
    ASSERT_EQ(rows->height(), 29);
    ASSERT_EQ(rows->channels(), 3);
    std::vector<float> banded(whole.pixels.size());
    for (int y = 0; y < 29; y += 10) rows->read(std::min(10, 29 - y), &banded[static_cast<std::size_t>(y) * 41 * 3]);
    EXPECT_EQ(banded, whole.pixels) << name;
  }
}

TEST_F(TiledTexture, BadFilesAreErrorsNamingThem) {
  const fs::path source = write_source("src.png", 64, 64, 3);
  // A scanline EXR is no tiled texture (load_image_texture reads it whole instead).
  const fs::path scanlines = dir_ / "scanlines.exr";
  image::write_image(image::read_image(source), scanlines);
  try {
    open_tiled_texture(scanlines, vm::TextureWrap::Repeat);
    ADD_FAILURE() << "a scanline EXR opened as tiled";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find(scanlines.string() + ": cannot read tiled texture"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(load_image_texture(scanlines, vm::TextureWrap::Repeat));
  // A texture cut short: opening works (the tile offsets are at the start), the missing tiles
  // are errors naming the file when a look-up needs them.
  const fs::path tiled_path = dir_ / "cut.exr";
  write_tiled_texture(source, tiled_path, 8);
  fs::resize_file(tiled_path, fs::file_size(tiled_path) * 2 / 3);
  const auto cut = load_image_texture(tiled_path, vm::TextureWrap::Repeat);
  bool failed = false;
  for (int y = 0; y < 64 && !failed; ++y)
    for (int x = 0; x < 64 && !failed; ++x) {
      try {
        vm::fetch(*cut, x, y, 0);
      } catch (const UserError& e) {
        failed = true;
        EXPECT_NE(std::string(e.what()).find(tiled_path.string() + ": cannot read tile"), std::string::npos) << e.what();
      }
    }
  EXPECT_TRUE(failed);
  // Tile sizes out of range, and a source with non-finite values.
  EXPECT_THROW(write_tiled_texture(source, dir_ / "t.exr", 4), UserError);
  image::Image nan(4, 4, 1, 0.5f);
  nan.at(2, 3) = std::nanf("");
  image::write_image(nan, dir_ / "nan.exr");
  try {
    write_tiled_texture(dir_ / "nan.exr", dir_ / "nan_tx.exr", 8);
    ADD_FAILURE() << "non-finite values written";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite values (row 3)"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "nan_tx.exr"));
}

}  // namespace
}  // namespace proctex::texture
