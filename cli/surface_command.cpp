// proctex surface MESH [--cells N] [--relax K] [--seed S] [--threads T] [--size WxH] -o DIR
//
// The seed's figure of Turk (1991), "Generating Textures on Arbitrary Surfaces Using
// Reaction-Diffusion", as files and pictures: (1) the mesh, (2) random points spread over it by
// area, (3) the points relaxed by repulsion, (4) their Voronoi cells. Each stage is a PLY file
// and a PNG in DIR.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/noise_options.h"
#include "cli/surface_figures.h"
#include "proctex/base/error.h"
#include "proctex/mesh/mesh_io.h"
#include "proctex/surface/pipeline.h"
#include "proctex/surface/statistics.h"

namespace proctex::cli {
namespace {

struct SurfaceArgs {
  std::string mesh, output, size = "512x512";
  std::size_t cells = 2000;
  std::optional<int> relax;
  std::uint64_t seed = 1;
  int threads = 0;
};

// Cells whose polygon reaches past 2 spacings from the site (a closed cell's corners lie about
// 0.7 spacings out): no neighbour or rim closed them off before the search's bound.
std::size_t open_cells(const std::vector<surface::CellPolygon>& polygons, float spacing) {
  std::size_t open = 0;
  for (const surface::CellPolygon& polygon : polygons) {
    float far = 0.0f;
    for (const Vec2f& c : polygon.corners) far = std::max(far, dot(c, c));
    if (far > 4.0f * spacing * spacing) ++open;
  }
  return open;
}

void check_output_folder(const std::string& output) {
  if (output.empty()) throw UserError("give -o DIR: the folder the stages are written to");
  std::error_code error;
  const auto status = std::filesystem::status(output, error);
  if (std::filesystem::exists(status) && !std::filesystem::is_directory(status))
    throw UserError("-o " + output + ": exists and is not a folder (the stages are written into a folder)");
}

void make_output_folder(const std::filesystem::path& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error || !std::filesystem::is_directory(folder))
    throw UserError("-o " + folder.string() + ": cannot make the folder (" + error.message() + ")");
}

// The pipeline's stages and what the pictures and the summary need of them.
struct Stages {
  mesh::TriangleMesh loaded;
  surface::SurfaceMesh mesh;
  surface::Pipeline pipeline;
  std::vector<Vec3f> random_positions, random_normals, relaxed_positions;
  double seconds = 0.0;  // points, relaxation and cells
};

Stages build_stages(const SurfaceArgs& a) {
  Stages s;
  s.loaded = mesh::load_mesh(a.mesh);
  s.mesh = surface::prepare_surface(s.loaded, a.mesh);
  surface::PipelineOptions options;
  options.cells = a.cells;
  options.seed = a.seed;
  options.relax_iterations = a.relax.value_or(-1);
  options.threads = a.threads;
  options.keep_stages = true;
  const auto start = std::chrono::steady_clock::now();
  s.pipeline = surface::build_pipeline(s.mesh, options);
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const surface::SurfacePoint& p : s.pipeline.random) {
    s.random_positions.push_back(p.position);
    s.random_normals.push_back(s.mesh.normal_at(p.triangle, p.position));
  }
  for (const surface::SurfacePoint& p : s.pipeline.cells.sites) s.relaxed_positions.push_back(p.position);
  return s;
}

void write_stage_files(const Stages& s, const std::filesystem::path& folder) {
  const mesh::TriangleMesh& loaded = s.loaded;
  ColouredMesh original{loaded.positions, loaded.normals, {}, loaded.triangles};
  for (const Vec4f& c : loaded.colors)
    for (int k = 0; k < 3; ++k)
      original.colors.push_back(static_cast<std::uint8_t>(std::lround(255.0f * std::clamp(c[k], 0.0f, 1.0f))));
  original.write_ply(folder / "1_mesh.ply");
  ColouredMesh{s.random_positions, s.random_normals, {}, {}}.write_ply(folder / "2_random.ply");
  ColouredMesh{s.relaxed_positions, s.pipeline.cells.normals, {}, {}}.write_ply(folder / "3_relaxed.ply");
  cell_mesh(s.pipeline.cells, s.pipeline.polygons).write_ply(folder / "4_cells.ply");
}

// Renders the four pictures (after write_stage_files); returns the seconds spent rendering.
double render_stage_pictures(const Stages& s, const std::filesystem::path& folder, Size size, int threads) {
  FigureOptions options;
  options.width = size.width;
  options.height = size.height;
  options.threads = threads;
  options.fit = fit_transform(s.loaded);
  const FigureRenderer figures(options);
  // Dots under half a cell spacing across: relaxed points stand well apart, random ones clump.
  const float dot_radius = 0.22f * s.pipeline.cells.spacing;
  dotted_mesh(s.loaded, s.random_positions, s.random_normals, dot_radius).write_ply(figures.scratch("random.ply"));
  dotted_mesh(s.loaded, s.relaxed_positions, s.pipeline.cells.normals, dot_radius)
      .write_ply(figures.scratch("relaxed.ply"));
  figures.render(folder / "1_mesh.ply", !s.loaded.colors.empty(), folder / "1_mesh.png");
  figures.render(figures.scratch("random.ply"), true, folder / "2_random.png");
  figures.render(figures.scratch("relaxed.ply"), true, folder / "3_relaxed.png");
  figures.render(folder / "4_cells.ply", true, folder / "4_cells.png");
  return figures.seconds();
}

void run_surface(const SurfaceArgs& a) {
  check_output_folder(a.output);
  const Size size = parse_size("--size", a.size);
  if (a.threads < 0) throw UserError("--threads " + std::to_string(a.threads) + ": must be 0 (all) or more");
  if (a.relax && (*a.relax < 0 || *a.relax > 10000))
    throw UserError("--relax " + std::to_string(*a.relax) + ": give 0 to 10000 passes");

  const Stages stages = build_stages(a);
  const surface::CellGraph& cells = stages.pipeline.cells;
  // Notes only once the cell count has passed the pipeline's check, so a bad one is one line.
  if (stages.mesh.nonmanifold_edges > 0)
    std::fprintf(stderr,
                 "proctex: note: %s: %zu non-manifold edges are cut (points do not walk across them); e.g. %s\n",
                 a.mesh.c_str(), stages.mesh.nonmanifold_edges, stages.mesh.first_nonmanifold.c_str());
  if (const std::size_t open = open_cells(stages.pipeline.polygons, cells.spacing))
    std::fprintf(stderr,
                 "proctex: note: %zu of the cells are not closed by neighbours or a rim (their polygons reach "
                 "past 2 cell spacings; they show as flaps), where the surface is cut or thin\n",
                 open);
  const double random_cv = surface::nearest_neighbour_cv(stages.random_positions, cells.spacing);
  const double relaxed_cv = surface::nearest_neighbour_cv(stages.relaxed_positions, cells.spacing);
  const double area_cv = surface::coefficient_of_variation(std::vector<double>(cells.areas.begin(), cells.areas.end()));

  const std::filesystem::path folder(a.output);
  make_output_folder(folder);
  write_stage_files(stages, folder);
  const double render_seconds = render_stage_pictures(stages, folder, size, a.threads);
  std::fprintf(stderr,
               "%s: %zu cells on %s, relaxed in %d passes (%.2f s; %.2f s with the points and cells); "
               "nearest-neighbour distance CV %.3f random, %.3f relaxed; cell area CV %.3f; pictures %dx%d "
               "in %.2f s\n",
               a.output.c_str(), cells.size(), a.mesh.c_str(), stages.pipeline.relaxation.passes,
               stages.pipeline.relaxation.seconds, stages.seconds, random_cv, relaxed_cv, area_cv, size.width,
               size.height, render_seconds);
}

}  // namespace

void add_surface_command(CLI::App& app) {
  auto a = std::make_shared<SurfaceArgs>();
  CLI::App* cmd = app.add_subcommand(
      "surface", "the stages of spreading cells over a mesh (Turk 1991): random points, relaxed, Voronoi cells");
  cmd->add_option("MESH", a->mesh, "a mesh file (OBJ, PLY, OFF, STL, glTF)")->required();
  cmd->add_option("--cells", a->cells, "the number of points (cells) spread over the surface")
      ->capture_default_str();
  cmd->add_option("--relax", a->relax,
                  "relaxation passes (default: until the largest move is below 1% of the repulsion radius, "
                  "at most 100)");
  cmd->add_option("--seed", a->seed, "random seed of the points")->capture_default_str();
  cmd->add_option("--threads", a->threads, "threads (0: all)")->capture_default_str();
  cmd->add_option("--size", a->size, "the pictures' size WxH")->capture_default_str();
  cmd->add_option("-o,--output", a->output,
                  "the folder to write 1_mesh, 2_random, 3_relaxed and 4_cells (.ply and .png) into "
                  "(made if missing)")
      ->required();
  cmd->callback([a] { run_surface(*a); });
}

}  // namespace proctex::cli
