#include "proctex/surface/geometry_inputs.h"

#include "proctex/base/error.h"
#include "proctex/surface/direction_field.h"

namespace proctex::surface {

std::optional<GeometryInput> geometry_input(std::string_view binding) {
  if (binding == "curvature") return GeometryInput::Mean;
  if (binding == "gaussian_curvature") return GeometryInput::Gaussian;
  if (binding == "principal.x") return GeometryInput::K1;
  if (binding == "principal.y") return GeometryInput::K2;
  if (binding == "principal_dir.x") return GeometryInput::DirectionX;
  if (binding == "principal_dir.y") return GeometryInput::DirectionY;
  if (binding == "principal_dir.z") return GeometryInput::DirectionZ;
  if (binding == "geodesic") return GeometryInput::Geodesic;
  if (binding == "geodesic_dir.x") return GeometryInput::GeodesicX;
  if (binding == "geodesic_dir.y") return GeometryInput::GeodesicY;
  if (binding == "geodesic_dir.z") return GeometryInput::GeodesicZ;
  return std::nullopt;
}

std::string geometry_input_error(std::string_view binding) {
  const std::string_view base = binding.substr(0, binding.find('.'));
  const bool component = base.size() != binding.size();
  if ((base == "curvature" || base == "gaussian_curvature" || base == "geodesic") && component)
    return "'" + std::string(base) + "' is a float (in float " + std::string(base) + ";)";
  if (base == "principal" && (!component || binding.back() == 'z' || binding.back() == 'w'))
    return "'principal' is a vec2, (k1, k2) (in vec2 principal;)";
  if (base == "principal_dir" && (!component || binding.back() == 'w'))
    return "'principal_dir' is a vec3, k1's direction (in vec3 principal_dir;)";
  if (base == "geodesic_dir" && (!component || binding.back() == 'w'))
    return "'geodesic_dir' is a vec3, the direction away from the sources (in vec3 geodesic_dir;)";
  return "";
}

bool is_curvature(GeometryInput input) {
  return input != GeometryInput::Geodesic && input != GeometryInput::GeodesicX && input != GeometryInput::GeodesicY &&
         input != GeometryInput::GeodesicZ;
}

float geometry_value(GeometryInput input, const SurfaceGeometry& g) {
  const Curvature& c = g.curvature;
  switch (input) {
    case GeometryInput::Geodesic: return g.geodesic;
    case GeometryInput::GeodesicX: return g.geodesic_dir[0];
    case GeometryInput::GeodesicY: return g.geodesic_dir[1];
    case GeometryInput::GeodesicZ: return g.geodesic_dir[2];
    case GeometryInput::Mean: return c.mean;
    case GeometryInput::Gaussian: return c.gaussian;
    case GeometryInput::K1: return c.k1;
    case GeometryInput::K2: return c.k2;
    case GeometryInput::DirectionX: return c.direction[0];
    case GeometryInput::DirectionY: return c.direction[1];
    case GeometryInput::DirectionZ: return c.direction[2];
  }
  return 0.0f;
}

SurfaceGeometry MeshGeometry::at(const std::array<std::uint32_t, 3>& t, float w0, float w1, float w2, const Vec3f& n) const {
  SurfaceGeometry g;
  if (!curvature.empty()) g.curvature = interpolate_curvature(curvature[t[0]], curvature[t[1]], curvature[t[2]], w0, w1, w2, n);
  if (!geodesic.empty()) {
    const float a = geodesic[t[0]], b = geodesic[t[1]], c = geodesic[t[2]];
    const bool unreached = a < 0.0f || b < 0.0f || c < 0.0f;
    g.geodesic = unreached ? -1.0f : a * w0 + b * w1 + c * w2;
    if (!unreached && !geodesic_dir.empty())
      g.geodesic_dir = tangent_direction(geodesic_dir[t[0]] * w0 + geodesic_dir[t[1]] * w1 + geodesic_dir[t[2]] * w2, n);
  }
  return g;
}

std::pair<std::vector<std::pair<std::string, GeometryInput>>, std::vector<std::string>> split_geometry_inputs(
    const std::vector<std::string>& bindings, const std::string& owner) {
  std::pair<std::vector<std::pair<std::string, GeometryInput>>, std::vector<std::string>> out;
  for (const std::string& binding : bindings) {
    if (const std::string why = geometry_input_error(binding); !why.empty())
      throw UserError(owner + ": the texture's input " + why);
    if (const auto geometry = geometry_input(binding)) out.first.emplace_back(binding, *geometry);
    else out.second.push_back(binding);
  }
  return out;
}

}  // namespace proctex::surface
