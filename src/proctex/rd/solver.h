#pragma once
// Explicit Euler on a regular grid, as on the seed's slides: C(t + dt) = C(t) + dt (M * C + R),
// with M the diffusion stencil (react_row.h, detail/rows.h) and R the model's reaction.
//
// Numerics:
//  - Boundaries wrap (periodic) or mirror the grid at its edges (zero flux).
//  - Each species diffuses with the model's rate times a tensor: an anisotropy
//    R(angle) diag(ax, ay) R(angle)^T, angle counter-clockwise from the image's x axis as the
//    image is viewed; times, per cell, a diffusion map's scale.
//  - dt above the explicit stability limit (for this stencil dt <= 2 h^2 / (4 (Dxx + Dyy) +
//    2 |Dxy|); D dt / h^2 <= 1/4 per axis when isotropic) is split into equal sub-steps at
//    most 0.9 of it, or refused when `strict`.
//  - Several steps are advanced per pass over the grid (temporal blocking): each band of rows
//    is carried through `fused_steps` steps while its rows are in cache, recomputing a few rows
//    at the band's edges. Every cell is computed by the same operations in any case, so the
//    result does not depend on the number of threads, the band size or `fused_steps`.
//  - A simulation that produces a non-finite value stops with a UserError; no NaN is returned.
#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>
#include <memory>
#include <string>
#include <vector>

#include "proctex/rd/grid.h"
#include "proctex/rd/model.h"

namespace proctex::rd {

enum class Boundary { Periodic, ZeroFlux };

// "periodic" or "zero-flux"; nothing for any other name.
std::optional<Boundary> parse_boundary(std::string_view name);

struct Anisotropy {
  float ax = 1.0f, ay = 1.0f;  // diffusion scale along the rotated x and y axes
  float angle_degrees = 0.0f;
};

struct SolverOptions {
  float dt = 1.0f;
  int steps = 0;
  Boundary boundary = Boundary::Periodic;
  std::vector<Anisotropy> anisotropy;   // per species (empty: isotropic for every species)
  std::vector<float> diffusion_scale;   // per cell, width * height, all > 0 (empty: 1)
  // Cells that keep their starting values (a cascade's settled spots); one flag per cell, or
  // empty. Freezing takes one step per pass over the grid.
  std::vector<std::uint8_t> frozen;
  bool strict = false;                  // refuse a dt above the stability limit
  int threads = 0;                      // 0: all hardware threads
  int fused_steps = 8;                  // steps per pass over the grid
  std::uint64_t seed = 1;               // the model's per-cell randomness
  int frame_every = 0;                  // call on_frame after every this many steps (0: never)
  std::function<void(int step, const Grid& grid)> on_frame;
  std::function<void(int step, int total)> on_progress;
};

// How a requested dt is taken.
struct StepPlan {
  float limit = 0.0f;  // the largest stable dt (infinite without diffusion)
  int substeps = 1;    // sub-steps per step
  float dt = 0.0f;     // the sub-step: requested dt / substeps
};

// The plan for these options; UserError when strict and dt exceeds the limit, or when dt, the
// anisotropy or the diffusion scale is not a positive finite number.
StepPlan plan_steps(const Model& model, const SolverOptions& options);
// The plan for a domain whose largest stable dt is `limit`; UserError when strict and dt
// exceeds it, quoting `rule` (how the limit follows from the rates).
StepPlan plan_steps(double limit, const SolverOptions& options,
                    const char* rule = "dt <= 2 h^2 / (4 (Dxx + Dyy) + 2 |Dxy|)");

struct RunReport {
  StepPlan plan;
  int steps = 0;               // as requested
  double seconds = 0.0;        // wall time of the stepping
  double cell_updates = 0.0;   // cells x sub-steps taken
};

namespace detail {
class Engine;
struct Progress {
  long long substeps = 0;
  int steps = 0;
};
}

// A running simulation: the grid in the solver's own layout, advanced step by step. Building
// one allocates and fills the solver's buffers (page faults cost); advancing reuses them. The
// grid is taken by value (move it in): at 4096x4096 each copy of the state is 128 MiB.
class Simulation {
 public:
  // `model` must outlive the simulation. UserError for bad options (see plan_steps).
  Simulation(const Model& model, Grid initial, SolverOptions options);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Advances `steps` steps (each options.dt, sub-stepped per the plan), calling on_progress
  // and on_frame as the options say. UserError when a value stops being finite.
  RunReport advance(int steps);
  // The grid now.
  const Grid& state();
  // The grid now, ending the simulation: the solver's buffers are given back first, so that the
  // state is held at most twice at any time.
  Grid take_state() &&;
  const StepPlan& plan() const { return plan_; }

 private:
  const Model& model_;
  SolverOptions options_;
  StepPlan plan_;
  Grid grid_;
  std::unique_ptr<detail::Engine> engine_;
  detail::Progress progress_;
};

// Advances `grid` (made by model.initial_state) by options.steps steps. On a bad option `grid`
// is left as it was; when a step blows up, it holds the state it reached.
RunReport simulate(const Model& model, Grid& grid, const SolverOptions& options);

}  // namespace proctex::rd
