#include "proctex/synth/coherence.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdlib>
#include <vector>

#include "proctex/base/hash.h"
#include "proctex/base/parallel.h"
#include "proctex/synth/appearance.h"
#include "proctex/synth/exemplar_edges.h"
#include "proctex/synth/neighbourhood.h"
#include "proctex/synth/pyramid.h"

namespace proctex::synth {
namespace {

// The coarsest level gets more passes: it starts from noise, not from a coarser answer.
constexpr int kCoarsestExtraPasses = 2;
// A similar pixel must match half as well again as a pixel that continues a neighbour's patch
// to be taken: without the bias, near-equal matches a few pixels apart break patches up.
constexpr float kSimilarPenalty = 1.5f;

struct LevelGrid {
  int width, height;  // the output at this level
  int ew, eh;         // the exemplar at this level
  bool wrap;          // the output is a torus
  Edges exemplar;     // the exemplar is a torus (wrap) or not (mirror)
};

// An exemplar pixel from any integer position: around a seamless exemplar's wrap, else clamped.
Coord clamped(int x, int y, const LevelGrid& g) {
  if (g.exemplar == Edges::wrap)
    return Coord{static_cast<std::uint16_t>(edge_index(x, g.ew, Edges::wrap)),
                 static_cast<std::uint16_t>(edge_index(y, g.eh, Edges::wrap))};
  return Coord{static_cast<std::uint16_t>(std::clamp(x, 0, g.ew - 1)),
               static_cast<std::uint16_t>(std::clamp(y, 0, g.eh - 1))};
}

// The coordinate of output pixel (x, y), which may lie outside the output: wrapped when the
// output is tileable, otherwise the nearest pixel's patch continued outwards.
Coord neighbour(const CoordMap& s, int x, int y, const LevelGrid& g) {
  if (x >= 0 && y >= 0 && x < g.width && y < g.height) return s.at(x, y);
  if (g.wrap) return s.at(edge_index(x, g.width, Edges::wrap), edge_index(y, g.height, Edges::wrap));
  const int cx = std::clamp(x, 0, g.width - 1), cy = std::clamp(y, 0, g.height - 1);
  const Coord c = s.at(cx, cy);
  return clamped(c.x + (x - cx), c.y + (y - cy), g);
}

// Eight running sums, so the compiler keeps them in one vector register (a single running sum
// is a chain of dependent adds it may not reorder). dims is a multiple of 8.
float match_distance(const float* a, const float* b, int dims) {
  float lanes[8] = {};
  for (int i = 0; i < dims; i += 8)
    for (int k = 0; k < 8; ++k) {
      const float d = a[i + k] - b[i + k];
      lanes[k] += d * d;
    }
  float sum = 0.0f;
  for (float lane : lanes) sum += lane;
  return sum;
}

// One pixel's correction: the best of its coherent candidates.
Coord best_candidate(const CoordMap& s, int x, int y, const LevelGrid& g, const MatchSpace& a) {
  const int dims = a.matches.dims, r = a.side / 2;
  float query[kMaxMatchDims] = {};
  float* out = query;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const Coord c = neighbour(s, x + dx, y + dy, g);
      const float* t = a.tap(c.x, c.y);
      out = std::copy(t, t + a.tap_dims, out);
    }
  // Candidates come from the 3x3 neighbours: each one's patch continued, and its similar pixels.
  constexpr int kMaxCandidates = 9 * 9;
  std::uint32_t candidates[kMaxCandidates];
  float weights[kMaxCandidates];
  int count = 0;
  const auto add = [&](std::uint32_t u, float weight) {
    for (int i = 0; i < count; ++i)
      if (candidates[i] == u) {
        weights[i] = std::min(weights[i], weight);
        return;
      }
    if (count < kMaxCandidates) {
      candidates[count] = u;
      weights[count++] = weight;
    }
  };
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const Coord n = neighbour(s, x + dx, y + dy, g);
      int ux = n.x - dx, uy = n.y - dy;
      if (g.exemplar == Edges::wrap) {
        ux = edge_index(ux, g.ew, Edges::wrap);
        uy = edge_index(uy, g.eh, Edges::wrap);
      } else if (ux < 0 || uy < 0 || ux >= g.ew || uy >= g.eh) {
        continue;  // no pixel of the exemplar continues this neighbour's patch
      }
      const std::uint32_t u = static_cast<std::uint32_t>(uy) * static_cast<std::uint32_t>(g.ew) + static_cast<std::uint32_t>(ux);
      add(u, 1.0f);
      for (int k = 0; k < a.k; ++k)
        add(a.similar[static_cast<std::size_t>(u) * static_cast<std::size_t>(a.k) + static_cast<std::size_t>(k)],
            kSimilarPenalty);
    }
  std::uint32_t best = candidates[0];
  float best_distance = weights[0] * match_distance(a.matches.row(best), query, dims);
  for (int i = 1; i < count; ++i) {
    const float d = weights[i] * match_distance(a.matches.row(candidates[i]), query, dims);
    if (d < best_distance || (d == best_distance && candidates[i] < best)) {
      best = candidates[i];
      best_distance = d;
    }
  }
  return Coord{static_cast<std::uint16_t>(best % static_cast<std::uint32_t>(g.ew)),
               static_cast<std::uint16_t>(best / static_cast<std::uint32_t>(g.ew))};
}

// Four passes, one per parity of (x, y). A pixel's query reads its whole match window, which
// holds pixels of its own parity two steps away, so each pass reads the map as it was before
// the pass: otherwise a pixel would see a neighbour's new or old coordinate depending on which
// thread got there first, and the result would depend on the number of threads.
void correct(CoordMap& s, const LevelGrid& g, const MatchSpace& a, int threads) {
  static constexpr int kParities[4][2] = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  CoordMap before = s;
  for (const auto& parity : kParities) {
    const int px = parity[0], py = parity[1];
    const std::size_t rows = static_cast<std::size_t>((g.height - py + 1) / 2);
    parallel_for_chunks(rows, 4, threads, [&](std::size_t begin, std::size_t end) {
      for (std::size_t r = begin; r < end; ++r) {
        const int y = 2 * static_cast<int>(r) + py;
        for (int x = px; x < g.width; x += 2) s.at(x, y) = best_candidate(before, x, y, g, a);
      }
    });
    before = s;
  }
}

float hashed_unit(std::uint64_t seed, int level, int x, int y, int axis) {
  const std::uint64_t key = mix64(seed ^ mix64((static_cast<std::uint64_t>(level) << 56) ^
                                               (static_cast<std::uint64_t>(axis) << 48) ^
                                               (static_cast<std::uint64_t>(static_cast<std::uint32_t>(y)) << 24) ^
                                               static_cast<std::uint64_t>(static_cast<std::uint32_t>(x))));
  return static_cast<float>(key >> 40) * (2.0f / 16777216.0f) - 1.0f;  // [-1, 1)
}

// The coarsest level's start, in the manner of image quilting (Efros and Freeman 2001): blocks of
// two thirds of the exemplar's side (half, if it does not wrap), each the exemplar from an offset chosen, of kStartTrials seeded
// ones, to continue best the blocks already placed on its left and above (their appearance
// across the shared edges). So the start varies, unlike a tiling, but keeps the exemplar's
// structure across blocks (rows of bricks meet rows), and the corrections mend the rest.
constexpr int kStartTrials = 48;

float edge_cost(const CoordMap& s, int x0, int y0, int bw, int bh, int ox, int oy, const LevelGrid& g,
                const MatchSpace& a) {
  float cost = 0.0f;
  const auto compare = [&](Coord placed, int cx, int cy) {
    const float* f = a.tap(placed.x, placed.y);
    const Coord c = clamped(cx, cy, g);
    const float* h = a.tap(c.x, c.y);
    for (int k = 0; k < a.tap_dims; ++k) cost += (f[k] - h[k]) * (f[k] - h[k]);
  };
  // The pixel left of the block, as the candidate would continue it, against the one placed there.
  if (x0 > 0)
    for (int y = y0; y < y0 + bh; ++y) compare(s.at(x0 - 1, y), ox - 1, oy + (y - y0));
  if (y0 > 0)
    for (int x = x0; x < x0 + bw; ++x) compare(s.at(x, y0 - 1), ox + (x - x0), oy - 1);
  return cost;
}

CoordMap quilted_start(const LevelGrid& g, const MatchSpace& a, std::uint64_t seed, int level) {
  // Blocks must fit inside an exemplar that does not wrap; smaller ones leave them more places.
  const int side = std::min(g.ew, g.eh);
  const int b = std::max(2, g.exemplar == Edges::wrap ? 2 * side / 3 : side / 2);
  CoordMap s(g.width, g.height);
  for (int y0 = 0; y0 < g.height; y0 += b)
    for (int x0 = 0; x0 < g.width; x0 += b) {
      const int bw = std::min(b, g.width - x0), bh = std::min(b, g.height - y0);
      int best_x = 0, best_y = 0;
      float best = std::numeric_limits<float>::infinity();
      for (int t = 0; t < kStartTrials; ++t) {
        const int key = -(1 + t + kStartTrials * (x0 / b + 4096 * (y0 / b)));
        // A block must fit inside an exemplar that does not wrap.
        const int range_x = g.exemplar == Edges::wrap ? g.ew : g.ew - bw + 1;
        const int range_y = g.exemplar == Edges::wrap ? g.eh : g.eh - bh + 1;
        const int ox = static_cast<int>(0.5f * (hashed_unit(seed, level, key, 0, 0) + 1.0f) * static_cast<float>(range_x));
        const int oy = static_cast<int>(0.5f * (hashed_unit(seed, level, key, 0, 1) + 1.0f) * static_cast<float>(range_y));
        const float cost = edge_cost(s, x0, y0, bw, bh, ox, oy, g, a);
        if (cost < best) {
          best = cost;
          best_x = ox;
          best_y = oy;
        }
        if (x0 == 0 && y0 == 0) break;  // the first block has nothing to continue
      }
      for (int y = y0; y < y0 + bh; ++y)
        for (int x = x0; x < x0 + bw; ++x) s.at(x, y) = clamped(best_x + (x - x0), best_y + (y - y0), g);
    }
  return s;
}

CoordMap upsample(const CoordMap& coarse, const LevelGrid& g) {
  CoordMap s(g.width, g.height);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const Coord parent = coarse.at(std::min(x / 2, coarse.width - 1), std::min(y / 2, coarse.height - 1));
      s.at(x, y) = clamped(2 * parent.x + (x & 1), 2 * parent.y + (y & 1), g);
    }
  return s;
}

void jitter(CoordMap& s, const LevelGrid& g, float amount, std::uint64_t seed, int level) {
  if (amount <= 0.0f) return;
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const Coord c = s.at(x, y);
      const int jx = static_cast<int>(std::lround(2.0f * amount * hashed_unit(seed, level, x, y, 2)));
      const int jy = static_cast<int>(std::lround(2.0f * amount * hashed_unit(seed, level, x, y, 3)));
      s.at(x, y) = clamped(c.x + jx, c.y + jy, g);
    }
}

// Patches of an upsampled level meet more often on the edges of coarser pixels, and a tileable
// output's wrap is always such an edge. Rolling the (toroidal) result by an odd offset puts the
// wrap where no level's edges fall, so it looks like any other line of the texture.
CoordMap roll_off_the_grid(const CoordMap& s, std::uint64_t seed) {
  const int ox = (static_cast<int>(mix64(seed ^ 0x0ff5e7ull) % static_cast<std::uint64_t>(s.width)) | 1) % s.width;
  const int oy = (static_cast<int>(mix64(seed ^ 0x0ff5e8ull) % static_cast<std::uint64_t>(s.height)) | 1) % s.height;
  CoordMap rolled(s.width, s.height);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) rolled.at(x, y) = s.at((x + ox) % s.width, (y + oy) % s.height);
  return rolled;
}

// The finest level matches colours (what is seen); coarser ones appearance, which sees further.
bool use_colour(int level, const image::Image& exemplar) {
  return level == 0 && padded_match_dims(kColourSide, exemplar.channels) <= kMaxMatchDims;
}

}  // namespace

CoordMap synthesize_coherence(const image::Image& exemplar, const SynthOptions& options, int levels) {
  const Edges edges = exemplar_edges(exemplar);
  const std::vector<image::Image> pyramid = gaussian_pyramid(exemplar, levels, edges);
  levels = static_cast<int>(pyramid.size());
  std::vector<LevelGrid> grids(static_cast<std::size_t>(levels));
  int w = options.width, h = options.height;
  double total_work = 0.0;
  for (int l = 0; l < levels; ++l) {
    grids[static_cast<std::size_t>(l)] = LevelGrid{w, h, pyramid[static_cast<std::size_t>(l)].width,
                                                   pyramid[static_cast<std::size_t>(l)].height, options.tileable, edges};
    total_work += static_cast<double>(w) * h * (options.passes + (l == levels - 1 ? kCoarsestExtraPasses : 0));
    w = (w + 1) / 2;
    h = (h + 1) / 2;
  }
  const int neighbourhood = options.neighbourhood > 0 ? options.neighbourhood : 5;
  double done = 0.0;
  CoordMap s;
  for (int l = levels - 1; l >= 0; --l) {
    const LevelGrid& g = grids[static_cast<std::size_t>(l)];
    const image::Image& level = pyramid[static_cast<std::size_t>(l)];
    const MatchSpace a = use_colour(l, level) ? colour_space(level, edges, options.similar, options.threads)
                                              : appearance_space(level, neighbourhood, edges, options.similar, options.threads);
    int passes = options.passes;
    if (l == levels - 1) {
      s = quilted_start(g, a, options.seed, l);
      jitter(s, g, options.jitter, options.seed, l);
      passes += kCoarsestExtraPasses;
    } else {
      s = upsample(s, g);
      // Not on the two finest levels: there it only breaks patches into pieces that look the same.
      if (l >= 2) jitter(s, g, options.jitter, options.seed, l);
    }
    for (int p = 0; p < passes; ++p) {
      correct(s, g, a, options.threads);
      done += static_cast<double>(g.width) * g.height;
      if (options.progress) options.progress(done / total_work);
    }
  }
  return options.tileable ? roll_off_the_grid(s, options.seed) : s;
}

}  // namespace proctex::synth
