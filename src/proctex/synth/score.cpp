#include "proctex/synth/score.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

#include "proctex/base/parallel.h"
#include "proctex/synth/neighbourhood.h"
#include "proctex/synth/search.h"

namespace proctex::synth {

namespace {

// Below one 8-bit step per value two neighbourhoods are the same picture; the ratios' floor.
constexpr double kDistanceFloor = 1.0 / 255.0;
constexpr int kHistogramBins = 8;
constexpr std::size_t kSamplesPerBlock = 4;
constexpr std::size_t kSearchChunk = 32;

const char* input_name(ScoreInput input) {
  switch (input) {
    case ScoreInput::exemplar: return "exemplar";
    case ScoreInput::output: return "output";
    case ScoreInput::coords: return "coordinate map";
  }
  return "input";
}

std::string size_text(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

struct Centre {
  int x = 0, y = 0;
};

// A regular grid over a w x h range of centres: ceil(w / s) * ceil(h / s) points.
std::size_t grid_count(int w, int h, int stride) {
  const std::size_t s = static_cast<std::size_t>(stride);
  return ((static_cast<std::size_t>(w) + s - 1) / s) * ((static_cast<std::size_t>(h) + s - 1) / s);
}

int smallest_stride(int w, int h, std::size_t budget) {
  int stride = 1;
  while (grid_count(w, h, stride) > budget) ++stride;
  return stride;
}

std::vector<Centre> grid_centres(int x0, int y0, int w, int h, int stride) {
  std::vector<Centre> out;
  for (int y = 0; y < h; y += stride)
    for (int x = 0; x < w; x += stride) out.push_back({x0 + x, y0 + y});
  return out;
}

// The exemplar's valid centres (square inside) as one vector each: index i is centre
// (r + i % valid_width, r + i / valid_width).
struct ExemplarNeighbourhoods {
  int radius = 0, valid_width = 0, valid_height = 0;
  VectorSet vectors;

  Centre centre(std::uint32_t index) const {
    return {radius + static_cast<int>(index % static_cast<std::uint32_t>(valid_width)),
            radius + static_cast<int>(index / static_cast<std::uint32_t>(valid_width))};
  }
};

ExemplarNeighbourhoods exemplar_neighbourhoods(const image::Image& exemplar, const std::vector<Offset>& offsets,
                                               int radius) {
  ExemplarNeighbourhoods out;
  out.radius = radius;
  out.valid_width = exemplar.width - 2 * radius;
  out.valid_height = exemplar.height - 2 * radius;
  out.vectors.dims = static_cast<int>(offsets.size()) * exemplar.channels;
  out.vectors.data.resize(static_cast<std::size_t>(out.valid_width) * static_cast<std::size_t>(out.valid_height) *
                          static_cast<std::size_t>(out.vectors.dims));
  std::size_t i = 0;
  for (int y = radius; y < exemplar.height - radius; ++y)
    for (int x = radius; x < exemplar.width - radius; ++x) gather(exemplar, x, y, offsets, Edges::mirror, out.vectors.row(i++));
  return out;
}

// The nearest exemplar neighbourhood of each centre's neighbourhood in `image`. With
// `leave_out`, the centres are the exemplar's own and every exemplar centre within its radius in
// both x and y is skipped (the leave-one-out rule); a centre with none left gets an infinite
// distance.
std::vector<Match> nearest_matches(const ExactSearch& search, const image::Image& image,
                                   const std::vector<Centre>& centres, const std::vector<Offset>& offsets,
                                   Edges edges, const ExemplarNeighbourhoods* leave_out, int threads) {
  std::vector<Match> matches(centres.size());
  const std::size_t dims = offsets.size() * static_cast<std::size_t>(image.channels);
  parallel_for_chunks(centres.size(), kSearchChunk, threads, [&](std::size_t begin, std::size_t end) {
    std::vector<float> query(dims);
    for (std::size_t i = begin; i < end; ++i) {
      const Centre c = centres[i];
      gather(image, c.x, c.y, offsets, edges, query.data());
      if (!leave_out) {
        matches[i] = search.nearest(query.data());
        continue;
      }
      const int r = leave_out->radius;
      matches[i] = search.nearest(query.data(), [&](std::uint32_t index) {
        const Centre other = leave_out->centre(index);
        return std::abs(other.x - c.x) <= r && std::abs(other.y - c.y) <= r;
      });
    }
  });
  return matches;
}

double rms(const Match& m, int dims) { return std::sqrt(std::max(0.0, static_cast<double>(m.distance2)) / dims); }

double mean_distance(const std::vector<Match>& matches, int dims) {
  double sum = 0.0;
  for (const Match& m : matches) sum += rms(m, dims);
  return matches.empty() ? 0.0 : sum / static_cast<double>(matches.size());
}

// Nearest rank: the ceil(p n)-th smallest.
double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  const std::size_t rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(values.size())));
  const std::size_t index = std::clamp<std::size_t>(rank, 1, values.size()) - 1;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(index), values.end());
  return values[index];
}

double leave_one_out_distance(const ExactSearch& search, const image::Image& exemplar,
                              const ExemplarNeighbourhoods& set, const std::vector<Offset>& offsets,
                              const ScoreOptions& options) {
  const int stride = smallest_stride(set.valid_width, set.valid_height, options.max_samples);
  const std::vector<Centre> centres = grid_centres(set.radius, set.radius, set.valid_width, set.valid_height, stride);
  const std::vector<Match> matches =
      nearest_matches(search, exemplar, centres, offsets, Edges::mirror, &set, options.threads);
  double sum = 0.0;
  std::size_t counted = 0;
  for (const Match& m : matches) {
    if (!std::isfinite(m.distance2)) continue;
    sum += rms(m, set.vectors.dims);
    ++counted;
  }
  if (counted == 0) {
    const int n = 2 * set.radius + 1, need = n + set.radius + 1;
    throw ScoreInputError(ScoreInput::exemplar,
                          size_text(exemplar.width, exemplar.height) + " is too small to compare its " +
                              size_text(n, n) + " neighbourhoods with one another: give at least " +
                              std::to_string(need) + " pixels in width or height");
  }
  return sum / static_cast<double>(counted);
}

// The output's sampling stride (see score.h): at most max_samples, but at least 4 samples per
// coverage block where the output has room for them.
int output_stride(int interior_width, int interior_height, std::size_t max_samples, std::size_t blocks) {
  int stride = smallest_stride(interior_width, interior_height, max_samples);
  while (stride > 1 && grid_count(interior_width, interior_height, stride) < kSamplesPerBlock * blocks) --stride;
  return stride;
}

double coverage(const std::vector<Match>& matches, const ExemplarNeighbourhoods& set) {
  const int block = set.radius + 1;
  const int across = (set.valid_width + block - 1) / block, down = (set.valid_height + block - 1) / block;
  std::vector<char> hit(static_cast<std::size_t>(across) * static_cast<std::size_t>(down), 0);
  for (const Match& m : matches) {
    const Centre c = set.centre(m.index);
    const int bx = (c.x - set.radius) / block, by = (c.y - set.radius) / block;
    hit[static_cast<std::size_t>(by) * static_cast<std::size_t>(across) + static_cast<std::size_t>(bx)] = 1;
  }
  return static_cast<double>(std::count(hit.begin(), hit.end(), 1)) / static_cast<double>(hit.size());
}

std::vector<double> colour_histogram(const image::Image& image) {
  const int channels = image.channels >= 3 ? 3 : 1;
  std::size_t bins = 1;
  for (int c = 0; c < channels; ++c) bins *= kHistogramBins;
  std::vector<double> histogram(bins, 0.0);
  for (std::size_t p = 0; p < image.pixel_count(); ++p) {
    std::size_t bin = 0;
    for (int c = 0; c < channels; ++c) {
      const float v = image.pixels[p * static_cast<std::size_t>(image.channels) + static_cast<std::size_t>(c)];
      const int b = v > 0.0f ? std::min(kHistogramBins - 1, static_cast<int>(std::min(v, 1.0f) * kHistogramBins)) : 0;
      bin = bin * kHistogramBins + static_cast<std::size_t>(b);
    }
    histogram[bin] += 1.0;
  }
  for (double& h : histogram) h /= static_cast<double>(image.pixel_count());
  return histogram;
}

// The output's centres whose squares cross its wrap, every k-th in scanline order.
std::vector<Centre> seam_centres(const image::Image& output, int radius, std::size_t max_samples) {
  const auto on_band = [&](int x, int y) {
    return x < radius || x >= output.width - radius || y < radius || y >= output.height - radius;
  };
  std::size_t band = 0;
  for (int y = 0; y < output.height; ++y)
    for (int x = 0; x < output.width; ++x) band += on_band(x, y) ? 1 : 0;
  const std::size_t step = std::max<std::size_t>(1, (band + max_samples - 1) / max_samples);
  std::vector<Centre> out;
  std::size_t seen = 0;
  for (int y = 0; y < output.height; ++y)
    for (int x = 0; x < output.width; ++x)
      if (on_band(x, y) && seen++ % step == 0) out.push_back({x, y});
  return out;
}

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n), size_(n, 1) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::size_t find(std::size_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void join(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (size_[a] < size_[b]) std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
  }
  std::size_t size_of_root(std::size_t root) const { return size_[root]; }

 private:
  std::vector<std::size_t> parent_, size_;
};

// Whether b - a == step modulo the exemplar size.
bool continues(Coord a, Coord b, int step_x, int step_y, int exemplar_width, int exemplar_height) {
  const auto wraps_to = [](int difference, int period) { return ((difference % period) + period) % period == 0; };
  return wraps_to(static_cast<int>(b.x) - static_cast<int>(a.x) - step_x, exemplar_width) &&
         wraps_to(static_cast<int>(b.y) - static_cast<int>(a.y) - step_y, exemplar_height);
}

IslandStats islands(const CoordMap& map, int exemplar_width, int exemplar_height, bool tileable) {
  const int w = map.width, h = map.height;
  const auto index = [w](int x, int y) { return static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x); };
  UnionFind sets(map.coords.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool right = x + 1 < w || (tileable && w > 1), down = y + 1 < h || (tileable && h > 1);
      const int xr = (x + 1) % w, yd = (y + 1) % h;
      if (right && continues(map.at(x, y), map.at(xr, y), 1, 0, exemplar_width, exemplar_height))
        sets.join(index(x, y), index(xr, y));
      if (down && continues(map.at(x, y), map.at(x, yd), 0, 1, exemplar_width, exemplar_height))
        sets.join(index(x, y), index(x, yd));
    }
  IslandStats stats;
  std::size_t largest = 0;
  for (std::size_t i = 0; i < map.coords.size(); ++i)
    if (sets.find(i) == i) {
      ++stats.count;
      largest = std::max(largest, sets.size_of_root(i));
    }
  const double pixels = static_cast<double>(map.coords.size());
  stats.largest_share = static_cast<double>(largest) / pixels;
  stats.mean_pixels = pixels / static_cast<double>(stats.count);
  return stats;
}

void check_inputs(const image::Image& exemplar, const image::Image& output, const ScoreOptions& options) {
  const int n = options.neighbourhood;
  if (n < 3 || n % 2 == 0)
    throw UserError("neighbourhood " + std::to_string(n) + ": give an odd size of 3 or more");
  if (options.max_samples == 0) throw UserError("max_samples 0: give at least 1 sample");
  const std::string square = size_text(n, n);
  if (exemplar.width < n || exemplar.height < n)
    throw ScoreInputError(ScoreInput::exemplar, size_text(exemplar.width, exemplar.height) +
                                                    " is smaller than the " + square + " neighbourhoods");
  if (output.width < n || output.height < n)
    throw ScoreInputError(ScoreInput::output, size_text(output.width, output.height) + " is smaller than the " +
                                                  square + " neighbourhoods");
  if (output.channels != exemplar.channels)
    throw ScoreInputError(ScoreInput::output, std::to_string(output.channels) + " channels, but the exemplar has " +
                                                  std::to_string(exemplar.channels) + "; they must be the same");
  if (const CoordMap* coords = options.coords) {
    if (coords->width != output.width || coords->height != output.height)
      throw ScoreInputError(ScoreInput::coords, size_text(coords->width, coords->height) + ", but the output is " +
                                                    size_text(output.width, output.height));
    for (std::size_t i = 0; i < coords->coords.size(); ++i) {
      const Coord c = coords->coords[i];
      if (c.x >= exemplar.width || c.y >= exemplar.height)
        throw ScoreInputError(ScoreInput::coords,
                              "pixel (" + std::to_string(i % static_cast<std::size_t>(coords->width)) + ", " +
                                  std::to_string(i / static_cast<std::size_t>(coords->width)) + ") points at (" +
                                  std::to_string(c.x) + ", " + std::to_string(c.y) + "), outside the " +
                                  size_text(exemplar.width, exemplar.height) + " exemplar");
    }
  }
}

}  // namespace

ScoreInputError::ScoreInputError(ScoreInput input, const std::string& detail)
    : UserError(std::string(input_name(input)) + ": " + detail), input_(input), detail_(detail) {}

Score score_synthesis(const image::Image& exemplar, const image::Image& output, const ScoreOptions& options) {
  check_inputs(exemplar, output, options);
  const int r = options.neighbourhood / 2;
  const std::vector<Offset> offsets = square_offsets(options.neighbourhood);
  const ExemplarNeighbourhoods set = exemplar_neighbourhoods(exemplar, offsets, r);
  const int dims = set.vectors.dims;
  const ExactSearch search(set.vectors);

  Score score;
  const double normaliser = leave_one_out_distance(search, exemplar, set, offsets, options);
  score.exemplar_distance = normaliser;

  const int block = r + 1;
  const std::size_t blocks = static_cast<std::size_t>((set.valid_width + block - 1) / block) *
                             static_cast<std::size_t>((set.valid_height + block - 1) / block);
  const int interior_width = output.width - 2 * r, interior_height = output.height - 2 * r;
  const int stride = output_stride(interior_width, interior_height, options.max_samples, blocks);
  const std::vector<Centre> centres = grid_centres(r, r, interior_width, interior_height, stride);
  const std::vector<Match> matches = nearest_matches(search, output, centres, offsets, Edges::mirror, nullptr, options.threads);
  score.samples = matches.size();

  std::vector<double> distances(matches.size());
  for (std::size_t i = 0; i < matches.size(); ++i) distances[i] = rms(matches[i], dims);
  const double interior_mean = mean_distance(matches, dims);
  const double scale = std::max(normaliser, kDistanceFloor);
  score.coherence_mean = interior_mean / scale;
  score.coherence_p90 = percentile(distances, 0.9) / scale;
  score.coverage = coverage(matches, set);
  score.histogram_distance = histogram_distance(exemplar, output);

  if (options.tileable) {
    const std::vector<Match> seam = nearest_matches(search, output, seam_centres(output, r, options.max_samples),
                                                    offsets, Edges::wrap, nullptr, options.threads);
    score.seam_ratio = std::max(mean_distance(seam, dims), kDistanceFloor) / std::max(interior_mean, kDistanceFloor);
  }
  if (options.coords) score.islands = islands(*options.coords, exemplar.width, exemplar.height, options.tileable);
  return score;
}

double histogram_distance(const image::Image& a, const image::Image& b) {
  const std::vector<double> ha = colour_histogram(a), hb = colour_histogram(b);
  double sum = 0.0;
  for (std::size_t i = 0; i < ha.size(); ++i) sum += std::abs(ha[i] - hb[i]);
  return 0.5 * sum;
}

}  // namespace proctex::synth
