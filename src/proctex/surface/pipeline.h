#pragma once
// The surface pipeline in one call, as the seed's slides run it: random points by area, relaxed
// by repulsion, their Voronoi cells. The stages are kept for `proctex surface`, which shows them.
#include <cstdint>
#include <functional>
#include <vector>

#include "proctex/surface/cells.h"
#include "proctex/surface/relax.h"
#include "proctex/surface/sampling.h"
#include "proctex/surface/surface_mesh.h"

namespace proctex::surface {

struct PipelineOptions {
  std::size_t cells = 10000;
  std::uint64_t seed = 1;
  int relax_iterations = -1;  // see RelaxOptions::iterations
  int threads = 0;
  bool keep_stages = false;   // keep the random points and the cell polygons
  std::function<void(int pass, float largest_move)> on_pass;
};

struct Pipeline {
  std::vector<SurfacePoint> random;   // when keep_stages
  RelaxReport relaxation;
  CellGraph cells;                    // sites spatially sorted (sort_spatially)
  std::vector<CellPolygon> polygons;  // when keep_stages
};

// UserError for a cell count below 4 or above 2^27.
Pipeline build_pipeline(const SurfaceMesh& mesh, const PipelineOptions& options);

}  // namespace proctex::surface
