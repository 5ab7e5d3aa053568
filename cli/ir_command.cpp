// proctex ir TEX.ptl: the IR the compiler makes of a texture, as text (ir/printer.h).
// --passes prints it after every compiler step; --no-optimize before optimisation.
#include <cstdio>
#include <string>

#include "cli/commands.h"
#include "cli/texture_loading.h"
#include "proctex/ir/printer.h"

namespace proctex::cli {

namespace {

struct IrArgs {
  std::string path;
  bool passes = false;
  bool no_optimize = false;
};

}  // namespace

void add_ir_command(CLI::App& app) {
  auto args = std::make_shared<IrArgs>();
  CLI::App* cmd = app.add_subcommand("ir", "print the IR of a texture");
  cmd->add_option("TEXTURE", args->path, "PTL program (.ptl) or IR (.ir)")->required();
  cmd->add_flag("--passes", args->passes, "print the IR after each compiler step");
  cmd->add_flag("--no-optimize", args->no_optimize, "skip constant folding and dead-code removal");
  cmd->callback([args] {
    texture::CompileOptions options;
    options.optimize = !args->no_optimize;
    if (args->passes)
      options.dump = [](const std::string& step, const ir::Program& program) {
        std::printf("; ---- after %s\n%s", step.c_str(), ir::print(program).c_str());
      };
    const auto texture = load_texture(args->path, options);
    if (!args->passes) std::fputs(ir::print(texture->program()).c_str(), stdout);
  });
}

}  // namespace proctex::cli
