#pragma once
// Reaction-diffusion on the cells of a surface (Turk 1991, "Reaction-Diffusion on a Mesh"):
// explicit Euler as on the grid, C(t + dt) = C(t) + dt (D lap C + R), with the Laplacian of the
// cell graph, lap_i = sum_j w_ij (C_j - C_i) (surface/laplacian.h). The model, its parameters,
// its reaction kernels, the stability guard, sub-steps, blow-up check, frames and progress are
// the grid solver's (solver.h); only the diffusion term differs.
//
//  - Anisotropy: with a tangent direction per cell, SolverOptions::anisotropy's ax scales
//    diffusion along the direction and ay across it. A pair's weight is scaled by
//    p cos^2 + q sin^2 of the angle between the pair and the direction (the mean over the two
//    cells), with p = 1.5 ax - 0.5 ay and q = 1.5 ay - 0.5 ax: on a hexagonal arrangement of
//    six neighbours that gives exactly ax along and ay across (plain cos^2 weighting gives only
//    a fraction of the ratio). q is kept above 5% of min(ax, ay): beyond a ratio of about 3 the
//    weights would turn negative, so stronger ratios saturate there.
//  - A diffusion map (SolverOptions::diffusion_scale, one value per cell) scales a pair by the
//    mean of its two cells' scales, which keeps every pair symmetric (mass is conserved).
//  - The stability limit is Gershgorin's: dt <= 2 / (2 max_i sum_j w_ij) for the fastest species.
//  - SolverOptions::frozen cells keep their values (a cascade's settled spots).
//  - Cells are updated in fixed chunks from the previous step's values, so the bits do not
//    depend on the thread count.
#include <memory>
#include <vector>

#include "proctex/base/vec.h"
#include "proctex/rd/domain.h"
#include "proctex/rd/grid.h"
#include "proctex/rd/model.h"
#include "proctex/rd/solver.h"
#include "proctex/surface/cells.h"

namespace proctex::rd {

struct SurfaceDiffusion {
  // The Laplacian's weights in the graph's CSR layout, in the model's units (h = the model's
  // spacing): surface::laplacian_weights(graph, kind, model.spacing()).
  std::vector<float> weights;
  // A unit tangent direction per cell for anisotropy (empty: isotropic).
  std::vector<Vec3f> direction;
};

namespace detail {
class CellEngine;
}

class CellSimulation {
 public:
  // `model` and `graph` must outlive the simulation; `initial` is model.initial_state on
  // Domain::cells(graph). UserError for bad options.
  CellSimulation(const Model& model, const surface::CellGraph& graph, const SurfaceDiffusion& diffusion,
                 const Grid& initial, SolverOptions options);
  ~CellSimulation();
  CellSimulation(const CellSimulation&) = delete;
  CellSimulation& operator=(const CellSimulation&) = delete;

  RunReport advance(int steps);
  const Grid& state();
  const StepPlan& plan() const { return plan_; }

 private:
  SolverOptions options_;
  StepPlan plan_;
  Grid grid_;
  std::unique_ptr<detail::CellEngine> engine_;
  detail::Progress progress_;
};

}  // namespace proctex::rd
