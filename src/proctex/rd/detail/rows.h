#pragma once
// What one row update reads and writes. The solver advances the grid a row at a time: a
// diffusion kernel turns three rows of a species (above, the row, below) into the row's
// diffusion term, then the model's reaction kernel combines the row's values, their diffusion
// terms and the model's per-cell data into the row's next values. Rows are padded: index -1
// and `width` are ghost cells that the solver fills from the boundary condition.
#include <cstddef>
#include <cstdint>

#include "proctex/rd/grid.h"
#include "proctex/rd/react_row.h"

namespace proctex::rd::detail {

using rd::StencilWeights;  // public: the Model interface's rows carry them (react_row.h)

struct DiffuseRow {
  int width = 0;
  const float* up = nullptr;    // row y-1, padded
  const float* mid = nullptr;   // row y, padded
  const float* down = nullptr;  // row y+1, padded
  float* lap = nullptr;         // out: [0, width)
  StencilWeights w;
  // Per-cell scale of the coefficients (a diffusion map), padded rows y-1, y, y+1; null: none.
  const float* map_up = nullptr;
  const float* map_mid = nullptr;
  const float* map_down = nullptr;
};

using rd::ReactRow;

// The diffusion terms of a span of a surface's cells, from a padded neighbour table (ELL layout:
// plane k holds every cell's k-th neighbour, unused slots pointing at the cell itself with
// weight 0): lap[i] = rate * sum_k w_k[i] (C[nb_k[i]] - C[i]), summed in k order whatever the
// instruction set, so the bits do not depend on it.
// Up to two species that share the weights (differing only by their rate) are done in one pass,
// which reads the table once.
struct DiffuseCells {
  int count = 0;                      // cells in the span
  int degree = 0;                     // planes
  std::size_t stride = 0;             // from plane k to plane k + 1
  const std::uint32_t* nb = nullptr;  // at the span's first cell (plane 0)
  const float* w = nullptr;           // likewise
  int species = 1;                    // 1 or 2
  const float* values[2] = {};        // C, the whole domain
  const float* mid[2] = {};           // C at the span's first cell
  float rate[2] = {};
  float* lap[2] = {};                 // out: [0, count)
};

}  // namespace proctex::rd::detail
