// proctex rd --model turing|meinhardt|gray-scott|general [--preset NAME] --size WxH --steps N
//   --dt DT --seed S --param NAME=VALUE... --anisotropy [SPECIES=]AX,AY[,ANGLE]...
//   --diffusion-map FILE[:MIN,MAX] --boundary periodic|zero-flux --init random|spot|IMAGE
//   --species NAME --colormap NAME|C1,C2,... --frames K --reaction FILE.ptl -o OUT
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/noise_options.h"
#include "cli/output_options.h"
#include "cli/progress.h"
#include "cli/rd_job.h"
#include "cli/rd_options.h"
#include "cli/rd_surface.h"
#include "cli/texture_loading.h"
#include "proctex/base/error.h"
#include "proctex/image/image_io.h"
#include "proctex/rd/colormap.h"
#include "proctex/rd/models.h"
#include "proctex/rd/ptl_model.h"
#include "proctex/rd/solver.h"

namespace proctex::cli {
namespace {


std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

void describe(const rd::Model& model) {
  std::printf("%s: chemicals", model.name().c_str());
  for (const std::string& s : model.species()) std::printf(" %s", s.c_str());
  std::printf(" (shown: %s)\nparameters:\n", model.display_species().c_str());
  for (const rd::Param& p : model.params())
    std::printf("  %-12s %-10g %s\n", p.name.c_str(), static_cast<double>(p.value), p.help.c_str());
  const auto& presets = rd::presets(model.name());
  if (!presets.empty()) std::printf("presets:\n");
  for (const rd::Preset& p : presets) {
    std::printf("  %-10s", p.name.c_str());
    for (const auto& [name, value] : p.values) std::printf(" %s=%g", name.c_str(), static_cast<double>(value));
    std::printf("  %s\n", p.description.c_str());
  }
}

// The picture of one chemical, or the raw field for .exr/.npy (every chemical as a channel
// unless --species names one).
struct Picture {
  int species = 0;
  bool all = true;
  rd::Colormap map;
  std::optional<std::array<float, 2>> range;

  image::Image colored(const rd::Grid& grid) const {
    const auto& plane = grid.planes[static_cast<std::size_t>(species)];
    const auto r = range ? *range : rd::value_range(plane);
    return rd::apply_colormap(plane, grid.width, grid.height, map, r[0], r[1]);
  }
  image::Image raw(const rd::Grid& grid) const {
    const int channels = all ? static_cast<int>(grid.planes.size()) : 1;
    image::Image out(grid.width, grid.height, channels);
    for (std::size_t i = 0; i < grid.cell_count(); ++i)
      for (int c = 0; c < channels; ++c)
        out.pixels[i * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c)] =
            grid.planes[static_cast<std::size_t>(all ? c : species)][i];
    return out;
  }
};

std::string frame_path(const std::string& output, int step) {
  const std::filesystem::path p(output);
  char suffix[32];
  std::snprintf(suffix, sizeof suffix, "_%04d.png", step);
  return (p.parent_path() / (p.stem().string() + suffix)).string();
}

void run_rd(const RdArgs& a) {
  if (!a.compression.empty()) write_options(a.compression, a.output);  // checked before the work
  std::shared_ptr<const texture::Texture> reaction;
  if (a.reaction.ends_with(".ptl") || a.reaction.ends_with(".ir"))
    reaction = load_texture(a.reaction);
  else if (!a.reaction.empty())
    reaction = compile_texture(rd::reaction_program(a.reaction), "--reaction");
  std::unique_ptr<rd::Model> model = rd::make_model(a.model, reaction);
  if (!a.preset.empty()) rd::apply_preset(*model, a.preset);
  for (const std::string& text : a.params) {
    const auto [name, value] = parse_param(text);
    model->set(name, value);
  }
  if (a.describe) return describe(*model);
  if (!a.mesh.empty()) return run_rd_surface(a, *model);
  if (a.output.empty()) throw UserError("give -o OUTPUT (.png, .exr or .npy)");
  const std::string ext = lower_extension(a.output);
  if (ext != ".png" && ext != ".exr" && ext != ".npy")
    throw UserError(a.output + ": unknown output format '" + ext + "' (use .png, .exr or .npy)");

  const GridSize size = parse_grid_size(a.size);
  Picture picture;
  picture.map = rd::parse_colormap(a.colormap);
  const std::string shown = a.species.empty() ? model->display_species() : a.species;
  picture.all = a.species.empty();
  picture.species = -1;
  for (std::size_t s = 0; s < model->species().size(); ++s)
    if (model->species()[s] == shown) picture.species = static_cast<int>(s);
  if (picture.species < 0) {
    std::string names;
    for (const std::string& n : model->species()) names += (names.empty() ? "" : ", ") + n;
    throw SettingError("species", shown, ": the " + model->name() +
                    " model has no chemical '" + shown + "' (its chemicals: " + names + ")");
  }
  if (!a.range.empty()) {
    const std::vector<float> r = parse_floats("--range", a.range, 2, 2);
    picture.range = std::array<float, 2>{r[0], r[1]};
  }
  if (a.frames < 0) throw UserError("--frames " + std::to_string(a.frames) + ": must not be negative");

  rd::SolverOptions options;
  options.dt = a.dt.value_or(model->default_dt());
  options.boundary = parse_boundary(a.boundary);
  std::vector<AnisotropySetting> settings;
  for (const std::string& text : a.anisotropy) settings.push_back(parse_anisotropy(text));
  options.anisotropy = resolve_anisotropy(settings, model->species());
  if (!a.diffusion_map.empty())
    options.diffusion_scale =
        load_diffusion_scale(parse_diffusion_map(a.diffusion_map), size.width, size.height);
  options.strict = a.strict;
  options.threads = a.threads;
  options.seed = a.seed;

  image::Image init_image;
  rd::InitialState init;
  if (a.init == "spot") {
    init.kind = rd::InitialState::Kind::Spot;
  } else if (a.init != "random") {
    init_image = image::read_image(a.init);
    init.kind = rd::InitialState::Kind::Image;
    init.image = &init_image;
  }
  rd::Grid grid = model->initial_state(size.width, size.height, init, a.seed);

  if (a.frames > 0) {
    options.frame_every = a.frames;
    options.on_frame = [&](int step, const rd::Grid& g) {
      image::write_image(picture.colored(g), frame_path(a.output, step));
    };
  }
  const std::vector<Stage> stages = stages_of(a);
  const rd::Domain domain = rd::Domain::grid(size.width, size.height);
  rd::RunReport report;
  rd::StepPlan plan;
  for (std::size_t k = 0; k < stages.size(); ++k) {
    const Stage& stage = stages[k];
    for (const std::string& text : stage.params) {
      const auto [name, value] = parse_param(text);
      model->set(name, value);
    }
    if (stage.freeze)
      options.frozen = frozen_cells(*stage.freeze, *model, grid.planes, std::move(options.frozen), static_cast<int>(k + 1));
    options.steps = stage.steps.value_or(model->default_steps(domain));
    plan = rd::plan_steps(*model, options);
    note_substeps(plan, options.dt, "these diffusion rates");
    ProgressBar progress(stages.size() > 1 ? a.output + " stage " + std::to_string(k + 1) : a.output);
    options.on_progress = [&](int done, int total) { progress.update(done, total); };
    const rd::RunReport part = rd::simulate(*model, grid, options);
    progress.finish();
    report.steps += part.steps;
    report.seconds += part.seconds;
    report.cell_updates += part.cell_updates;
  }
  if (ext == ".png")
    image::write_image(picture.colored(grid), a.output);
  else
    image::write_image(picture.raw(grid), a.output, write_options(a.compression, a.output));
  const double seconds = std::max(report.seconds, 1e-9);
  std::fprintf(stderr, "%s: %s %dx%d, %d steps of %g%s, %.3f s, %.0f steps/s, %.1f Mcell-updates/s\n",
               a.output.c_str(), model->name().c_str(), size.width, size.height, report.steps,
               static_cast<double>(options.dt),
               plan.substeps > 1 ? (" (" + std::to_string(plan.substeps) + " sub-steps each)").c_str() : "",
               report.seconds, report.steps / seconds, report.cell_updates / seconds * 1e-6);
}

}  // namespace

void add_rd_command(CLI::App& app) {
  auto a = std::make_shared<RdArgs>();
  CLI::App* cmd = app.add_subcommand("rd", "grow a reaction-diffusion texture on a grid or on a mesh's surface");
  cmd->add_option("--model", a->model, "turing, meinhardt, gray-scott or general")
      ->capture_default_str();
  cmd->add_option("--preset", a->preset, "a named parameter set (gray-scott: spots, stripes, ...)");
  cmd->add_option("--size", a->size, "grid size WxH, or N for NxN")->capture_default_str();
  cmd->add_option("--steps", a->steps, "steps (default: what the model needs to settle)");
  cmd->add_option("--dt", a->dt, "time step (default: the model's)");
  cmd->add_option("--seed", a->seed, "random seed")->capture_default_str();
  cmd->add_option("--param", a->params, "NAME=VALUE: set a model parameter (see --describe)");
  cmd->add_option("--anisotropy", a->anisotropy,
                  "[CHEMICAL=]AX,AY[,ANGLE]: scale diffusion along x and y, rotated by ANGLE "
                  "degrees counter-clockwise");
  cmd->add_option("--diffusion-map", a->diffusion_map,
                  "IMAGE|TEX.ptl[:MIN,MAX]: map value v scales diffusion by MIN + v (MAX - MIN); "
                  "default 0.5,2");
  cmd->add_option("--boundary", a->boundary, "periodic or zero-flux")->capture_default_str();
  cmd->add_option("--init", a->init, "random, spot or an IMAGE whose luminance disturbs the start")
      ->capture_default_str();
  cmd->add_option("--species", a->species, "the chemical to show (and the only one in .exr/.npy)");
  cmd->add_option("--colormap", a->colormap, "a map name or colours as hex: 1a1a1a,f2d9a0")
      ->capture_default_str();
  cmd->add_option("--range", a->range, "LO,HI: the values the colour map spans (default: 0.5th to 99.5th percentile)");
  cmd->add_option("--frames", a->frames, "K: also write every K-th step as OUT_NNNN.png");
  cmd->add_option("--reaction", a->reaction, "the general model's reaction term: a PTL program (FILE.ptl) or an expression for R, "
                  "e.g. 'C.x * C.y - C.x, 0.5 - C.y, 0, 0'");
  cmd->add_option("--threads", a->threads, "threads (0: all)")->capture_default_str();
  cmd->add_flag("--strict", a->strict, "refuse a --dt above the stability limit");
  cmd->add_flag("--describe", a->describe, "list the model's chemicals, parameters and presets");
  cmd->add_option("-o,--output", a->output,
                  "image to write (.png colour-mapped; .exr, .npy raw); with --mesh the cells (.ply)");
  cmd->add_option("--mesh", a->mesh, "grow the pattern on this mesh's surface (Turk 1991) instead of a grid");
  cmd->add_option("--cells", a->cells, "with --mesh: the number of cells spread over the surface")
      ->capture_default_str();
  cmd->add_option("--relax", a->relax,
                  "with --mesh: relaxation passes (default: until the largest move is below 1% of the "
                  "repulsion radius, at most 100)");
  cmd->add_option("--laplacian", a->laplacian, "with --mesh: turk (the seed's) or fv (finite volumes)")
      ->capture_default_str();
  cmd->add_option("--direction", a->direction,
                  "with --mesh: a direction field for --anisotropy AX,AY (along, across): along-x|y|z, "
                  "around-x|y|z or TEX.ptl writing `out vec3 direction`");
  cmd->add_option("--retile", a->retile, "with --mesh: also write Turk's re-tiled surface, coloured (.ply)");
  cmd->add_option("--curvature-scale", a->curvature_scale,
                  "with --mesh: the radius the curvature inputs of --diffusion-map and --direction textures are averaged over");
  cmd->add_option("--geodesic-from", a->geodesic_from,
                  "X,Y,Z or REGION.ptl, with --mesh: a source of the geodesic input of --diffusion-map and --direction textures")
      ->allow_extra_args(false);
  add_compression_option(cmd, a->compression);
  cmd->add_option("JOB", a->job, "a job file (.toml) describing the run, e.g. a cascade in stages (docs/rd.md)");
  cmd->callback([a, cmd] {
    if (a->job.empty()) return run_rd(*a);
    for (const CLI::Option* option : cmd->get_options())
      if (option->count() > 0 && option->get_name() != "JOB" && option->get_name() != "--threads" &&
          option->get_name() != "--output" && option->get_name() != "--compression")
        throw UserError(a->job + ": a job file sets the run's options itself (only --threads, -o and --compression "
                        "may be added; " + option->get_name() + " was given)");
    RdArgs job = read_rd_job(a->job);
    job.threads = a->threads;
    job.compression = a->compression;
    if (!a->output.empty()) job.output = a->output;
    try {
      run_rd(job);
    } catch (const SettingError& e) {
      throw in_job_terms(e, job);
    }
  });
}

}  // namespace proctex::cli
