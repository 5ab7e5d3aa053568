#pragma once
// The curvature of a triangle mesh at its vertices, for the textures' curvature inputs
// (`in float curvature;`, `gaussian_curvature`, `principal`, `principal_dir`; docs/ptl.md),
// interpolated at the points shaded. Signs follow the normals: a sphere whose normals point out
// has positive curvature 1/r.
#include <vector>

#include "proctex/base/vec.h"
#include "proctex/mesh/mesh.h"

namespace proctex::surface {

struct Curvature {
  float mean = 0.0f;      // H = (k1 + k2) / 2
  float gaussian = 0.0f;  // K = k1 k2
  float k1 = 0.0f, k2 = 0.0f;  // the principal curvatures, k1 >= k2
  Vec3f direction{};      // the unit tangent along which the surface bends by k1
};

struct CurvatureOptions {
  // The radius, in the mesh's units, over which each vertex's estimates are averaged (weighted
  // by the vertices' areas, over those facing the same way), so that a scan's noise does not
  // dominate; 0: each vertex's own ring of faces.
  float scale = 0.0f;
};

// Per vertex (Meyer, Desbrun, Schröder and Barr 2003; Rusinkiewicz 2004):
//   mean      the cotangent Laplacian of the positions over the vertex's mixed Voronoi area,
//             -1/2 its component along the normal;
//   gaussian  the angle defect, 2 pi less the angles at the vertex, over the same area;
//   k1, k2, direction  the eigen decomposition of the shape operator: fitted on each face to the
//             change of the vertex normals along its edges, turned into the tangent plane of each
//             of its vertices and averaged there, weighted by the face's area at the vertex.
// On a boundary (a scan's hole), where the ring of faces is open, mean and gaussian come from
// the shape operator too. Normals: the mesh's own, else the face normals by Max's weights.
// Degenerate faces are skipped; a vertex on none gets zeros.
std::vector<Curvature> vertex_curvature(const mesh::TriangleMesh& mesh, const CurvatureOptions& options = {});

// The curvature at a point of a triangle whose corners have a, b and c, by its barycentric
// weights: values interpolated; the directions, each taken with the sign that agrees with a's
// (a direction has no sign), summed, made tangent to `normal` and normalised.
Curvature interpolate_curvature(const Curvature& a, const Curvature& b, const Curvature& c, float wa, float wb, float wc,
                                const Vec3f& normal);

}  // namespace proctex::surface
