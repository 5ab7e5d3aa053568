#include "proctex/base/companion_files.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <system_error>

#ifndef PROCTEX_COMPANION_INSTALL_DIR
#error "PROCTEX_COMPANION_INSTALL_DIR must name the companion directory relative to bin/"
#endif

namespace proctex {
namespace fs = std::filesystem;

namespace {

// The file holding this function: dladdr names the shared object it was loaded from, or the
// program when the static library is linked into it.
fs::path this_binary() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&this_binary), &info) == 0 || info.dli_fname == nullptr) return {};
  std::error_code ec;
  fs::path path = fs::canonical(info.dli_fname, ec);
  return ec ? fs::path{} : path;
}

fs::path running_program() {
  std::error_code ec;
  fs::path path = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path{} : path;
}

void add_unique(std::vector<fs::path>& list, fs::path path) {
  path = path.lexically_normal();
  if (std::find(list.begin(), list.end(), path) == list.end()) list.push_back(std::move(path));
}

}  // namespace

std::string_view companion_install_dir() { return PROCTEX_COMPANION_INSTALL_DIR; }

std::vector<fs::path> companion_candidates(std::string_view name, const fs::path& built) {
  std::vector<fs::path> list;
  if (const char* dir = std::getenv("PROCTEX_COMPANION_DIR"); dir && *dir) add_unique(list, fs::path(dir) / name);
  for (const fs::path& binary : {this_binary(), running_program()}) {
    if (binary.empty()) continue;
    const fs::path dir = binary.parent_path();
    add_unique(list, dir / name);
    add_unique(list, dir / companion_install_dir() / name);
  }
  if (!built.empty()) add_unique(list, built);
  return list;
}

std::optional<fs::path> find_companion(std::string_view name, const fs::path& built) {
  for (const fs::path& candidate : companion_candidates(name, built)) {
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) return candidate;
  }
  return std::nullopt;
}

std::string missing_companion_message(std::string_view what, std::string_view name, const fs::path& built) {
  std::string message = std::string(what) + ": " + std::string(name) +
                        " was not found (set PROCTEX_COMPANION_DIR to its directory); looked in:";
  for (const fs::path& candidate : companion_candidates(name, built)) message += "\n  " + candidate.string();
  return message;
}

}  // namespace proctex
