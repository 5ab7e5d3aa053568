#pragma once
// The part of mesh reading that Assimp does: import, check what the importer built, triangulate
// and merge every node's meshes. It runs in its own process (import_helper_main.cpp), because
// Assimp can abort, crash or loop on a hostile file; mesh_io.cpp starts that process.
#include <filesystem>
#include <string>
#include <string_view>

#include "proctex/mesh/detail/merged_mesh.h"

namespace proctex::mesh::detail {

// Reads the file at `path`, or, when memory.data() is not null, those bytes with the format
// named by the path's extension. UserError "PATH: ..." for anything wrong.
MergedMesh import_with_assimp(const std::filesystem::path& path, std::string_view memory);

// Assimp's messages sometimes span lines; the CLI prints a UserError as one line.
std::string one_line(std::string text);

}  // namespace proctex::mesh::detail
