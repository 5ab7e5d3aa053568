// Reaction-diffusion on the cells of a surface: the same models as on the grid, measured by the
// properties that matter (mass, the spots' density against the grid's, alignment with a field,
// determinism), on generated meshes and the Stanford bunny.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "proctex/base/cpu.h"
#include "proctex/base/transform.h"
#include "proctex/mesh/mesh_io.h"
#include "proctex/rd/cell_solver.h"
#include "proctex/rd/models.h"
#include "proctex/rd/rd_test_util.h"
#include "proctex/surface/laplacian.h"
#include "proctex/surface/pipeline.h"
#include "proctex/surface/test_meshes.h"

namespace proctex::rd {
namespace {

using testing::diffusion_model;
using testing::error_of;

surface::CellGraph cells_of(const mesh::TriangleMesh& m, std::size_t n) {
  const surface::SurfaceMesh s = surface::prepare_surface(m, "test mesh");
  surface::PipelineOptions options;
  options.cells = n;
  return surface::build_pipeline(s, options).cells;
}

SurfaceDiffusion diffusion_for(const surface::CellGraph& g, const Model& model,
                               surface::LaplacianKind kind = surface::LaplacianKind::Turk) {
  SurfaceDiffusion d;
  d.weights = surface::laplacian_weights(g, kind, model.spacing());
  return d;
}

SolverOptions steps(int n, int threads = 1) {
  SolverOptions o;
  o.steps = n;
  o.threads = threads;
  return o;
}

// Connected components of cells above `threshold` through the neighbour lists.
int components(const std::vector<std::uint32_t>& offsets, const std::vector<std::uint32_t>& nb,
               const std::vector<float>& v, float threshold) {
  std::vector<int> label(v.size(), -1);
  int count = 0;
  for (std::size_t start = 0; start < v.size(); ++start) {
    if (v[start] <= threshold || label[start] >= 0) continue;
    std::vector<std::size_t> stack{start};
    label[start] = count;
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k)
        if (v[nb[k]] > threshold && label[nb[k]] < 0) label[nb[k]] = count, stack.push_back(nb[k]);
    }
    ++count;
  }
  return count;
}

float midpoint(const std::vector<float>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return 0.5f * (*lo + *hi);
}

// Spots: the components of cells below the midpoint of b (Turing's spots are low b in a
// connected high field).
int spots(const std::vector<std::uint32_t>& offsets, const std::vector<std::uint32_t>& nb,
          const std::vector<float>& b) {
  std::vector<float> negated(b.size());
  for (std::size_t i = 0; i < b.size(); ++i) negated[i] = -b[i];
  return components(offsets, nb, negated, -midpoint(b));
}

TEST(RdSurface, PureDiffusionConservesMassOnClosedMeshesAndWithHoles) {
  std::unique_ptr<Model> model = diffusion_model(0.2f);
  for (const auto& m : {surface::testing::uv_sphere(16, 32), surface::testing::sheet(12, 1.0f, 0.0f, true)}) {
    const surface::CellGraph g = cells_of(m, 1500);
    const Domain domain = Domain::cells(g);
    Grid start = model->initial_state(domain, {InitialState::Kind::Spot}, 1);
    for (const auto kind : {surface::LaplacianKind::Turk, surface::LaplacianKind::FiniteVolume}) {
      CellSimulation sim(*model, g, diffusion_for(g, *model, kind), start, steps(0));
      sim.advance(400);
      double before = 0.0, after = 0.0;
      for (std::size_t i = 0; i < g.size(); ++i) {
        const double w = kind == surface::LaplacianKind::FiniteVolume ? g.areas[i] : 1.0;
        before += w * start.planes[0][i];
        after += w * sim.state().planes[0][i];
      }
      EXPECT_NEAR(after / before, 1.0, 1e-5);
      const auto [lo, hi] = std::minmax_element(sim.state().planes[0].begin(), sim.state().planes[0].end());
      EXPECT_LT(*hi - *lo, 0.9f * (1.5f - 1.0f));  // the spot spread out
    }
  }
}

TEST(RdSurface, SameBitsForAnyThreadCount) {
  std::unique_ptr<Model> model = make_turing_model();
  const surface::CellGraph g = cells_of(surface::testing::torus(48, 16, 1.0f, 0.4f), 3000);
  const Grid start = model->initial_state(Domain::cells(g), {}, 5);
  CellSimulation one(*model, g, diffusion_for(g, *model), start, steps(0, 1));
  CellSimulation two(*model, g, diffusion_for(g, *model), start, steps(0, 2));
  one.advance(300);
  two.advance(300);
  EXPECT_EQ(one.state().planes, two.state().planes);
  // And for every instruction set the CPU has (the kernels vectorise differently).
  const Isa saved = active_isa();
  for (Isa isa : {Isa::Generic, Isa::Avx2, Isa::Avx512}) {
    if (set_active_isa(isa) != isa) continue;
    CellSimulation other(*model, g, diffusion_for(g, *model), start, steps(0, 1));
    other.advance(300);
    EXPECT_EQ(other.state().planes, one.state().planes) << isa_name(isa);
  }
  set_active_isa(saved);
}

// Turing's spots on a sphere have the density (spots per cell) that the grid gives at the same
// cell spacing.
TEST(RdSurface, SlowTuringSpotDensityMatchesTheGrid) {
  std::unique_ptr<Model> model = make_turing_model();
  model->set("s", 0.025f);  // settles in 4000 steps
  const int n = 128;
  Grid grid = model->initial_state(n, n, {}, 3);
  SolverOptions options = steps(4000, 2);
  simulate(*model, grid, options);
  std::vector<std::uint32_t> offsets{0}, nb;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
        nb.push_back(static_cast<std::uint32_t>(((y + dy + n) % n) * n + (x + dx + n) % n));
      offsets.push_back(static_cast<std::uint32_t>(nb.size()));
    }
  const auto& b = grid.planes[1];
  const double grid_density = spots(offsets, nb, b) / double(n * n);

  const surface::CellGraph g = cells_of(surface::testing::uv_sphere(48, 96), n * n);
  const Grid start = model->initial_state(Domain::cells(g), {}, 3);
  CellSimulation sim(*model, g, diffusion_for(g, *model), start, steps(0, 2));
  sim.advance(4000);
  const auto& bs = sim.state().planes[1];
  const double sphere_density = spots(g.offsets, g.neighbours, bs) / double(g.size());
  std::printf("  Turing spots per 1000 cells: grid %.3f, sphere %.3f\n", 1000 * grid_density, 1000 * sphere_density);
  EXPECT_GT(grid_density * n * n, 50);
  EXPECT_NEAR(sphere_density / grid_density, 1.0, 0.25);
}

// Diffusion faster along a field than across it stretches Turing's spots along the field: the
// pattern then changes more across the field than along it.
TEST(RdSurface, SlowDirectedDiffusionAlignsThePatternWithTheField) {
  std::unique_ptr<Model> model = make_turing_model();
  model->set("s", 0.025f);
  const surface::CellGraph g = cells_of(surface::testing::uv_sphere(32, 64), 8000);
  SurfaceDiffusion d = diffusion_for(g, *model);
  for (std::size_t i = 0; i < g.size(); ++i) {  // around the y axis (lines of latitude)
    const Vec3f p = g.sites[i].position;
    d.direction.push_back(normalize(vec3(-p[2], 0.0f, p[0])));
  }
  auto along_over_across = [&](const Grid& state) {
    double along = 0.0, across = 0.0;
    const auto& b = state.planes[1];
    for (std::size_t i = 0; i < g.size(); ++i) {
      if (std::fabs(g.sites[i].position[1]) > 0.8f) continue;  // the field is undefined at the poles
      for (std::uint32_t k = g.offsets[i]; k < g.offsets[i + 1]; ++k) {
        const std::uint32_t j = g.neighbours[k];
        const Vec3f e = normalize(g.sites[j].position - g.sites[i].position);
        const double c2 = std::pow(dot(e, d.direction[i]), 2.0);
        const double change = std::pow((b[j] - b[i]) / g.distances[k], 2.0);
        along += c2 * change;
        across += (1.0 - c2) * change;
      }
    }
    return along / across;
  };
  const Grid start = model->initial_state(Domain::cells(g), {}, 2);
  SolverOptions options = steps(0, 2);
  CellSimulation plain(*model, g, diffusion_for(g, *model), start, options);
  plain.advance(4000);
  options.anisotropy.assign(2, Anisotropy{1.6f, 0.8f, 0.0f});
  CellSimulation directed(*model, g, d, start, options);
  directed.advance(4000);
  const double isotropic = along_over_across(plain.state()), aligned = along_over_across(directed.state());
  std::printf("  change along / across the field: isotropic %.3f, directed %.3f\n", isotropic, aligned);
  EXPECT_NEAR(isotropic, 1.0, 0.2);
  EXPECT_LT(aligned, 0.75 * isotropic);
}

TEST(RdSurface, SlowGrayScottStartsFromPatchesAndGrowsOnTheBunny) {
  const mesh::TriangleMesh bunny = mesh::load_mesh(PROCTEX_SOURCE_DIR "/examples/meshes/bunny_res3.ply");
  const surface::CellGraph g = cells_of(bunny, 6000);
  std::unique_ptr<Model> model = make_gray_scott_model();
  apply_preset(*model, "spots");
  const Grid start = model->initial_state(Domain::cells(g), {}, 1);
  int seeded = 0;
  for (float v : start.planes[1]) seeded += v > 0.1f;
  // 24 patches of about 100 cells per 65536 cells: ~2 patches here, some 200 cells.
  EXPECT_GT(seeded, 80);
  EXPECT_LT(seeded, 600);
  CellSimulation sim(*model, g, diffusion_for(g, *model), start, steps(0, 2));
  sim.advance(10000);
  int grown = 0;
  for (float v : sim.state().planes[1]) grown += v > 0.1f;
  EXPECT_GT(grown, 2 * seeded);  // the spots multiplied across the surface
}

// A cascade's frozen cells keep their values, on the grid and on cells; the rest move on.
TEST(RdSurface, FrozenCellsKeepTheirValuesOnBothDomains) {
  std::unique_ptr<Model> model = make_turing_model();
  auto check = [](const Grid& before, const Grid& after, const std::vector<std::uint8_t>& frozen) {
    int moved = 0;
    for (std::size_t s = 0; s < before.planes.size(); ++s)
      for (std::size_t i = 0; i < frozen.size(); ++i) {
        if (frozen[i]) ASSERT_EQ(after.planes[s][i], before.planes[s][i]) << i;
        else moved += after.planes[s][i] != before.planes[s][i];
      }
    EXPECT_GT(moved, 100);
  };
  Grid grid = model->initial_state(48, 40, {InitialState::Kind::Spot}, 1);
  SolverOptions options = steps(200);
  options.frozen.assign(grid.cell_count(), 0);
  for (std::size_t i = 0; i < grid.cell_count(); i += 3) options.frozen[i] = 1;
  const Grid before = grid;
  simulate(*model, grid, options);
  check(before, grid, options.frozen);

  const surface::CellGraph g = cells_of(surface::testing::uv_sphere(12, 24), 800);
  const Grid start = model->initial_state(Domain::cells(g), {InitialState::Kind::Spot}, 1);
  SolverOptions cell_options = steps(0);
  cell_options.frozen.assign(g.size(), 0);
  for (std::size_t i = 0; i < g.size(); i += 3) cell_options.frozen[i] = 1;
  CellSimulation sim(*model, g, diffusion_for(g, *model), start, cell_options);
  sim.advance(200);
  check(start, sim.state(), cell_options.frozen);
}

TEST(RdSurface, AnImageStartNeedsAGrid) {
  std::unique_ptr<Model> model = make_turing_model();
  const surface::CellGraph g = cells_of(surface::testing::uv_sphere(8, 16), 200);
  image::Image picture(4, 4, 1);
  InitialState init{InitialState::Kind::Image, &picture};
  EXPECT_EQ(error_of([&] { model->initial_state(Domain::cells(g), init, 1); }),
            "--init IMAGE: a start from an image needs a grid; on a mesh use random or spot");
}

}  // namespace
}  // namespace proctex::rd
