#pragma once
// `proctex synth EXEMPLAR --mesh MESH`: the exemplar's texture grown on the mesh's surface itself
// (Turk 2001; synth/surface_synthesis.h), written as coloured points with their neighbour graph.
#include <cstdint>
#include <string>
#include <vector>

#include "proctex/synth/synthesis.h"

namespace proctex::cli {

struct SurfaceSynthArgs {
  std::string exemplar, mesh, direction = "along-y", output;
  std::string stages;  // a folder for the per-level pictures (empty: none)
  std::size_t vertices = 64000;
  // similar: 8 on a surface (its candidates are fewer than an image's: 0.63 against 0.73 for 2 at
  // 16k points, as good as exhaustive search's 0.64, for 10% more time).
  int levels = 4, neighbourhood = 5, passes = 1, similar = 8, threads = 0;
  synth::Search search = synth::Search::tree;
  std::uint64_t seed = 1;
  // A --direction texture's curvature and geodesic inputs (cell_textures.h).
  float curvature_scale = 0.0f;
  std::vector<std::string> geodesic_from;
};

void run_synth_surface(const SurfaceSynthArgs& args);

}  // namespace proctex::cli
