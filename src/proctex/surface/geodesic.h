#pragma once
// Distance along a triangle mesh's surface from source points, for the textures' `in float
// geodesic;` input: the heat method (Crane, Weischedel and Wardetzky 2013). Heat is let flow
// from the sources for a short time, its gradient normalised gives the direction away from
// them, and the distance is the function whose gradient that is (one Poisson equation). Both
// linear systems are the cotangent Laplacian's, factored once (Eigen's sparse Cholesky).
//
// Why not an exact method: exact polyhedral geodesics (Mitchell, Mount and Papadimitriou; the
// window propagation of Surazhsky et al.) cost O(n^2) in the worst case and are fragile on scans
// with holes and slivers; the heat method is two sparse solves, smooth, and within a few percent
// at the resolutions textures are shown at (2% on a sphere, tested). Why not CGAL's
// Heat_method_3: it needs the mesh as a CGAL surface mesh (a manifold), which scans are not, and
// the method is short.
#include <vector>

#include "proctex/base/vec.h"
#include "proctex/mesh/mesh.h"

namespace proctex::surface {

// Per vertex, the distance along the surface from the nearest of `sources` (each snapped to its
// nearest vertex). Parts of the mesh that no source reaches (other connected pieces) get -1.
// Degenerate faces are skipped. Empty when there are no sources or no faces.
std::vector<float> geodesic_distance(const mesh::TriangleMesh& mesh, const std::vector<Vec3f>& sources);

// The same from `sources` and from a region: the vertices v with region[v] set (one entry per
// vertex, or none), where the distance is 0. Empty when there is neither.
std::vector<float> geodesic_distance(const mesh::TriangleMesh& mesh, const std::vector<Vec3f>& sources,
                                     const std::vector<bool>& region);

// Per vertex, the unit direction in which `distance` (per vertex, as geodesic_distance gives it)
// grows fastest along the surface: the way away from the sources. The area-weighted mean of the
// gradients of the faces around the vertex, in its tangent plane; zero where a face's corner is
// unreached, at a source and at the places (cut loci) where the ways cancel.
std::vector<Vec3f> geodesic_direction(const mesh::TriangleMesh& mesh, const std::vector<float>& distance);

}  // namespace proctex::surface
