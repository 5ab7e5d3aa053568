#pragma once
// A triangle mesh prepared for work on its surface: vertices welded by position (so that a seam
// a file splits for its uv or normals is not a boundary), each triangle's plane and area, the
// triangle across each of its edges, and the triangles around each vertex. Points that walk on
// the surface (relax.h) cross edges through `across`; neighbourhoods along the surface (cells.h)
// grow through `vertex_triangles`.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "proctex/base/vec.h"
#include "proctex/mesh/mesh.h"

namespace proctex::surface {

inline constexpr std::uint32_t kNone = 0xffffffffu;

struct SurfaceMesh {
  std::string source;                                  // the file, for messages
  std::vector<Vec3f> positions;                        // welded vertices
  std::vector<Vec3f> vertex_normals;                   // area-weighted, unit
  std::vector<std::array<std::uint32_t, 3>> triangles;  // into positions
  std::vector<Vec3f> face_normals;                     // unit; zero for a degenerate triangle
  std::vector<float> areas;                            // zero for a degenerate triangle
  // across[t][e]: the triangle on the other side of edge e (corner e to corner e + 1), or kNone
  // where the edge is a boundary (a hole's rim) or its neighbour is degenerate.
  std::vector<std::array<std::uint32_t, 3>> across;
  // rim[t][e]: edge e of t belongs to t alone (a hole's or the surface's edge), as opposed to an
  // edge that is cut (non-manifold) or meets a degenerate triangle, past which the surface goes on.
  std::vector<std::array<bool, 3>> rim;
  // The triangles around vertex v: vertex_triangles[vertex_offsets[v] .. vertex_offsets[v + 1]).
  std::vector<std::uint32_t> vertex_offsets, vertex_triangles;
  double area = 0.0;            // of the whole surface
  float diagonal = 0.0f;        // of the bounding box
  std::size_t boundary_edges = 0;
  std::size_t degenerate_triangles = 0;
  std::size_t duplicate_triangles = 0;  // the same three vertices again (either winding): dropped
  // Edges shared by three or more triangles (scans have such fins where range images were
  // zippered): no single way across, so they are cut, as rims. `first_nonmanifold` says where.
  std::size_t nonmanifold_edges = 0;
  std::string first_nonmanifold;

  bool degenerate(std::uint32_t t) const { return areas[t] == 0.0f; }
  Vec3f corner(std::uint32_t t, int c) const { return positions[triangles[t][static_cast<std::size_t>(c)]]; }
  // The smooth normal at a point of triangle t (the vertex normals, interpolated).
  Vec3f normal_at(std::uint32_t t, const Vec3f& p) const;
};

// Barycentric coordinates of p (in or near the plane of triangle t) with respect to its corners.
Vec3f barycentric(const SurfaceMesh& mesh, std::uint32_t t, const Vec3f& p);
// The point of triangle t closest to p (p near its plane).
Vec3f clamp_to_triangle(const SurfaceMesh& mesh, std::uint32_t t, const Vec3f& p);

// Prepares `mesh`; `source` names it in messages. UserError, starting with the source, when a
// position is not finite, an index is out of range, the surface has no area, or more than 5% of
// its edges are shared by three or more triangles (not a surface; the message names the first
// such edge by its two vertices' positions and the triangles' indices). Fewer non-manifold
// edges are cut and counted.
SurfaceMesh prepare_surface(const mesh::TriangleMesh& mesh, std::string_view source);

}  // namespace proctex::surface
