// libFuzzer target for the image readers (`--init`, `--diffusion-map`, exemplars, textures):
// the first byte picks the format (PNG, EXR, JPEG, TIFF, .npy), the rest is written to a file in
// /dev/shm and read with image::read_image, then by bands (image::open_rows) and, for a tiled
// EXR, tile by tile (image::TiledExrReader, as tiled textures read it). Any bytes must give a
// consistent image or a UserError naming the file. Run with scripts/fuzz image.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <algorithm>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "proctex/base/error.h"
#include "proctex/image/image_io.h"
#include "proctex/image/image_rows.h"
#include "proctex/image/tiled_exr.h"

namespace {

// The first bands of rows (a hostile header may claim 2^18 rows).
void read_by_rows(const std::string& path) {
  const auto rows = proctex::image::open_rows(path);
  if (rows->width() <= 0 || rows->height() <= 0 || rows->channels() <= 0) __builtin_trap();
  const std::size_t row = static_cast<std::size_t>(rows->width()) * static_cast<std::size_t>(rows->channels());
  if (row > (std::size_t{1} << 22)) return;
  std::vector<float> band(row * 4);
  for (int y = 0; y < rows->height() && y < 64; y += 4) rows->read(std::min(4, rows->height() - y), band.data());
}

// Some tiles of every level, as look-ups would read them.
void read_by_tiles(const std::string& path) {
  if (!proctex::image::is_mipmapped_exr(path)) return;
  const proctex::image::TiledExrReader reader(path);
  const proctex::image::TiledLayout& layout = reader.layout();
  if (layout.levels <= 0 || layout.tile_width <= 0 || layout.tile_height <= 0) __builtin_trap();
  std::vector<float> tile(static_cast<std::size_t>(layout.tile_width) * static_cast<std::size_t>(layout.tile_height) * 4);
  for (int level = 0; level < layout.levels; ++level)
    for (int ty = 0; ty < layout.tiles_y(level) && ty < 4; ++ty)
      for (int tx = 0; tx < layout.tiles_x(level) && tx < 4; ++tx) reader.read_tile(level, tx, ty, tile.data());
}

template <typename Read>
void expect_named_error(const std::string& path, Read read) {
  try {
    read(path);
  } catch (const proctex::UserError& e) {
    if (std::string_view(e.what()).find(path) == std::string_view::npos) __builtin_trap();  // names the file
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const char* kExtensions[] = {".png", ".exr", ".jpg", ".tif", ".npy"};
  if (size < 1) return 0;
  const std::string path = "/dev/shm/proctex_image_fuzz_" + std::to_string(getpid()) + kExtensions[data[0] % 5];
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data + 1, 1, size - 1, f);
    std::fclose(f);
  } else {
    return 0;
  }
  try {
    const proctex::image::Image image = proctex::image::read_image(path);
    if (image.width <= 0 || image.height <= 0 || image.channels <= 0) __builtin_trap();
    if (image.pixels.size() != image.pixel_count() * static_cast<std::size_t>(image.channels)) __builtin_trap();
  } catch (const proctex::UserError& e) {
    if (std::string_view(e.what()).find(path) == std::string_view::npos) __builtin_trap();  // names the file
  }
  expect_named_error(path, read_by_rows);
  expect_named_error(path, read_by_tiles);
  std::remove(path.c_str());
  return 0;
}
