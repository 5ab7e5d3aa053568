#include "proctex/rd/solver.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstdint>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <new>
#include <numbers>
#include <optional>
#include <string>

#include "proctex/base/error.h"
#include "proctex/base/float_mode.h"
#include "proctex/base/page_buffer.h"
#include "proctex/base/parallel.h"
#include "proctex/rd/detail/kernels.h"
#include "proctex/rd/detail/rows.h"
#include "proctex/rd/detail/stepping.h"
#include "proctex/rd/detail/workspace_pool.h"

namespace proctex::rd {

std::optional<Boundary> parse_boundary(std::string_view name) {
  if (name == "periodic") return Boundary::Periodic;
  if (name == "zero-flux") return Boundary::ZeroFlux;
  return std::nullopt;
}
namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

struct Tensor {
  double xx = 0, yy = 0, xy = 0;  // in image coordinates, y up
};

Tensor diffusion_tensor(double rate, const Anisotropy& a) {
  const double angle = a.angle_degrees * std::numbers::pi / 180.0;
  const double c = std::cos(angle), s = std::sin(angle);
  return {rate * (a.ax * c * c + a.ay * s * s), rate * (a.ax * s * s + a.ay * c * c),
          rate * (a.ax - a.ay) * c * s};
}

// The stencil weights of each species (before any diffusion map), and the stability limit
// with the map's largest scale.
struct Stencils {
  std::vector<StencilWeights> weights;
  double limit = std::numeric_limits<double>::infinity();
};

Stencils stencils(const Model& model, const SolverOptions& options) {
  const std::vector<float> rates = model.diffusion();
  if (!options.anisotropy.empty() && options.anisotropy.size() != rates.size())
    throw UserError("internal: anisotropy needs one entry per species");
  const double h = model.spacing();
  if (!(h > 0.0) || !std::isfinite(h))
    throw SettingError("param", "h=" + number(h), ": the grid spacing must be positive");
  double max_scale = 1.0;
  if (!options.diffusion_scale.empty())
    max_scale = *std::max_element(options.diffusion_scale.begin(), options.diffusion_scale.end());
  Stencils out;
  for (std::size_t s = 0; s < rates.size(); ++s) {
    if (!(rates[s] >= 0.0f))
      throw UserError("the diffusion rate of " + model.species()[s] + " (" + number(rates[s]) +
                      ") must not be negative");
    const Anisotropy a = options.anisotropy.empty() ? Anisotropy{} : options.anisotropy[s];
    const Tensor t = diffusion_tensor(rates[s], a);
    // Rows count downwards, so the mixed term changes sign.
    const double xy_rows = -t.xy;
    const double h2 = h * h;
    out.weights.push_back({static_cast<float>(t.xx / h2), static_cast<float>(t.yy / h2),
                           static_cast<float>(xy_rows / (2.0 * h2)),
                           static_cast<float>(-xy_rows / (2.0 * h2))});
    const double spectral = max_scale * (4.0 * (t.xx + t.yy) + 2.0 * std::abs(t.xy)) / h2;
    if (spectral > 0.0) out.limit = std::min(out.limit, 2.0 / spectral);
  }
  return out;
}

void check_options(const SolverOptions& o, int width, int height) {
  if (!(o.dt > 0.0f) || !std::isfinite(o.dt))
    throw SettingError("dt", number(o.dt), ": the time step must be a positive number");
  if (o.steps < 0) throw SettingError("steps", std::to_string(o.steps), ": must not be negative");
  for (const Anisotropy& a : o.anisotropy) {
    if (!(a.ax > 0.0f) || !(a.ay > 0.0f) || !std::isfinite(a.ax) || !std::isfinite(a.ay) ||
        !std::isfinite(a.angle_degrees))
      throw SettingError("anisotropy", number(a.ax) + "," + number(a.ay) + "," + number(a.angle_degrees),
                         ": the scales must be positive numbers");
  }
  if (!o.diffusion_scale.empty()) {
    if (o.diffusion_scale.size() !=
        static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
      throw UserError("internal: the diffusion scale needs one value per cell");
    for (float s : o.diffusion_scale)
      if (!(s > 0.0f) || !std::isfinite(s))
        throw UserError("the diffusion map's scale must be positive everywhere (got " +
                        number(s) + "); give MIN,MAX above 0");
  }
}

// Rows start on a 64-byte boundary (kRowOffset floats into their padded row), so that the
// kernels' loads at x and their stores are aligned; only the loads at x - 1 and x + 1 straddle
// cache lines.
constexpr std::size_t kAlign = 64;
constexpr std::size_t kRowOffset = kAlign / sizeof(float);

std::size_t padded_stride(int width) {
  const std::size_t used = kRowOffset + static_cast<std::size_t>(width) + 1;
  return (used + kRowOffset - 1) / kRowOffset * kRowOffset;
}

// Zeroed floats on a 64-byte boundary.
class AlignedFloats {
 public:
  AlignedFloats() = default;
  explicit AlignedFloats(std::size_t count)
      : data_(static_cast<float*>(::operator new[](count * sizeof(float), std::align_val_t{kAlign}))),
        size_(count) {
    std::fill_n(data_.get(), count, 0.0f);
  }
  float* data() { return data_.get(); }
  const float* data() const { return data_.get(); }
  std::size_t size() const { return size_; }
  float* begin() { return data_.get(); }
  float* end() { return data_.get() + size_; }
  const float* begin() const { return data_.get(); }
  const float* end() const { return data_.get() + size_; }

 private:
  struct Free {
    void operator()(float* p) const { ::operator delete[](p, std::align_val_t{kAlign}); }
  };
  std::unique_ptr<float[], Free> data_;
  std::size_t size_ = 0;
};

// The grid in padded rows: each row holds a ghost cell before and after its `width` cells. The
// planes are fresh kernel pages (base/page_buffer.h): nothing is zero-filled up front, and a page
// is first touched by the thread that writes its rows, so the faults are shared between cores.
struct PaddedPlanes {
  int width = 0, height = 0;
  std::size_t stride = 0;
  std::vector<PageBuffer<float>> planes;

  PaddedPlanes() = default;

  PaddedPlanes(int w, int h, std::size_t species) : width(w), height(h), stride(padded_stride(w)) {
    for (std::size_t s = 0; s < species; ++s)
      planes.emplace_back(stride * static_cast<std::size_t>(h));
  }
  float* row(std::size_t s, int y) {
    return planes[s].data() + stride * static_cast<std::size_t>(y) + kRowOffset;
  }
  const float* row(std::size_t s, int y) const {
    return planes[s].data() + stride * static_cast<std::size_t>(y) + kRowOffset;
  }
};

void fill_ghosts(float* row, int width, Boundary boundary) {
  if (boundary == Boundary::Periodic) {
    row[-1] = row[width - 1];
    row[width] = row[0];
  } else {
    row[-1] = row[0];
    row[width] = row[width - 1];
  }
}

// A thread's scratch: the rows of the intermediate steps (three per step and species), the
// diffusion terms of one row and the model's reaction.
struct Workspace {
  AlignedFloats ring;
  AlignedFloats lap;
  AlignedFloats zeros;
  std::unique_ptr<RowReaction> reaction;
};

}  // namespace

namespace detail {

class Engine {
 public:
  Engine(const Model& model, const Grid& grid, const SolverOptions& options,
         const Stencils& stencils, const StepPlan& plan)
      : model_(model), options_(options), weights_(stencils.weights), plan_(plan),
        width_(grid.width), height_(grid.height), species_(grid.planes.size()),
        current_(grid.width, grid.height, species_), next_(grid.width, grid.height, species_),
        kernels_(detail::row_kernels(active_isa())) {
    load(grid);
    cell_ = model.cell_data(Domain::grid(width_, height_), options.seed);
    if (!options.diffusion_scale.empty()) {
      map_.emplace(width_, height_, 1);
      for (int y = 0; y < height_; ++y) {
        float* row = map_->row(0, y);
        std::copy_n(options.diffusion_scale.data() + static_cast<std::size_t>(y) * width_,
                    width_, row);
        fill_ghosts(row, width_, options.boundary);
      }
    }
    fused_ = std::max(1, options.fused_steps);
    if (!options.frozen.empty()) {
      // Frozen cells are put back after every step, so steps cannot be fused.
      fused_ = 1;
      for (std::size_t i = 0; i < options.frozen.size(); ++i) {
        if (!options.frozen[i]) continue;
        frozen_.push_back(i);
        for (std::size_t s = 0; s < species_; ++s) frozen_values_.push_back(grid.planes[s][i]);
      }
    }
    // The built-in reactions work out the plain 5-point term in their own loop.
    fused_diffusion_ = !map_ && model.reaction(Domain::grid(1, 1))->fuses_diffusion();
    for (const StencilWeights& w : weights_) fused_diffusion_ = fused_diffusion_ && !w.diagonal();
    const int threads = options.threads > 0 ? options.threads : hardware_threads();
    // Enough bands to keep every thread busy, each tall enough that the rows recomputed at
    // its edges (about fused_steps) cost little.
    band_ = std::max(4 * fused_, (height_ + 4 * threads - 1) / (4 * threads));
  }

  void load(const Grid& grid) {
    for_rows([&](int y) {
      for (std::size_t s = 0; s < species_; ++s) {
        float* row = current_.row(s, y);
        std::copy_n(grid.planes[s].data() + grid.index(0, y), width_, row);
        fill_ghosts(row, width_, options_.boundary);
      }
    });
  }

  // Copies the state into `grid`, giving it planes first where it has none (Simulation keeps
  // none while it runs).
  void store(Grid& grid) const {
    for (auto& plane : grid.planes)
      if (plane.size() != grid.cell_count()) plane = std::vector<float>(grid.cell_count());
    for_rows([&](int y) {
      for (std::size_t s = 0; s < species_; ++s)
        std::copy_n(current_.row(s, y), width_, grid.planes[s].data() + grid.index(0, y));
    });
  }

  // Gives back the buffer the next step writes (taken again by the next advance).
  void release_scratch() { next_ = PaddedPlanes(); }

  // Non-finite floats are those whose magnitude bits are at least infinity's; an integer max
  // over the plane vectorises, where testing each value would not. The rows are shared between
  // the threads: at 4096x4096 a check reads 128 MiB.
  bool finite() const {
    std::atomic<bool> all_finite{true};
    for_rows([&](int y) {
      std::uint32_t largest = 0;
      for (std::size_t s = 0; s < species_; ++s) {
        const float* row = current_.row(s, y);
        for (int x = 0; x < width_; ++x)
          largest = std::max(largest, std::bit_cast<std::uint32_t>(row[x]) & 0x7fffffffu);
      }
      if (largest >= 0x7f800000u) all_finite.store(false, std::memory_order_relaxed);
    });
    return all_finite.load();
  }

  // Sub-steps per pass: the options' (frozen cells take one at a time).
  int batch_size() const { return fused_; }

  // Advances `count` (<= fused_steps()) sub-steps, the first at simulated time `time`.
  void advance(int count, double time) {
    if (next_.planes.empty()) next_ = PaddedPlanes(width_, height_, species_);
    const std::size_t bands = static_cast<std::size_t>((height_ + band_ - 1) / band_);
    parallel_for_chunks(bands, 1, options_.threads, [&](std::size_t begin, std::size_t end) {
      // Flush denormals (and treat them as zero) while stepping: concentrations decaying
      // towards 0 would otherwise spend most of their time in slow denormal arithmetic.
      const FlushDenormals flush;
      std::unique_ptr<Workspace> ws = acquire();
      for (std::size_t b = begin; b < end; ++b) {
        const int b0 = static_cast<int>(b) * band_;
        run_band(*ws, b0, std::min(height_, b0 + band_), count, time);
      }
      release(std::move(ws));
    });
    std::swap(current_, next_);
    restore_frozen();
  }

 private:
  // Puts the frozen cells' values back, then refreshes the ghost cells of the rows they are in.
  void restore_frozen() {
    for (std::size_t k = 0; k < frozen_.size(); ++k) {
      const int y = static_cast<int>(frozen_[k] / static_cast<std::size_t>(width_));
      const int x = static_cast<int>(frozen_[k] % static_cast<std::size_t>(width_));
      for (std::size_t s = 0; s < species_; ++s) current_.row(s, y)[x] = frozen_values_[k * species_ + s];
    }
    int last_row = -1;
    for (std::size_t index : frozen_) {
      const int y = static_cast<int>(index / static_cast<std::size_t>(width_));
      if (y == last_row) continue;
      for (std::size_t s = 0; s < species_; ++s) fill_ghosts(current_.row(s, y), width_, options_.boundary);
      last_row = y;
    }
  }

  // Runs body(y) for every row, in bands on the options' threads.
  template <class Body>
  void for_rows(Body body) const {
    parallel_for_chunks(static_cast<std::size_t>(height_), 64, options_.threads, [&](std::size_t begin, std::size_t end) {
      for (std::size_t y = begin; y < end; ++y) body(static_cast<int>(y));
    });
  }

  // The physical row of a virtual row index (bands compute rows beyond their edges).
  int physical(int r) const {
    if (options_.boundary == Boundary::Periodic) return ((r % height_) + height_) % height_;
    const int period = 2 * height_;
    const int m = ((r % period) + period) % period;
    return m < height_ ? m : period - 1 - m;
  }

  std::unique_ptr<Workspace> acquire() {
    return pool_.acquire([&] {
      auto ws = std::make_unique<Workspace>();
      ws->ring = AlignedFloats(static_cast<std::size_t>(std::max(0, fused_ - 1)) * 3 * species_ *
                               current_.stride);
      ws->lap = AlignedFloats(species_ * current_.stride);
      ws->zeros = AlignedFloats(current_.stride);
      ws->reaction = model_.reaction(Domain::grid(width_, height_));
      return ws;
    });
  }
  void release(std::unique_ptr<Workspace> ws) { pool_.release(std::move(ws)); }

  // Row r of intermediate level j (1 .. count - 1) in the ring, species s.
  static float* ring_row(Workspace& ws, std::size_t species, std::size_t stride, int level,
                         int r, std::size_t s) {
    const std::size_t slot = static_cast<std::size_t>(((r % 3) + 3) % 3);
    return ws.ring.data() +
           ((static_cast<std::size_t>(level - 1) * 3 + slot) * species + s) * stride + kRowOffset;
  }

  // Carries rows [b0, b1) through `count` sub-steps. Level j holds the rows after j sub-steps;
  // level 0 is current_, level `count` goes to next_. Level j needs rows
  // [b0 - (count - j), b1 + (count - j)), computed from three rows each of level j - 1.
  void run_band(Workspace& ws, int b0, int b1, int count, double time) {
    const std::size_t stride = current_.stride;
    auto level_row = [&](int level, int r, std::size_t s) -> const float* {
      if (level == 0) return current_.row(s, physical(r));
      return ring_row(ws, species_, stride, level, r, s);
    };
    for (int t = b0 - count + 2; t < b1 + count; ++t) {
      for (int j = 1; j <= count; ++j) {
        const int r = t - j;
        if (r < b0 - (count - j) || r >= b1 + (count - j)) continue;
        const int p = physical(r);
        ReactRow react;
        react.width = width_;
        react.dt = plan_.dt;
        react.row = p;
        react.first = static_cast<std::size_t>(p) * static_cast<std::size_t>(width_);
        react.time = static_cast<float>(time + (j - 1) * static_cast<double>(plan_.dt));
        for (std::size_t c = 0; c < cell_.size() && c < 2; ++c)
          react.cell[c] = cell_[c].data() + static_cast<std::size_t>(p) * width_;
        react.fused = fused_diffusion_;
        for (std::size_t s = 0; s < species_; ++s) {
          react.up[s] = level_row(j - 1, r - 1, s);
          react.mid[s] = level_row(j - 1, r, s);
          react.down[s] = level_row(j - 1, r + 1, s);
          react.w[s] = weights_[s];
          react.out[s] = j == count ? next_.row(s, p) : ring_row(ws, species_, stride, j, r, s);
          if (fused_diffusion_) continue;
          const StencilWeights& w = weights_[s];
          if (w.wx == 0.0f && w.wy == 0.0f && !w.diagonal()) {
            react.lap[s] = ws.zeros.data();
            continue;
          }
          float* lap = ws.lap.data() + s * stride;
          detail::DiffuseRow d;
          d.width = width_;
          d.up = react.up[s];
          d.mid = react.mid[s];
          d.down = react.down[s];
          d.lap = lap;
          d.w = w;
          if (map_) {
            d.map_up = map_->row(0, physical(r - 1));
            d.map_mid = map_->row(0, p);
            d.map_down = map_->row(0, physical(r + 1));
          }
          kernels_.diffuse(d);
          react.lap[s] = lap;
        }
        ws.reaction->react(react);
        for (std::size_t s = 0; s < species_; ++s)
          fill_ghosts(react.out[s], width_, options_.boundary);
      }
    }
  }

  const Model& model_;
  const SolverOptions& options_;
  std::vector<StencilWeights> weights_;
  StepPlan plan_;
  int width_, height_;
  std::size_t species_;
  PaddedPlanes current_, next_;
  std::optional<PaddedPlanes> map_;
  std::vector<std::vector<float>> cell_;
  const detail::RowKernels& kernels_;
  int fused_ = 8;
  std::vector<std::size_t> frozen_;   // cell indices, row-major, ascending
  std::vector<float> frozen_values_;  // species_ per frozen cell
  bool fused_diffusion_ = false;
  int band_ = 64;
  WorkspacePool<Workspace> pool_;
};

}  // namespace detail

StepPlan plan_steps(double limit, const SolverOptions& options, const char* rule) {
  StepPlan plan;
  plan.limit = static_cast<float>(limit);
  plan.dt = options.dt;
  if (static_cast<double>(options.dt) > limit * (1.0 + 1e-6)) {
    if (options.strict)
      throw SettingError("dt", number(options.dt), " exceeds the explicit stability limit " +
                      number(limit) +
                      " for these diffusion rates (" + rule + "); "
                      "give a smaller --dt, or leave out --strict to sub-step");
    // Sub-steps stay 10% under the limit: at the limit itself the grid's checkerboard mode
    // is only neutral for diffusion, and a reaction's own dynamics can make it grow.
    const double target = 0.9 * limit;
    if (!(static_cast<double>(options.dt) / target < 1e6))
      throw SettingError("dt", number(options.dt), " would need more than a million sub-steps per step: the "
                      "stability limit is " + number(limit) + " (diffusion rates or weights too large)");
    plan.substeps = static_cast<int>(std::ceil(options.dt / target * (1.0 - 1e-9)));
    plan.substeps = std::max(plan.substeps, 2);
    plan.dt = static_cast<float>(static_cast<double>(options.dt) / plan.substeps);
    while (static_cast<double>(plan.dt) > target) {
      ++plan.substeps;
      plan.dt = static_cast<float>(static_cast<double>(options.dt) / plan.substeps);
    }
  }
  return plan;
}

StepPlan plan_steps(const Model& model, const SolverOptions& options) {
  return plan_steps(stencils(model, options).limit, options);
}

namespace {

// UserError when the options or the grid cannot run (before anything is moved or allocated).
void check_simulation(const Model& model, const Grid& grid, const SolverOptions& options) {
  check_options(options, grid.width, grid.height);
  if (!options.frozen.empty() && options.frozen.size() != grid.cell_count())
    throw UserError("internal: frozen cells need one flag per cell");
  if (grid.planes.size() != model.species().size())
    throw UserError("internal: the grid does not belong to the " + model.name() + " model");
  plan_steps(model, options);
}

}  // namespace

Simulation::Simulation(const Model& model, Grid initial, SolverOptions options)
    : model_(model), options_(std::move(options)), grid_(std::move(initial)) {
  check_simulation(model, grid_, options_);
  plan_ = plan_steps(model, options_);
  engine_ = std::make_unique<detail::Engine>(model, grid_, options_, stencils(model, options_),
                                             plan_);
  // The engine holds the state now: the grid's own planes are given back while it runs, and
  // state() fills them again.
  for (std::vector<float>& plane : grid_.planes) std::vector<float>().swap(plane);
}

Simulation::~Simulation() = default;

RunReport Simulation::advance(int steps) {
  return detail::run_steps(*engine_, steps, plan_, options_, progress_, grid_);
}

const Grid& Simulation::state() {
  engine_->store(grid_);
  return grid_;
}

Grid Simulation::take_state() && {
  engine_->release_scratch();
  engine_->store(grid_);
  engine_.reset();
  return std::move(grid_);
}

RunReport simulate(const Model& model, Grid& grid, const SolverOptions& options) {
  check_simulation(model, grid, options);  // a bad option leaves `grid` as it was
  Simulation simulation(model, std::move(grid), options);
  RunReport report;
  try {
    report = simulation.advance(options.steps);
  } catch (...) {
    grid = std::move(simulation).take_state();  // as far as it got
    throw;
  }
  grid = std::move(simulation).take_state();
  return report;
}

}  // namespace proctex::rd
