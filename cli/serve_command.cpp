// proctex serve [--port 8765] [--root DIR] [--host ADDR] [--allow-write]: the live editor
// (cli/serve/editor_server.h) on http://127.0.0.1:PORT/.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <system_error>

#include "cli/commands.h"
#include "cli/serve/editor_server.h"

#ifndef PROCTEX_WEB_DIR
#define PROCTEX_WEB_DIR ""
#endif

namespace proctex::cli {

std::filesystem::path web_directory() {
  if (const char* dir = std::getenv("PROCTEX_WEB_DIR"); dir && *dir) return dir;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed = self.parent_path().parent_path() / "share/proctex/web";
    if (std::filesystem::exists(installed / "index.html", ec)) return installed;
  }
  return PROCTEX_WEB_DIR;
}

void add_serve_command(CLI::App& app) {
  auto options = std::make_shared<serve::ServeOptions>();
  options->web_dir = web_directory();
  CLI::App* cmd = app.add_subcommand("serve", "the live texture editor in a browser");
  cmd->add_option("--port", options->port, "TCP port (0: any free one, printed)")->capture_default_str();
  cmd->add_option("--root", options->root, "the directory of textures to open and save")->capture_default_str();
  cmd->add_option("--host", options->host, "the address to listen on; only loopback by default")->capture_default_str();
  cmd->add_flag("--allow-write", options->allow_write, "let the page save .ptl files under --root");
  cmd->callback([options] {
    serve::serve(*options, [&](int port) {
      std::printf("proctex serve: http://%s:%d/ (textures in %s)\n",
                  options->host == "127.0.0.1" ? "127.0.0.1" : options->host.c_str(), port,
                  options->root.string().c_str());
      std::fflush(stdout);
    });
  });
}

}  // namespace proctex::cli
