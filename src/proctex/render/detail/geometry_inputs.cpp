#include "proctex/surface/direction_field.h"
#include "proctex/render/detail/geometry_inputs.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "proctex/base/transform.h"

namespace proctex::render::detail {

namespace {

// The unit direction around the y axis at p, or +x on the axis.
Vec3f around_y(const Vec3f& p) {
  const float ring = std::hypot(p[0], p[2]);
  return ring > 1e-12f ? vec3(-p[2] / ring, 0.0f, p[0] / ring) : vec3(1.0f, 0.0f, 0.0f);
}

surface::Curvature principal(float k1, float k2, const Vec3f& direction) {
  surface::Curvature c;
  c.k1 = k1;
  c.k2 = k2;
  c.mean = 0.5f * (k1 + k2);
  c.gaussian = k1 * k2;
  c.direction = direction;
  return c;
}

}  // namespace

surface::Curvature shape_curvature(const Shape& shape, const Vec3f& p, const Vec3f& n) {
  switch (shape.kind) {
    case Shape::Kind::Sphere: {
      const float k = 1.0f / shape.radius;
      return principal(k, k, around_y(p));
    }
    case Shape::Kind::Cylinder:
      // The side bends by 1/r around the axis; the caps are flat.
      if (std::abs(n[1]) < 0.5f) return principal(1.0f / shape.radius, 0.0f, around_y(p));
      return principal(0.0f, 0.0f, vec3(1.0f, 0.0f, 0.0f));
    case Shape::Kind::Torus: {
      // Around the tube by 1/r; around the y axis by cos(v) / (R + r cos(v)), v the angle
      // around the tube from the outer equator (cos(v) is the normal's outward part).
      const Vec3f ring = around_y(p), outward = vec3(ring[2], 0.0f, -ring[0]);
      const float cos_v = dot(n, outward);
      const float k_tube = 1.0f / shape.minor_radius;
      const float k_ring = cos_v / (shape.radius + shape.minor_radius * cos_v);
      return principal(k_tube, k_ring, normalize(cross(ring, n)));
    }
    default:
      // Boxes and planes are flat: any direction; the one around the y axis for steadiness.
      return principal(0.0f, 0.0f, std::abs(n[1]) > 0.5f ? vec3(1.0f, 0.0f, 0.0f) : around_y(p));
  }
}

std::optional<ShapeGeodesic> shape_geodesic(const Shape& shape, const Vec3f& p, const std::vector<Vec3f>& sources) {
  ShapeGeodesic best{std::numeric_limits<float>::infinity(), {}};
  if (shape.kind == Shape::Kind::Sphere) {
    const Vec3f a = normalize(p);
    for (const Vec3f& s : sources) {
      const float l = length(s);
      const Vec3f b = l > 0.0f ? s * (1.0f / l) : vec3(0.0f, 1.0f, 0.0f);
      // The angle by atan2 of the cross and dot products: exact near 0, where acos is not.
      const float d = shape.radius * std::atan2(length(cross(a, b)), dot(a, b));
      if (d < best.distance) best = {d, surface::tangent_direction(a - b, a)};  // along the great circle from b
    }
    return best;
  }
  if (shape.kind == Shape::Kind::Plane) {
    const int axis = shape.plane_axis;
    for (Vec3f s : sources) {
      s[axis] = 0.0f;
      Vec3f q = p;
      q[axis] = 0.0f;
      const float d = length(q - s);
      if (d < best.distance) best = {d, d > 0.0f ? (q - s) * (1.0f / d) : Vec3f{}};
    }
    return best;
  }
  return std::nullopt;
}

}  // namespace proctex::render::detail
