#pragma once
// Cells as a PLY file, for other tools (MeshLab, Blender, numpy) and for proctex's renderer:
// binary little-endian; `element vertex` with x y z nx ny nz, one float property per field
// (named after it: a chemical's species) and `area`; `element edge` with vertex1 vertex2 (int)
// and a float `weight` (the neighbour graph, each pair once). The reader takes any PLY whose
// vertices have x y z (ascii or binary, either byte order, any numeric property types), which
// is what a field given to the renderer needs.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "proctex/base/vec.h"
#include "proctex/surface/cells.h"

namespace proctex::surface {

struct NamedValues {
  std::string name;
  const std::vector<float>* values = nullptr;  // one per cell
};

// Writes atomically (a failure leaves no file). `edge_weights` (CSR of the graph; may be empty:
// weight 0) are written for each pair i < j. `rgb` (3 bytes per cell, or empty) adds 8-bit
// red green blue vertex colours, as MeshLab and Blender show them.
void write_cells_ply(const std::filesystem::path& path, const CellGraph& graph,
                     const std::vector<NamedValues>& fields, const std::vector<float>& edge_weights,
                     const std::vector<std::uint8_t>& rgb = {});

// The vertices of a PLY file: positions, normals (empty when it has none) and every other
// numeric vertex property by name.
struct PlyVertices {
  std::vector<Vec3f> positions, normals;
  std::vector<std::string> names;
  std::vector<std::vector<float>> values;
  // Per property: 255 for uchar, 65535 for ushort (the value that means 1, as in 8-bit
  // colours), else 1.
  std::vector<float> full_scale;
  // The cell spacing: sqrt of the mean `area` when the file has one, else from the mean
  // distance of `edge` pairs, else from the bounding box and the count.
  float spacing = 0.0f;
  int find(const std::string& name) const;
};

// UserError naming the file (and the header line) for a file that is missing, not a PLY, or
// malformed: no x y z, a property list in the vertices, fewer bytes or numbers than it declares.
PlyVertices read_ply_vertices(const std::filesystem::path& path);

}  // namespace proctex::surface
