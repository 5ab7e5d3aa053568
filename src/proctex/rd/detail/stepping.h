#pragma once
// The stepping loop both solvers share (solver.h on grids, cell_solver.h on cells): a run of
// steps, each plan.substeps sub-steps, handed to the engine in batches of at most
// engine.batch_size() sub-steps; blow-up checks and progress about every 2% of the run (every
// 64 sub-steps at most, every 4096 at least, so the scan over the state costs little); frames
// every options.frame_every steps.
#include <algorithm>
#include <chrono>
#include <string>

#include "proctex/base/error.h"
#include "proctex/rd/grid.h"
#include "proctex/rd/solver.h"

namespace proctex::rd::detail {

// (Progress, where a simulation is, is declared in solver.h.)
// Engine: advance(count, time) takes `count` sub-steps from simulated time `time`; finite();
// store(Grid&); batch_size().
template <class Engine>
RunReport run_steps(Engine& engine, int steps, const StepPlan& plan, const SolverOptions& options,
                    Progress& progress, Grid& grid) {
  RunReport report;
  report.plan = plan;
  report.steps = steps;
  const long long substeps = static_cast<long long>(steps) * plan.substeps;
  const long long frame = static_cast<long long>(options.frame_every) * plan.substeps;
  const long long batch = std::max(1, engine.batch_size());
  const long long check_every = std::clamp<long long>(substeps / 50, 64, 4096);
  const auto start = std::chrono::steady_clock::now();
  long long done = 0, last_check = 0;
  auto check = [&] {
    if (!engine.finite())
      throw UserError("the simulation blew up (non-finite values) before step " +
                      std::to_string(progress.steps + done / plan.substeps + 1) +
                      ": the reaction is too fast for this --dt; give a smaller --dt");
  };
  while (done < substeps) {
    long long count = std::min(batch, substeps - done);
    const long long absolute = progress.substeps + done;
    if (frame > 0) count = std::min(count, frame - absolute % frame);
    engine.advance(static_cast<int>(count), static_cast<double>(absolute) * static_cast<double>(plan.dt));
    done += count;
    if (done - last_check >= check_every || done == substeps) {
      last_check = done;
      check();
      if (options.on_progress) options.on_progress(static_cast<int>(done / plan.substeps), steps);
    }
    if (frame > 0 && (progress.substeps + done) % frame == 0 && options.on_frame) {
      check();
      engine.store(grid);
      options.on_frame(static_cast<int>((progress.substeps + done) / plan.substeps), grid);
    }
  }
  progress.substeps += substeps;
  progress.steps += steps;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.cell_updates = static_cast<double>(substeps) * static_cast<double>(grid.cell_count());
  return report;
}

}  // namespace proctex::rd::detail
