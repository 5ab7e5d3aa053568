// proctex bake TEX.ptl -o OUT --size WxH [--region x0,y0,x1,y1] [--set NAME=VALUE]... [--spp N]
//   [--tileable] [--threads N]; or --points FILE|- to print r g b a per point; or
//   --mesh MESH [--gutter N] to bake into the mesh's UV atlas (texture/atlas.h).
// proctex run-ir FILE.ir takes the same options and runs IR text without the PTL front end.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/job_split.h"
#include "cli/commands.h"
#include "cli/field_options.h"
#include "cli/frame_options.h"
#include "cli/noise_options.h"
#include "cli/output_options.h"
#include "cli/point_file.h"
#include "cli/show_probe.h"
#include "cli/texture_loading.h"
#include "proctex/base/error.h"
#include "proctex/base/srgb.h"
#include "proctex/base/transform.h"
#include "proctex/image/image_io.h"
#include "proctex/mesh/mesh_io.h"
#include "proctex/surface/curvature.h"
#include "proctex/surface/geodesic.h"
#include "proctex/surface/geometry_inputs.h"
#include "proctex/texture/atlas.h"
#include "proctex/texture/bake.h"
#include "proctex/texture/parameters.h"
#include "proctex/texture/points.h"
#include "proctex/texture/trace.h"

namespace proctex::cli {

namespace {

struct BakeArgs {
  std::string path, output, points, mesh;
  std::vector<std::string> fields;
  int gutter = 4;
  std::string size = "512x512";
  std::string region = "0,0,1,1";
  std::vector<std::string> settings;
  int spp = 1;
  bool tileable = false;
  bool reference = false;
  bool srgb = false;
  std::string compression;
  int threads = 0;
  float time = 0.0f;
  int frame = 0;
  std::string mouse;  // X,Y for the convention uniforms (u_mouse, iMouse)
  std::string show;   // --show EXPR[@LINE]
  bool trace = false;  // --points with --trace
  float curvature_scale = 0.0f;             // --mesh: the curvature inputs' averaging radius
  std::vector<std::string> geodesic_from;   // --mesh: the geodesic input's sources
  std::uint64_t max_iterations = 1'000'000;
  std::string tile;            // --tile I/N: a band of the image's rows, as an EXR part
  bool skip_existing = false;  // --skip-existing
};

// For --srgb: the image's colour channels (RGB, or grey) sRGB-encoded in place; alpha stays
// linear.
void encode_colour_srgb(image::Image& image) {
  const int colours = image.channels >= 3 ? 3 : 1;
  const auto channels = static_cast<std::size_t>(image.channels);
  for (std::size_t i = 0; i < image.pixel_count(); ++i)
    for (int c = 0; c < colours; ++c) {
      float& v = image.pixels[i * channels + static_cast<std::size_t>(c)];
      v = encode_srgb(v);
    }
}

void print_points(const texture::Texture& texture, const vm::ParameterValues& parameters,
                  const BakeArgs& a) {
  std::vector<float> flat;
  if (a.points == "-") {
    flat = read_points(std::cin, "<stdin>", 3, " (x y z)");
  } else {
    std::ifstream file(a.points);
    if (!file) throw UserError(a.points + ": cannot open points file");
    flat = read_points(file, a.points, 3, " (x y z)");
  }
  std::vector<std::array<float, 3>> points(flat.size() / 3);
  for (std::size_t i = 0; i < points.size(); ++i)
    points[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
  if (a.trace) {
    if (points.empty()) throw UserError("--trace: give one point (x y z)");
    std::ifstream source_file(a.path, std::ios::binary);
    const std::string source((std::istreambuf_iterator<char>(source_file)), {});
    texture::TraceOptions options;
    options.time = a.time;
    options.max_iterations = a.max_iterations;
    std::printf("%s at (%g, %g, %g)%s:\n", a.path.c_str(), static_cast<double>(points[0][0]), static_cast<double>(points[0][1]),
                static_cast<double>(points[0][2]), points.size() > 1 ? " (the first of the points given)" : "");
    std::fputs(texture::format_trace(texture::trace_point(texture, parameters, source, points[0], options)).c_str(), stdout);
    return;
  }
  texture::PointOptions options;
  options.threads = a.threads;
  options.time = a.time;
  options.max_iterations = a.max_iterations;
  options.reference = a.reference;
  const auto colors = texture::evaluate_points(texture, parameters, points, options);
  std::ostringstream out;
  char line[128];
  for (const auto& c : colors) {
    std::snprintf(line, sizeof line, "%.9g %.9g %.9g %.9g\n", static_cast<double>(c[0]),
                  static_cast<double>(c[1]), static_cast<double>(c[2]), static_cast<double>(c[3]));
    out << line;
  }
  std::cout << out.str();
}

struct AtlasBake {
  texture::AtlasImage atlas;
  double seconds = 0.0;
  std::size_t triangles = 0;
};

// The texture baked into --mesh's UV atlas (a band of it, with `band`), its fields and geometry
// inputs read at each texel's point.
AtlasBake atlas_of(const texture::Texture& texture, const vm::ParameterValues& parameters, const BakeArgs& a, Size size,
                   const std::optional<RowBand>& band) {
  texture::AtlasOptions options;
  options.width = size.width;
  options.height = size.height;
  options.spp = a.spp;
  options.gutter = a.gutter;
  options.threads = a.threads;
  options.time = a.time;
  options.max_iterations = a.max_iterations;
  options.reference = a.reference;
  if (band) options.first_row = band->first, options.row_count = band->count;
  check_curvature_scale(a.curvature_scale);
  parse_geodesic_sources(a.geodesic_from);  // malformed points and missing regions, before the mesh
  try {
    texture::check_atlas_options(options);
  } catch (const UserError& e) {
    throw UserError(std::string("--") + e.what());  // "size 0x8: ..." names the option
  }
  const mesh::TriangleMesh mesh = mesh::load_mesh(a.mesh);
  if (mesh.uv.empty())
    throw UserError(a.mesh + ": the mesh has no texture coordinates (uv); bake --mesh needs a UV atlas");
  // Surface fields (the cells of proctex rd --mesh on this mesh), read at each texel's point.
  std::vector<surface::FieldRequest> requests;
  for (const std::string& text : a.fields) requests.push_back(parse_field(text));
  // The geometry inputs (curvature, geodesic distance) from the mesh itself, the rest from files.
  const auto [geometry_inputs, inputs] = surface::split_geometry_inputs(texture.field_inputs(), a.path);
  const std::vector<surface::BoundField> fields = surface::load_fields(requests, inputs);
  const std::string missing = surface::missing_field(fields, inputs);
  if (!missing.empty())
    throw UserError(a.path + ": the texture reads the surface field '" + missing + "'; give --field CELLS.ply:" + missing);
  const surface::MeshGeometry geometry = mesh_geometry(mesh, geometry_inputs, a.curvature_scale, a.geodesic_from, a.path);
  for (const surface::BoundField& f : fields) options.fields.push_back(f.input);
  for (const auto& [binding, input] : geometry_inputs) options.fields.push_back(binding);
  if (!options.fields.empty())
    options.fill_fields = [&](const texture::SurfaceBatch& points, std::span<float* const> planes) {
      for (std::size_t f = 0; f < fields.size(); ++f)
        fields[f].sample(points.count, points.P, points.N, planes[f]);
      if (geometry_inputs.empty()) return;
      for (std::size_t lane = 0; lane < points.count; ++lane) {
        const surface::SurfaceGeometry g =
            geometry.at(mesh.triangles[points.triangle[lane]], points.barycentric[0][lane], points.barycentric[1][lane],
                        points.barycentric[2][lane], vec3(points.N[0][lane], points.N[1][lane], points.N[2][lane]));
        for (std::size_t k = 0; k < geometry_inputs.size(); ++k)
          planes[fields.size() + k][lane] = surface::geometry_value(geometry_inputs[k].second, g);
      }
    };
  const auto start = std::chrono::steady_clock::now();
  AtlasBake out{texture::bake_atlas(texture, parameters, mesh, options, a.mesh), 0.0, mesh.triangles.size()};
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (out.atlas.overlapping_samples > 0)
    std::fprintf(stderr, "%s: warning: %zu samples lie in more than one UV triangle (overlapping uv); each takes the lowest-numbered triangle\n",
                 a.mesh.c_str(), out.atlas.overlapping_samples);
  return out;
}

// --mesh: the texture baked into the mesh's UV atlas, written.
void bake_mesh_atlas(const texture::Texture& texture, const vm::ParameterValues& parameters,
                     const BakeArgs& a, Size size, const std::optional<RowBand>& band) {
  AtlasBake baked = atlas_of(texture, parameters, a, size, band);
  texture::AtlasImage& atlas = baked.atlas;
  const double seconds = baked.seconds;
  if (a.srgb) encode_colour_srgb(atlas.image);
  if (band)
    image::write_image_part(atlas.image, {0, band->first, size.width, size.height, ""}, a.output,
                            write_options(a.compression, a.output));
  else
    image::write_image(atlas.image, a.output, write_options(a.compression, a.output));
  const double texels = static_cast<double>(size.width) * atlas.image.height;
  std::fprintf(stderr, "%s: %dx%d atlas of %s (%zu triangles, %.1f%% of texels covered), %d spp, %.3f s, %.1f Mtexels/s\n",
               a.output.c_str(), size.width, atlas.image.height, a.mesh.c_str(), baked.triangles,
               100.0 * static_cast<double>(atlas.covered_texels) / texels, a.spp * a.spp, seconds,
               texels / seconds * 1e-6);
}

texture::BakeOptions plane_options(const BakeArgs& a, const Size& size) {
  const std::vector<float> region = parse_floats("--region", a.region, 4, 4);
  texture::BakeOptions options;
  options.width = size.width;
  options.height = size.height;
  options.region = {region[0], region[1], region[2], region[3]};
  options.spp = a.spp;
  options.tileable = a.tileable;
  options.threads = a.threads;
  options.time = a.time;
  options.max_iterations = a.max_iterations;
  options.reference = a.reference;
  return options;
}

// --show: a value inside the texture baked on the plane, or into --mesh's atlas (show_probe.h).
void run_show(const BakeArgs& a, const Size& size) {
  if (a.output.empty()) throw UserError("--show writes an image: give -o OUTPUT");
  ShowArgs show{a.path, a.show, a.output, a.settings, size.width, size.height, a.time, a.frame, a.mouse};
  if (a.mesh.empty()) return bake_show(show, plane_options(a, size));
  // An atlas bakes colours only: the value's (x, y, z), then its (w, components), in two bakes.
  const ShownTexture xyz = show_colour_texture(show, 0), w_count = show_colour_texture(show, 1);
  bake_atlas_show(show, atlas_of(*xyz.texture, xyz.parameters, a, size, std::nullopt).atlas.image,
                  atlas_of(*w_count.texture, w_count.parameters, a, size, std::nullopt).atlas.image);
}

void run_bake(const BakeArgs& a) {
  if (a.points.empty() && a.output.empty()) throw UserError("give -o OUTPUT or --points FILE");
  if (!a.points.empty() && !a.output.empty())
    throw UserError("--points prints values; it cannot be combined with -o");
  if (a.trace && a.points.empty()) throw UserError("--trace follows one point: give it with --points FILE (or - for stdin)");
  if (!a.output.empty()) write_options(a.compression, a.output);  // checked before the work
  const Size size = parse_size("--size", a.size);
  std::optional<RowBand> band;
  if (!a.tile.empty()) {
    if (!a.show.empty() || !a.points.empty())
      throw UserError("--tile " + a.tile + ": splits a bake of the plane or of an atlas (not --show or --points)");
    if (std::filesystem::path(a.output).extension() != ".exr")
      throw UserError("--tile " + a.tile + ": a tile is written as an EXR part of the whole image (give -o PART.exr); "
                      "proctex merge joins the parts into a PNG or EXR");
    band = row_band(size.height, parse_task_index("--tile", a.tile));
  }
  if (a.skip_existing && !a.output.empty() && std::filesystem::exists(a.output)) {
    std::fprintf(stderr, "%s: exists, skipped (--skip-existing)\n", a.output.c_str());
    return;
  }
  if (!a.show.empty()) return run_show(a, size);
  const auto texture = load_texture(a.path);
  vm::ParameterValues parameters(texture->executable());
  texture::bind_conventions(parameters, frame_inputs(size.width, size.height, a.time, a.frame, a.mouse));
  texture::apply_settings(parameters, a.settings);
  if (!a.points.empty()) return print_points(*texture, parameters, a);

  if (!a.mesh.empty()) return bake_mesh_atlas(*texture, parameters, a, size, band);
  texture::BakeOptions options = plane_options(a, size);
  if (band) options.first_row = band->first, options.row_count = band->count;
  const auto start = std::chrono::steady_clock::now();
  image::Image image = texture::bake(*texture, parameters, options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (a.srgb) encode_colour_srgb(image);
  if (band)  // the values as a PNG would hold them: merge writes them as they are
    image::write_image_part(image, {0, band->first, size.width, size.height, ""}, a.output, write_options(a.compression, a.output));
  else
    image::write_image(image, a.output, write_options(a.compression, a.output));
  std::fprintf(stderr, "%s: %dx%d, %d spp, %.3f s, %.1f Msamples/s\n", a.output.c_str(),
               size.width, image.height, a.spp * a.spp, seconds,
               static_cast<double>(size.width) * image.height * a.spp * a.spp / seconds * 1e-6);
}

void add_bake_options(CLI::App* cmd, BakeArgs& a, const char* what) {
  cmd->add_option("TEXTURE", a.path, what)->required();
  CLI::Option* output = cmd->add_option("-o,--output", a.output, "image to write (.png, .exr, .npy)");
  cmd->add_option("--size", a.size, "image size WxH")->capture_default_str();
  CLI::Option* region =
      cmd->add_option("--region", a.region, "x0,y0,x1,y1: the part of the plane z = 0 to bake")
          ->capture_default_str();
  cmd->add_option("--set", a.settings, "NAME=VALUE: set a uniform (VALUE like 0.3 or 1,0.3,0.2)");
  cmd->add_option("--spp", a.spp, "N: N x N stratified samples per pixel, box-filtered")
      ->capture_default_str();
  CLI::Option* tileable =
      cmd->add_flag("--tileable", a.tileable, "set the input `tile` to the region's size");
  cmd->add_option("--threads", a.threads, "threads (0: all)")->capture_default_str();
  cmd->add_option("--time", a.time, "the input `time` (and u_time, iTime)")->capture_default_str();
  cmd->add_option("--frame", a.frame, "the frame number (iFrame)")->capture_default_str();
  cmd->add_option("--mouse", a.mouse, "X,Y: the mouse in pixels from the bottom left (u_mouse, iMouse)");
  cmd->add_option("--max-iterations", a.max_iterations,
                  "a loop running more iterations than this is an error")
      ->capture_default_str();
  CLI::Option* points =
      cmd->add_option("--points", a.points, "evaluate at points x y z (a file, or - for stdin)")
          ->excludes(output);
  CLI::Option* mesh =
      cmd->add_option("--mesh", a.mesh,
                      "bake into this mesh's UV atlas (OBJ, PLY, glTF, ...): each texel shaded at "
                      "its surface point")
          ->excludes(region)
          ->excludes(tileable)
          ->excludes(points);
  cmd->add_option("--tile", a.tile,
                  "I/N: bake only the I-th of N bands of the image's rows, as an EXR part (proctex merge joins them)");
  cmd->add_flag("--skip-existing", a.skip_existing, "leave the output as it is when it already exists (a task run again)");
  cmd->add_option("--gutter", a.gutter,
                  "N: with --mesh, rings of texels around the atlas's charts filled from their edge")
      ->capture_default_str()
      ->needs(mesh);
  cmd->add_option("--field", a.fields,
                  "[INPUT=]CELLS.ply:PROPERTY: with --mesh, a surface field for the texture's `in float "
                  "INPUT;` (e.g. the cells of proctex rd --mesh on the same mesh); for `in vec3 INPUT;`, "
                  "CELLS.ply:a,b,c or CELLS.ply:color (the points of proctex synth --mesh)")
      ->needs(mesh);
  cmd->add_flag("--srgb", a.srgb,
                "store the colour sRGB-encoded, as an 8-bit colour map is read (alpha stays linear); "
                "by default the values are stored as the texture computes them")
      ->excludes(points);
  add_compression_option(cmd, a.compression);
  cmd->add_flag("--reference", a.reference, "use the scalar reference executor (slow)");
  cmd->add_option("--curvature-scale", a.curvature_scale,
                  "DISTANCE: with --mesh, the curvature inputs averaged over this radius (0: each vertex's ring)");
  cmd->add_option("--geodesic-from", a.geodesic_from, "X,Y,Z or REGION.ptl: with --mesh, a source of the texture's `in float geodesic;` (a point or the region a texture marks)")
      ->allow_extra_args(false);
  cmd->add_flag("--trace", a.trace, "with --points: print each statement's value for the first point, by source line");
  cmd->add_option("--show", a.show,
                  "EXPR[@LINE]: bake a variable or expression of the texture instead of its colour, when main returns "
                  "or at the end of LINE (scalars in false colour, vectors as RGB; EXR and NPY get the raw values)");
}

}  // namespace

void add_bake_command(CLI::App& app) {
  auto args = std::make_shared<BakeArgs>();
  CLI::App* cmd = app.add_subcommand("bake", "evaluate a texture over an image or at points");
  add_bake_options(cmd, *args, "PTL program (.ptl)");
  cmd->callback([args] { run_bake(*args); });
}

void add_run_ir_command(CLI::App& app) {
  auto args = std::make_shared<BakeArgs>();
  CLI::App* cmd = app.add_subcommand("run-ir", "run IR text (as `proctex ir` prints it) like bake");
  add_bake_options(cmd, *args, "IR file (.ir)");
  cmd->callback([args] {
    if (!args->path.ends_with(".ir"))
      throw UserError(args->path + ": run-ir reads IR text; its name must end in .ir");
    run_bake(*args);
  });
}

}  // namespace proctex::cli
