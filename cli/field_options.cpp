#include "cli/field_options.h"

#include <cmath>
#include <filesystem>

#include "cli/noise_options.h"
#include "proctex/base/error.h"
#include "proctex/base/transform.h"
#include "proctex/mesh/normals.h"
#include "proctex/surface/curvature.h"
#include "proctex/surface/geodesic.h"
#include "proctex/texture/region.h"

namespace proctex::cli {

surface::FieldRequest parse_field(const std::string& text) {
  surface::FieldRequest field;
  std::string rest = text;
  const auto equals = rest.find('=');
  if (equals != std::string::npos) {
    field.input = rest.substr(0, equals);
    rest = rest.substr(equals + 1);
  }
  const auto colon = rest.rfind(':');
  if (colon == std::string::npos || colon + 1 == rest.size() || colon == 0)
    throw UserError("--field " + text + ": expected CELLS.ply:PROPERTY (e.g. spots.ply:b), INPUT=CELLS.ply:PROPERTY, or for a vector field "
                    "INPUT=CELLS.ply:a,b,c or CELLS.ply:color");
  field.path = rest.substr(0, colon);
  field.property = rest.substr(colon + 1);
  if (field.input.empty()) field.input = field.property;
  if (!std::filesystem::is_regular_file(field.path))
    throw UserError("--field " + text + ": file not found: '" + field.path + "'");
  return field;
}

GeodesicSources parse_geodesic_sources(const std::vector<std::string>& texts) {
  GeodesicSources sources;
  for (const std::string& text : texts) {
    if (text.ends_with(".ptl")) {
      if (!std::filesystem::is_regular_file(text))
        throw UserError("--geodesic-from " + text + ": region texture not found: '" + text + "'");
      sources.regions.push_back(text);
      continue;
    }
    const std::vector<float> xyz = parse_floats("--geodesic-from", text, 3, 3);
    sources.points.push_back(vec3(xyz[0], xyz[1], xyz[2]));
  }
  return sources;
}

std::vector<bool> geodesic_region(const mesh::TriangleMesh& mesh, const std::vector<std::string>& regions) {
  if (regions.empty()) return {};
  const std::vector<Vec3f> normals = mesh.normals.size() == mesh.positions.size() ? mesh.normals : mesh::smooth_normals(mesh);
  return texture::texture_region(regions, mesh.positions, normals);
}

void check_curvature_scale(float scale) {
  if (!(scale >= 0.0f) || !std::isfinite(scale))
    throw UserError("--curvature-scale: expected a distance >= 0, got " + std::to_string(scale));
}

surface::MeshGeometry mesh_geometry(const mesh::TriangleMesh& mesh,
                                    const std::vector<std::pair<std::string, surface::GeometryInput>>& inputs,
                                    float curvature_scale, const std::vector<std::string>& geodesic_from,
                                    const std::string& owner) {
  surface::MeshGeometry geometry;
  bool curvature = false, geodesic = false;
  for (const auto& [binding, input] : inputs) (surface::is_curvature(input) ? curvature : geodesic) = true;
  if (curvature) geometry.curvature = surface::vertex_curvature(mesh, {.scale = curvature_scale});
  if (geodesic) {
    if (geodesic_from.empty())
      throw UserError(owner + ": the texture reads the geodesic distance; give its sources with --geodesic-from X,Y,Z "
                              "or --geodesic-from REGION.ptl");
    const GeodesicSources sources = parse_geodesic_sources(geodesic_from);
    geometry.geodesic = surface::geodesic_distance(mesh, sources.points, geodesic_region(mesh, sources.regions));
    geometry.geodesic_dir = surface::geodesic_direction(mesh, geometry.geodesic);
    if (geometry.geodesic.empty())
      throw UserError(owner + ": the geodesic distance has no source on the surface (" +
                      (mesh.triangles.empty() ? std::string("it has no faces") : "the region textures mark no vertex") + ")");
  }
  return geometry;
}

}  // namespace proctex::cli
