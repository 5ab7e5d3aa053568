#include "proctex/render/detail/fields.h"

#include "proctex/base/error.h"
#include "proctex/render/lathe.h"
#include "proctex/render/tessellate.h"
#include "proctex/mesh/normals.h"
#include "proctex/surface/geodesic.h"
#include "proctex/texture/region.h"

namespace proctex::render::detail {

namespace {

// The triangles' vertices in the region textures of the object, shaded where its own texture
// is: at the rest points of a deformed object, in a fitted mesh's file coordinates.
std::vector<bool> vertex_region(const PreparedObject& object, const Object& source) {
  if (source.geodesic_regions.empty()) return {};
  std::vector<Vec3f> points = object.rest;
  if (points.empty())
    for (const Vec3f& p : object.mesh.positions) points.push_back((p - object.fit_offset) * (1.0f / object.fit_scale));
  const std::vector<Vec3f> normals =
      object.mesh.normals.size() == object.mesh.positions.size() ? object.mesh.normals : mesh::smooth_normals(object.mesh);
  return texture::texture_region(source.geodesic_regions, points, normals);
}

void check_reached(const std::vector<float>& distance, const Object& source, const std::string& owner) {
  if (!distance.empty()) return;
  throw UserError(owner + (source.geodesic_regions.empty() ? ": the mesh has no faces to measure a geodesic distance on"
                                                           : ": the geodesic distance has no source: its region textures mark no point of the surface"));
}

// The geodesic distance from the object's sources: closed forms on spheres and planes from
// points, the heat method on triangles, and on other shapes (or from regions) on their
// tessellation, looked up by position.
void prepare_geodesic(PreparedObject& object, const Object& source, const std::string& owner) {
  if (source.geodesic_sources.empty() && source.geodesic_regions.empty())
    throw UserError(owner + ": the texture reads the geodesic distance, but the object has no sources for it "
                            "(give --geodesic-from X,Y,Z or REGION.ptl, or geodesic_from = [[x, y, z]] or [\"REGION.ptl\"])");
  for (const Vec3f& s : source.geodesic_sources) object.geodesic_sources.push_back(s * object.fit_scale + object.fit_offset);
  if (object.triangles) {
    object.vertex_geodesic = surface::geodesic_distance(object.mesh, object.geodesic_sources, vertex_region(object, source));
    check_reached(object.vertex_geodesic, source, owner);
    if (object.needs_geodesic_dir) object.vertex_geodesic_dir = surface::geodesic_direction(object.mesh, object.vertex_geodesic);
    return;
  }
  if (source.geodesic_regions.empty() && shape_geodesic(source.shape, vec3(0.0f, 0.0f, 0.0f), object.geodesic_sources)) return;
  mesh::TriangleMesh tessellated = tessellate(source.shape, 192);
  std::vector<float> distance = surface::geodesic_distance(
      tessellated, object.geodesic_sources,
      texture::texture_region(source.geodesic_regions, tessellated.positions, tessellated.normals));
  check_reached(distance, source, owner);
  const std::vector<Vec3f> direction =
      object.needs_geodesic_dir ? surface::geodesic_direction(tessellated, distance) : std::vector<Vec3f>(distance.size());
  std::vector<std::vector<float>> values(4);
  values[0] = std::move(distance);
  for (const Vec3f& d : direction)
    for (int c = 0; c < 3; ++c) values[static_cast<std::size_t>(c) + 1].push_back(d[c]);
  double edges = 0.0;
  for (const auto& t : tessellated.triangles) edges += length(tessellated.positions[t[1]] - tessellated.positions[t[0]]);
  const float spacing = static_cast<float>(edges / static_cast<double>(std::max<std::size_t>(1, tessellated.triangles.size())));
  object.geodesic_samples = std::make_shared<const surface::CellSamples>(
      std::move(tessellated.positions), std::move(tessellated.normals),
      std::vector<std::string>{"geodesic", "geodesic_dir.x", "geodesic_dir.y", "geodesic_dir.z"}, std::move(values), spacing);
}

}  // namespace

void prepare_fields(PreparedObject& object, const Object& source, const std::string& owner) {
  auto [geometry, inputs] = surface::split_geometry_inputs(
      object.texture.texture ? object.texture.texture->field_inputs() : std::vector<std::string>{}, owner);
  object.geometry_inputs = std::move(geometry);
  for (const auto& [binding, input] : object.geometry_inputs) {
    object.needs_curvature = object.needs_curvature || is_curvature(input);
    object.needs_geodesic = object.needs_geodesic || !is_curvature(input);
    object.needs_geodesic_dir = object.needs_geodesic_dir || (!is_curvature(input) && input != GeometryInput::Geodesic);
  }
  if (object.needs_curvature && object.triangles && !object.projected_torus) {
    const Shape& shape = source.shape;
    if (shape.kind == Shape::Kind::Lathe && object.rest.empty())
      object.vertex_curvature = lathe_curvature(shape.profile.empty() ? vase_profile() : shape.profile, kLatheSegments);
    else  // meshes in their file's units (the scale is), deformed shapes as deformed
      object.vertex_curvature = surface::vertex_curvature(object.mesh, {.scale = source.curvature_scale * object.fit_scale});
  }
  if (object.needs_geodesic) prepare_geodesic(object, source, owner);
  object.fields = surface::load_fields(source.fields, inputs, object.fit_scale, object.fit_offset);
  const std::string missing = surface::missing_field(object.fields, inputs);
  if (!missing.empty())
    throw UserError(owner + ": the texture reads the surface field '" + missing +
                    "', but the object carries none of that name (give --field CELLS.ply:" + missing +
                    " or [objects.fields] " + missing + " = \"CELLS.ply\")");
}

void sample_fields(const PreparedObject& object, std::size_t m, const float* const P[3],
                   const float* const N[3], std::vector<float>& planes, std::vector<vm::FieldInput>& table,
                   const SurfaceGeometry* geometry) {
  planes.resize((object.fields.size() + object.geometry_inputs.size()) * m);
  table.clear();
  for (std::size_t g = 0; g < object.geometry_inputs.size(); ++g) {
    float* out = planes.data() + (object.fields.size() + g) * m;
    const GeometryInput input = object.geometry_inputs[g].second;
    for (std::size_t s = 0; s < m; ++s) out[s] = geometry_value(input, geometry[s]);
    table.push_back({object.geometry_inputs[g].first, out});
  }
  for (std::size_t f = 0; f < object.fields.size(); ++f) {
    const surface::BoundField& field = object.fields[f];
    float* out = planes.data() + f * m;
    field.sample(m, P, N, out);
    table.push_back({field.input, out});
  }
}

}  // namespace proctex::render::detail
