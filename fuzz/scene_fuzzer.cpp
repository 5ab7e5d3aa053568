// libFuzzer target for the scene file reader (`proctex render SCENE.toml`): any text must parse
// to a scene or give a UserError naming the scene file. The scene's directory is the examples'
// scenes folder, so that the file names the seed scenes use resolve. Run with scripts/fuzz scene.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "proctex/base/error.h"
#include "proctex/render/scene_file.h"

#ifndef PROCTEX_EXAMPLES_DIR
#error "PROCTEX_EXAMPLES_DIR must name the examples directory"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  static const std::string path = std::string(PROCTEX_EXAMPLES_DIR) + "/scenes/fuzz.toml";
  try {
    (void)proctex::render::parse_scene(text, path);
  } catch (const proctex::UserError& e) {
    if (std::string_view(e.what()).find("fuzz.toml") == std::string_view::npos) __builtin_trap();
  }
  return 0;
}
