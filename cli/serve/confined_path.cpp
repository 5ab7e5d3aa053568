#include "cli/serve/confined_path.h"

namespace proctex::cli::serve {

namespace fs = std::filesystem;

namespace {

bool inside(const fs::path& root, const fs::path& p) {
  auto r = root.begin(), q = p.begin();
  for (; r != root.end(); ++r, ++q)
    if (q == p.end() || *r != *q) return false;
  return true;
}

}  // namespace

std::optional<fs::path> confine(const fs::path& root, const std::string& relative, std::string& why) {
  if (relative.empty() || relative.size() > 1024) {
    why = "the path is empty or too long";
    return std::nullopt;
  }
  if (relative.find('\0') != std::string::npos || relative.find('\\') != std::string::npos) {
    why = "the path has a NUL or a backslash";
    return std::nullopt;
  }
  const fs::path p(relative);
  if (p.is_absolute() || p.has_root_name() || p.has_root_directory()) {
    why = "the path must be relative to the served directory";
    return std::nullopt;
  }
  for (const fs::path& part : p) {
    if (part == "..") {
      why = "the path may not contain '..'";
      return std::nullopt;
    }
  }
  std::error_code ec;
  const fs::path resolved = fs::weakly_canonical(root / p, ec);
  if (ec || !inside(root, resolved)) {
    why = "the path leads outside the served directory";
    return std::nullopt;
  }
  return resolved;
}

}  // namespace proctex::cli::serve
