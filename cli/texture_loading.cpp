#include "cli/texture_loading.h"

#include <cstdio>

namespace proctex::cli {

std::shared_ptr<const texture::Texture> load_texture(const std::string& path,
                                                     const texture::CompileOptions& options) {
  texture::CompileResult result = texture::Texture::load(path, options);
  if (!result.texture) throw DiagnosticsError(result.formatted());
  if (!result.diagnostics.empty()) std::fputs(result.formatted().c_str(), stderr);
  return result.texture;
}

}  // namespace proctex::cli
