#include "cli/rd_surface.h"

#include <cstdio>
#include <filesystem>

#include "cli/cell_textures.h"
#include "cli/field_options.h"
#include "cli/noise_options.h"
#include "cli/progress.h"
#include "cli/texture_loading.h"
#include "proctex/base/error.h"
#include "proctex/base/transform.h"
#include "proctex/mesh/mesh_io.h"
#include "proctex/rd/cell_solver.h"
#include "proctex/rd/colormap.h"
#include "proctex/surface/cell_ply.h"
#include "proctex/surface/direction_field.h"
#include "proctex/surface/laplacian.h"
#include "proctex/surface/pipeline.h"
#include "proctex/surface/retile.h"

namespace proctex::cli {
namespace {

bool is_texture(const std::string& path) { return path.ends_with(".ptl") || path.ends_with(".ir"); }

std::string ply_frame_path(const std::string& output, int step) {
  const std::filesystem::path p(output);
  char suffix[32];
  std::snprintf(suffix, sizeof suffix, "_%04d.ply", step);
  return (p.parent_path() / (p.stem().string() + suffix)).string();
}

// The index of the chemical --species names (or the model's display species).
std::size_t shown_species(const RdArgs& a, const rd::Model& model) {
  const std::string shown = a.species.empty() ? model.display_species() : a.species;
  for (std::size_t s = 0; s < model.species().size(); ++s)
    if (model.species()[s] == shown) return s;
  std::string names;
  for (const std::string& n : model.species()) names += (names.empty() ? "" : ", ") + n;
  throw UserError("--species " + shown + ": the " + model.name() + " model has no chemical '" + shown +
                  "' (its chemicals: " + names + ")");
}

void write_retile(const RdArgs& a, const surface::CellGraph& cells, const std::vector<float>& values) {
  const rd::Colormap map = rd::parse_colormap(a.colormap);
  std::array<float, 2> range = rd::value_range(values);
  if (!a.range.empty()) {
    const std::vector<float> r = parse_floats("--range", a.range, 2, 2);
    range = {r[0], r[1]};
  }
  const image::Image colours = rd::apply_colormap(values, static_cast<int>(values.size()), 1, map, range[0], range[1]);
  std::vector<std::uint8_t> rgb(3 * cells.size());
  for (std::size_t i = 0; i < rgb.size(); ++i)
    rgb[i] = static_cast<std::uint8_t>(std::lround(255.0f * std::clamp(colours.pixels[i], 0.0f, 1.0f)));
  std::vector<Vec3f> positions(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) positions[i] = cells.sites[i].position;
  surface::write_mesh_ply(a.retile, positions, cells.normals, rgb, surface::retile_triangles(cells));
}

}  // namespace

void check_direction_preset(const std::string& spec) {
  // preset_directions refuses a non-preset before it looks at the cells, with the message.
  if (!surface::is_direction_preset(spec)) surface::preset_directions(spec, {});
}

std::vector<Vec3f> direction_field(const std::string& spec, const surface::CellGraph& cells, int threads,
                                   const CellSurface& surface) {
  if (is_texture(spec)) return direction_at_cells(*load_texture(spec), cells, threads, surface);
  return surface::preset_directions(spec, cells);
}

void run_rd_surface(const RdArgs& a, rd::Model& model) {
  if (a.output.empty()) throw UserError("give -o CELLS.ply");
  const std::filesystem::path out(a.output);
  if (out.extension() != ".ply")
    throw UserError(a.output + ": on a mesh the output is the cells as a PLY file (give -o CELLS.ply)");
  if (!a.retile.empty() && std::filesystem::path(a.retile).extension() != ".ply")
    throw UserError("--retile " + a.retile + ": the re-tiled surface is written as PLY (give --retile OUT.ply)");
  if (!a.reaction.empty() && model.name() != "general")
    throw UserError("--reaction is the general model's reaction term");
  if (!a.anisotropy.empty() && a.direction.empty())
    throw UserError("--anisotropy on a mesh scales diffusion along and across a direction field: give --direction too");
  if (a.frames < 0) throw UserError("--frames " + std::to_string(a.frames) + ": must not be negative");
  check_curvature_scale(a.curvature_scale);
  parse_geodesic_sources(a.geodesic_from);  // malformed points and missing regions, before the cells
  const std::size_t shown = shown_species(a, model);
  if (a.init != "random" && a.init != "spot")
    throw UserError("--init " + a.init + ": a start from an image needs a grid; on a mesh use random or spot");
  if (a.cells < 4 || a.cells > (std::size_t{1} << 27))
    throw UserError("--cells " + std::to_string(a.cells) + ": give 4 to 134217728 cells");
  // Textures are compiled and checked before the (slower) cells are made.
  std::shared_ptr<const texture::Texture> direction_texture, map_texture;
  if (!a.direction.empty() && !is_texture(a.direction)) check_direction_preset(a.direction);
  if (is_texture(a.direction)) {
    direction_texture = load_texture(a.direction);
    check_direction_output(*direction_texture);
  }
  if (!a.diffusion_map.empty()) {
    const std::string path = parse_diffusion_map(a.diffusion_map).path;
    if (!is_texture(path))
      throw UserError("--diffusion-map " + a.diffusion_map +
                      ": on a mesh the map is a PTL texture, evaluated at each cell (an image would need a UV atlas)");
    map_texture = load_texture(path);
  }
  const surface::LaplacianKind laplacian = surface::parse_laplacian(a.laplacian);

  const surface::SurfaceMesh mesh = surface::prepare_surface(mesh::load_mesh(a.mesh), a.mesh);
  if (mesh.nonmanifold_edges > 0)
    std::fprintf(stderr, "proctex: note: %s: %zu non-manifold edges are cut (points do not walk across them); e.g. %s\n",
                 a.mesh.c_str(), mesh.nonmanifold_edges, mesh.first_nonmanifold.c_str());
  surface::PipelineOptions pipeline_options;
  pipeline_options.cells = a.cells;
  pipeline_options.seed = a.seed;
  pipeline_options.relax_iterations = a.relax;
  pipeline_options.threads = a.threads;
  const surface::Pipeline pipeline = surface::build_pipeline(mesh, pipeline_options);
  const surface::CellGraph& cells = pipeline.cells;
  std::fprintf(stderr, "%s: %zu cells on %s, relaxed in %d passes (%.2f s, largest last move %.1f%% of r)\n",
               a.output.c_str(), cells.size(), a.mesh.c_str(), pipeline.relaxation.passes,
               pipeline.relaxation.seconds,
               100.0 * pipeline.relaxation.largest_move / pipeline.relaxation.radius);

  const rd::Domain domain = rd::Domain::cells(cells);
  rd::SurfaceDiffusion diffusion;
  diffusion.weights = surface::laplacian_weights(cells, laplacian, model.spacing());
  const CellSurface on{&mesh, a.curvature_scale, a.geodesic_from};
  if (direction_texture) diffusion.direction = direction_at_cells(*direction_texture, cells, a.threads, on);
  else if (!a.direction.empty()) diffusion.direction = direction_field(a.direction, cells, a.threads, on);

  rd::SolverOptions options;
  options.dt = a.dt.value_or(model.default_dt());
  std::vector<AnisotropySetting> settings;
  for (const std::string& text : a.anisotropy) settings.push_back(parse_anisotropy(text));
  options.anisotropy = resolve_anisotropy(settings, model.species());
  if (!a.diffusion_map.empty()) {
    const DiffusionMapSpec spec = parse_diffusion_map(a.diffusion_map);
    std::vector<float> scale = luminance_at_cells(*map_texture, cells, a.threads, on);
    for (float& v : scale) {
      if (!std::isfinite(v)) throw UserError("--diffusion-map " + spec.path + ": the map has non-finite values");
      v = spec.min + std::clamp(v, 0.0f, 1.0f) * (spec.max - spec.min);
    }
    options.diffusion_scale = std::move(scale);
  }
  options.strict = a.strict;
  options.threads = a.threads;
  options.seed = a.seed;

  rd::InitialState init;
  if (a.init == "spot") init.kind = rd::InitialState::Kind::Spot;
  rd::Grid state = model.initial_state(domain, init, a.seed);

  auto write_cells = [&](const std::string& path, const rd::Grid& g) {
    std::vector<surface::NamedValues> fields;
    for (std::size_t s = 0; s < model.species().size(); ++s) fields.push_back({model.species()[s], &g.planes[s]});
    surface::write_cells_ply(path, cells, fields, diffusion.weights);
  };
  if (a.frames > 0) {
    options.frame_every = a.frames;
    options.on_frame = [&](int step, const rd::Grid& g) { write_cells(ply_frame_path(a.output, step), g); };
  }
  const std::vector<Stage> stages = stages_of(a);
  rd::RunReport report;
  for (std::size_t k = 0; k < stages.size(); ++k) {
    const Stage& stage = stages[k];
    for (const std::string& text : stage.params) {
      const auto [name, value] = parse_param(text);
      model.set(name, value);
    }
    if (stage.freeze)
      options.frozen = frozen_cells(*stage.freeze, model, state.planes, std::move(options.frozen), static_cast<int>(k + 1));
    options.steps = stage.steps.value_or(model.default_steps(domain));
    if (options.steps < 0) throw UserError("--steps " + std::to_string(options.steps) + ": must not be negative");
    // The model's spacing may change between stages.
    diffusion.weights = surface::laplacian_weights(cells, laplacian, model.spacing());
    ProgressBar progress(stages.size() > 1 ? a.output + " stage " + std::to_string(k + 1) : a.output);
    options.on_progress = [&](int done, int total) { progress.update(done, total); };
    rd::CellSimulation simulation(model, cells, diffusion, state, options);
    note_substeps(simulation.plan(), options.dt, "these cells");
    const rd::RunReport part = simulation.advance(options.steps);
    progress.finish();
    state = simulation.state();
    report.steps += part.steps;
    report.seconds += part.seconds;
    report.cell_updates += part.cell_updates;
  }
  write_cells(a.output, state);
  if (!a.retile.empty()) write_retile(a, cells, state.planes[shown]);
  const double seconds = std::max(report.seconds, 1e-9);
  std::fprintf(stderr, "%s: %s on %zu cells, %d steps of %g, %.3f s, %.1f Mcell-updates/s\n", a.output.c_str(),
               model.name().c_str(), cells.size(), report.steps, static_cast<double>(options.dt), report.seconds,
               report.cell_updates / seconds * 1e-6);
}

}  // namespace proctex::cli
