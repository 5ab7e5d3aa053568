#include "proctex/image/tiled_exr.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfStandardAttributes.h>
#include <ImfTiledInputFile.h>
#include <ImfThreading.h>
#include <ImfTiledOutputFile.h>

#include <exception>
#include <mutex>
#include <string>

#include "proctex/base/error.h"
#include "proctex/base/parallel.h"
#include "proctex/image/detail/exr.h"
#include "proctex/image/detail/read_limits.h"

namespace proctex::image {
namespace fs = std::filesystem;

namespace {

constexpr int kMaxTileSide = 4096;

bool mipmapped_round_down(const Imf::Header& header) {
  if (!header.hasTileDescription()) return false;
  const Imf::TileDescription& tiles = header.tileDescription();
  return tiles.mode == Imf::MIPMAP_LEVELS && tiles.roundingMode == Imf::ROUND_DOWN;
}

// The tile's pixels as absolute coordinates map to `rgba`: the base pointer of a slice for
// channel `c` (x stride 4 floats, y stride a tile row).
char* slice_base(float* rgba, int c, const Imath::Box2i& box, int tile_width) {
  const std::ptrdiff_t xs = 4 * static_cast<std::ptrdiff_t>(sizeof(float));
  const std::ptrdiff_t ys = xs * tile_width;
  return reinterpret_cast<char*>(rgba + c) - static_cast<std::ptrdiff_t>(box.min.x) * xs -
         static_cast<std::ptrdiff_t>(box.min.y) * ys;
}

}  // namespace

bool is_mipmapped_exr(const fs::path& path) {
  try {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return false;
    Imf::TiledInputFile file(path.c_str());
    return mipmapped_round_down(file.header());
  } catch (const std::exception&) {
    return false;  // not an EXR, scanlines, or damaged: the whole-image reader says which
  }
}

struct TiledExrReader::File {
  fs::path path;
  std::unique_ptr<Imf::TiledInputFile> exr;
  TiledLayout layout;
  bool grey = false;  // Y instead of R, G, B
  std::mutex mutex;   // a frame buffer is set, then read: one tile at a time
};

TiledExrReader::TiledExrReader(const fs::path& path) : file_(std::make_unique<File>()) {
  file_->path = path;
  const std::string what = path.string() + ": cannot read tiled texture: ";
  try {
    file_->exr = std::make_unique<Imf::TiledInputFile>(path.c_str());
  } catch (const std::exception& e) {
    throw UserError(what + detail::openexr_message(e.what()));
  }
  const Imf::Header& header = file_->exr->header();
  if (!mipmapped_round_down(header))
    throw UserError(what + "its levels are not a mip chain rounded down (remake it with proctex maketx)");
  const Imath::Box2i window = header.dataWindow();
  const long long width = static_cast<long long>(window.max.x) - window.min.x + 1;
  const long long height = static_cast<long long>(window.max.y) - window.min.y + 1;
  TiledLayout& layout = file_->layout;
  const Imf::TileDescription& tiles = header.tileDescription();
  if (width <= 0 || height <= 0 || width > detail::kMaxStreamedSide || height > detail::kMaxStreamedSide)
    throw UserError(what + "its size " + std::to_string(width) + "x" + std::to_string(height) + " is out of range");
  if (tiles.xSize < 1 || tiles.ySize < 1 || tiles.xSize > kMaxTileSide || tiles.ySize > kMaxTileSide)
    throw UserError(what + "its tiles (" + std::to_string(tiles.xSize) + "x" + std::to_string(tiles.ySize) +
                    ") are over " + std::to_string(kMaxTileSide) + " texels a side");
  layout.width = static_cast<int>(width);
  layout.height = static_cast<int>(height);
  layout.tile_width = static_cast<int>(tiles.xSize);
  layout.tile_height = static_cast<int>(tiles.ySize);
  layout.levels = file_->exr->numLevels();
  const Imf::ChannelList& channels = header.channels();
  file_->grey = !channels.findChannel("R") && channels.findChannel("Y");
  if (!channels.findChannel("R") && !file_->grey) throw UserError(what + "it has neither an R nor a Y channel");
}

TiledExrReader::~TiledExrReader() = default;

const TiledLayout& TiledExrReader::layout() const { return file_->layout; }
const fs::path& TiledExrReader::path() const { return file_->path; }

void TiledExrReader::read_tile(int level, int tx, int ty, float* rgba) const {
  const TiledLayout& layout = file_->layout;
  std::fill_n(rgba, static_cast<std::size_t>(layout.tile_width) * static_cast<std::size_t>(layout.tile_height) * 4, 0.0f);
  const std::size_t xs = 4 * sizeof(float), ys = xs * static_cast<std::size_t>(layout.tile_width);
  std::lock_guard lock(file_->mutex);
  try {
    const Imath::Box2i box = file_->exr->dataWindowForTile(tx, ty, level);
    Imf::FrameBuffer frame;
    static const char* kColour[] = {"R", "G", "B"};
    if (file_->grey) {
      frame.insert("Y", Imf::Slice(Imf::FLOAT, slice_base(rgba, 0, box, layout.tile_width), xs, ys));
    } else {
      for (int c = 0; c < 3; ++c)
        frame.insert(kColour[c], Imf::Slice(Imf::FLOAT, slice_base(rgba, c, box, layout.tile_width), xs, ys, 1, 1, 0.0));
    }
    frame.insert("A", Imf::Slice(Imf::FLOAT, slice_base(rgba, 3, box, layout.tile_width), xs, ys, 1, 1, 1.0));
    file_->exr->setFrameBuffer(frame);
    file_->exr->readTile(tx, ty, level);
  } catch (const std::exception& e) {
    throw UserError(file_->path.string() + ": cannot read tile (" + std::to_string(tx) + ", " + std::to_string(ty) +
                    ") of level " + std::to_string(level) + ": " + detail::openexr_message(e.what()));
  }
  if (file_->grey) {
    const std::size_t count = static_cast<std::size_t>(layout.tile_width) * static_cast<std::size_t>(layout.tile_height);
    for (std::size_t i = 0; i < count; ++i) rgba[i * 4 + 1] = rgba[i * 4 + 2] = rgba[i * 4];
  }
}

struct TiledExrWriter::File {
  fs::path shown_path;
  std::unique_ptr<Imf::TiledOutputFile> exr;
};

TiledExrWriter::TiledExrWriter(const fs::path& path, const fs::path& shown_path, int width, int height, int tile_size)
    : file_(std::make_unique<File>()) {
  file_->shown_path = shown_path;
  try {
    Imf::Header header(width, height);
    header.compression() = Imf::ZIP_COMPRESSION;
    // Tiles are stored in the order they come, so none waits in memory for its turn.
    header.lineOrder() = Imf::RANDOM_Y;
    header.setTileDescription(Imf::TileDescription(static_cast<unsigned>(tile_size), static_cast<unsigned>(tile_size),
                                                   Imf::MIPMAP_LEVELS, Imf::ROUND_DOWN));
    for (const char* name : {"R", "G", "B", "A"}) header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    // A tile row's tiles are compressed on OpenEXR's thread pool, one thread per core.
    static const int threads = [] {
      Imf::setGlobalThreadCount(hardware_threads());
      return hardware_threads();
    }();
    file_->exr = std::make_unique<Imf::TiledOutputFile>(path.c_str(), header, threads);
  } catch (const std::exception& e) {
    throw UserError(shown_path.string() + ": cannot write EXR: " + detail::openexr_message(e.what()));
  }
  layout_.width = width;
  layout_.height = height;
  layout_.tile_width = layout_.tile_height = tile_size;
  layout_.levels = file_->exr->numLevels();
}

TiledExrWriter::~TiledExrWriter() = default;

void TiledExrWriter::write_tile(int level, int tx, int ty, const float* rgba) {
  const std::size_t xs = 4 * sizeof(float), ys = xs * static_cast<std::size_t>(layout_.tile_width);
  try {
    const Imath::Box2i box = file_->exr->dataWindowForTile(tx, ty, level);
    Imf::FrameBuffer frame;
    static const char* kNames[] = {"R", "G", "B", "A"};
    // OpenEXR takes a non-const base pointer for reading and writing alike; it only reads here.
    float* data = const_cast<float*>(rgba);
    for (int c = 0; c < 4; ++c)
      frame.insert(kNames[c], Imf::Slice(Imf::FLOAT, slice_base(data, c, box, layout_.tile_width), xs, ys));
    file_->exr->setFrameBuffer(frame);
    file_->exr->writeTile(tx, ty, level);
  } catch (const std::exception& e) {
    throw UserError(file_->shown_path.string() + ": cannot write EXR: " + detail::openexr_message(e.what()));
  }
}

void TiledExrWriter::write_tile_row(int level, int ty, const float* rows) {
  const int width = layout_.level_width(level);
  const std::size_t xs = 4 * sizeof(float), ys = xs * static_cast<std::size_t>(width);
  try {
    const Imath::Box2i box = file_->exr->dataWindowForTile(0, ty, level);
    Imf::FrameBuffer frame;
    static const char* kNames[] = {"R", "G", "B", "A"};
    float* data = const_cast<float*>(rows);  // only read, as in write_tile
    for (int c = 0; c < 4; ++c) frame.insert(kNames[c], Imf::Slice(Imf::FLOAT, slice_base(data, c, box, width), xs, ys));
    file_->exr->setFrameBuffer(frame);
    file_->exr->writeTiles(0, layout_.tiles_x(level) - 1, ty, ty, level);
  } catch (const std::exception& e) {
    throw UserError(file_->shown_path.string() + ": cannot write EXR: " + detail::openexr_message(e.what()));
  }
}

}  // namespace proctex::image
