// `proctex --version`: the version, and where this program found the files it loads or starts
// at run time, so that a moved or partly copied installation says what it is missing.
#include <string>

#include "cli/commands.h"
#include "proctex/base/error.h"
#include "proctex/image/image_io.h"
#include "proctex/mesh/mesh_io.h"

#ifndef PROCTEX_VERSION
#error "PROCTEX_VERSION must be the project's version"
#endif

namespace proctex::cli {

std::string version_text() {
  std::string text = "proctex " PROCTEX_VERSION;
  try {
    text += "\nmesh import helper: " + mesh::import_helper_path().string();
  } catch (const UserError&) {
    text += "\nmesh import helper: not found (meshes other than OFF cannot be read)";
  }
  const auto oiio = image::oiio_module_path();
  text += "\nOpenImageIO module: " + (oiio ? oiio->string() : "not found (JPEG and TIFF cannot be read)");
  std::error_code ec;
  const std::filesystem::path web = web_directory();
  text += "\neditor page: " + (std::filesystem::exists(web / "index.html", ec) ? web.string() : "not found");
  return text;
}

}  // namespace proctex::cli
