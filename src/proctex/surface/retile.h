#pragma once
// Turk's re-tiled surface (Turk 1991, after "Mesh Construction"): a triangle mesh whose
// vertices are the cells. Three cells form a triangle where each is a Voronoi neighbour of the
// other two and they follow each other around the first cell, which is the Delaunay
// triangulation dual to the cells; triangles are wound counter-clockwise about the surface's
// normal.
#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "proctex/surface/cells.h"

namespace proctex::surface {

std::vector<std::array<std::uint32_t, 3>> retile_triangles(const CellGraph& graph);

// A binary little-endian PLY of a triangle mesh with vertex normals and 8-bit RGB vertex
// colours (colors: 3 per vertex, or empty), written atomically.
void write_mesh_ply(const std::filesystem::path& path, const std::vector<Vec3f>& positions,
                    const std::vector<Vec3f>& normals, const std::vector<std::uint8_t>& colors,
                    const std::vector<std::array<std::uint32_t, 3>>& triangles);

}  // namespace proctex::surface
