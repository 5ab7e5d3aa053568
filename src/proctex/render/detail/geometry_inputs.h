#pragma once
// The geometry inputs (surface/geometry_inputs.h) on the renderer's analytic shapes: curvature
// in closed form, and geodesic distance where a closed form exists (spheres and planes).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "proctex/base/vec.h"
#include "proctex/render/scene.h"
#include "proctex/surface/curvature.h"
#include "proctex/surface/geometry_inputs.h"

namespace proctex::render::detail {

using surface::GeometryInput;
using surface::SurfaceGeometry;

// The closed-form geodesic distance on a sphere (great circles) or a bounded or unbounded plane
// (straight lines) from the nearest of `sources` (projected onto the surface), and the unit
// tangent away from it; nothing for other shapes, which the renderer tessellates.
struct ShapeGeodesic {
  float distance = 0.0f;
  Vec3f direction{};
};
std::optional<ShapeGeodesic> shape_geodesic(const Shape& shape, const Vec3f& p, const std::vector<Vec3f>& sources);

// The curvature of an analytic shape (sphere, cylinder, box, plane, torus) at its point p with
// unit normal n, both in object space. Where every direction bends alike (a sphere, a plane),
// the direction is the one around the y axis (or +x on the axis).
surface::Curvature shape_curvature(const Shape& shape, const Vec3f& p, const Vec3f& n);

}  // namespace proctex::render::detail
