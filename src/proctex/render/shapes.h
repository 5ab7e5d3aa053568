#pragma once
// Ray intersection with the analytic shapes of a scene (scene.h), in object space: plain scalar
// math, double precision inside, for the renderer's Embree user-geometry callbacks. Lathes and
// meshes are not analytic here: the renderer turns them into triangles (lathe.h, mesh/).
#include <limits>
#include <optional>

#include "proctex/base/vec.h"
#include "proctex/render/scene.h"

namespace proctex::render {

// Points origin + t * direction with tmin < t < tmax. The direction need not be unit length;
// t is measured in units of it, as Embree does.
struct Ray {
  Vec3f origin;
  Vec3f direction;
  float tmin = 0.0f;
  float tmax = std::numeric_limits<float>::infinity();
};

// Where a ray meets a surface. The normal is unit length and points out of the solid (the plane
// has no inside: its normal is always + its axis, +y by default, whichever side the ray comes
// from). uv by shape, with
// angles measured as atan2(z, x) from +x towards +z, so u grows the same way on every shape:
//   sphere    u = longitude / 2pi in [0, 1], v = latitude from the south pole (y = -r) / pi
//   torus     u = angle around the y axis / 2pi, v = angle around the tube / 2pi, both in
//             [0, 1], v = 0 on the outer equator and 0.25 on top
//   cylinder  side: u = angle / 2pi, v = (y + height/2) / height; caps: x and z mapped from
//             [-radius, radius] to [0, 1]
//   box       per face, the two other axes mapped from [-half, half] to [0, 1]: (z, y) on the
//             x faces, (x, z) on the y faces, (x, y) on the z faces
//   plane     unscaled: (x, z) for the y axis, (x, y) for z, (z, y) for x
struct SurfaceHit {
  float t;
  Vec3f normal;
  Vec2f uv;
};

// An unbounded plane (plane_size 0) is a square of this half side, in intersect and bounds
// alike: the acceleration structure needs finite bounds, and a ray that hits one of the two
// must hit the other.
inline constexpr float kUnboundedPlaneHalfSize = 1e4f;

// The nearest hit with tmin < t < tmax; for a ray starting inside a solid, where it leaves.
// nullopt for a miss, for a zero direction, for a shape with a non-positive size (a plane's
// plane_size 0 means unbounded), and always for Lathe and Mesh (triangulated elsewhere).
std::optional<SurfaceHit> intersect(const Shape& shape, const Ray& ray);

// An axis-aligned box in object space.
struct Box3 {
  Vec3f lo, hi;
};

// The tight bounds of the shape. A plane's box is flat along its axis (lo = hi = 0 there). A lathe's box comes
// from its profile. A mesh is not loaded here, so its box is empty (lo = +inf, hi = -inf).
Box3 bounds(const Shape& shape);

}  // namespace proctex::render
