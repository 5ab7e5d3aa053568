#pragma once
// Vertices at exactly the same position (+0 and -0 alike) made one: files split a surface's
// vertices along its uv and normal seams, which would otherwise be boundaries for anything that
// works along the surface (surface_mesh.h, curvature.h, geodesic.h).
#include <cstdint>
#include <vector>

#include "proctex/base/vec.h"
#include "proctex/mesh/mesh.h"

namespace proctex::surface {

struct WeldedPositions {
  std::vector<Vec3f> positions;       // one per distinct position, in order of first appearance
  std::vector<std::uint32_t> remap;   // per input vertex: its index in `positions`
};

WeldedPositions weld_positions(const std::vector<Vec3f>& positions);

// The mesh with its vertices welded (triangles mapped; normals, when it has them, summed over the
// copies and normalised; uv and colours dropped), and each input vertex's welded index.
// Triangle indices out of range are kept as they are (the callers skip them).
struct WeldedMesh {
  mesh::TriangleMesh mesh;
  std::vector<std::uint32_t> remap;
};
WeldedMesh weld(const mesh::TriangleMesh& mesh);

}  // namespace proctex::surface
