#include "proctex/render/renderer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <future>
#include <memory>
#include <mutex>

#include "proctex/base/error.h"
#include "proctex/base/float_mode.h"
#include "proctex/base/hash.h"
#include "proctex/base/parallel.h"
#include "proctex/render/camera.h"
#include "proctex/render/detail/embree_scene.h"
#include "proctex/render/detail/shading.h"
#include "proctex/render/detail/tile_merge.h"
#include "proctex/render/film.h"

namespace proctex::render {
namespace {

using detail::kTile;

// Within a film tile (detail/tile_merge.h), camera rays are traced kBlock x kBlock pixels at a
// time. The two sizes trade different costs: a tile's film buffer and its merge cost per tile,
// so tiles should be large; a generation's rays, hits and VM planes should stay in the core's
// cache (a 16x16-pixel block at 9 samples per pixel did not, and ran 1.4x slower than 8x8).
constexpr int kBlock = 8;

// The camera rays of one block: spp x spp strata per pixel; within a stratum, one jitter per
// 2x2 quad, so the quad's four rays are exactly one pixel apart. Lane order is the VM's: the
// lower row first (y up), then the row above.
void camera_rays(const CameraRays& camera, int x0, int y0, int width, int height, int spp,
                 detail::Generation& gen, std::vector<Sample>& samples) {
  // Sized once and filled in place: growing four vectors ray by ray was a tenth of the time.
  const std::size_t count = static_cast<std::size_t>(kBlock * kBlock * spp * spp);
  gen.quads = true;
  gen.depth = 0;
  gen.rays.resize(count);
  gen.sample.resize(count);
  gen.throughput.assign(count, vec3(1.0f, 1.0f, 1.0f));
  samples.resize(count);
  const Vec3f origin = camera.origin();
  std::size_t i = 0;
  for (int sy = 0; sy < spp; ++sy) {
    for (int sx = 0; sx < spp; ++sx) {
      for (int qy = y0; qy < y0 + kBlock; qy += 2) {
        for (int qx = x0; qx < x0 + kBlock; qx += 2) {
          SplitMix64 random(mix64((static_cast<std::uint64_t>(qy) << 40) ^
                                  (static_cast<std::uint64_t>(qx) << 16) ^
                                  static_cast<std::uint64_t>(sy * spp + sx)));
          const float jx = (static_cast<float>(sx) + random.uniform()) / static_cast<float>(spp);
          const float jy = (static_cast<float>(sy) + random.uniform()) / static_cast<float>(spp);
          const int lane_x[4] = {0, 1, 0, 1}, lane_y[4] = {1, 1, 0, 0};
          for (int lane = 0; lane < 4; ++lane) {
            const int px = qx + lane_x[lane], py = qy + lane_y[lane];
            Sample& s = samples[i];
            s = Sample{};
            s.x = static_cast<float>(px) + jx;
            s.y = static_cast<float>(py) + jy;
            s.on_film = px < width && py < height;
            detail::set_ray(gen.rays[i], origin, camera.direction(s.x, s.y), 0.0f);
            gen.sample[i] = static_cast<int>(i);
            ++i;
          }
        }
      }
    }
  }
}

}  // namespace

RenderResult render(const Scene& scene, const RenderOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const Settings& settings = scene.settings;
  // The output images are zero-filled while the scene is prepared: on machines with slow page
  // faults, filling them took as long as preparing the scene.
  std::future<FilmImages> allocated = std::async(std::launch::async, [&] {
    return FilmImages::allocate(settings.width, settings.height, options.aovs);
  });
  texture::FrameInputs frame;
  frame.width = settings.width;
  frame.height = settings.height;
  frame.time = options.time;
  frame.time_delta = options.time_delta;
  frame.frame = options.frame;
  frame.mouse = options.mouse;
  const detail::PreparedScene prepared = detail::prepare(scene, frame);
  const detail::EmbreeScene embree(prepared);
  const CameraRays camera(scene.camera, settings.width, settings.height);
  const Filter filter(settings.filter);
  const int channels = options.aovs ? kFilmChannels : kColorChannels;
  const detail::TileGrid grid(settings.width, settings.height);
  const std::size_t tiles = grid.count();
  Film film(settings.width, settings.height, channels);
  FilmImages images = allocated.get();
  detail::OrderedMerge merge(grid, filter, channels, film, images);
  // With RenderOptions::rows, the tiles that add nothing to those rows are merged empty (adding
  // zeros), so that every pixel of the band is summed as in the whole image.
  const int band_first = options.rows ? options.rows->first : 0;
  const int band_last = options.rows ? options.rows->first + options.rows->count : settings.height;
  if (band_first < 0 || band_last > settings.height || band_last <= band_first)
    throw UserError("rows " + std::to_string(band_first) + " to " + std::to_string(band_last - 1) + " are not rows of the " +
                    std::to_string(settings.height) + "-row image");
  // Blocks of rows whose samples' filter footprint misses the band are not traced either: a
  // pixel's sum is formed from the same samples in the same order without them.
  const int margin = static_cast<int>(std::ceil(filter.radius()));
  const auto reaches_band = [&](int y0, int rows) { return y0 + rows + margin > band_first && y0 - margin < band_last; };
  std::atomic<double> rays{0.0};
  std::atomic<int> done{0};
  std::atomic<std::size_t> next_tile{0};
  std::mutex progress_mutex;

  // Texture evaluators are kept per thread and reused from tile to tile: making one allocates
  // the VM's register planes, and on this kind of machine the page faults cost more than a tile.
  std::mutex pool_mutex;
  std::vector<std::unique_ptr<detail::Shaders>> pool;
  auto acquire = [&] {
    std::lock_guard lock(pool_mutex);
    if (pool.empty()) return std::make_unique<detail::Shaders>(prepared, options.time);
    auto shaders = std::move(pool.back());
    pool.pop_back();
    return shaders;
  };
  // Blocks whose pyramid of camera rays misses the scene's bounds skip tracing (where the
  // background is a plain colour; a sky texture still needs its directions).
  const detail::SceneBounds bounds = embree.bounds();
  const bool plain_background = !prepared.sky.texture;
  const Vec3f background = scene.background.color;
  auto trace_block = [&](detail::Generation& first, detail::Generation& spare,
                         std::vector<Sample>& samples, detail::Shaders& shaders,
                         detail::ShadeStats& stats) {
    detail::Generation* gen = &first;
    detail::Generation* next = &spare;
    while (gen->size() > 0) {
      detail::shade(prepared, embree.handle(), shaders, *gen, *next, samples, stats);
      std::swap(gen, next);
    }
  };
  // One worker per thread, each taking the next tile in order: tiles then finish nearly in
  // order, and few wait to be merged.
  const int workers = options.threads > 0 ? options.threads : hardware_threads();
  parallel_for_chunks(static_cast<std::size_t>(workers), 1, workers,
                      [&](std::size_t, std::size_t) {
    const FlushDenormals flush;  // see float_mode.h
    std::unique_ptr<detail::Shaders> owned = acquire();
    detail::Shaders& shaders = *owned;
    // Kept per thread, like the shading scratch (see shading.cpp).
    thread_local std::vector<Sample> samples;
    thread_local detail::Generation ping, pong;
    for (std::size_t t = next_tile++; t < tiles; t = next_tile++) {
      const int x0 = grid.x0(t), y0 = grid.y0(t);
      const int x1 = std::min(x0 + kTile, settings.width);
      const int y1 = std::min(y0 + kTile, settings.height);
      std::unique_ptr<TileFilm> tile = merge.acquire(t);
      detail::ShadeStats stats;
      for (int by = y0; by < y1; by += kBlock) {
        if (!reaches_band(by, std::min(kBlock, y1 - by))) continue;
        for (int bx = x0; bx < x1; bx += kBlock) {
          camera_rays(camera, bx, by, settings.width, settings.height, settings.spp, ping,
                      samples);
          if (plain_background &&
              !camera.may_reach(static_cast<float>(bx), static_cast<float>(by),
                                static_cast<float>(bx + kBlock), static_cast<float>(by + kBlock),
                                bounds.lower, bounds.upper)) {
            // Every ray of the block misses the scene: it sees the background, as shade()
            // would find after asking Embree. They count as traced.
            stats.rays += static_cast<double>(samples.size());
            for (Sample& s : samples)
              for (int c = 0; c < 3; ++c) s.value[c] += background[c];
          } else {
            trace_block(ping, pong, samples, shaders, stats);
          }
          tile->add_all(samples);
        }
      }
      merge.finish(t, std::move(tile));
      double expected = rays.load();
      while (!rays.compare_exchange_weak(expected, expected + stats.rays)) {
      }
      const int finished = ++done;
      if (options.progress) {
        std::lock_guard lock(progress_mutex);
        options.progress(finished, static_cast<int>(tiles));
      }
    }
    std::lock_guard lock(pool_mutex);
    pool.push_back(std::move(owned));
  });

  RenderResult result;
  const auto band = [&](image::Image& whole) {
    if (!options.rows || whole.pixels.empty()) return std::move(whole);
    image::Image rows(whole.width, options.rows->count, whole.channels);
    const std::size_t row = static_cast<std::size_t>(whole.width) * static_cast<std::size_t>(whole.channels);
    std::copy_n(whole.pixels.begin() + static_cast<std::ptrdiff_t>(row * static_cast<std::size_t>(band_first)),
                row * static_cast<std::size_t>(options.rows->count), rows.pixels.begin());
    return rows;
  };
  result.color = band(images.color);
  result.normal = band(images.normal);
  result.depth = band(images.depth);
  result.albedo = band(images.albedo);
  result.rays = rays.load();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace proctex::render
