#pragma once
// Paths a request names, confined to the served root: relative, no `..`, and still inside the
// root once every symbolic link on the way is resolved (so a link cannot lead out of it).
#include <filesystem>
#include <optional>
#include <string>

namespace proctex::cli::serve {

// `root` must be canonical (std::filesystem::canonical). Returns the resolved path of `relative`
// under it, or nullopt with `why` set: an empty, absolute or `..` path, a NUL or backslash, or
// one that leads outside the root. The path itself need not exist (a file to save); its
// existing part is resolved.
std::optional<std::filesystem::path> confine(const std::filesystem::path& root, const std::string& relative,
                                             std::string& why);

}  // namespace proctex::cli::serve
