#include "proctex/surface/sweep.h"

#include <algorithm>
#include <cmath>

#include "proctex/base/parallel.h"

namespace proctex::surface {
namespace {

// How much further along the field j is than i: the step between them along the mean of their
// two directions.
float run(const CellGraph& cells, const std::vector<Vec3f>& field, std::size_t i, std::size_t j) {
  return dot(cells.sites[j].position - cells.sites[i].position, (field[i] + field[j]) * 0.5f);
}

void relax_sweep(const CellGraph& cells, const std::vector<Vec3f>& field, std::vector<float>& s, int passes,
                 int threads) {
  std::vector<float> next(s.size());
  for (int pass = 0; pass < passes; ++pass) {
    parallel_for_chunks(cells.size(), 2048, threads, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        const std::uint32_t from = cells.offsets[i], to = cells.offsets[i + 1];
        if (from == to) {
          next[i] = s[i];
          continue;
        }
        // s_i = mean(s_j - run(i -> j)): the value that makes each step's difference the field's run.
        double sum = 0.0;
        for (std::uint32_t k = from; k < to; ++k) sum += s[cells.neighbours[k]] - run(cells, field, i, cells.neighbours[k]);
        next[i] = static_cast<float>(sum / static_cast<double>(to - from));
      }
    });
    s.swap(next);
  }
}

}  // namespace

std::vector<std::vector<float>> sweep_distances(const PointHierarchy& h, const std::vector<std::vector<Vec3f>>& field,
                                                int passes, int threads) {
  const int levels = h.level_count();
  std::vector<std::vector<float>> out(static_cast<std::size_t>(levels));
  for (int l = levels - 1; l >= 0; --l) {
    const std::size_t li = static_cast<std::size_t>(l);
    const CellGraph& cells = h.levels[li];
    std::vector<float> s(cells.size(), 0.0f);
    std::size_t kept = 0;
    if (l + 1 < levels) {
      // Coarser points keep their values; new ones start from their coarser neighbours'.
      const std::vector<float>& coarser = out[li + 1];
      kept = coarser.size();
      for (std::size_t i = 0; i < kept; ++i) s[i] = coarser[i];
      for (std::size_t i = kept; i < cells.size(); ++i) {
        double sum = 0.0;
        int count = 0;
        for (std::uint32_t k = cells.offsets[i]; k < cells.offsets[i + 1]; ++k) {
          const std::uint32_t j = cells.neighbours[k];
          if (j >= kept) continue;
          sum += coarser[j] - run(cells, field[li], i, j);
          ++count;
        }
        s[i] = count ? static_cast<float>(sum / count) : 0.0f;
      }
    }
    // The coarsest level starts from nothing, and Jacobi passes spread a value about one cell
    // each, so settling takes about as many passes as the level has cells across, squared.
    const int level_passes =
        l == levels - 1 ? std::max(passes, static_cast<int>(std::min<std::size_t>(2 * cells.size(), 20000))) : passes;
    relax_sweep(cells, field[li], s, level_passes, threads);
    out[li] = std::move(s);
  }
  return out;
}

}  // namespace proctex::surface
