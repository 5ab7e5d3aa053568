#pragma once
// What one row update reads and writes. The solver advances the grid a row at a time: a
// diffusion kernel turns three rows of a species (above, the row, below) into the row's
// diffusion term, then the model's reaction kernel combines the row's values, their diffusion
// terms and the model's per-cell data into the row's next values. Rows are padded: index -1
// and `width` are ghost cells that the solver fills from the boundary condition.
#include <cstddef>
#include <cstdint>

#include "proctex/rd/grid.h"

namespace proctex::rd::detail {

// The 9-point stencil of div(D grad C) for a constant tensor D, in pairwise form:
// lap = wx (C[x-1] + C[x+1] - 2C) + wy (C[y-1] + C[y+1] - 2C)
//     + wd1 (C[x+1,y+1] + C[x-1,y-1] - 2C) + wd2 (C[x+1,y-1] + C[x-1,y+1] - 2C),
// with y counting rows downwards and each weight already divided by h^2. Because every pair of
// cells exchanges through one symmetric weight, the scheme conserves mass; a diffusion map
// scales a pair's weight by the mean of the two cells' scales, which keeps that property.
struct StencilWeights {
  float wx = 0.0f, wy = 0.0f, wd1 = 0.0f, wd2 = 0.0f;
  bool diagonal() const { return wd1 != 0.0f || wd2 != 0.0f; }
};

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

// One row of a reaction: out = mid + dt (lap + R(mid, cell data)), species by species.
// The diffusion term comes precomputed in `lap`, or, when `fused`, the reaction kernel works
// it out itself from up/mid/down with the plain 5-point weights w[s] (no diagonal terms, no
// map): one pass over the row instead of three, which is most of the built-in models' speed.
struct ReactRow {
  int width = 0;
  float dt = 0.0f;
  bool fused = false;
  const float* up[kMaxSpecies] = {};    // padded rows y-1, y, y+1
  const float* mid[kMaxSpecies] = {};
  const float* down[kMaxSpecies] = {};
  StencilWeights w[kMaxSpecies];
  const float* lap[kMaxSpecies] = {};   // [0, width); when not fused
  float* out[kMaxSpecies] = {};         // [0, width)
  const float* cell[2] = {};           // the model's per-cell data for this row, [0, width)
  int row = 0;                         // the physical row (0 on a surface)
  std::size_t first = 0;               // the domain's index of the row's first cell
  float time = 0.0f;                   // simulated time at the start of the step
};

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
