// proctex check TEX.ptl: diagnostics only. Exit 0 when the program compiles (warnings are
// printed), 1 with every error otherwise.
#include <cstdio>
#include <string>

#include "cli/commands.h"
#include "cli/texture_loading.h"

namespace proctex::cli {

void add_check_command(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("check", "report a texture's errors and warnings");
  cmd->add_option("TEXTURE", *path, "PTL program (.ptl) or IR (.ir)")->required();
  cmd->callback([path] {
    load_texture(*path);
    std::printf("%s: ok\n", path->c_str());
  });
}

}  // namespace proctex::cli
