#pragma once
// The cells of points on a surface (Turk 1991, "Mesh Construction"): each point's Voronoi cell,
// computed in its tangent plane from the nearby points, gives its neighbours, the length of the
// Voronoi edge it shares with each, their distance, and its area. Diffusion between cells flows
// through these edges (laplacian.h).
//
// Nearby means nearby along the surface: a point's candidates are the points within reach in
// space whose triangles are joined to its own through triangles within that reach, so the other
// side of a thin part (an ear, two close sheets) is never a neighbour. Nearby points are laid
// into the tangent plane in their direction with their true distance; a hole's rim clips the
// cells at it (zero flux: no neighbour there).
#include <array>
#include <cstdint>
#include <vector>

#include "proctex/base/vec.h"
#include "proctex/surface/sampling.h"
#include "proctex/surface/surface_mesh.h"

namespace proctex::surface {

struct CellGraph {
  std::vector<SurfacePoint> sites;  // the points, one cell each
  std::vector<Vec3f> normals;       // the surface's smooth normal at each site
  std::vector<float> areas;         // of each cell
  // Cell i's neighbours: neighbours[offsets[i] .. offsets[i + 1]), with the length of the shared
  // Voronoi edge and the distance between the two sites. Symmetric: j lists i with the same
  // length and distance.
  std::vector<std::uint32_t> offsets{0}, neighbours;
  std::vector<float> edge_lengths, distances;
  double surface_area = 0.0;  // of the mesh
  float spacing = 0.0f;       // sqrt(surface_area / cells): the side of a square of a cell's area

  std::size_t size() const { return sites.size(); }
  std::size_t degree(std::size_t i) const { return offsets[i + 1] - offsets[i]; }
};

// A cell's polygon in its tangent plane, for pictures: corners relative to the site along the
// plane's axes u and v.
struct CellPolygon {
  Vec3f u, v;
  std::vector<Vec2f> corners;
};

struct CellOptions {
  int threads = 0;
  bool keep_polygons = false;
};

// The cells of `points`, which must lie on `mesh`. `polygons` receives each cell's polygon when
// options.keep_polygons.
CellGraph build_cells(const SurfaceMesh& mesh, std::vector<SurfacePoint> points,
                      const CellOptions& options = {}, std::vector<CellPolygon>* polygons = nullptr);

}  // namespace proctex::surface
