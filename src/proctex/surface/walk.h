#pragma once
// Moving a point along a surface: the straight path of a displacement in the point's triangle,
// carried across each edge it meets onto the next triangle, unfolded about the shared edge (the
// part of the path along the edge is kept and the part across it turns into the new plane), so
// the point stays on the surface and its distance travelled is the displacement's length.
#include "proctex/surface/sampling.h"
#include "proctex/surface/surface_mesh.h"

namespace proctex::surface {

// `from` moved by `displacement` (its component along the triangle's normal is dropped). At a
// boundary edge (a hole's rim) the point stops on the edge: points never leave the surface.
SurfacePoint walk(const SurfaceMesh& mesh, SurfacePoint from, Vec3f displacement);

}  // namespace proctex::surface
