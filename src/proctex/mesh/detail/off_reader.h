#pragma once
// proctex's own reader for Object File Format meshes (OFF, and the COFF, NOFF, CNOFF and STOFF
// variants with per-vertex colours, normals and texture coordinates), read instead of Assimp's:
// that one aborts on a file shorter than its header promises and clamps indices past the vertex
// count without a word. Every count and index is checked, and errors name the line.
#include <string>
#include <string_view>

#include "proctex/mesh/detail/merged_mesh.h"

namespace proctex::mesh::detail {

// True when the text starts (after blank lines and comments) with an OFF keyword.
bool looks_like_off(std::string_view text);

// Parses `text`; polygons become triangle fans, points and lines are ignored and vertices no
// triangle uses are dropped. Colours may be 0..1 floats or 0..255 integers. Throws UserError
// "NAME: line L: ..." on anything malformed (a count the file does not hold, an index out of
// range, a non-finite value, a binary or non-3D variant).
MergedMesh read_off(std::string_view text, const std::string& name);

}  // namespace proctex::mesh::detail
