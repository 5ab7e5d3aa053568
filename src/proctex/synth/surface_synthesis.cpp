#include "proctex/synth/surface_synthesis.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

#include "proctex/base/error.h"
#include "proctex/base/hash.h"
#include "proctex/base/transform.h"
#include "proctex/surface/retile.h"
#include "proctex/synth/appearance.h"
#include "proctex/synth/exemplar_edges.h"
#include "proctex/synth/neighbourhood.h"
#include "proctex/synth/pyramid.h"
#include "proctex/synth/search.h"
#include "proctex/synth/surface_neighbourhood.h"

namespace proctex::synth {
namespace {

constexpr int kCoarseSide = 3;

// The exemplar at one pyramid level, as the surface matches it: per pixel the n x n square and
// the 3x3 square around its parent one level coarser (when there is one), both softened
// (pyramid.h's soften): a flattened sample is interpolated between points, and against the
// crisp pixels such smoothed queries would match smooth regions best and lose thin features
// (a brick wall's mortar joints). The colours a point takes stay the crisp pixels'.
struct ExemplarLevel {
  const image::Image* image = nullptr;
  bool has_coarser = false;
  int fine_samples = 0, coarse_samples = 0;
  VectorSet vectors;
  std::vector<std::uint32_t> similar;
  int k = 0;
  Edges edges = Edges::mirror;
};

ExemplarLevel exemplar_level(const image::Image& here, const image::Image* coarser, int n, Edges edges, int k,
                             int threads) {
  ExemplarLevel e;
  e.image = &here;
  e.has_coarser = coarser != nullptr;
  e.fine_samples = n * n;
  e.coarse_samples = coarser ? kCoarseSide * kCoarseSide : 0;
  e.edges = edges;
  const int c = here.channels;
  e.vectors.dims = (e.fine_samples + e.coarse_samples) * c;
  e.vectors.data.resize(here.pixel_count() * static_cast<std::size_t>(e.vectors.dims));
  const std::vector<Offset> fine = square_offsets(n), coarse = square_offsets(kCoarseSide);
  const image::Image soft = soften(here, edges);
  const image::Image soft_coarser = coarser ? soften(*coarser, edges) : image::Image{};
  for (int y = 0; y < here.height; ++y)
    for (int x = 0; x < here.width; ++x) {
      float* row = e.vectors.row(static_cast<std::size_t>(y) * static_cast<std::size_t>(here.width) + static_cast<std::size_t>(x));
      gather(soft, x, y, fine, edges, row);
      if (coarser) gather(soft_coarser, x / 2, y / 2, coarse, edges, row + static_cast<std::ptrdiff_t>(e.fine_samples) * c);
    }
  e.k = k;
  e.similar = similar_sets(e.vectors, here.width, here.height, edges, k, threads);
  return e;
}

// A point's neighbourhood: values and which samples are known, fine samples then coarse ones.
struct Query {
  std::vector<float> values;
  std::vector<std::uint8_t> known;
};

float masked_distance(const float* e, const Query& q, int channels) {
  float sum = 0.0f;
  const std::size_t samples = q.known.size();
  for (std::size_t s = 0; s < samples; ++s) {
    if (!q.known[s]) continue;
    for (int c = 0; c < channels; ++c) {
      const std::size_t i = s * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c);
      const float d = e[i] - q.values[i];
      sum += d * d;
    }
  }
  return sum;
}

// An exemplar position continued by an offset: wrapped on a seamless exemplar, else kept only
// when inside.
bool continued(const image::Image& e, Edges edges, int x, int y, std::uint32_t& out) {
  if (edges == Edges::wrap) {
    x = edge_index(x, e.width, Edges::wrap);
    y = edge_index(y, e.height, Edges::wrap);
  } else if (x < 0 || y < 0 || x >= e.width || y >= e.height) {
    return false;
  }
  out = static_cast<std::uint32_t>(y) * static_cast<std::uint32_t>(e.width) + static_cast<std::uint32_t>(x);
  return true;
}

LevelMesh mesh_of(const surface::CellGraph& cells) {
  std::vector<Vec3f> positions(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) positions[i] = cells.sites[i].position;
  return level_mesh(std::move(positions), cells.normals, surface::retile_triangles(cells));
}

}  // namespace

void check_surface_synth_options(const SurfaceSynthOptions& options) {
  const int n = options.neighbourhood;
  if (n < 3 || n > 15 || n % 2 == 0)
    throw UserError("--neighbourhood " + std::to_string(n) + ": give an odd size from 3 to 15 on a surface");
  if (options.passes < 1 || options.passes > 4) throw UserError("--passes " + std::to_string(options.passes) + ": give 1 to 4 on a surface");
  if (options.similar < 0 || options.similar > 16)
    throw UserError("--similar " + std::to_string(options.similar) + ": give 0 to 16 on a surface");
  if (options.threads < 0) throw UserError("--threads " + std::to_string(options.threads) + ": must be 0 (all) or more");
}

std::vector<SurfaceSynthLevel> synthesize_on_surface(const image::Image& exemplar, const surface::PointHierarchy& h,
                                                     const std::vector<std::vector<Vec3f>>& field,
                                                     const std::vector<std::vector<float>>& sweep,
                                                     const SurfaceSynthOptions& options) {
  check_surface_synth_options(options);
  const int n = options.neighbourhood;
  const int levels = h.level_count();
  const Edges edges = exemplar_edges(exemplar);
  const std::vector<image::Image> pyramid = gaussian_pyramid(exemplar, levels, edges);
  const int channels = exemplar.channels;
  std::vector<SurfaceSynthLevel> out(static_cast<std::size_t>(levels));
  double total = 0.0, done = 0.0;
  for (std::size_t c : h.counts) total += static_cast<double>(c) * options.passes;

  LevelMesh coarser_mesh;
  for (int l = levels - 1; l >= 0; --l) {
    const auto start = std::chrono::steady_clock::now();
    const std::size_t li = static_cast<std::size_t>(l);
    const surface::CellGraph& cells = h.levels[li];
    const std::size_t count = cells.size();
    const int el = std::min(l, static_cast<int>(pyramid.size()) - 1);
    const image::Image& here = pyramid[static_cast<std::size_t>(el)];
    const bool has_coarser = l + 1 < levels && el + 1 < static_cast<int>(pyramid.size());
    const ExemplarLevel e = exemplar_level(here, has_coarser ? &pyramid[static_cast<std::size_t>(el) + 1] : nullptr, n,
                                           edges, options.search == Search::tree ? options.similar : 0, options.threads);
    const LevelMesh mesh = mesh_of(cells);
    const SurfaceSynthLevel* coarser = has_coarser ? &out[li + 1] : nullptr;
    const std::size_t coarser_count = has_coarser ? h.counts[li + 1] : 0;
    const float coarser_spacing = has_coarser ? h.levels[li + 1].spacing : 0.0f;

    SurfaceSynthLevel& result = out[li];
    result.coords.assign(count, Coord{});
    result.colours.assign(count * static_cast<std::size_t>(channels), 0.0f);
    std::vector<char> coloured(count, 0);
    std::vector<std::uint32_t> order(count);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return sweep[li][a] < sweep[li][b]; });

    Query q;
    q.values.assign(static_cast<std::size_t>(e.fine_samples + e.coarse_samples) * static_cast<std::size_t>(channels), 0.0f);
    q.known.assign(static_cast<std::size_t>(e.fine_samples + e.coarse_samples), 0);
    FlattenScratch fine_scratch, coarse_scratch;
    std::vector<std::uint32_t> candidates;
    double distance_sum = 0.0;
    std::size_t known_sum = 0;
    for (int pass = 0; pass < options.passes; ++pass) {
      // A second pass sees every sample: the whole level is coloured by then.
      const std::vector<char>* mask = pass == 0 ? &coloured : nullptr;
      distance_sum = 0.0;
      known_sum = 0;
      for (std::uint32_t v : order) {
        const Vec3f along = field[li][v], normal = cells.normals[v], across = cross(normal, along);
        flatten(mesh, FlatFrame{v, along, cells.spacing, n}, result.colours.data(), channels, mask, q.values.data(),
                q.known.data(), fine_scratch);
        // The coarser level, around the same point: from the point itself if the coarser level
        // holds it, else from its nearest coarser neighbour.
        std::uint32_t parent = v;
        if (coarser && v >= coarser_count) {
          parent = std::numeric_limits<std::uint32_t>::max();
          float best = std::numeric_limits<float>::infinity();
          for (std::uint32_t k = cells.offsets[v]; k < cells.offsets[v + 1]; ++k) {
            const std::uint32_t j = cells.neighbours[k];
            if (j < coarser_count && cells.distances[k] < best) best = cells.distances[k], parent = j;
          }
        }
        const bool coarse_part = coarser && parent != std::numeric_limits<std::uint32_t>::max();
        if (e.coarse_samples > 0) {
          float* cv = q.values.data() + static_cast<std::ptrdiff_t>(e.fine_samples) * channels;
          std::uint8_t* ck = q.known.data() + e.fine_samples;
          if (coarse_part) {
            FlatFrame frame{parent, along, coarser_spacing, kCoarseSide};
            frame.at_point = true;
            frame.point = cells.sites[v].position;
            frame.normal = normal;
            flatten(coarser_mesh, frame, coarser->colours.data(), channels, nullptr, cv, ck, coarse_scratch);
          } else {
            std::fill(ck, ck + e.coarse_samples, std::uint8_t{0});
          }
        }
        // The candidates.
        candidates.clear();
        const auto add = [&](std::uint32_t u) {
          candidates.push_back(u);
          for (int k = 0; k < e.k; ++k) candidates.push_back(e.similar[static_cast<std::size_t>(u) * static_cast<std::size_t>(e.k) + static_cast<std::size_t>(k)]);
        };
        if (options.search == Search::exhaustive) {
          candidates.resize(here.pixel_count());
          std::iota(candidates.begin(), candidates.end(), 0u);
        } else {
          const Vec3f p = cells.sites[v].position;
          const auto propose = [&](Coord c, const Vec3f& from, float scale, float spacing) {
            const Vec3f d = from - p;
            const int dx = static_cast<int>(std::lround(dot(d, along) / spacing));
            const int dy = static_cast<int>(std::lround(dot(d, across) / spacing));
            std::uint32_t u = 0;
            if (continued(here, edges, static_cast<int>(scale * c.x) - dx, static_cast<int>(scale * c.y) - dy, u)) add(u);
          };
          if (pass > 0) add(static_cast<std::uint32_t>(result.coords[v].y) * static_cast<std::uint32_t>(here.width) + result.coords[v].x);
          for (std::uint32_t k = cells.offsets[v]; k < cells.offsets[v + 1]; ++k) {
            const std::uint32_t j = cells.neighbours[k];
            if (coloured[j]) propose(result.coords[j], cells.sites[j].position, 1.0f, cells.spacing);
            if (coarser && j < coarser_count) propose(coarser->coords[j], cells.sites[j].position, 2.0f, cells.spacing);
          }
          if (coarser && v < coarser_count) propose(coarser->coords[v], cells.sites[v].position, 2.0f, cells.spacing);
          if (candidates.empty()) {  // nothing coloured near: a seeded random pixel
            SplitMix64 rng(mix64(options.seed ^ (static_cast<std::uint64_t>(l) << 40) ^ v));
            add(rng.below(static_cast<std::uint32_t>(here.pixel_count())));
          }
        }
        std::uint32_t best = candidates[0];
        float best_distance = std::numeric_limits<float>::infinity();
        for (std::uint32_t u : candidates) {
          const float d = masked_distance(e.vectors.row(u), q, channels);
          if (d < best_distance || (d == best_distance && u < best)) best = u, best_distance = d;
        }
        const Coord c{static_cast<std::uint16_t>(best % static_cast<std::uint32_t>(here.width)),
                      static_cast<std::uint16_t>(best / static_cast<std::uint32_t>(here.width))};
        result.coords[v] = c;
        const float* colour = &here.pixels[here.index(c.x, c.y, 0)];
        std::copy(colour, colour + channels, result.colours.data() + static_cast<std::size_t>(v) * static_cast<std::size_t>(channels));
        coloured[v] = 1;
        std::size_t known = 0;
        for (std::uint8_t k : q.known) known += k;
        if (known > 0 && std::isfinite(best_distance)) {
          distance_sum += best_distance;
          known_sum += known * static_cast<std::size_t>(channels);
        }
        done += 1.0;
        if (options.progress && (static_cast<std::size_t>(done) & 4095) == 0) options.progress(done / total);
      }
    }
    result.mean_distance = known_sum ? std::sqrt(distance_sum / static_cast<double>(known_sum)) : 0.0;
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    coarser_mesh = mesh;
  }
  if (options.progress) options.progress(1.0);
  return out;
}

}  // namespace proctex::synth
