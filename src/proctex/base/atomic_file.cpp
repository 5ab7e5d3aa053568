#include "proctex/base/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <string>
#include <system_error>

#include "proctex/base/error.h"

namespace proctex {
namespace fs = std::filesystem;

namespace {

fs::path temporary_beside(const fs::path& path) {
  static std::atomic<unsigned> counter{0};
  // Built by appending: GCC 12 warns falsely (-Wrestrict) about "." + std::string.
  std::string name(".");
  name.append(path.stem().string());
  name.append(".tmp");
  name.append(std::to_string(::getpid()));
  name.push_back('_');
  name.append(std::to_string(counter++));
  name.append(path.extension().string());
  return path.parent_path() / name;
}

}  // namespace

void write_file_atomically(const fs::path& path,
                           const std::function<void(const fs::path&)>& write) {
  const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw UserError(path.string() + ": cannot write: directory '" + dir.string() +
                    "' does not exist");
  }
  if (fs::is_directory(path, ec)) {
    throw UserError(path.string() + ": cannot write: it is a directory");
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw UserError(path.string() + ": cannot write: directory '" + dir.string() +
                    "' is not writable");
  }
  const fs::path temp = temporary_beside(path);
  try {
    write(temp);
  } catch (...) {
    fs::remove(temp, ec);
    throw;
  }
  fs::rename(temp, path, ec);
  if (ec) {
    fs::remove(temp, ec);
    throw UserError(path.string() + ": cannot write: " + ec.message());
  }
}

}  // namespace proctex
