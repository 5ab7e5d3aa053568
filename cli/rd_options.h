#pragma once
// Parsing `proctex rd`'s option values, with errors that name the option and the value.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "proctex/rd/model.h"
#include "proctex/rd/solver.h"

namespace proctex::cli {

// A stage of a cascade (Turk 1991's cheetah and leopard spots): new parameter values, a number
// of steps, and optionally cells frozen from then on where a chemical is past a threshold.
struct Freeze {
  std::string species;
  float threshold = 0.0f;
  bool above = true;  // freeze where the chemical is above (else below) the threshold
};
struct Stage {
  std::vector<std::string> params;  // NAME=VALUE, as --param
  std::optional<int> steps;         // default: the model's
  std::optional<Freeze> freeze;
};

// `proctex rd`'s options as given.
struct RdArgs {
  std::string model = "turing", preset, size = "256x256", output, init = "random";
  std::string compression;  // --compression, for .exr output
  std::string boundary = "periodic", species, colormap = "grey", diffusion_map, reaction, range;
  std::vector<std::string> params, anisotropy;
  std::optional<int> steps;
  std::optional<float> dt;
  int frames = 0, threads = 0;
  std::uint64_t seed = 1;
  bool strict = false, describe = false;
  // On a mesh's surface (cli/rd_surface.cpp).
  std::string mesh, laplacian = "turk", retile, direction;
  // with --mesh: for PTL maps and directions reading the surface's curvature or geodesic distance
  float curvature_scale = 0.0f;
  std::vector<std::string> geodesic_from;
  std::size_t cells = 10000;
  int relax = -1;
  std::string job;            // a job file (cli/rd_job.cpp) gave these
  // Where the job file gave each key: "job.toml:3:1: dt", by key ("dt", "params.F",
  // "stages[1].params.s"), so that an error about a value names the line that gave it.
  std::map<std::string, std::string> origins;
  std::vector<Stage> stages;  // empty: one stage of --steps
};

// The stages to run: the job's, or one of --steps.
std::vector<Stage> stages_of(const RdArgs& args);

// The cells frozen after a stage's freeze (those frozen before stay frozen): one flag per cell.
// UserError naming the stage for an unknown chemical.
std::vector<std::uint8_t> frozen_cells(const Freeze& freeze, const rd::Model& model,
                                       const std::vector<std::vector<float>>& planes,
                                       std::vector<std::uint8_t> frozen, int stage);


// "256" (square) or "WxH".
struct GridSize {
  int width = 0, height = 0;
};
GridSize parse_grid_size(const std::string& text);

// "NAME=VALUE" for --param.
std::pair<std::string, float> parse_param(const std::string& text);

// "[SPECIES=]AX,AY[,ANGLE]" for --anisotropy; species is empty when it applies to all.
struct AnisotropySetting {
  std::string species;
  rd::Anisotropy value;
};
AnisotropySetting parse_anisotropy(const std::string& text);

// Per-species anisotropy for a model: later settings override earlier ones.
std::vector<rd::Anisotropy> resolve_anisotropy(const std::vector<AnisotropySetting>& settings,
                                               const std::vector<std::string>& species);

// "FILE[:MIN,MAX]" for --diffusion-map: a map value v in [0, 1] (an image's luminance or a
// texture's colour luminance) scales diffusion by MIN + v (MAX - MIN). Defaults 0.5, 2.
struct DiffusionMapSpec {
  std::string path;
  float min = 0.5f, max = 2.0f;
};
DiffusionMapSpec parse_diffusion_map(const std::string& text);

// The per-cell scale for a grid: the image, or the texture baked over [0, 1]^2 at the grid's
// size, resampled and mapped.
std::vector<float> load_diffusion_scale(const DiffusionMapSpec& spec, int width, int height);

rd::Boundary parse_boundary(const std::string& text);

// On stderr, when `plan` sub-steps the requested dt: the note that says so (`what`: "these
// diffusion rates" on a grid, "these cells" on a mesh).
void note_substeps(const rd::StepPlan& plan, float dt, const char* what);

}  // namespace proctex::cli
