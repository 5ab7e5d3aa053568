#pragma once
// Reading triangle meshes from files: OFF by proctex's own reader (detail/off_reader.h), OBJ, PLY,
// STL and glTF (.gltf, .glb) through Assimp, which runs in a child process so that a file it
// cannot read safely (it asserts, crashes or loops on some) gives an error instead of taking
// proctex down; other formats Assimp knows are read too, untested.
#include <filesystem>
#include <string_view>

#include "proctex/mesh/mesh.h"

namespace proctex::mesh {

// Every mesh of the file, placed by its node's transform (the node tree is walked, so a mesh used
// by two nodes appears twice), merged into one triangle mesh. Polygons are triangulated, identical
// vertices are joined and vertices no triangle uses are dropped. Points and lines are ignored.
//
// uv is texture coordinate channel 0, in Assimp's convention (v up, as in OBJ: glTF's v is
// flipped to 1 - v), when any mesh has one; parts without get (0, 0). Vertex colours are colour
// set 0 (RGBA, 0..1), when any mesh has one; parts without are white. Normals are the file's when
// it has them; where it has none, or a zero or non-finite one (STL's "facet normal 0 0 0"), the
// vertex gets smooth_normals' area-weighted normal. A mirroring transform reverses the winding of
// the triangles so that it stays counter-clockwise seen from the side the normals point to.
//
// Throws UserError, its message starting with the path, when the file is missing or empty, Assimp
// cannot read it (Assimp's message is included, or how it failed: "Assimp failed on it: it
// aborted ..."), it has no triangles, a vertex position or uv is not finite, or a face refers to
// a vertex that does not exist (OFF errors name the line). Assimp prints nothing.
TriangleMesh load_mesh(const std::filesystem::path& path);

// The same for a file's bytes in memory, its format told by `name`'s extension (the fuzzer's
// way in; a glTF's external buffers cannot be found this way).
TriangleMesh load_mesh_from_memory(std::string_view bytes, const std::filesystem::path& name);

// The Assimp helper program load_mesh starts (proctex-mesh-import): $PROCTEX_MESH_IMPORT, else
// the first companion place that holds it (base/companion_files.h). UserError listing the places
// looked in when there is none.
std::filesystem::path import_helper_path();

}  // namespace proctex::mesh
