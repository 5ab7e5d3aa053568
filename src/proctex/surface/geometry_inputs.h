#pragma once
// The texture inputs computed from the surface itself, where other surface fields come from
// files (docs/ptl.md): `in float curvature;` (the mean curvature), `in float
// gaussian_curvature;`, `in vec2 principal;` (k1 >= k2), `in vec3 principal_dir;` (k1's
// direction, a unit tangent) and `in float geodesic;` (the distance along the surface from
// sources) with `in vec3 geodesic_dir;` (the unit tangent in which it grows: away from the
// sources), all in object space. The renderer computes them on its shapes (closed forms where
// they exist) and meshes, the atlas bake on its mesh; MeshGeometry is what both do on meshes.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "proctex/base/vec.h"
#include "proctex/mesh/mesh.h"
#include "proctex/surface/curvature.h"

namespace proctex::surface {

enum class GeometryInput { Mean, Gaussian, K1, K2, DirectionX, DirectionY, DirectionZ, Geodesic, GeodesicX, GeodesicY, GeodesicZ };

// What the geometry inputs are at a point.
struct SurfaceGeometry {
  Curvature curvature;
  float geodesic = 0.0f;  // -1 where no source reaches
  Vec3f geodesic_dir{};   // zero there, at the sources and where the ways away cancel
};

// The input a texture's field binding ("curvature", "principal.x", "principal_dir.z", ...)
// names, if it is one.
std::optional<GeometryInput> geometry_input(std::string_view binding);

// Why a binding of one of these names has the wrong type ("'principal' is a vec2 (k1, k2)..."),
// or "" when it is right or not one of them.
std::string geometry_input_error(std::string_view binding);

float geometry_value(GeometryInput input, const SurfaceGeometry& g);

bool is_curvature(GeometryInput input);

// The geometry inputs on a triangle mesh: the curvature (vertex_curvature, or given per vertex)
// and the geodesic distance (geodesic_distance) at its vertices, interpolated at points of its
// triangles.
struct MeshGeometry {
  std::vector<Curvature> curvature;  // per vertex, or empty when not asked
  std::vector<float> geodesic;       // per vertex, or empty when not asked
  std::vector<Vec3f> geodesic_dir;   // per vertex (geodesic_direction), with `geodesic`

  // At the point of triangle `t` with barycentric weights (w0, w1, w2) and unit normal n. The
  // distance is -1 and its direction zero where a corner is unreached.
  SurfaceGeometry at(const std::array<std::uint32_t, 3>& t, float w0, float w1, float w2, const Vec3f& n) const;
};

// Sorts a texture's field bindings into the geometry inputs (with their binding names) and the
// rest. UserError, starting with `owner`, for one of the geometry names with the wrong type.
std::pair<std::vector<std::pair<std::string, GeometryInput>>, std::vector<std::string>> split_geometry_inputs(
    const std::vector<std::string>& bindings, const std::string& owner);

}  // namespace proctex::surface
