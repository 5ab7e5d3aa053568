#pragma once
// Surfaces of revolution: a (radius, y) profile revolved about the y axis into a triangle mesh
// for the renderer, and the profile of the built-in vase.
#include <vector>

#include "proctex/base/vec.h"
#include "proctex/mesh/mesh.h"
#include "proctex/surface/curvature.h"

namespace proctex::render {

// The segments around the axis the renderer revolves a lathe's profile in.
inline constexpr int kLatheSegments = 96;

// Throws UserError naming the first problem, points counted from 1: fewer than 2 points, a
// non-finite coordinate, a negative radius, or two consecutive points that are the same (their
// segment has no direction, so no normal).
void validate_lathe_profile(const std::vector<Vec2f>& profile);

// The profile (validated as above) revolved about y in `segments` steps (at least 3, and at most
// 100 million vertices in all, else a UserError). Profile point i at angle a = 2pi j / segments is the vertex
// i * (segments + 1) + j, at (r cos a, y, r sin a) with uv = (j / segments, the arc length from
// the first point to point i over the whole length). Column j = segments repeats column 0 at
// u = 1, so the texture does not wrap backwards across the seam.
// Normals are smooth: the profile's tangent at the point (the mean of its two segments'
// directions), turned to the right of the direction of travel. A profile that goes up the outside
// of a solid, or round its cross-section counter-clockwise in the (radius, y) plane (the solid on
// its left), therefore gets outward normals. Where an end of the profile lies on the axis the normal is along +-y.
// (points - 1) * segments * 2 triangles, counter-clockwise seen from the side the normals point
// to; a triangle with a corner on the axis has zero area.
mesh::TriangleMesh lathe_mesh(const std::vector<Vec2f>& profile, int segments);

// The curvature at each vertex of lathe_mesh(profile, segments), exact for the profile as given:
// along the profile (the meridian) its turning angle per length at each point, and around the
// axis the normal's radial component over the radius (the meridian's on the axis), the larger
// one k1 with its direction. Positive where the surface bends away from its normal.
std::vector<surface::Curvature> lathe_curvature(const std::vector<Vec2f>& profile, int segments);

// The cross-section of a vase about 1.04 tall, standing on y = 0, as a closed solid with a wall
// about 0.02 thick: from the centre of its base out to the foot (radius 0.26), up the outside
// over the belly (0.385) and the neck (0.14) to a lip that flares to 0.215 and rolls over, then
// down the inside to the inner floor at y = 0.055 and back to the axis. A centripetal
// Catmull-Rom spline through hand-placed points, sampled densely; about 230 points.
std::vector<Vec2f> vase_profile();

}  // namespace proctex::render
