#pragma once
// The texture inputs the renderer computes from the surface itself, where other field inputs
// come from files (docs/ptl.md): `in float curvature;` (the mean curvature),
// `in float gaussian_curvature;`, `in vec2 principal;` (k1 >= k2) and `in vec3 principal_dir;`
// (k1's direction, a unit tangent), in object space; and `in float geodesic;`, the distance along
// the surface from the object's geodesic sources. Exact on the analytic shapes and lathes,
// estimated per vertex on meshes (surface/curvature.h) and interpolated at the hit.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "proctex/base/vec.h"
#include "proctex/render/scene.h"
#include "proctex/surface/curvature.h"

namespace proctex::render::detail {

enum class GeometryInput { Mean, Gaussian, K1, K2, DirectionX, DirectionY, DirectionZ, Geodesic };

// What the geometry inputs are at a hit.
struct SurfaceGeometry {
  surface::Curvature curvature;
  float geodesic = 0.0f;  // -1 where no source reaches
};

// The input a texture's field binding ("curvature", "principal.x", "principal_dir.z", ...)
// names, if it is one.
std::optional<GeometryInput> geometry_input(std::string_view binding);

// Why a binding of one of these names has the wrong type ("'principal' is a vec2 (k1, k2)..."),
// or "" when it is right or not one of them.
std::string geometry_input_error(std::string_view binding);

float geometry_value(GeometryInput input, const SurfaceGeometry& g);

bool is_curvature(GeometryInput input);

// The closed-form geodesic distance on a sphere (great circles) or a bounded or unbounded plane
// (straight lines) from the nearest of `sources` (projected onto the surface); nothing for other
// shapes, which the renderer tessellates.
std::optional<float> shape_geodesic(const Shape& shape, const Vec3f& p, const std::vector<Vec3f>& sources);

// The curvature of an analytic shape (sphere, cylinder, box, plane, torus) at its point p with
// unit normal n, both in object space. Where every direction bends alike (a sphere, a plane),
// the direction is the one around the y axis (or +x on the axis).
surface::Curvature shape_curvature(const Shape& shape, const Vec3f& p, const Vec3f& n);

}  // namespace proctex::render::detail
