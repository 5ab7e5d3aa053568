#pragma once
// Neighbourhoods on a surface by flattening (Turk 2001, section 6): around a vertex, a square grid
// of sample positions in its tangent plane, one axis along the direction field and one across it,
// spaced like the level's points; the nearby triangles of the level's mesh are laid flat into
// that plane (projected along the normal), and each sample takes the value interpolated in the
// flat triangle that holds it. Only triangles reached across the mesh from the vertex count, so
// the other side of a thin part never lends its colours.
#include <array>
#include <cstdint>
#include <vector>

#include "proctex/base/vec.h"

namespace proctex::synth {

// A level's local triangulation, with each vertex's triangles.
struct LevelMesh {
  std::vector<Vec3f> positions, normals;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::uint32_t> offsets, vertex_triangles;  // triangles of vertex v: [offsets[v], offsets[v + 1])

  std::size_t size() const { return positions.size(); }
};

LevelMesh level_mesh(std::vector<Vec3f> positions, std::vector<Vec3f> normals,
                     std::vector<std::array<std::uint32_t, 3>> triangles);

// The frame of a neighbourhood: sample (i, j) of an n x n grid lies at
// centre + spacing * ((i - n/2) * along + (j - n/2) * across), across = normal x along, so the
// grid reads like an image (x along the field, y down) seen from outside the surface.
struct FlatFrame {
  std::uint32_t centre = 0;  // the vertex the triangles are reached from
  Vec3f along;               // unit, tangent
  float spacing = 0.0f;
  int side = 0;              // n, odd
  // The grid's centre and plane: the centre vertex's own unless given (a point of a finer level
  // flattened on a coarser level's mesh is not one of its vertices).
  bool at_point = false;
  Vec3f point{}, normal{};
};

// Reusable per-thread buffers of flatten().
struct FlattenScratch {
  std::vector<std::uint32_t> stamp;  // per triangle: the call that last took it
  std::uint32_t call = 0;
  std::vector<std::uint32_t> queue;
};

// Fills out (side * side * channels floats, sample by sample) and known (side * side: 1 where the
// sample was interpolated; 0 where no flat triangle holds it or, with `coloured`, one of its
// triangle's vertices is not coloured yet). values: channels floats per vertex.
void flatten(const LevelMesh& mesh, const FlatFrame& frame, const float* values, int channels,
             const std::vector<char>* coloured, float* out, std::uint8_t* known, FlattenScratch& scratch);

}  // namespace proctex::synth
