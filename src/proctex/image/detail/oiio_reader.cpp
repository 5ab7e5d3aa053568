#include "proctex/image/detail/oiio_reader.h"

#include <dlfcn.h>

#include <mutex>
#include <string>
#include <system_error>
#include <vector>

#include "proctex/base/companion_files.h"
#include "proctex/base/error.h"

#ifndef PROCTEX_OIIO_MODULE
#error "PROCTEX_OIIO_MODULE must name the built module"
#endif

namespace proctex::image::detail {
namespace fs = std::filesystem;

inline constexpr const char* kModuleName = "libproctex_image_oiio.so";

namespace {

struct Module {
  OiioReadFunction read = nullptr;
  std::string problem;  // why it could not be loaded
};

const Module& module() {
  static const Module loaded = [] {
    Module m;
    const std::vector<fs::path> candidates = companion_candidates(kModuleName, PROCTEX_OIIO_MODULE);
    std::error_code ec;
    for (const fs::path& candidate : candidates) {
      if (!fs::exists(candidate, ec)) continue;
      // Never unloaded: OpenImageIO keeps global state for the life of the process.
      void* handle = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!handle) {
        const char* why = dlerror();
        m.problem = why ? why : ("cannot load " + candidate.string());
        continue;
      }
      m.read = reinterpret_cast<OiioReadFunction>(dlsym(handle, kOiioReadSymbol));
      if (m.read) return m;
      m.problem = candidate.string() + " has no " + kOiioReadSymbol;
    }
    if (m.problem.empty()) m.problem = missing_companion_message("cannot load it", kModuleName, PROCTEX_OIIO_MODULE);
    return m;
  }();
  return loaded;
}

}  // namespace

Image read_with_oiio(const fs::path& path) {
  const Module& m = module();
  if (!m.read)
    throw UserError(path.string() + ": cannot read image: OpenImageIO is not available: " +
                    m.problem);
  Image image;
  char error[512] = "";
  if (!m.read(path.c_str(), &image, error, sizeof error))
    throw UserError(path.string() + ": cannot read image: " + error);
  return image;
}

}  // namespace proctex::image::detail

namespace proctex::image {

std::optional<std::filesystem::path> oiio_module_path() {
  return find_companion(detail::kModuleName, PROCTEX_OIIO_MODULE);
}

}  // namespace proctex::image
