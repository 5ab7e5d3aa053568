#pragma once
// A mesh as a reader builds it, before smooth normals fill in what the file did not give:
// per vertex, whether the file's normal is usable.
#include <vector>

#include "proctex/mesh/mesh.h"

namespace proctex::mesh::detail {

struct MergedMesh {
  TriangleMesh mesh;            // uv and colors sized like positions while merging
  std::vector<char> has_normal;  // per vertex: 1 when mesh.normals holds the file's normal
  bool any_uv = false;
  bool any_color = false;
};

}  // namespace proctex::mesh::detail
