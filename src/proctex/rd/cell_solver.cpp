#include "proctex/rd/cell_solver.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <string>

#include "proctex/base/error.h"
#include "proctex/base/float_mode.h"
#include "proctex/base/parallel.h"
#include "proctex/base/transform.h"
#include "proctex/rd/detail/kernels.h"
#include "proctex/rd/detail/rows.h"
#include "proctex/rd/detail/stepping.h"
#include "proctex/rd/detail/workspace_pool.h"

namespace proctex::rd {
namespace {

// Cells per chunk: a chunk is one "row" for the reaction kernels, and the unit of parallel work.
constexpr std::size_t kChunk = 1024;
// Planes of the padded neighbour table: relaxed cells have 4 to 9 neighbours (6 on average).
constexpr std::uint32_t kMaxDegree = 7;

// cos^2 of the angle between a pair's direction e, laid into the tangent plane of normal n, and
// the field's direction d there.
float alignment(const Vec3f& e, const Vec3f& n, const Vec3f& d) {
  const float c = dot(normalize(e - n * dot(e, n)), d);
  return c * c;
}

// The anisotropy scale of each pair for (ax, ay) along and across the direction field.
std::vector<float> anisotropy_scale(const surface::CellGraph& g, const std::vector<Vec3f>& dir,
                                    const Anisotropy& a) {
  const float p = 1.5f * a.ax - 0.5f * a.ay;
  const float q = std::max(1.5f * a.ay - 0.5f * a.ax, 0.05f * std::min(a.ax, a.ay));
  const float pp = std::max(p, 0.05f * std::min(a.ax, a.ay));
  std::vector<float> scale(g.neighbours.size());
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::uint32_t k = g.offsets[i]; k < g.offsets[i + 1]; ++k) {
      const std::uint32_t j = g.neighbours[k];
      const Vec3f e = g.sites[j].position - g.sites[i].position;
      const float c2 = std::clamp(0.5f * (alignment(e, g.normals[i], dir[i]) + alignment(e, g.normals[j], dir[j])),
                                  0.0f, 1.0f);
      scale[k] = pp * c2 + q * (1.0f - c2);
    }
  return scale;
}

struct Workspace {
  std::vector<float> lap;
  std::unique_ptr<RowReaction> reaction;
};

}  // namespace

namespace detail {

class CellEngine {
 public:
  CellEngine(const Model& model, const surface::CellGraph& graph, const SurfaceDiffusion& diffusion,
             const Grid& initial, const SolverOptions& options)
      : model_(model), graph_(graph), options_(options), domain_(Domain::cells(graph)),
        n_(graph.size()), species_(initial.planes.size()) {
    if (diffusion.weights.size() != graph.neighbours.size())
      throw UserError("internal: the surface Laplacian needs one weight per neighbour pair");
    const std::vector<float> rates = model.diffusion();
    std::vector<float> map_scale;
    if (!options.diffusion_scale.empty()) {
      map_scale.resize(graph.neighbours.size());
      for (std::size_t i = 0; i < n_; ++i)
        for (std::uint32_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k)
          map_scale[k] = 0.5f * (options.diffusion_scale[i] + options.diffusion_scale[graph.neighbours[k]]);
    }
    // Species whose weights differ only by their rate share one array.
    for (std::size_t s = 0; s < species_; ++s) {
      const Anisotropy a = options.anisotropy.empty() || diffusion.direction.empty()
                               ? Anisotropy{} : options.anisotropy[s];
      std::size_t found = arrays_.size();
      for (std::size_t k = 0; k < arrays_.size(); ++k)
        if (array_anisotropy_[k].ax == a.ax && array_anisotropy_[k].ay == a.ay) found = k;
      if (found == arrays_.size()) {
        std::vector<float> w = diffusion.weights;
        if (a.ax != 1.0f || a.ay != 1.0f) {
          const std::vector<float> scale = anisotropy_scale(graph, diffusion.direction, a);
          for (std::size_t k = 0; k < w.size(); ++k) w[k] *= scale[k];
        }
        for (std::size_t k = 0; k < map_scale.size(); ++k) w[k] *= map_scale[k];
        arrays_.push_back(std::move(w));
        array_anisotropy_.push_back(a);
      }
      species_array_.push_back(found);
      rate_.push_back(rates[s]);
    }
    // Gershgorin: the spectral radius of D lap is at most 2 max_i D sum_j w_ij.
    limit_ = std::numeric_limits<double>::infinity();
    for (std::size_t s = 0; s < species_; ++s) {
      const std::vector<float>& w = arrays_[species_array_[s]];
      double row_max = 0.0;
      for (std::size_t i = 0; i < n_; ++i) {
        double sum = 0.0;
        for (std::uint32_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) sum += w[k];
        row_max = std::max(row_max, sum);
      }
      const double spectral = 2.0 * static_cast<double>(rate_[s]) * row_max;
      if (spectral > 0.0) limit_ = std::min(limit_, 2.0 / spectral);
    }
    to_padded_table();
    current_ = initial.planes;
    next_ = initial.planes;
    cell_ = model.cell_data(domain_, options.seed);
    frozen_ = options.frozen;
  }

  double limit() const { return limit_; }


  bool finite() const {
    std::uint32_t largest = 0;
    for (const auto& plane : current_)
      for (float v : plane) largest = std::max(largest, std::bit_cast<std::uint32_t>(v) & 0x7fffffffu);
    return largest < 0x7f800000u;
  }

  void store(Grid& grid) const { grid.planes = current_; }

  void set_dt(float dt) { dt_ = dt; }
  // One sub-step at a time: cells are not fused.
  int batch_size() const { return 1; }

  // `count` sub-steps of dt, the first at simulated time `time`.
  void advance(int count, double time) {
    for (int k = 0; k < count; ++k) {
      const double at = time + k * static_cast<double>(dt_);
      const std::size_t chunks = (n_ + kChunk - 1) / kChunk;
      parallel_for_chunks(chunks, 1, options_.threads, [&](std::size_t begin, std::size_t end) {
        const FlushDenormals flush;
        std::unique_ptr<Workspace> ws = acquire();
        for (std::size_t c = begin; c < end; ++c) step_chunk(*ws, c * kChunk, std::min(n_, (c + 1) * kChunk), dt_, at);
        release(std::move(ws));
      });
      std::swap(current_, next_);
    }
  }

 private:
  void step_chunk(Workspace& ws, std::size_t b, std::size_t e, float dt, double time) {
    const std::size_t count = e - b;
    const std::uint32_t* nb = graph_.neighbours.data();
    ReactRow row;
    row.width = static_cast<int>(count);
    row.dt = dt;
    row.fused = false;
    row.first = b;
    row.time = static_cast<float>(time);
    for (std::size_t c = 0; c < cell_.size() && c < 2; ++c) row.cell[c] = cell_[c].data() + b;
    const std::uint32_t overflow_begin = overflow_offsets_[b], overflow_end = overflow_offsets_[e];
    for (std::size_t s = 0; s < species_; ++s) {
      const float* C = current_[s].data();
      row.mid[s] = C + b;
      row.up[s] = row.down[s] = row.mid[s];
      row.lap[s] = ws.lap.data() + s * kChunk;
      row.out[s] = next_[s].data() + b;
    }
    // Species that share a weight array go through the kernel in pairs.
    for (std::size_t s = 0; s < species_;) {
      const std::size_t a = species_array_[s];
      const bool pair = s + 1 < species_ && species_array_[s + 1] == a;
      DiffuseCells d;
      d.count = static_cast<int>(count);
      d.degree = static_cast<int>(degree_);
      d.stride = n_;
      d.nb = table_nb_.data() + b;
      d.w = table_w_[a].data() + b;
      d.species = pair ? 2 : 1;
      for (int k = 0; k < d.species; ++k) {
        const std::size_t sk = s + static_cast<std::size_t>(k);
        d.values[k] = current_[sk].data();
        d.mid[k] = current_[sk].data() + b;
        d.rate[k] = rate_[sk];
        d.lap[k] = ws.lap.data() + sk * kChunk;
      }
      kernels_.diffuse_cells(d);
      s += static_cast<std::size_t>(d.species);
    }
    for (std::size_t s = 0; s < species_ && overflow_begin != overflow_end; ++s) {
      const float* w = arrays_[species_array_[s]].data();
      const float* C = current_[s].data();
      float* lap = ws.lap.data() + s * kChunk;
      for (std::uint32_t o = overflow_begin; o < overflow_end; ++o) {
        const std::uint32_t i = overflow_cell_[o], k = overflow_[o];
        lap[i - b] += rate_[s] * (w[k] * (C[nb[k]] - C[i]));
      }
    }
    ws.reaction->react(row);
    if (!frozen_.empty())
      for (std::size_t s = 0; s < species_; ++s)
        for (std::size_t i = b; i < e; ++i)
          if (frozen_[i]) next_[s][i] = current_[s][i];
  }

  // The neighbour lists as a padded table of kMaxDegree planes at most (detail::DiffuseCells);
  // the rare neighbours past it stay in a small overflow list.
  void to_padded_table() {
    std::uint32_t widest = 0;
    for (std::size_t i = 0; i < n_; ++i) widest = std::max(widest, graph_.offsets[i + 1] - graph_.offsets[i]);
    degree_ = std::min<std::uint32_t>(widest, kMaxDegree);
    table_nb_.assign(static_cast<std::size_t>(degree_) * n_, 0);
    table_w_.assign(arrays_.size(), std::vector<float>(static_cast<std::size_t>(degree_) * n_, 0.0f));
    overflow_offsets_.assign(n_ + 1, 0);
    for (std::size_t i = 0; i < n_; ++i) {
      const std::uint32_t first = graph_.offsets[i], count = graph_.offsets[i + 1] - first;
      for (std::uint32_t k = 0; k < degree_; ++k) {
        const std::size_t slot = static_cast<std::size_t>(k) * n_ + i;
        table_nb_[slot] = k < count ? graph_.neighbours[first + k] : static_cast<std::uint32_t>(i);
        for (std::size_t a = 0; a < arrays_.size(); ++a) table_w_[a][slot] = k < count ? arrays_[a][first + k] : 0.0f;
      }
      for (std::uint32_t k = degree_; k < count; ++k) {
        overflow_.push_back(first + k);
        overflow_cell_.push_back(static_cast<std::uint32_t>(i));
      }
      overflow_offsets_[i + 1] = static_cast<std::uint32_t>(overflow_.size());
    }
  }

  std::unique_ptr<Workspace> acquire() {
    return pool_.acquire([&] {
      auto ws = std::make_unique<Workspace>();
      ws->lap.assign(species_ * kChunk, 0.0f);
      ws->reaction = model_.reaction(domain_);
      return ws;
    });
  }
  void release(std::unique_ptr<Workspace> ws) { pool_.release(std::move(ws)); }

  const Model& model_;
  const surface::CellGraph& graph_;
  const SolverOptions& options_;
  Domain domain_;
  std::size_t n_, species_;
  std::vector<std::vector<float>> arrays_;
  std::vector<Anisotropy> array_anisotropy_;
  std::vector<std::size_t> species_array_;
  std::vector<float> rate_;
  double limit_ = 0.0;
  float dt_ = 0.0f;
  std::vector<std::vector<float>> current_, next_, cell_;
  std::vector<std::uint8_t> frozen_;
  const RowKernels& kernels_ = row_kernels(active_isa());
  std::uint32_t degree_ = 0;
  std::vector<std::uint32_t> table_nb_;            // degree_ planes of n_
  std::vector<std::vector<float>> table_w_;        // per weight array, likewise
  std::vector<std::uint32_t> overflow_offsets_, overflow_;  // CSR positions past degree_
  std::vector<std::uint32_t> overflow_cell_;               // the cell of each overflow_ entry
  WorkspacePool<Workspace> pool_;
};

}  // namespace detail

CellSimulation::CellSimulation(const Model& model, const surface::CellGraph& graph,
                               const SurfaceDiffusion& diffusion, const Grid& initial,
                               SolverOptions options)
    : options_(std::move(options)), grid_(initial) {
  if (initial.planes.size() != model.species().size() || initial.cell_count() != graph.size())
    throw UserError("internal: the state does not belong to the " + model.name() + " model on these cells");
  if (!(options_.dt > 0.0f) || !std::isfinite(options_.dt))
    throw SettingError("dt", std::to_string(options_.dt), ": the time step must be a positive number");
  if (!options_.diffusion_scale.empty() && options_.diffusion_scale.size() != graph.size())
    throw UserError("internal: the diffusion scale needs one value per cell");
  for (float s : options_.diffusion_scale)
    if (!(s > 0.0f) || !std::isfinite(s))
      throw UserError("the diffusion map's scale must be positive everywhere (got " + std::to_string(s) +
                      "); give MIN,MAX above 0");
  for (const Anisotropy& a : options_.anisotropy)
    if (!(a.ax > 0.0f) || !(a.ay > 0.0f) || !std::isfinite(a.ax) || !std::isfinite(a.ay))
      throw SettingError("anisotropy", "", ": the scales must be positive numbers");
  if (!options_.anisotropy.empty() && options_.anisotropy.size() != model.species().size())
    throw UserError("internal: anisotropy needs one entry per species");
  if (!options_.frozen.empty() && options_.frozen.size() != graph.size())
    throw UserError("internal: frozen cells need one flag per cell");
  if (!diffusion.direction.empty() && diffusion.direction.size() != graph.size())
    throw UserError("internal: the direction field needs one direction per cell");
  engine_ = std::make_unique<detail::CellEngine>(model, graph, diffusion, initial, options_);
  plan_ = plan_steps(engine_->limit(), options_, "on cells, dt <= 1 / max_i sum_j D w_ij");
  engine_->set_dt(plan_.dt);
}

CellSimulation::~CellSimulation() = default;


RunReport CellSimulation::advance(int steps) {
  return detail::run_steps(*engine_, steps, plan_, options_, progress_, grid_);
}

const Grid& CellSimulation::state() {
  engine_->store(grid_);
  return grid_;
}

}  // namespace proctex::rd
