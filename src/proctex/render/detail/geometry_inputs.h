#pragma once
// The texture inputs the renderer computes from the surface itself, where other field inputs
// come from files (docs/ptl.md): `in float curvature;` (the mean curvature),
// `in float gaussian_curvature;`, `in vec2 principal;` (k1 >= k2) and `in vec3 principal_dir;`
// (k1's direction, a unit tangent), in object space. Exact on the analytic shapes and lathes,
// estimated per vertex on meshes (surface/curvature.h) and interpolated at the hit.
#include <optional>
#include <string>
#include <string_view>

#include "proctex/base/vec.h"
#include "proctex/render/scene.h"
#include "proctex/surface/curvature.h"

namespace proctex::render::detail {

enum class GeometryInput { Mean, Gaussian, K1, K2, DirectionX, DirectionY, DirectionZ };

// The input a texture's field binding ("curvature", "principal.x", "principal_dir.z", ...)
// names, if it is one.
std::optional<GeometryInput> geometry_input(std::string_view binding);

// Why a binding of one of these names has the wrong type ("'principal' is a vec2 (k1, k2)..."),
// or "" when it is right or not one of them.
std::string geometry_input_error(std::string_view binding);

float geometry_value(GeometryInput input, const surface::Curvature& c);

// The curvature of an analytic shape (sphere, cylinder, box, plane, torus) at its point p with
// unit normal n, both in object space. Where every direction bends alike (a sphere, a plane),
// the direction is the one around the y axis (or +x on the axis).
surface::Curvature shape_curvature(const Shape& shape, const Vec3f& p, const Vec3f& n);

}  // namespace proctex::render::detail
