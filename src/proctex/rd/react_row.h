#pragma once
// The row a model's reaction computes (Model::react): public, because models written outside
// the library implement that interface. The solver advances the grid a row at a time; rows
// are padded (index -1 and `width` are ghost cells the solver fills from the boundary).
#include <cstddef>

#include "proctex/rd/grid.h"

namespace proctex::rd {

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

}  // namespace proctex::rd
