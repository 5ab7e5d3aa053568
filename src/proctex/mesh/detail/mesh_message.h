#pragma once
// What the mesh reader's child process sends back (base/child_process.h): the merged mesh as
// flat arrays, or the one-line error it met. The receiving side checks every count and index,
// so that nothing a child sends can take the parent out of bounds.
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "proctex/mesh/detail/merged_mesh.h"

namespace proctex::mesh::detail {

// Writes the message to fd; false when the pipe is gone.
bool send_mesh(int fd, const MergedMesh& merged);
bool send_error(int fd, const std::string& message);

// The mesh or the error message; nullopt when the bytes are not one whole, consistent message
// (the child died while writing).
std::optional<std::variant<MergedMesh, std::string>> receive(std::string_view bytes);

}  // namespace proctex::mesh::detail
