#pragma once
// A strict check of a PLY file's header before Assimp reads it: Assimp's PLY reader spins (for
// minutes, growing memory) on some malformed headers, which the mesh fuzzer found. The header
// must be what the PLY format defines, line by line, and its element counts must fit the file.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace proctex::mesh::detail {

// True when `start` (the file's first bytes) begins like a PLY file ("ply" on the first line).
bool looks_like_ply(std::string_view start);

// UserError "NAME: line L: ..." when the header is malformed: a line that is not
// format/element/property/comment/obj_info/end_header, an unknown format, version or type, a
// property before any element, no end_header within `start` (the file's first bytes, up to
// kPlyHeaderLimit), or element counts that need more bytes than the file's `file_size` has.
void check_ply_header(std::string_view start, std::uint64_t file_size, const std::string& name);

// The most bytes a header may take (far more than any real one, with all its comments).
inline constexpr std::size_t kPlyHeaderLimit = std::size_t{1} << 20;

}  // namespace proctex::mesh::detail
