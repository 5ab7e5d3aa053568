// The surface pipeline and reaction-diffusion on its cells, against baselines measured in the
// same run (bench/run prints the tables through bench/surface_report.py):
//
//  1. Placement and relaxation on a generated sphere (uv_sphere(128, 256), 65k triangles):
//     random_points, a fixed number of relaxation passes from that random start, and
//     build_cells, for 25k, 100k and 400k points on 1 and 2 threads. Relaxation is reported per
//     pass (points x passes per second, and how the per-pass time grows with the points), in
//     random_points' order (as build_pipeline relaxes) and, for comparison, spatially sorted.
//  2. Reaction-diffusion (Turing and Gray-Scott, Turk's Laplacian) on the 100k cells that
//     build_pipeline makes on that sphere, on 1 and 2 threads, interleaved with the grid solver
//     (rd::Simulation) on a 316 x 316 grid (99,856 cells) on as many threads, so that load on
//     the shared machine falls on both alike. Also the surface solver on each instruction set
//     the CPU has (Turing, one thread): the diffusion's neighbour look-ups are gathers.
//
// With --export DIR it also writes the cell graph (CSR offsets and neighbours), each model's
// Turk weights, start, per-cell data, step plan and parameters, and its state after
// kCheckSteps steps, for bench/rd_surface_scipy.py: the SciPy baseline runs the same steps
// from the same start and checks that it reaches the same state.
//
// Plain timing rather than Google Benchmark: each repetition runs every variant once, in turn;
// reported are the medians over the repetitions (RD) or the best (relaxation, whose repetitions
// are few and long). Prints JSON on stdout; progress on stderr.
//
// Usage: surface_bench [--export DIR] [--repetitions N] [--quick]
//   --quick: 25k and 100k points only, 3 repetitions (a smoke test).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "proctex/base/cpu.h"
#include "proctex/rd/cell_solver.h"
#include "proctex/rd/domain.h"
#include "proctex/rd/models.h"
#include "proctex/rd/solver.h"
#include "proctex/surface/cells.h"
#include "proctex/surface/laplacian.h"
#include "proctex/surface/pipeline.h"
#include "proctex/surface/relax.h"
#include "proctex/surface/sampling.h"
#include "proctex/surface/surface_mesh.h"
#include "proctex/surface/test_meshes.h"

namespace {

using namespace proctex;
using Clock = std::chrono::steady_clock;

constexpr int kRelaxPasses = 5;
constexpr std::size_t kRdCells = 100000;
constexpr int kGridSide = 316;
constexpr int kCheckSteps = 50;
constexpr double kTargetSeconds = 0.12;  // per timed run of the RD benchmarks
const int kThreads[] = {1, 2};

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string number(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  return buffer;
}

template <class T>
void write_raw(const std::string& path, const std::vector<T>& data) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(data.data()),
            static_cast<std::streamsize>(data.size() * sizeof(T)));
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::vector<float> concat(const std::vector<std::vector<float>>& planes) {
  std::vector<float> all;
  for (const auto& p : planes) all.insert(all.end(), p.begin(), p.end());
  return all;
}

// 1. Placement and relaxation. Each repetition relaxes the same random start on 1 and 2 threads,
// in the order random_points gives (as build_pipeline relaxes them) and, as a diagnostic, sorted
// along a Morton curve first (sort_spatially: neighbours near in memory). The best of the
// repetitions is reported: on a shared machine the noise only ever adds time. 400k points get
// fewer repetitions, to keep the run short.
std::string bench_relaxation(const surface::SurfaceMesh& mesh, const std::vector<std::size_t>& sizes,
                             int repetitions) {
  std::ostringstream json;
  json << "[";
  bool first = true;
  for (std::size_t n : sizes) {
    const int reps = n >= 400000 ? std::min(repetitions, 2) : repetitions;
    std::vector<double> pass_s[2], sorted_pass_s[2];
    double random_s[2] = {}, cells_s[2] = {}, sort_s = 0.0;
    std::vector<surface::SurfacePoint> start, sorted_start;
    std::size_t edges = 0;
    for (int rep = 0; rep < reps; ++rep)
      for (int t = 0; t < 2; ++t) {
        const int threads = kThreads[t];
        surface::RelaxOptions options;
        options.iterations = kRelaxPasses;
        options.threads = threads;
        // random_points, sort_spatially and build_cells are timed once (first repetition).
        if (rep == 0) {
          auto s = Clock::now();
          start = surface::random_points(mesh, n, 1, threads);
          random_s[t] = seconds_since(s);
          if (t == 0) {
            sorted_start = start;
            s = Clock::now();
            surface::sort_spatially(sorted_start);
            sort_s = seconds_since(s);
          }
        }
        std::vector<surface::SurfacePoint> points = start;
        auto s = Clock::now();
        surface::RelaxReport report = surface::relax(mesh, points, options);
        pass_s[t].push_back(seconds_since(s) / report.passes);
        std::vector<surface::SurfacePoint> sorted = sorted_start;
        s = Clock::now();
        report = surface::relax(mesh, sorted, options);
        sorted_pass_s[t].push_back(seconds_since(s) / report.passes);
        if (rep == 0) {
          surface::sort_spatially(points);
          surface::CellOptions cell_options;
          cell_options.threads = threads;
          const auto c = Clock::now();
          const surface::CellGraph graph = surface::build_cells(mesh, points, cell_options);
          cells_s[t] = seconds_since(c);
          edges = graph.neighbours.size();
        }
      }
    for (int t = 0; t < 2; ++t) {
      json << (first ? "" : ",") << "\n  {\"points\": " << n << ", \"threads\": " << kThreads[t]
           << ", \"passes\": " << kRelaxPasses << ", \"repetitions\": " << reps
           << ", \"pass_s\": " << number(*std::min_element(pass_s[t].begin(), pass_s[t].end()))
           << ", \"pass_s_median\": " << number(median(pass_s[t]))
           << ", \"sorted_pass_s\": "
           << number(*std::min_element(sorted_pass_s[t].begin(), sorted_pass_s[t].end()))
           << ", \"random_points_s\": " << number(random_s[t])
           << ", \"sort_spatially_s\": " << number(sort_s)
           << ", \"build_cells_s\": " << number(cells_s[t])
           << ", \"mean_degree\": " << number(static_cast<double>(edges) / static_cast<double>(n))
           << "}";
      first = false;
    }
    std::fprintf(stderr, "relaxation: %zu points done\n", n);
  }
  json << "\n]";
  return json.str();
}

// Steps (a multiple of `multiple`) that take about kTargetSeconds, from one timed probe.
template <class Advance>
int calibrate(Advance&& advance, int probe, int multiple) {
  const auto s = Clock::now();
  advance(probe);
  const double per_step = seconds_since(s) / probe;
  const int steps = static_cast<int>(kTargetSeconds / std::max(per_step, 1e-9));
  return std::max(multiple, steps / multiple * multiple);
}

// 2. Reaction-diffusion on the cells against the grid solver; with `dir`, the export for SciPy.
std::string bench_rd(const surface::CellGraph& graph, int repetitions, const std::string& dir) {
  std::ostringstream json;
  json << "[";
  bool first = true;
  std::ostringstream meta_models;
  for (const std::string name : {"turing", "gray-scott"}) {
    const std::unique_ptr<rd::Model> model = rd::make_model(name);
    const rd::Domain domain = rd::Domain::cells(graph);
    const rd::Grid initial = model->initial_state(domain, {}, 1);
    rd::SurfaceDiffusion diffusion;
    diffusion.weights = surface::laplacian_weights(graph, surface::LaplacianKind::Turk, model->spacing());

    if (!dir.empty()) {
      rd::SolverOptions options;
      options.threads = 1;
      rd::CellSimulation check(*model, graph, diffusion, initial, options);
      check.advance(kCheckSteps);
      const std::vector<std::vector<float>> cell = model->cell_data(domain, options.seed);
      write_raw(dir + "/" + name + ".weights.f32", diffusion.weights);
      write_raw(dir + "/" + name + ".initial.f32", concat(initial.planes));
      write_raw(dir + "/" + name + ".cell.f32", concat(cell));
      write_raw(dir + "/" + name + ".after.f32", concat(check.state().planes));
      meta_models << (meta_models.tellp() > 0 ? ", " : "") << "\"" << name << "\": {\"species\": "
                  << initial.planes.size() << ", \"cell_planes\": " << cell.size()
                  << ", \"dt\": " << number(check.plan().dt) << ", \"substeps\": " << check.plan().substeps
                  << ", \"params\": {";
      for (std::size_t p = 0; p < model->params().size(); ++p)
        meta_models << (p ? ", " : "") << "\"" << model->params()[p].name << "\": "
                    << number(model->params()[p].value);
      meta_models << "}}";
    }

    // One simulation per variant, all warm; each repetition runs every variant once.
    const rd::Grid grid_initial = model->initial_state(kGridSide, kGridSide, {}, 1);
    std::vector<std::unique_ptr<rd::CellSimulation>> surface_sims;
    std::vector<std::unique_ptr<rd::Simulation>> grid_sims;
    std::vector<int> surface_steps, grid_steps;
    for (int threads : kThreads) {
      rd::SolverOptions options;
      options.threads = threads;
      surface_sims.push_back(std::make_unique<rd::CellSimulation>(*model, graph, diffusion, initial, options));
      grid_sims.push_back(std::make_unique<rd::Simulation>(*model, grid_initial, options));
      rd::CellSimulation& s = *surface_sims.back();
      rd::Simulation& g = *grid_sims.back();
      s.advance(8);
      g.advance(64);
      surface_steps.push_back(calibrate([&](int n) { s.advance(n); }, 32, 4));
      grid_steps.push_back(calibrate([&](int n) { g.advance(n); }, 256, 8 * 4));
    }
    std::vector<double> surface_rate[2], grid_rate[2];
    for (int rep = 0; rep < repetitions; ++rep)
      for (int t = 0; t < 2; ++t) {
        const rd::RunReport s = surface_sims[t]->advance(surface_steps[t]);
        surface_rate[t].push_back(s.cell_updates / s.seconds * 1e-6);
        const rd::RunReport g = grid_sims[t]->advance(grid_steps[t]);
        grid_rate[t].push_back(g.cell_updates / g.seconds * 1e-6);
      }
    for (int t = 0; t < 2; ++t) {
      json << (first ? "" : ",") << "\n  {\"model\": \"" << name << "\", \"threads\": " << kThreads[t]
           << ", \"cells\": " << graph.size() << ", \"grid_cells\": " << kGridSide * kGridSide
           << ", \"substeps\": " << surface_sims[t]->plan().substeps
           << ", \"surface_steps\": " << surface_steps[t] << ", \"grid_steps\": " << grid_steps[t]
           << ", \"repetitions\": " << repetitions
           << ", \"surface_mcells\": " << number(median(surface_rate[t]))
           << ", \"grid_mcells\": " << number(median(grid_rate[t])) << "}";
      first = false;
    }
    std::fprintf(stderr, "rd: %s done\n", name.c_str());
  }
  json << "\n]";

  if (!dir.empty()) {
    write_raw(dir + "/offsets.u32", graph.offsets);
    write_raw(dir + "/neighbours.u32", graph.neighbours);
    std::ofstream meta(dir + "/meta.json");
    meta << "{\"cells\": " << graph.size() << ", \"edges\": " << graph.neighbours.size()
         << ", \"check_steps\": " << kCheckSteps << ", \"models\": {" << meta_models.str() << "}}\n";
    if (!meta) throw std::runtime_error("cannot write " + dir + "/meta.json");
  }
  return json.str();
}

// The surface solver on each instruction set the CPU has (Turing, one thread), interleaved.
std::string bench_isa(const surface::CellGraph& graph, int repetitions) {
  const std::unique_ptr<rd::Model> model = rd::make_model("turing");
  const rd::Grid initial = model->initial_state(rd::Domain::cells(graph), {}, 1);
  rd::SurfaceDiffusion diffusion;
  diffusion.weights = surface::laplacian_weights(graph, surface::LaplacianKind::Turk, model->spacing());
  const Isa before = active_isa();
  std::vector<Isa> isas;
  std::vector<std::unique_ptr<rd::CellSimulation>> sims;
  std::vector<int> steps;
  for (Isa isa : {Isa::Generic, Isa::Avx2, Isa::Avx512}) {
    if (set_active_isa(isa) != isa) continue;
    rd::SolverOptions options;
    options.threads = 1;
    // The kernels are chosen when the simulation (and its reaction) is made.
    sims.push_back(std::make_unique<rd::CellSimulation>(*model, graph, diffusion, initial, options));
    isas.push_back(isa);
    sims.back()->advance(8);
    rd::CellSimulation& s = *sims.back();
    steps.push_back(calibrate([&](int n) { s.advance(n); }, 32, 4));
  }
  set_active_isa(before);
  std::vector<std::vector<double>> rate(isas.size());
  for (int rep = 0; rep < repetitions; ++rep)
    for (std::size_t k = 0; k < isas.size(); ++k) {
      const rd::RunReport r = sims[k]->advance(steps[k]);
      rate[k].push_back(r.cell_updates / r.seconds * 1e-6);
    }
  std::ostringstream json;
  json << "{";
  for (std::size_t k = 0; k < isas.size(); ++k)
    json << (k ? ", " : "") << "\"" << isa_name(isas[k]) << "\": " << number(median(rate[k]));
  json << "}";
  return json.str();
}

}  // namespace

int main(int argc, char** argv) {
  std::string dir;
  int repetitions = 5;
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--export" && i + 1 < argc)
      dir = argv[++i];
    else if (arg == "--repetitions" && i + 1 < argc)
      repetitions = std::max(1, std::atoi(argv[++i]));
    else if (arg == "--quick")
      quick = true;
    else {
      std::fprintf(stderr, "usage: surface_bench [--export DIR] [--repetitions N] [--quick]\n");
      return 2;
    }
  }
  if (quick) repetitions = std::min(repetitions, 3);
  try {
    const surface::SurfaceMesh mesh =
        surface::prepare_surface(surface::testing::uv_sphere(128, 256), "uv_sphere(128, 256)");

    const std::vector<std::size_t> sizes =
        quick ? std::vector<std::size_t>{25000, 100000} : std::vector<std::size_t>{25000, 100000, 400000};
    const std::string relaxation = bench_relaxation(mesh, sizes, std::min(repetitions, 3));

    // The RD cells: the whole pipeline, as `proctex rd --mesh` builds them (relaxed until
    // settled), timed once on 2 threads.
    surface::PipelineOptions options;
    options.cells = kRdCells;
    options.threads = 2;
    const auto s = Clock::now();
    const surface::Pipeline pipeline = surface::build_pipeline(mesh, options);
    const double pipeline_s = seconds_since(s);
    const surface::CellGraph& graph = pipeline.cells;
    std::uint32_t max_degree = 0;
    for (std::size_t i = 0; i < graph.size(); ++i)
      max_degree = std::max<std::uint32_t>(max_degree, static_cast<std::uint32_t>(graph.degree(i)));
    std::fprintf(stderr, "pipeline: %zu cells in %.2f s\n", graph.size(), pipeline_s);

    const std::string rd = bench_rd(graph, repetitions, dir);
    const std::string isa = bench_isa(graph, std::min(repetitions, 3));

    std::printf("{\"isa\": \"%s\", \"hardware_threads\": %u,\n", std::string(isa_name(active_isa())).c_str(),
                std::thread::hardware_concurrency());
    std::printf("\"mesh\": {\"triangles\": %zu, \"area\": %s},\n", mesh.triangles.size(),
                number(mesh.area).c_str());
    std::printf("\"pipeline\": {\"cells\": %zu, \"threads\": 2, \"seconds\": %s, \"relax_passes\": %d, "
                "\"mean_degree\": %s, \"max_degree\": %u},\n",
                graph.size(), number(pipeline_s).c_str(), pipeline.relaxation.passes,
                number(static_cast<double>(graph.neighbours.size()) / static_cast<double>(graph.size())).c_str(),
                max_degree);
    std::printf("\"relaxation\": %s,\n\"rd\": %s,\n\"rd_isa\": %s}\n", relaxation.c_str(), rd.c_str(),
                isa.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "surface_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
