// proctex synth EXEMPLAR --size WxH [--method coherence|wei-levoy] [--levels L] [--neighbourhood N]
//   [--search exhaustive|tree] [--jitter J] [--passes P] [--tileable] [--seed S] [--threads T]
//   [--coords FILE] [--maps A,B,...] -o OUT
//
// Example-based texture synthesis on images (synth/synthesis.h). Everything is checked before
// the work starts; every file is written whole or not at all.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/noise_options.h"
#include "cli/progress.h"
#include "cli/synth_surface.h"
#include "proctex/base/error.h"
#include "proctex/image/image_io.h"
#include "proctex/synth/synthesis.h"

namespace proctex::cli {
namespace {

struct SynthArgs {
  std::string exemplar, size, method = "coherence", search = "tree", coords, maps, output;
  synth::SynthOptions options;
  // On a mesh (Turk 2001):
  std::string mesh, direction = "along-y", stages;
  bool passes_given = false, similar_given = false;  // their defaults differ on a mesh
  std::size_t vertices = 64000;
  float curvature_scale = 0.0f;
  std::vector<std::string> geodesic_from;
};

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, ','))
    if (!part.empty()) parts.push_back(part);
  return parts;
}

// out.png + rough.png -> out_rough.png: beside the output, in the output's format.
std::filesystem::path companion_path(const std::filesystem::path& output, const std::filesystem::path& map) {
  return output.parent_path() / (output.stem().string() + "_" + map.stem().string() + output.extension().string());
}

struct CompanionMap {
  std::filesystem::path source, destination;
  image::Image image;
};

std::vector<CompanionMap> load_companion_maps(const SynthArgs& a, const image::Image& exemplar) {
  std::vector<CompanionMap> maps;
  for (const std::string& name : split_commas(a.maps)) {
    CompanionMap m{name, companion_path(a.output, name), image::read_image(name)};
    if (m.image.width != exemplar.width || m.image.height != exemplar.height)
      throw UserError(name + ": a companion map must be the exemplar's size, " + std::to_string(exemplar.width) + "x" +
                      std::to_string(exemplar.height) + "; this one is " + std::to_string(m.image.width) + "x" +
                      std::to_string(m.image.height));
    image::check_writable_format(m.destination);
    maps.push_back(std::move(m));
  }
  return maps;
}

void run_synth_on_mesh(const SynthArgs& a) {
  if (!a.size.empty()) throw UserError("--size is an image's; on a mesh give --vertices N");
  if (!a.coords.empty() || !a.maps.empty()) throw UserError("--coords and --maps are for images, not meshes (yet)");
  if (a.method != "coherence" && a.method != "wei-levoy")
    throw UserError("--method " + a.method + ": unknown; give coherence or wei-levoy");
  SurfaceSynthArgs s;
  s.exemplar = a.exemplar;
  s.mesh = a.mesh;
  s.direction = a.direction;
  s.output = a.output;
  s.stages = a.stages;
  s.vertices = a.vertices;
  s.curvature_scale = a.curvature_scale;
  s.geodesic_from = a.geodesic_from;
  s.levels = a.options.levels > 0 ? a.options.levels : 4;
  s.neighbourhood = a.options.neighbourhood > 0 ? a.options.neighbourhood : 5;
  if (a.passes_given) s.passes = a.options.passes;
  const auto search = synth::parse_search(a.search);
  if (!search) throw UserError("--search " + a.search + ": unknown; give exhaustive or tree");
  s.search = *search;
  if (a.similar_given) s.similar = a.options.similar;
  s.seed = a.options.seed;
  s.threads = a.options.threads;
  run_synth_surface(s);
}

void run_synth(SynthArgs& a) {
  if (!a.mesh.empty()) return run_synth_on_mesh(a);
  if (!a.stages.empty()) throw UserError("--stages shows the levels of a synthesis on a mesh: give --mesh MESH too");
  if (a.curvature_scale != 0.0f || !a.geodesic_from.empty())
    throw UserError("--curvature-scale and --geodesic-from are for a --direction texture on a mesh: give --mesh MESH too");
  if (a.size.empty()) throw UserError("give --size WxH (or --mesh MESH to grow the texture on a surface)");
  synth::SynthOptions& o = a.options;
  const Size size = parse_size("--size", a.size);
  o.width = size.width;
  o.height = size.height;
  const auto method = synth::parse_method(a.method);
  if (!method) throw UserError("--method " + a.method + ": unknown; give coherence or wei-levoy");
  o.method = *method;
  const auto search = synth::parse_search(a.search);
  if (!search) throw UserError("--search " + a.search + ": unknown; give exhaustive or tree");
  o.search = *search;
  image::check_writable_format(a.output);
  if (!a.coords.empty()) image::check_writable_format(a.coords);

  const image::Image exemplar = image::read_image(a.exemplar);
  const std::vector<CompanionMap> maps = load_companion_maps(a, exemplar);
  ProgressBar bar("synth");
  o.progress = [&bar](double share) { bar.update(static_cast<long long>(1000.0 * share), 1000); };
  const auto start = std::chrono::steady_clock::now();
  synth::SynthResult result;
  try {
    result = synth::synthesize(exemplar, o);
  } catch (const UserError& e) {
    bar.finish();
    throw UserError(a.exemplar + ": " + e.what());
  }
  bar.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  image::write_image(result.image, a.output);
  if (!a.coords.empty()) image::write_image(synth::coords_image(result.coords), a.coords);
  for (const CompanionMap& m : maps) image::write_image(synth::apply_coords(result.coords, m.image), m.destination);
  std::fprintf(stderr, "%s: %dx%d from %s (%dx%d) by %s in %.2f s, %.2f Mpixels/s\n", a.output.c_str(), o.width,
               o.height, a.exemplar.c_str(), exemplar.width, exemplar.height, a.method.c_str(), seconds,
               static_cast<double>(o.width) * o.height / 1e6 / seconds);
}

}  // namespace

void add_synth_command(CLI::App& app) {
  auto a = std::make_shared<SynthArgs>();
  CLI::App* cmd = app.add_subcommand("synth", "example-based texture synthesis: a new texture like the exemplar");
  cmd->add_option("EXEMPLAR", a->exemplar, "the exemplar image (PNG, EXR, JPEG, TIFF, NPY), at least 32x32")
      ->required();
  cmd->add_option("--size", a->size, "the output's size WxH (up to 16384x16384)");
  cmd->add_option("--mesh", a->mesh,
                  "grow the texture on this mesh's surface instead (Turk 2001): OBJ, PLY, OFF, STL, glTF; -o OUT.ply");
  cmd->add_option("--vertices", a->vertices, "on a mesh: points on the finest level")->capture_default_str();
  cmd->add_option("--direction", a->direction,
                  "on a mesh: the field the exemplar's x follows: along-x|y|z, around-x|y|z, KEYS.toml "
                  "([[key]] position, direction) or TEX.ptl (out vec3 direction)")
      ->capture_default_str();
  cmd->add_option("--curvature-scale", a->curvature_scale,
                  "on a mesh: the radius a --direction texture's curvature inputs are averaged over (0: each vertex's ring)");
  cmd->add_option("--geodesic-from", a->geodesic_from,
                  "X,Y,Z or REGION.ptl, on a mesh: a source of a --direction texture's `in float geodesic;`")
      ->allow_extra_args(false);
  cmd->add_option("--method", a->method, "coherence (fast, the default) or wei-levoy (the reference)")
      ->capture_default_str();
  cmd->add_option("--stages", a->stages,
                  "on a mesh: also write each level's coloured points, coarse to fine, as PLY and PNG into this folder");
  cmd->add_option("--levels", a->options.levels, "pyramid levels (default: down to an ~8-pixel exemplar)");
  cmd->add_option("--neighbourhood", a->options.neighbourhood,
                  "neighbourhood side, odd (default 5 for coherence, 9 for wei-levoy)");
  cmd->add_option("--search", a->search, "wei-levoy's search: tree (k-d tree on PCA) or exhaustive")
      ->capture_default_str();
  cmd->add_option("--jitter", a->options.jitter, "coherence: extra scatter of coordinates on the coarse levels, 0 (none) to 1 (up to 2 pixels there)")
      ->capture_default_str();
  cmd->add_option("--passes", a->options.passes, "coherence: correction passes per level")->capture_default_str();
  cmd->add_option("--similar", a->options.similar,
                  "coherence: how many similar exemplar pixels each candidate brings (k-coherence)")
      ->capture_default_str();
  cmd->add_flag("--tileable", a->options.tileable, "make the output wrap seamlessly");
  cmd->add_option("--seed", a->options.seed, "random seed")->capture_default_str();
  cmd->add_option("--threads", a->options.threads, "threads (0: all); the output is the same for any number")
      ->capture_default_str();
  cmd->add_option("--coords", a->coords, "also write the exemplar coordinate (x, y) of every pixel (.exr or .npy)");
  cmd->add_option("--maps", a->maps,
                  "companion maps of the exemplar (comma-separated), each synthesised with the same coordinates "
                  "and written beside the output as OUT_NAME");
  cmd->add_option("-o,--output", a->output, "the output image (.png, .exr or .npy); with --mesh, a .ply")->required();
  cmd->callback([a, cmd] {
    a->passes_given = cmd->count("--passes") > 0;
    a->similar_given = cmd->count("--similar") > 0;
    run_synth(*a);
  });
}

}  // namespace proctex::cli
