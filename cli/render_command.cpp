// proctex render TEX.ptl --object torus|sphere|plane|vase|box|cylinder|MESH_FILE [--size WxH]
//   [--spp N] [--filter gaussian|mitchell|box] [--set NAME=VALUE]... [--threads N]
//   [--frames A:B] [--aov normal,depth,albedo] -o OUT
// proctex render SCENE.toml [the same options override the scene's] -o OUT
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cli/job_split.h"
#include "cli/commands.h"
#include "cli/field_options.h"
#include "cli/frame_options.h"
#include "cli/noise_options.h"
#include "cli/output_options.h"
#include "cli/progress.h"
#include "cli/texture_loading.h"
#include "proctex/base/error.h"
#include "proctex/base/transform.h"
#include "proctex/image/image_io.h"
#include "proctex/render/renderer.h"
#include "proctex/render/film.h"
#include "proctex/render/object_scene.h"
#include "proctex/render/scene.h"
#include "proctex/render/scene_file.h"

namespace proctex::cli {
namespace {

struct RenderArgs {
  std::string input, object = "torus", output, size, filter, frames, aov, tone_map, compression;
  bool object_given = false;
  std::vector<std::string> settings, fields;
  std::optional<int> spp, max_depth;
  std::optional<float> exposure;
  int threads = 0;
  float time = 0.0f;
  int frame = 0;
  std::string mouse;  // X,Y for the convention uniforms (u_mouse, iMouse)
  float curvature_scale = 0.0f;
  std::vector<std::string> geodesic_from;  // X,Y,Z each
  std::string task, tile;      // --task I/N (of --frames), --tile I/N (of the image's rows)
  bool skip_existing = false;  // --skip-existing
};

std::string lower_extension(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// `proctex render TEX.ptl --object NAME`: render::object_scene with the --field sources.
render::Scene texture_scene(const RenderArgs& a) {
  render::Scene scene = render::object_scene(a.input, a.object, a.settings);
  for (const std::string& text : a.fields) scene.objects[0].fields.push_back(parse_field(text));
  check_curvature_scale(a.curvature_scale);
  scene.objects[0].curvature_scale = a.curvature_scale;
  GeodesicSources sources = parse_geodesic_sources(a.geodesic_from);
  scene.objects[0].geodesic_sources = std::move(sources.points);
  scene.objects[0].geodesic_regions = std::move(sources.regions);
  return scene;
}

render::Settings::ToneMap parse_tone_map(const std::string& text) {
  if (const auto tone_map = render::parse_tone_map(text)) return *tone_map;
  throw UserError("--tone-map '" + text + "': expected clamp or reinhard");
}

render::Settings::Filter parse_filter(const std::string& text) {
  if (const auto filter = render::parse_filter(text)) return *filter;
  throw UserError("--filter '" + text + "': expected gaussian, mitchell or box");
}

// The image and its AOVs beside it (OUT_NAME.exr); with `band`, as parts of the whole image
// (EXR). The image is written last, so that a task killed part way leaves it missing
// (--skip-existing then renders it again).
void write_outputs(const render::RenderResult& r, const render::Settings& settings,
                   const std::filesystem::path& out, const std::vector<std::string>& aovs,
                   const image::WriteOptions& options, const std::optional<RowBand>& band) {
  const auto write = [&](const image::Image& img, const std::filesystem::path& path, const std::string& display) {
    if (!band) return image::write_image(img, path, options);
    image::write_image_part(img, {0, band->first, settings.width, settings.height, display}, path, options);
  };
  for (const std::string& aov : aovs) {
    const image::Image& img = aov == "normal" ? r.normal : aov == "depth" ? r.depth : r.albedo;
    write(img, out.parent_path() / (out.stem().string() + "_" + aov + ".exr"), "");
  }
  if (lower_extension(out) == ".png") return image::write_image(render::to_display(r.color, settings), out, options);
  write(r.color, out, render::display_note(settings));
}

// --compression for the render's EXR outputs: the image itself, or its AOVs beside a PNG.
image::WriteOptions render_write_options(const RenderArgs& a, bool aovs) {
  image::WriteOptions options;
  if (a.compression.empty()) return options;
  if (lower_extension(a.output) != ".exr" && !aovs)
    throw UserError("--compression " + a.compression + ": applies to .exr output (the image or --aov), not '" +
                    a.output + "'");
  options.exr_compression = image::parse_exr_compression(a.compression);
  return options;
}

void run_render(const RenderArgs& a) {
  if (a.output.empty()) throw UserError("give -o OUTPUT (.png or .exr)");
  const std::string ext = lower_extension(a.output);
  if (ext != ".png" && ext != ".exr")
    throw UserError(a.output + ": unknown output format '" + ext + "' (use .png or .exr)");
  if (!a.task.empty() && a.frames.empty())
    throw UserError("--task " + a.task + ": splits the frames of --frames A:B; for one image's rows give --tile I/N");
  if (!a.tile.empty() && !a.frames.empty())
    throw UserError("--tile " + a.tile + ": splits one image; a turntable is split by frames with --task I/N");
  if (!a.tile.empty() && ext != ".exr")
    throw UserError("--tile " + a.tile + ": a tile is written as an EXR part of the whole image (give -o PART.exr); "
                    "proctex merge joins the parts into a PNG or EXR");
  const std::optional<TaskIndex> task = a.task.empty() ? std::nullopt : std::optional(parse_task_index("--task", a.task));
  const std::optional<TaskIndex> tile = a.tile.empty() ? std::nullopt : std::optional(parse_task_index("--tile", a.tile));
  std::vector<std::string> aovs;
  if (!a.aov.empty()) {
    std::size_t start = 0;
    while (start <= a.aov.size()) {
      const std::size_t comma = std::min(a.aov.find(',', start), a.aov.size());
      const std::string name = a.aov.substr(start, comma - start);
      if (name != "normal" && name != "depth" && name != "albedo")
        throw UserError("--aov '" + name + "': expected normal, depth or albedo");
      aovs.push_back(name);
      start = comma + 1;
    }
  }
  const image::WriteOptions write = render_write_options(a, !aovs.empty());
  render::Scene scene;
  if (lower_extension(a.input) == ".toml") {
    if (!a.settings.empty() || a.object_given || !a.fields.empty() || a.curvature_scale != 0.0f || !a.geodesic_from.empty())
      throw UserError(a.input + ": --object, --set and --field apply to a texture; a scene file sets its "
                                "objects, their parameters and fields itself");
    scene = render::load_scene(a.input);
  } else {
    scene = texture_scene(a);
  }
  // Compile every texture once here, as bake and rd do: a program with errors gets the
  // compiler's messages and exit status 1, and warnings are printed.
  for (const render::Object& object : scene.objects)
    if (!object.texture.empty()) load_texture(object.texture);
  if (!scene.background.texture.empty()) load_texture(scene.background.texture);
  if (!a.size.empty()) {
    const Size s = parse_size("--size", a.size);
    scene.settings.width = s.width;
    scene.settings.height = s.height;
  }
  if (a.spp && (*a.spp < 1 || *a.spp > 64))
    throw UserError("--spp " + std::to_string(*a.spp) + ": must be 1 to 64");
  if (a.spp) scene.settings.spp = *a.spp;
  if (a.threads < 0) throw UserError("--threads " + std::to_string(a.threads) + ": must be 0 (all) or more");
  if (!a.filter.empty()) scene.settings.filter = parse_filter(a.filter);
  if (a.max_depth && (*a.max_depth < 0 || *a.max_depth > 64))
    throw UserError("--max-depth " + std::to_string(*a.max_depth) + ": must be 0 to 64");
  if (a.max_depth) scene.settings.max_depth = *a.max_depth;
  if (a.exposure && !std::isfinite(*a.exposure))
    throw UserError("--exposure: expected a finite number of stops");
  if (a.exposure) scene.settings.exposure = *a.exposure;
  if (!a.tone_map.empty()) scene.settings.tone_map = parse_tone_map(a.tone_map);

  int first = 0, last = 1;
  const bool animation = !a.frames.empty();
  if (animation) {
    const auto colon = a.frames.find(':');
    try {
      if (colon == std::string::npos) throw std::invalid_argument("no colon");
      const std::string from = a.frames.substr(0, colon), to = a.frames.substr(colon + 1);
      std::size_t used_from = 0, used_to = 0;
      first = std::stoi(from, &used_from);
      last = std::stoi(to, &used_to);
      if (used_from != from.size() || used_to != to.size()) throw std::invalid_argument("junk");
    } catch (const std::exception&) {
      throw UserError("--frames '" + a.frames + "': expected A:B, e.g. 0:24");
    }
    if (first < 0 || last <= first)
      throw UserError("--frames '" + a.frames + "': expected 0 <= A < B");
  }
  const render::Camera base = scene.camera;
  const FrameSlice slice = task ? frame_slice(first, last, *task) : FrameSlice{first, last};
  const std::optional<RowBand> band = tile ? std::optional(row_band(scene.settings.height, *tile)) : std::nullopt;
  if (task && slice.first == slice.last)
    std::fprintf(stderr, "proctex: note: --task %s: %d frames in %d tasks leave this one none\n", a.task.c_str(), last - first,
                 task->count);
  for (int frame = slice.first; frame < slice.last; ++frame) {
    render::RenderOptions options;
    if (band) options.rows = render::RenderOptions::Rows{band->first, band->count};
    options.threads = a.threads;
    options.aovs = !aovs.empty();
    options.time = animation ? static_cast<float>(frame) / 24.0f : a.time;
    // A turntable's frames are 1/24 s apart; a still has its --frame.
    const texture::FrameInputs inputs = frame_inputs(scene.settings.width, scene.settings.height, options.time,
                                                     animation ? frame : a.frame, a.mouse);
    options.frame = inputs.frame;
    options.time_delta = animation ? 1.0f / 24.0f : 0.0f;
    options.mouse = inputs.mouse;
    std::filesystem::path out = a.output;
    if (animation) {
      // A turntable: the camera circles the look-at point once over the frames.
      const float angle = 360.0f * static_cast<float>(frame - first) / static_cast<float>(last - first);
      const Affine spin = Affine::rotate(base.up, angle);
      scene.camera.position = base.look_at + spin.vector(base.position - base.look_at);
      char suffix[32];
      std::snprintf(suffix, sizeof suffix, "_%04d", frame);
      out = out.parent_path() / (out.stem().string() + suffix + out.extension().string());
    }
    if (a.skip_existing && std::filesystem::exists(out)) {
      std::fprintf(stderr, "%s: exists, skipped (--skip-existing)\n", out.string().c_str());
      continue;
    }
    ProgressBar progress(out.string());
    options.progress = [&](int done, int total) { progress.update(done, total); };
    const render::RenderResult result = render::render(scene, options);
    progress.finish();
    write_outputs(result, scene.settings, out, aovs, write, band);
    std::fprintf(stderr, "%s: %dx%d, %d spp, %.3f s, %.2f Mrays/s\n", out.string().c_str(),
                 scene.settings.width, scene.settings.height,
                 scene.settings.spp * scene.settings.spp, result.seconds,
                 result.rays / std::max(result.seconds, 1e-9) * 1e-6);
  }
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "render a texture on an object, or a scene file");
  cmd->add_option("INPUT", a->input, "a PTL texture (.ptl) for --object, or a scene (.toml)")
      ->required();
  cmd->add_option_function<std::string>("--object", [a](const std::string& v) {
       a->object = v;
       a->object_given = true;
     },
                  "torus (default), sphere, plane, vase, box, cylinder or a mesh file (OBJ, PLY, "
                  "OFF, STL, glTF)");
  cmd->add_option("-o,--output", a->output, "image to write (.png sRGB 8-bit, .exr linear)");
  cmd->add_option("--size", a->size, "image size WxH (default 512x512 or the scene's)");
  cmd->add_option("--spp", a->spp, "N: N x N stratified samples per pixel");
  cmd->add_option("--filter", a->filter, "gaussian (default), mitchell or box");
  cmd->add_option("--set", a->settings, "NAME=VALUE: set a uniform of the texture")
      ->allow_extra_args(false);  // one value per --set: the texture name is not taken as one
  cmd->add_option("--field", a->fields,
                  "[INPUT=]CELLS.ply:PROPERTY: a surface field for the texture's `in float INPUT;` "
                  "(e.g. the cells of proctex rd --mesh), looked up at each point; for `in vec3 INPUT;`, "
                  "CELLS.ply:a,b,c or CELLS.ply:color (the points of proctex synth --mesh)");
  cmd->add_option("--curvature-scale", a->curvature_scale,
                  "DISTANCE: meshes' curvature inputs averaged over this radius, in the file's units (0: each vertex's ring)");
  cmd->add_option("--geodesic-from", a->geodesic_from,
                  "X,Y,Z or REGION.ptl: a source of the texture's `in float geodesic;`, a point or the region a texture marks "
                  "(repeatable; a mesh's in its file's coordinates)")
      ->allow_extra_args(false);
  cmd->add_option("--threads", a->threads, "threads (0: all)")->capture_default_str();
  cmd->add_option("--max-depth", a->max_depth, "reflection and refraction bounces");
  cmd->add_option("--exposure", a->exposure, "stops: the PNG's colours times 2^STOPS (default 0)");
  cmd->add_option("--tone-map", a->tone_map, "clamp (default) or reinhard: how PNG colours over 1 show");
  add_compression_option(cmd, a->compression);
  cmd->add_option("--time", a->time, "the textures' input `time` (and u_time, iTime)")->capture_default_str();
  cmd->add_option("--frame", a->frame, "the frame number (iFrame); --frames sets it per frame")->capture_default_str();
  cmd->add_option("--mouse", a->mouse, "X,Y: the mouse in pixels from the bottom left (u_mouse, iMouse)");
  cmd->add_option("--frames", a->frames, "A:B: frames A to B-1 of a turntable, OUT_NNNN.ext");
  cmd->add_option("--aov", a->aov, "normal,depth,albedo: also write OUT_NAME.exr");
  cmd->add_option("--task", a->task, "I/N: with --frames, render only the I-th of N slices of the frames (a cluster's task)");
  cmd->add_option("--tile", a->tile,
                  "I/N: render only the I-th of N bands of the image's rows, as an EXR part (proctex merge joins them)");
  cmd->add_flag("--skip-existing", a->skip_existing, "leave outputs that already exist as they are (a task run again)");
  cmd->callback([a] { run_render(*a); });
}

}  // namespace proctex::cli
