#include "cli/synth_surface.h"

#include <toml++/toml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "cli/cell_textures.h"
#include "cli/field_options.h"
#include "cli/progress.h"
#include "cli/texture_loading.h"
#include "cli/rd_surface.h"
#include "cli/surface_figures.h"
#include "proctex/base/error.h"
#include "proctex/image/image_io.h"
#include "proctex/mesh/mesh_io.h"
#include "proctex/surface/cell_ply.h"
#include "proctex/surface/direction_field.h"
#include "proctex/surface/hierarchy.h"
#include "proctex/surface/retile.h"
#include "proctex/surface/sweep.h"
#include "proctex/synth/exemplar_edges.h"
#include "proctex/synth/pyramid.h"
#include "proctex/synth/surface_score.h"
#include "proctex/synth/surface_synthesis.h"

namespace proctex::cli {
namespace {

Vec3f vector_at(const toml::node* node, const std::string& path, const std::string& where) {
  const toml::array* a = node ? node->as_array() : nullptr;
  Vec3f v{};
  if (!a || a->size() != 3) throw UserError(path + ": " + where + " must be an array of 3 numbers");
  for (int k = 0; k < 3; ++k) {
    const auto x = (*a)[static_cast<std::size_t>(k)].value<double>();
    if (!x || !std::isfinite(*x)) throw UserError(path + ": " + where + " must be an array of 3 numbers");
    v[k] = static_cast<float>(*x);
  }
  return v;
}

// A key file: [[key]] tables of position = [x, y, z] and direction = [x, y, z].
std::vector<surface::DirectionKey> read_keys(const std::string& path) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw UserError(path + ":" + std::to_string(e.source().begin.line) + ":" + std::to_string(e.source().begin.column) +
                    ": " + std::string(e.description()));
  }
  const toml::array* keys = root["key"].as_array();
  if (!keys || keys->empty())
    throw UserError(path + ": no [[key]] tables (each with position = [x, y, z] and direction = [x, y, z])");
  std::vector<surface::DirectionKey> out;
  for (std::size_t i = 0; i < keys->size(); ++i) {
    const toml::table* t = (*keys)[i].as_table();
    const std::string where = "key " + std::to_string(i + 1);
    if (!t) throw UserError(path + ": " + where + " is not a table");
    out.push_back({vector_at(t->get("position"), path, where + ".position"),
                   vector_at(t->get("direction"), path, where + ".direction")});
  }
  return out;
}

std::vector<std::uint8_t> to_rgb(const std::vector<float>& colours, int channels) {
  const std::size_t n = colours.size() / static_cast<std::size_t>(channels);
  std::vector<std::uint8_t> rgb(3 * n);
  for (std::size_t v = 0; v < n; ++v)
    for (int k = 0; k < 3; ++k) {
      const float value = colours[v * static_cast<std::size_t>(channels) + static_cast<std::size_t>(std::min(k, channels - 1))];
      rgb[3 * v + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(std::lround(255.0f * std::clamp(value, 0.0f, 1.0f)));
    }
  return rgb;
}

// The seed's "coarse to fine" figure: each level's points as Turk's re-tiled surface in their
// colours, level_1 the coarsest, as PLY and PNG.
void write_stages(const std::string& folder, const mesh::TriangleMesh& loaded, const surface::PointHierarchy& h,
                  const std::vector<synth::SurfaceSynthLevel>& levels, int channels, int threads) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error || !std::filesystem::is_directory(folder))
    throw UserError("--stages " + folder + ": cannot make the folder (" + error.message() + ")");
  FigureOptions options;
  options.threads = threads;
  options.fit = fit_transform(loaded);
  const FigureRenderer figures(options);
  for (int l = h.level_count() - 1, stage = 1; l >= 0; --l, ++stage) {
    const surface::CellGraph& cells = h.levels[static_cast<std::size_t>(l)];
    ColouredMesh m;
    for (const surface::SurfacePoint& p : cells.sites) m.positions.push_back(p.position);
    m.normals = cells.normals;
    m.colors = to_rgb(levels[static_cast<std::size_t>(l)].colours, channels);
    m.triangles = surface::retile_triangles(cells);
    const std::string name = "level_" + std::to_string(stage) + "_" + std::to_string(cells.size());
    const std::filesystem::path ply = std::filesystem::path(folder) / (name + ".ply");
    m.write_ply(ply);
    figures.render(ply, true, std::filesystem::path(folder) / (name + ".png"));
  }
}

}  // namespace

void run_synth_surface(const SurfaceSynthArgs& a) {
  if (std::filesystem::path(a.output).extension() != ".ply")
    throw UserError(a.output + ": on a mesh the output is the coloured points as a PLY file (give -o OUT.ply)");
  // Every option is checked before the (slower) points are made.
  synth::SurfaceSynthOptions options;
  options.neighbourhood = a.neighbourhood;
  options.search = a.search;
  options.passes = a.passes;
  options.similar = a.similar;
  options.seed = a.seed;
  options.threads = a.threads;
  synth::check_surface_synth_options(options);
  surface::HierarchyOptions hierarchy_options;
  hierarchy_options.finest = a.vertices;
  hierarchy_options.levels = a.levels;
  hierarchy_options.seed = a.seed;
  hierarchy_options.threads = a.threads;
  surface::check_hierarchy_options(hierarchy_options);
  check_curvature_scale(a.curvature_scale);
  parse_geodesic_sources(a.geodesic_from);
  const bool keys_file = a.direction.ends_with(".toml");
  if (!keys_file && !a.direction.ends_with(".ptl") && !a.direction.ends_with(".ir")) check_direction_preset(a.direction);
  const std::vector<surface::DirectionKey> keys = keys_file ? read_keys(a.direction) : std::vector<surface::DirectionKey>{};
  if (a.direction.ends_with(".ptl") || a.direction.ends_with(".ir")) check_direction_output(*load_texture(a.direction));
  const image::Image exemplar = image::read_image(a.exemplar);
  if (exemplar.width < synth::kMinExemplarSide || exemplar.height < synth::kMinExemplarSide)
    throw UserError(a.exemplar + ": the exemplar is " + std::to_string(exemplar.width) + "x" +
                    std::to_string(exemplar.height) + "; it must be at least 32x32 pixels");
  const auto start = std::chrono::steady_clock::now();
  const mesh::TriangleMesh loaded = mesh::load_mesh(a.mesh);
  const surface::SurfaceMesh surface = surface::prepare_surface(loaded, a.mesh);
  if (surface.nonmanifold_edges > 0)
    std::fprintf(stderr, "proctex: note: %s: %zu non-manifold edges are cut (points do not walk across them); e.g. %s\n",
                 a.mesh.c_str(), surface.nonmanifold_edges, surface.first_nonmanifold.c_str());

  const surface::PointHierarchy hierarchy = surface::build_hierarchy(surface, hierarchy_options);
  const double points_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::vector<Vec3f> guide = keys_file ? std::vector<Vec3f>{} : direction_field(a.direction, hierarchy.levels[0], a.threads, {&surface, a.curvature_scale, a.geodesic_from});
  const auto field = surface::hierarchy_directions(hierarchy, keys, guide, 40, a.threads);
  const auto sweep = surface::sweep_distances(hierarchy, field, 60, a.threads);

  ProgressBar bar("synth");
  options.progress = [&bar](double share) { bar.update(static_cast<long long>(1000.0 * share), 1000); };
  const auto levels = synth::synthesize_on_surface(exemplar, hierarchy, field, sweep, options);
  bar.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const surface::CellGraph& finest = hierarchy.levels[0];
  const int channels = exemplar.channels;
  surface::write_cells_ply(a.output, finest, {}, {}, to_rgb(levels[0].colours, channels));
  if (!a.stages.empty()) write_stages(a.stages, loaded, hierarchy, levels, channels, a.threads);
  // Each level scored against its own pyramid level (a level too small for 7x7 squares: "-").
  const std::vector<image::Image> pyramid =
      synth::gaussian_pyramid(exemplar, hierarchy.level_count(), synth::exemplar_edges(exemplar));
  std::string scores;
  double histogram = 0.0;  // the finest level's
  for (int l = hierarchy.level_count() - 1; l >= 0; --l) {
    const std::size_t li = static_cast<std::size_t>(l);
    char text[32] = " -";
    try {
      if (li < pyramid.size()) {
        const synth::SurfaceScore s =
            synth::score_on_surface(pyramid[li], hierarchy.levels[li], field[li], levels[li].colours, nullptr, 4096, a.threads);
        if (s.samples > 0) std::snprintf(text, sizeof text, " %.3f", s.coherence_mean);
        if (l == 0) histogram = s.histogram_distance;
      }
    } catch (const UserError&) {
    }
    scores += text;
  }
  std::fprintf(stderr, "%s: %zu points on %s in %d levels (points and cells %.2f s; levels", a.output.c_str(), finest.size(),
               a.mesh.c_str(), hierarchy.level_count(), points_seconds);
  for (int l = hierarchy.level_count() - 1; l >= 0; --l) std::fprintf(stderr, " %.2f", levels[static_cast<std::size_t>(l)].seconds);
  std::fprintf(stderr,
               " s, coarse to fine); coherence on flattened neighbourhoods, per level%s; colour histogram distance %.3f; "
               "%.2f s in all\n",
               scores.c_str(), histogram, seconds);
}

}  // namespace proctex::cli
