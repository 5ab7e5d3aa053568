#include "cli/surface_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <system_error>

#include "cli/progress.h"
#include "proctex/base/error.h"
#include "proctex/base/hash.h"
#include "proctex/image/image_io.h"
#include "proctex/mesh/normals.h"
#include "proctex/render/film.h"
#include "proctex/render/renderer.h"
#include "proctex/render/scene.h"
#include "proctex/surface/retile.h"

namespace proctex::cli {
namespace {

// Twelve colours far apart in hue and lightness (after Glasbey's and Tableau's categorical
// palettes), so that two neighbouring cells never look alike.
constexpr std::array<std::array<std::uint8_t, 3>, 12> kCellPalette{{
    {{214, 39, 40}}, {{31, 119, 180}}, {{255, 187, 40}}, {{44, 160, 44}}, {{148, 103, 189}},
    {{23, 190, 207}}, {{255, 127, 14}}, {{140, 86, 75}}, {{227, 119, 194}}, {{188, 189, 34}},
    {{90, 90, 100}}, {{174, 199, 232}},
}};
constexpr std::array<std::uint8_t, 3> kSurfaceColour{{225, 218, 200}};  // ivory
constexpr std::array<std::uint8_t, 3> kDotColour{{25, 22, 30}};
constexpr int kDiscSides = 12;

void push_colour(ColouredMesh& m, const std::array<std::uint8_t, 3>& c) {
  m.colors.insert(m.colors.end(), c.begin(), c.end());
}

// Two unit vectors spanning the plane with normal n.
std::array<Vec3f, 2> tangent_axes(const Vec3f& n) {
  const Vec3f helper = std::abs(n[0]) < 0.8f ? vec3(1.0f, 0.0f, 0.0f) : vec3(0.0f, 1.0f, 0.0f);
  const Vec3f u = normalize(cross(helper, n));
  return {u, cross(n, u)};
}

std::uint32_t index_of(const ColouredMesh& m) { return static_cast<std::uint32_t>(m.positions.size()); }

}  // namespace

void ColouredMesh::write_ply(const std::filesystem::path& path) const {
  surface::write_mesh_ply(path, positions, normals, colors, triangles);
}

ColouredMesh cell_mesh(const surface::CellGraph& cells, const std::vector<surface::CellPolygon>& polygons) {
  const std::size_t n = cells.size();
  std::vector<int> colour(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    std::array<bool, kCellPalette.size()> taken{};
    for (std::uint32_t k = cells.offsets[i]; k < cells.offsets[i + 1]; ++k)
      if (colour[cells.neighbours[k]] >= 0) taken[static_cast<std::size_t>(colour[cells.neighbours[k]])] = true;
    const auto start = static_cast<std::size_t>(mix64(i) % kCellPalette.size());
    colour[i] = static_cast<int>(start);
    for (std::size_t step = 0; step < kCellPalette.size(); ++step) {
      const std::size_t c = (start + step) % kCellPalette.size();
      if (!taken[c]) {
        colour[i] = static_cast<int>(c);
        break;
      }
    }
  }
  ColouredMesh out;
  for (std::size_t i = 0; i < n && i < polygons.size(); ++i) {
    const surface::CellPolygon& polygon = polygons[i];
    if (polygon.corners.size() < 3) continue;
    const Vec3f site = cells.sites[i].position;
    const Vec3f normal = cells.normals[i];
    const auto& rgb = kCellPalette[static_cast<std::size_t>(colour[i])];
    const std::uint32_t centre = index_of(out);
    out.positions.push_back(site);
    for (const Vec2f& c : polygon.corners) out.positions.push_back(site + polygon.u * c[0] + polygon.v * c[1]);
    // The corners run counter-clockwise in (u, v); wind the fan counter-clockwise about the normal.
    const bool flip = dot(cross(polygon.u, polygon.v), normal) < 0.0f;
    const auto k = static_cast<std::uint32_t>(polygon.corners.size());
    for (std::uint32_t j = 0; j < k; ++j) {
      const std::uint32_t a = centre + 1 + j, b = centre + 1 + (j + 1) % k;
      out.triangles.push_back(flip ? std::array{centre, b, a} : std::array{centre, a, b});
    }
    for (std::uint32_t j = 0; j <= k; ++j) {
      out.normals.push_back(normal);
      push_colour(out, rgb);
    }
  }
  return out;
}

ColouredMesh dotted_mesh(const mesh::TriangleMesh& mesh, const std::vector<Vec3f>& points,
                         const std::vector<Vec3f>& normals, float radius) {
  ColouredMesh out;
  out.positions = mesh.positions;
  out.normals = mesh.normals.size() == mesh.positions.size() ? mesh.normals : mesh::smooth_normals(mesh);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) push_colour(out, kSurfaceColour);
  out.triangles = mesh.triangles;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3f n = normals[i];
    const auto [u, v] = tangent_axes(n);
    const Vec3f centre = points[i] + n * (0.1f * radius);
    const std::uint32_t first = index_of(out);
    out.positions.push_back(centre);
    for (int s = 0; s < kDiscSides; ++s) {
      const float angle = 6.2831853f * static_cast<float>(s) / kDiscSides;
      out.positions.push_back(centre + (u * std::cos(angle) + v * std::sin(angle)) * radius);
    }
    for (int s = 0; s <= kDiscSides; ++s) {
      out.normals.push_back(n);
      push_colour(out, kDotColour);
    }
    for (std::uint32_t s = 0; s < kDiscSides; ++s)
      out.triangles.push_back({first, first + 1 + s, first + 1 + (s + 1) % kDiscSides});
  }
  return out;
}

Affine fit_transform(const mesh::TriangleMesh& mesh) {
  const mesh::Bounds box = mesh::bounds(mesh);
  const Vec3f extent = box.hi - box.lo;
  const float largest = std::max({extent[0], extent[1], extent[2]});
  const float scale = largest > 0.0f ? 2.0f / largest : 1.0f;
  const Vec3f centre = (box.lo + box.hi) * 0.5f;
  const Vec3f offset = vec3(-centre[0] * scale, -1.0f - box.lo[1] * scale, -centre[2] * scale);
  return Affine::translate(offset) * Affine::scale(vec3(scale, scale, scale));
}

FigureRenderer::FigureRenderer(FigureOptions options) : options_(options) {
  const std::filesystem::path temp = std::filesystem::temp_directory_path();
  std::string name = (temp / "proctex_surface_XXXXXX").string();
  if (!::mkdtemp(name.data())) throw UserError("cannot make a scratch folder in " + temp.string());
  scratch_ = name;
  colour_texture_ = scratch_ / "vertex_colours.ptl";
  // 8-bit vertex colours are display colours (sRGB), as PLY viewers show them; the renderer
  // shades in linear light.
  std::ofstream(colour_texture_) << "varying vec4 Cd;\n"
                                    "void main() { gl_FragColor = vec4(pow(Cd.rgb, vec3(2.2)), 1.0); }\n";
}

FigureRenderer::~FigureRenderer() {
  std::error_code ignored;
  std::filesystem::remove_all(scratch_, ignored);
}

void FigureRenderer::render(const std::filesystem::path& ply, bool vertex_colours,
                            const std::filesystem::path& png) const {
  using render::Shape;
  render::Scene scene;
  scene.settings.width = options_.width;
  scene.settings.height = options_.height;
  scene.settings.spp = 2;  // 4 samples a pixel: dots a few pixels wide stay round
  // A three-quarter view from -x, +z and a little above, where the Stanford bunny (y up, as
  // scanned) shows its face; lit from above, behind the camera.
  scene.camera.position = vec3(-3.6f, 1.8f, 3.4f);
  scene.camera.look_at = vec3(0.0f, -0.1f, 0.0f);
  scene.camera.fov_degrees = 38.0f;
  render::Light light;
  light.position = vec3(-1.0f, 8.0f, 7.0f);
  scene.lights.push_back(light);
  render::Object object;
  object.name = ply.filename().string();
  object.shape.kind = Shape::Kind::Mesh;
  object.shape.mesh_path = ply.string();
  object.transform = options_.fit;
  if (vertex_colours) object.texture = colour_texture_.string();
  object.material.color = vec3(0.75f, 0.75f, 0.75f);
  scene.objects.push_back(object);
  render::Object ground;
  ground.name = "ground";
  ground.shape.kind = Shape::Kind::Plane;
  ground.shape.plane_size = 0.0f;  // unbounded
  ground.transform = Affine::translate(vec3(0.0f, -1.0f, 0.0f));
  ground.material.color = vec3(0.55f, 0.55f, 0.5f);
  ground.material.specular = 0.0f;
  scene.objects.push_back(ground);

  render::RenderOptions options;
  options.threads = options_.threads;
  ProgressBar progress(png.string());
  options.progress = [&](int done, int total) { progress.update(done, total); };
  const render::RenderResult result = render::render(scene, options);
  progress.finish();
  image::write_image(render::to_display(result.color, scene.settings), png);
  seconds_ += result.seconds;
}

}  // namespace proctex::cli
