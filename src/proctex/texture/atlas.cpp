#include "proctex/texture/atlas.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <string>

#include "proctex/base/error.h"
#include "proctex/base/parallel.h"
#include "proctex/texture/detail/atlas_mesh.h"
#include "proctex/texture/detail/uv_raster.h"
#include "proctex/texture/evaluator.h"

namespace proctex::texture {

namespace {

using detail::AtlasChannels;
using detail::AtlasMesh;

constexpr std::uint32_t kNoTriangle = 0xffffffffu;
constexpr std::uint32_t kHelperLane = 0xffffffffu;
// One work unit is two texel rows (2n sample rows, n rows of quads), as in bake.cpp; a chunk of
// units shares one executor and one bin of triangles (AtlasMesh), rasterised in bands.
constexpr std::size_t kUnitsPerChunk = 8;
// Lanes shaded per executor run at most (a 2048-texel row of quads at 1 spp).
constexpr std::size_t kLanesPerBatch = 4096;

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

// One chunk's lanes: up to kLanesPerBatch samples, gathered as (triangle, sample position),
// then interpolated into surface points, shaded, and added to their texels.
struct Lanes {
  std::size_t count = 0;
  std::vector<float> planes;
  float *P[3], *N[3], *I[3], *uv[2], *Cd[4], *barycentric[3], *color[4], *opacity;
  std::vector<std::uint32_t> triangle;   // the triangle whose plane the lane lies on
  std::vector<std::uint32_t> sample_x;   // the sample's column
  std::vector<std::uint8_t> upper;       // 1: the quad row's upper sample row
  std::vector<std::uint8_t> covered;     // 0: a helper lane
  std::vector<std::uint32_t> texel;      // index into the unit's accumulator, or kHelperLane
  std::vector<float> field_storage;
  std::vector<float*> field_planes;
  std::vector<vm::FieldInput> fields;

  Lanes() {
    constexpr std::size_t kPlanes = 3 + 3 + 3 + 2 + 4 + 3 + 4 + 1;
    planes.assign(kPlanes * kLanesPerBatch, 0.0f);
    float* next = planes.data();
    auto take = [&] {
      float* plane = next;
      next += kLanesPerBatch;
      return plane;
    };
    for (auto& p : P) p = take();
    for (auto& p : N) p = take();
    for (auto& p : I) p = take();
    for (auto& p : uv) p = take();
    for (auto& p : Cd) p = take();
    for (auto& p : barycentric) p = take();
    for (auto& p : color) p = take();
    opacity = take();
    for (auto* v : {&triangle, &sample_x, &texel}) v->resize(kLanesPerBatch);
    for (auto* v : {&upper, &covered}) v->resize(kLanesPerBatch);
  }

  void reset(const std::vector<std::string>& field_names) {
    count = 0;
    field_storage.resize(field_names.size() * kLanesPerBatch);
    field_planes.clear();
    fields.clear();
    for (std::size_t k = 0; k < field_names.size(); ++k) {
      field_planes.push_back(field_storage.data() + k * kLanesPerBatch);
      fields.push_back({field_names[k], field_planes.back()});
    }
  }
};

// Sums of a unit's (two texel rows') covered samples.
struct Accumulator {
  std::vector<float> sum;              // RGBA per texel
  std::vector<std::uint32_t> samples;  // covered samples per texel
  void resize(std::size_t texels) {
    sum.resize(texels * 4);
    samples.resize(texels);
  }
  void clear() {
    std::fill(sum.begin(), sum.end(), 0.0f);
    std::fill(samples.begin(), samples.end(), 0u);
  }
};

// A chunk's buffers, kept in a pool across chunks and bakes: fresh pages cost more to fault in
// (on the virtual machines this runs on) than a simple texture costs to shade. (Not
// thread_local: a fill_fields that runs parallel work could have this thread start another
// chunk while it waits.)
struct Scratch {
  Lanes lanes;
  Accumulator accumulator;
  std::vector<std::uint32_t> owner;
};

class ScratchPool {
 public:
  std::unique_ptr<Scratch> take() {
    const std::lock_guard lock(mutex_);
    if (free_.empty()) return std::make_unique<Scratch>();
    std::unique_ptr<Scratch> scratch = std::move(free_.back());
    free_.pop_back();
    return scratch;
  }
  void give(std::unique_ptr<Scratch> scratch) {
    const std::lock_guard lock(mutex_);
    if (free_.size() < static_cast<std::size_t>(2 * hardware_threads()))
      free_.push_back(std::move(scratch));
  }

 private:
  std::mutex mutex_;
  std::vector<std::unique_ptr<Scratch>> free_;
};

ScratchPool& scratch_pool() {
  static ScratchPool pool;
  return pool;
}

// The state of a chunk of units.
struct ChunkState {
  Evaluator evaluator;
  Lanes& lanes;
  Accumulator& accumulator;
  // The triangle covering each sample of sample rows [band_begin, band_end), or kNoTriangle,
  // row by row, sample_width + 1 per row (the last, past the grid, always kNoTriangle).
  std::vector<std::uint32_t>& owner;
  std::size_t chunk = 0;
  std::size_t band_begin = 0, band_end = 0;
  std::size_t upper_row = 0;   // the current quad row's upper sample row
  float v[2] = {0.0f, 0.0f};  // its lower and upper sample rows' v
  std::size_t overlapping = 0;
  // At 1 spp a covered lane is its texel: flush() writes it straight into the result.
  AtlasImage* result = nullptr;
  std::size_t unit_texel = 0;  // the result's index of the current unit's first texel
  std::size_t covered_texels = 0;
};

class AtlasBaker {
 public:
  AtlasBaker(const Texture& texture, const vm::ParameterValues& parameters,
             const mesh::TriangleMesh& mesh, const AtlasOptions& options)
      : options_(options),
        n_(static_cast<std::size_t>(options.spp)),
        width_(static_cast<std::size_t>(options.width)),
        height_(static_cast<std::size_t>(options.height)),
        sample_width_(width_ * n_),
        sample_height_(height_ * n_),
        units_((height_ + 1) / 2),
        channels_(texture.program(), !options.fields.empty(), !mesh.colors.empty()),
        band_rows_(band_rows(sample_width_)),
        prepared_(mesh, channels_, sample_width_, sample_height_, kUnitsPerChunk * 2 * n_,
                  (units_ + kUnitsPerChunk - 1) / kUnitsPerChunk, options.threads),
        texture_(texture),
        parameters_(parameters) {
    evaluator_options_.max_iterations = options.max_iterations;
    evaluator_options_.reference = options.reference;
    evaluator_options_.time = options.time;
    // Per sample column (one past the grid for a quad's helper): its u, and its texel column.
    sample_u_.resize(sample_width_ + 1);
    texel_column_.resize(sample_width_ + 1);
    for (std::size_t sx = 0; sx <= sample_width_; ++sx) {
      sample_u_[sx] = (static_cast<float>(sx) + 0.5f) / static_cast<float>(sample_width_);
      texel_column_[sx] = static_cast<std::uint32_t>(std::min(sx / n_, width_ - 1));
    }
  }

  void run(AtlasImage& result) {
    // The rows baked: all, or a band with the rows its gutter reads, out to whole chunks (each
    // chunk rasterises its triangles from its first row, so a chunk is baked whole or not at all).
    const std::size_t band_first = static_cast<std::size_t>(options_.first_row);
    const std::size_t band_rows = options_.row_count > 0 ? static_cast<std::size_t>(options_.row_count) : height_;
    const std::size_t gutter = static_cast<std::size_t>(std::max(0, options_.gutter));
    const std::size_t rows_per_chunk = 2 * kUnitsPerChunk;
    const std::size_t first_chunk = (band_first - std::min(band_first, gutter)) / rows_per_chunk;
    const std::size_t last_chunk = (std::min(height_, band_first + band_rows + gutter) + rows_per_chunk - 1) / rows_per_chunk;
    row_offset_ = first_chunk * rows_per_chunk;
    const std::size_t held_rows = std::min(height_, last_chunk * rows_per_chunk) - row_offset_;
    const std::size_t first_unit = first_chunk * kUnitsPerChunk;
    const std::size_t units = std::min(units_, last_chunk * kUnitsPerChunk) - first_unit;
    image::Image& image = result.image;
    if (image.width != options_.width || image.height != static_cast<int>(held_rows) || image.channels != 4)
      image = image::Image(options_.width, static_cast<int>(held_rows), 4);
    result.covered_samples.resize(width_ * held_rows);  // every texel is written
    std::atomic<std::size_t> overlapping{0}, covered{0};
    parallel_for_chunks(units, kUnitsPerChunk, options_.threads,
                        [&](std::size_t chunk_begin, std::size_t chunk_end) {
                          const std::size_t begin = first_unit + chunk_begin, end = first_unit + chunk_end;
                          std::unique_ptr<Scratch> scratch = scratch_pool().take();
                          scratch->lanes.reset(options_.fields);
                          scratch->accumulator.resize(2 * width_);
                          scratch->owner.resize(band_rows_ * (sample_width_ + 1));
                          ChunkState state{Evaluator(texture_, parameters_, evaluator_options_),
                                           scratch->lanes, scratch->accumulator, scratch->owner};
                          state.result = &result;
                          state.chunk = begin / kUnitsPerChunk;
                          for (std::size_t unit = begin; unit < end; ++unit) bake_unit(unit, state);
                          overlapping += state.overlapping;
                          covered += state.covered_texels;
                          scratch_pool().give(std::move(scratch));
                        });
    result.overlapping_samples = overlapping;
    result.covered_texels = covered;
    fill_gutter(result.image, result.covered_samples, options_.gutter, options_.threads);
    if (held_rows != band_rows) keep_band(result, band_first - row_offset_, band_rows);
  }

  // The band's rows of what was baked, and its covered texels.
  void keep_band(AtlasImage& result, std::size_t first, std::size_t rows) const {
    image::Image band(static_cast<int>(width_), static_cast<int>(rows), 4);
    std::copy_n(result.image.pixels.begin() + static_cast<std::ptrdiff_t>(first * width_ * 4), rows * width_ * 4, band.pixels.begin());
    result.image = std::move(band);
    std::vector<std::uint16_t> covered(result.covered_samples.begin() + static_cast<std::ptrdiff_t>(first * width_),
                                       result.covered_samples.begin() + static_cast<std::ptrdiff_t>((first + rows) * width_));
    result.covered_samples = std::move(covered);
    result.covered_texels = static_cast<std::size_t>(
        std::count_if(result.covered_samples.begin(), result.covered_samples.end(), [](std::uint16_t s) { return s > 0; }));
  }

 private:
  // Two texel rows.
  void bake_unit(std::size_t unit, ChunkState& state) const {
    AtlasImage& result = *state.result;
    state.unit_texel = (unit * 2 - row_offset_) * width_;
    const std::size_t texels = std::min(2 * width_, result.covered_samples.size() - state.unit_texel);
    if (n_ == 1)
      std::fill_n(&result.covered_samples[state.unit_texel], texels, std::uint16_t{0});
    else
      state.accumulator.clear();
    for (std::size_t quad_row = 0; quad_row < n_; ++quad_row) {
      // Sample rows from the top; `upper` is window y + 1 (lanes 2 and 3 of each quad).
      const std::size_t upper = unit * 2 * n_ + 2 * quad_row;
      if (upper + 2 > state.band_end) rasterize_band(upper, state);
      gather(unit, upper, state);
    }
    if (n_ > 1) {
      state.covered_texels += resolve(unit, state.accumulator, result);
    } else {
      // The texels no lane wrote (cheaper than clearing every texel first).
      float* pixels = &result.image.pixels[state.unit_texel * 4];
      const std::uint16_t* covered = &result.covered_samples[state.unit_texel];
      for (std::size_t i = 0; i < texels; ++i)
        if (covered[i] == 0) std::fill_n(pixels + 4 * i, 4, 0.0f);
    }
  }

  // Sample rows rasterised at once: a band of up to 32 (within a chunk), in a buffer of about
  // 4 MB at most.
  static std::size_t band_rows(std::size_t sample_width) {
    const std::size_t rows = (std::size_t{1} << 20) / (sample_width + 1);
    return std::clamp<std::size_t>(rows & ~std::size_t{1}, 2, 32);
  }

  // Rasterises the chunk's triangles over sample rows [first, first + band_rows) of its rows.
  void rasterize_band(std::size_t first, ChunkState& state) const {
    const std::size_t chunk_end = std::min(units_, (state.chunk + 1) * kUnitsPerChunk) * 2 * n_;
    state.band_begin = first;
    state.band_end = std::min(first + band_rows_, chunk_end);
    std::vector<std::uint32_t>& owner = state.owner;
    std::fill(owner.begin(), owner.end(), kNoTriangle);
    const std::size_t stride = sample_width_ + 1;
    const int band_begin = static_cast<int>(first);
    const int band_end = static_cast<int>(std::min(state.band_end, sample_height_));
    std::size_t overlapping = 0;
    const std::size_t bin = state.chunk;
    for (std::size_t k = prepared_.bin_start[bin]; k < prepared_.bin_start[bin + 1]; ++k) {
      const std::uint32_t t = prepared_.bin_triangles[k];
      const detail::UvRasterTriangle& tri = prepared_.raster[t];
      const int y_begin = std::max(tri.y0, band_begin), y_end = std::min(tri.y1, band_end);
      if (y_begin >= y_end) continue;
      detail::scan_rows(tri, y_begin, y_end, [&](int x, int y, bool inside) {
        // The lowest-numbered triangle keeps a sample (bins are in triangle order).
        std::uint32_t& sample = owner[static_cast<std::size_t>(y - band_begin) * stride +
                                      static_cast<std::size_t>(x)];
        const std::uint32_t current = sample;
        const bool taken = current != kNoTriangle;
        sample = inside && !taken ? t : current;
        overlapping += inside && taken ? 1 : 0;
      });
    }
    state.overlapping += overlapping;
  }

  // Every quad of the row pair with a covered sample becomes four lanes: the covered samples,
  // and helper lanes on the plane of the quad's first covered sample's triangle.
  void gather(std::size_t unit, std::size_t upper, ChunkState& state) const {
    const std::size_t lower = upper + 1;
    const std::size_t stride = sample_width_ + 1;
    const std::uint32_t* upper_row = state.owner.data() + (upper - state.band_begin) * stride;
    const std::uint32_t* lower_row = upper_row + stride;
    // The accumulator's row of each sample row (meaningful for rows inside the grid).
    const std::uint32_t texel_row[2] = {
        static_cast<std::uint32_t>((std::min(lower, sample_height_ - 1) / n_ - unit * 2) * width_),
        static_cast<std::uint32_t>((upper / n_ - unit * 2) * width_)};
    Lanes& lanes = state.lanes;
    state.upper_row = upper;
    state.v[0] = sample_v(lower);
    state.v[1] = sample_v(upper);
    for (std::size_t x = 0; x < sample_width_; x += 2) {
      // Lanes (x, y), (x+1, y), (x, y+1), (x+1, y+1), window y up: the lower row first.
      const std::uint32_t quad[4] = {lower_row[x], lower_row[x + 1], upper_row[x], upper_row[x + 1]};
      if ((quad[0] & quad[1] & quad[2] & quad[3]) == kNoTriangle) continue;
      if (lanes.count + 4 > kLanesPerBatch) flush(state);
      int first = 0;
      while (quad[first] == kNoTriangle) ++first;
      for (int k = 0; k < 4; ++k) {
        const std::size_t lane = lanes.count + static_cast<std::size_t>(k);
        const std::size_t sx = x + (k & 1);
        const bool covered = quad[k] != kNoTriangle;
        lanes.triangle[lane] = covered ? quad[k] : quad[first];
        lanes.sample_x[lane] = static_cast<std::uint32_t>(sx);
        lanes.upper[lane] = static_cast<std::uint8_t>(k >> 1);
        lanes.covered[lane] = covered ? 1 : 0;
        lanes.texel[lane] = covered ? texel_row[k >> 1] + texel_column_[sx] : kHelperLane;
      }
      lanes.count += 4;
    }
    flush(state);  // a batch holds one quad row's lanes: v is per row
  }

  float sample_v(std::size_t sy) const {
    return 1.0f - (static_cast<float>(sy) + 0.5f) / static_cast<float>(sample_height_);
  }

  // The gathered lanes' surface points: each lane's triangle's planes at its sample's centre
  // (outside the triangle, for a helper lane, they extrapolate). One loop per quantity, over
  // plain arrays, so that nothing the compiler must assume aliased is reloaded.
  template <int kScalars>
  void interpolate_planes(const Lanes& lanes, std::size_t upper_row, int first,
                          float* const* out) const {
    const std::size_t count = lanes.count;
    const std::uint32_t* __restrict triangle = lanes.triangle.data();
    const std::uint32_t* __restrict sample_x = lanes.sample_x.data();
    const std::uint8_t* __restrict upper = lanes.upper.data();
    const float* __restrict records = prepared_.records.data() + 3 * first;
    const std::int32_t* __restrict origins = prepared_.origins.data();
    const std::size_t stride = prepared_.stride;
    const auto lower_row = static_cast<std::int32_t>(upper_row + 1);
    float* __restrict planes[kScalars];
    for (int c = 0; c < kScalars; ++c) planes[c] = out[c];
    for (std::size_t k = 0; k < count; ++k) {
      const std::uint32_t t = triangle[k];
      const float dx = static_cast<float>(static_cast<std::int32_t>(sample_x[k]) - origins[2 * t]);
      const float dy = static_cast<float>(lower_row - upper[k] - origins[2 * t + 1]);
      const float* r = records + t * stride;
      for (int c = 0; c < kScalars; ++c)
        planes[c][k] = r[3 * c] + r[3 * c + 1] * dx + r[3 * c + 2] * dy;
    }
  }

  void interpolate(Lanes& lanes, std::size_t upper_row) const {
    const std::size_t count = lanes.count;
    if (channels_.p >= 0) interpolate_planes<3>(lanes, upper_row, channels_.p, lanes.P);
    if (channels_.n >= 0) {
      interpolate_planes<3>(lanes, upper_row, channels_.n, lanes.N);
      float* __restrict nx = lanes.N[0];
      float* __restrict ny = lanes.N[1];
      float* __restrict nz = lanes.N[2];
      for (std::size_t k = 0; k < count; ++k) {
        const float length2 = nx[k] * nx[k] + ny[k] * ny[k] + nz[k] * nz[k];
        const bool zero = !(length2 > 0.0f);
        const float scale = zero ? 0.0f : 1.0f / std::sqrt(zero ? 1.0f : length2);
        nx[k] *= scale;
        ny[k] *= scale;
        nz[k] = zero ? 1.0f : nz[k] * scale;
      }
    }
    if (channels_.I)
      for (int c = 0; c < 3; ++c) {
        const float* __restrict n = lanes.N[c];
        float* __restrict i = lanes.I[c];
        for (std::size_t k = 0; k < count; ++k) i[k] = -n[k];
      }
    if (channels_.uv) {
      const std::uint32_t* __restrict sample_x = lanes.sample_x.data();
      float* __restrict u = lanes.uv[0];
      const float* __restrict sample_u = sample_u_.data();
      for (std::size_t k = 0; k < count; ++k) u[k] = sample_u[sample_x[k]];
    }
    if (channels_.cd >= 0) interpolate_planes<4>(lanes, upper_row, channels_.cd, lanes.Cd);
    if (channels_.weights >= 0)
      interpolate_planes<3>(lanes, upper_row, channels_.weights, lanes.barycentric);
  }

  // Shades the gathered lanes (one quad row's) and adds each covered one to its texel, in lane
  // order.
  void flush(ChunkState& state) const {
    Lanes& lanes = state.lanes;
    if (lanes.count == 0) return;
    interpolate(lanes, state.upper_row);
    vm::ShadingBatch batch;
    batch.count = lanes.count;
    batch.quads = true;
    for (int c = 0; c < 3; ++c) {
      if (channels_.P) batch.P[c] = batch.Pref[c] = lanes.P[c];
      if (channels_.N) batch.N[c] = lanes.N[c];
      if (channels_.I) batch.I[c] = lanes.I[c];
    }
    if (channels_.uv) {
      float* __restrict v = lanes.uv[1];
      const std::uint8_t* __restrict upper = lanes.upper.data();
      for (std::size_t k = 0; k < lanes.count; ++k) v[k] = state.v[upper[k]];
      batch.uv[0] = lanes.uv[0];
      batch.uv[1] = lanes.uv[1];
    }
    if (channels_.cd >= 0)
      for (int c = 0; c < 4; ++c) batch.Cd[c] = lanes.Cd[c];
    if (!lanes.fields.empty()) {
      SurfaceBatch points;
      points.count = lanes.count;
      for (int c = 0; c < 3; ++c) {
        points.P[c] = lanes.P[c];
        points.N[c] = lanes.N[c];
        points.barycentric[c] = lanes.barycentric[c];
      }
      points.uv[0] = lanes.uv[0];
      points.uv[1] = lanes.uv[1];
      points.triangle = lanes.triangle.data();
      points.covered = lanes.covered.data();
      options_.fill_fields(points, lanes.field_planes);
      batch.fields = lanes.fields;
    }
    vm::OutputBatch out;
    for (int c = 0; c < 4; ++c) out.color[c] = lanes.color[c];
    out.opacity = lanes.opacity;
    state.evaluator.run(batch, out);
    if (n_ == 1)
      store_texels(state);
    else
      accumulate(state);
    lanes.count = 0;
  }

  // 1 spp: each covered lane is its texel's value.
  void store_texels(ChunkState& state) const {
    const Lanes& lanes = state.lanes;
    float* __restrict pixels = &state.result->image.pixels[state.unit_texel * 4];
    std::uint16_t* __restrict covered = &state.result->covered_samples[state.unit_texel];
    const float* __restrict r = lanes.color[0];
    const float* __restrict g = lanes.color[1];
    const float* __restrict b = lanes.color[2];
    const float* __restrict a = lanes.color[3];
    const float* __restrict opacity = lanes.opacity;
    std::size_t stored = 0;
    for (std::size_t lane = 0; lane < lanes.count; ++lane) {
      const std::uint32_t texel = lanes.texel[lane];
      if (texel == kHelperLane) continue;
      float* pixel = pixels + static_cast<std::size_t>(texel) * 4;
      pixel[0] = r[lane];
      pixel[1] = g[lane];
      pixel[2] = b[lane];
      pixel[3] = a[lane] * opacity[lane];
      covered[texel] = 1;
      ++stored;
    }
    state.covered_texels += stored;
  }

  // n x n spp: each covered lane adds to its texel's sums, in lane order.
  void accumulate(ChunkState& state) const {
    const Lanes& lanes = state.lanes;
    Accumulator& accumulator = state.accumulator;
    for (std::size_t lane = 0; lane < lanes.count; ++lane) {
      const std::uint32_t texel = lanes.texel[lane];
      if (texel == kHelperLane) continue;
      float* sum = &accumulator.sum[static_cast<std::size_t>(texel) * 4];
      sum[0] += lanes.color[0][lane];
      sum[1] += lanes.color[1][lane];
      sum[2] += lanes.color[2][lane];
      sum[3] += lanes.color[3][lane] * lanes.opacity[lane];
      ++accumulator.samples[texel];
    }
  }

  // The unit's texels: the mean of their covered samples. Returns the texels with one.
  std::size_t resolve(std::size_t unit, const Accumulator& accumulator, AtlasImage& result) const {
    std::size_t covered_texels = 0;
    for (std::size_t r = 0; r < 2 && unit * 2 + r < height_; ++r) {
      const std::size_t row = unit * 2 + r - row_offset_;  // in the rows held
      float* pixels = &result.image.pixels[row * width_ * 4];
      std::uint16_t* covered = &result.covered_samples[row * width_];
      for (std::size_t i = 0; i < width_; ++i) {
        const std::uint32_t samples = accumulator.samples[r * width_ + i];
        covered[i] = static_cast<std::uint16_t>(samples);
        const float* sum = &accumulator.sum[(r * width_ + i) * 4];
        const float count = static_cast<float>(std::max(samples, 1u));
        for (int c = 0; c < 4; ++c) pixels[i * 4 + c] = samples <= 1 ? sum[c] : sum[c] / count;
        covered_texels += samples > 0 ? 1 : 0;
      }
    }
    return covered_texels;
  }

  const AtlasOptions& options_;
  const std::size_t n_, width_, height_, sample_width_, sample_height_, units_;
  const AtlasChannels channels_;
  const std::size_t band_rows_;
  const AtlasMesh prepared_;
  const Texture& texture_;
  const vm::ParameterValues& parameters_;
  EvaluatorOptions evaluator_options_;
  std::vector<float> sample_u_;
  std::vector<std::uint32_t> texel_column_;
  std::size_t row_offset_ = 0;  // the first row baked (the result's row 0)
};

}  // namespace

void check_atlas_options(const AtlasOptions& options) {
  const std::string size = std::to_string(options.width) + "x" + std::to_string(options.height);
  if (options.width < 1 || options.height < 1 || options.width > kMaxAtlasSide ||
      options.height > kMaxAtlasSide)
    throw UserError("size " + size + ": width and height must be 1 to " +
                    std::to_string(kMaxAtlasSide));
  if (static_cast<std::int64_t>(options.width) * options.height > kMaxAtlasTexels)
    throw UserError("size " + size + ": at most " + std::to_string(kMaxAtlasTexels) +
                    " texels (16384x16384)");
  if (options.spp < 1 || options.spp > kMaxAtlasSpp)
    throw UserError("spp " + std::to_string(options.spp) + ": must be 1 to " +
                    std::to_string(kMaxAtlasSpp));
  if (options.gutter < 0 || options.gutter > kMaxAtlasGutter)
    throw UserError("gutter " + std::to_string(options.gutter) + ": must be 0 to " +
                    std::to_string(kMaxAtlasGutter));
  if (!options.fields.empty() && !options.fill_fields)
    throw std::invalid_argument("AtlasOptions: fields without fill_fields");
}

void check_atlas_rows(const AtlasOptions& options) {
  if (options.first_row < 0 || options.row_count < 0 || options.first_row + std::max(options.row_count, 1) > options.height)
    throw UserError("rows " + std::to_string(options.first_row) + " + " + std::to_string(options.row_count) +
                    ": a band of the atlas's rows must lie inside it");
}

void check_atlas_mesh(const mesh::TriangleMesh& mesh, const std::string& mesh_name) {
  const std::size_t vertices = mesh.positions.size();
  const auto counts = [&] { return " but " + std::to_string(vertices) + " vertices"; };
  if (mesh.uv.empty())
    throw UserError(mesh_name +
                    ": the mesh has no texture coordinates (uv); an atlas bake needs a UV layout");
  if (mesh.uv.size() != vertices)
    throw UserError(mesh_name + ": the mesh has " + std::to_string(mesh.uv.size()) + " uv" + counts());
  if (!mesh.normals.empty() && mesh.normals.size() != vertices)
    throw UserError(mesh_name + ": the mesh has " + std::to_string(mesh.normals.size()) +
                    " normals" + counts());
  if (!mesh.colors.empty() && mesh.colors.size() != vertices)
    throw UserError(mesh_name + ": the mesh has " + std::to_string(mesh.colors.size()) +
                    " colours" + counts());
  if (mesh.triangles.empty()) throw UserError(mesh_name + ": the mesh has no triangles");
  for (std::size_t k = 0; k < vertices; ++k) {
    const Vec2f uv = mesh.uv[k];
    const Vec3f p = mesh.positions[k];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw UserError(mesh_name + ": the position of vertex " + std::to_string(k) +
                      " is not finite");
    const auto where = [&] {
      return mesh_name + ": the uv of vertex " + std::to_string(k) + ", (" + number(uv[0]) +
             ", " + number(uv[1]) + "),";
    };
    if (!std::isfinite(uv[0]) || !std::isfinite(uv[1])) throw UserError(where() + " is not finite");
    if (std::abs(uv[0]) > detail::kMaxUvMagnitude || std::abs(uv[1]) > detail::kMaxUvMagnitude)
      throw UserError(where() + " is out of range (|u| and |v| must be at most " +
                      number(detail::kMaxUvMagnitude) + ")");
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (std::uint32_t v : mesh.triangles[t])
      if (v >= vertices)
        throw UserError(mesh_name + ": triangle " + std::to_string(t) + " refers to vertex " +
                        std::to_string(v) + ", but the mesh has " + std::to_string(vertices) +
                        " vertices");
}

AtlasImage bake_atlas(const Texture& texture, const vm::ParameterValues& parameters,
                      const mesh::TriangleMesh& mesh, const AtlasOptions& options,
                      const std::string& mesh_name) {
  AtlasImage atlas;
  bake_atlas_into(texture, parameters, mesh, options, atlas, mesh_name);
  return atlas;
}

void bake_atlas_into(const Texture& texture, const vm::ParameterValues& parameters,
                     const mesh::TriangleMesh& mesh, const AtlasOptions& options,
                     AtlasImage& atlas, const std::string& mesh_name) {
  check_atlas_options(options);
  check_atlas_rows(options);
  check_atlas_mesh(mesh, mesh_name);
  AtlasBaker baker(texture, parameters, mesh, options);
  baker.run(atlas);
}

}  // namespace proctex::texture
