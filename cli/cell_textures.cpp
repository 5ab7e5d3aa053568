#include "cli/cell_textures.h"

#include <algorithm>

#include "cli/field_options.h"

#include "proctex/base/error.h"
#include "proctex/base/parallel.h"
#include "proctex/base/transform.h"
#include "proctex/surface/curvature.h"
#include "proctex/surface/geodesic.h"
#include "proctex/surface/geometry_inputs.h"
#include "proctex/texture/evaluator.h"
#include "proctex/vm/parameter_values.h"

namespace proctex::cli {
namespace {

constexpr std::size_t kChunk = 256;

// The geometry inputs the texture reads, at each cell (empty when it reads none).
struct CellGeometry {
  std::vector<std::pair<std::string, surface::GeometryInput>> inputs;
  std::vector<surface::SurfaceGeometry> at;  // per cell
};

CellGeometry cell_geometry(const texture::Texture& texture, const surface::CellGraph& cells, const CellSurface& surface) {
  CellGeometry out;
  out.inputs = surface::split_geometry_inputs(texture.field_inputs(), texture.file_name()).first;
  if (out.inputs.empty()) return out;
  if (!surface.mesh) throw UserError(texture.file_name() + ": this texture's curvature or geodesic inputs have no surface here");
  mesh::TriangleMesh welded;
  welded.positions = surface.mesh->positions;
  welded.normals = surface.mesh->vertex_normals;
  welded.triangles = surface.mesh->triangles;
  const surface::MeshGeometry geometry =
      mesh_geometry(welded, out.inputs, surface.curvature_scale, surface.geodesic_from, texture.file_name());
  out.at.resize(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const surface::SurfacePoint& site = cells.sites[i];
    if (site.triangle >= welded.triangles.size()) continue;
    const Vec3f w = surface::barycentric(*surface.mesh, site.triangle, site.position);
    out.at[i] = geometry.at(welded.triangles[site.triangle], w[0], w[1], w[2], cells.normals[i]);
  }
  return out;
}

// Runs the texture over the cells in chunks; `fill` receives each chunk's outputs.
template <class Fill>
void shade_cells(const texture::Texture& texture, const surface::CellGraph& cells, int threads,
                 bool want_direction, const CellSurface& surface, Fill&& fill) {
  const vm::ParameterValues parameters(texture.executable());
  const CellGeometry geometry = cell_geometry(texture, cells, surface);
  parallel_for_chunks(cells.size(), kChunk, threads, [&](std::size_t begin, std::size_t end) {
    texture::Evaluator evaluator(texture, parameters, {});
    const std::size_t n = end - begin;
    std::vector<float> planes(13 * n);
    float* p[3] = {planes.data(), planes.data() + n, planes.data() + 2 * n};
    float* nn[3] = {p[2] + n, p[2] + 2 * n, p[2] + 3 * n};
    float* color[4] = {nn[2] + n, nn[2] + 2 * n, nn[2] + 3 * n, nn[2] + 4 * n};
    float* dir[3] = {color[3] + n, color[3] + 2 * n, color[3] + 3 * n};
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) {
        p[c][i] = cells.sites[begin + i].position[c];
        nn[c][i] = cells.normals[begin + i][c];
      }
    vm::ShadingBatch batch;
    batch.count = n;
    for (int c = 0; c < 3; ++c) batch.P[c] = p[c], batch.N[c] = nn[c];
    std::vector<float> geometry_planes(geometry.inputs.size() * n);
    std::vector<vm::FieldInput> fields;
    for (std::size_t k = 0; k < geometry.inputs.size(); ++k) {
      float* plane = geometry_planes.data() + k * n;
      for (std::size_t i = 0; i < n; ++i) plane[i] = surface::geometry_value(geometry.inputs[k].second, geometry.at[begin + i]);
      fields.push_back({geometry.inputs[k].first, plane});
    }
    batch.fields = fields;
    vm::OutputBatch out;
    for (int c = 0; c < 4; ++c) out.color[c] = color[c];
    if (want_direction) out.other.push_back({"direction", {dir[0], dir[1], dir[2]}});
    evaluator.run(batch, out);
    fill(begin, n, color, dir);
  });
}

}  // namespace

std::vector<float> luminance_at_cells(const texture::Texture& texture, const surface::CellGraph& cells,
                                      int threads, const CellSurface& surface) {
  std::vector<float> out(cells.size());
  shade_cells(texture, cells, threads, false, surface, [&](std::size_t begin, std::size_t n, float* const* color, float* const*) {
    for (std::size_t i = 0; i < n; ++i)
      out[begin + i] = 0.2126f * color[0][i] + 0.7152f * color[1][i] + 0.0722f * color[2][i];
  });
  return out;
}

void check_direction_output(const texture::Texture& texture) {
  bool found = false;
  for (const auto& output : texture.program().outputs) found = found || (output.name == "direction" && output.regs.size() == 3);
  if (!found)
    throw UserError(texture.file_name() + ": a direction field needs the texture to write `out vec3 direction;`");
}

std::vector<Vec3f> direction_at_cells(const texture::Texture& texture, const surface::CellGraph& cells,
                                      int threads, const CellSurface& surface) {
  check_direction_output(texture);
  std::vector<Vec3f> out(cells.size());
  shade_cells(texture, cells, threads, true, surface, [&](std::size_t begin, std::size_t n, float* const*, float* const* dir) {
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3f d{{dir[0][i], dir[1][i], dir[2][i]}};
      const Vec3f normal = cells.normals[begin + i];
      out[begin + i] = normalize(d - normal * dot(d, normal));
    }
  });
  return out;
}

}  // namespace proctex::cli
