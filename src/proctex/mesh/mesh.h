#pragma once
// Triangle meshes: shared vertices with optional smooth normals, uv and colours, and index
// triples.
#include <array>
#include <cstdint>
#include <vector>

#include "proctex/base/vec.h"

namespace proctex::mesh {

struct TriangleMesh {
  std::vector<Vec3f> positions;
  std::vector<Vec3f> normals;  // per vertex (same size as positions) or empty
  std::vector<Vec2f> uv;       // per vertex or empty; v up (OpenGL's and OBJ's convention)
  std::vector<Vec4f> colors;   // per vertex RGBA (the file's first colour set) or empty
  // Vertex indices, wound as in the file (usually counter-clockwise seen from the front).
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

}  // namespace proctex::mesh
