#pragma once
// The HTTP server of `proctex serve`: the editor page (web/) and its JSON API.
//   GET  /api/textures           the .ptl files under the root: [{"path"}]
//   GET  /api/texture?path=P     one of them, as text/plain
//   POST /api/compile            PTL source (text/plain, or JSON {"source"}) -> cli/glsl_json.h
//   POST /api/render, /api/bake  JSON (serve/cpu_jobs.h) -> image/png
//   POST /api/save               JSON {"path", "source"}, only with --allow-write
// Security: every request's Host must name this server (127.0.0.1, localhost or [::1] with its
// port, or the --host given), so a DNS-rebinding page cannot reach it; a request with an Origin
// must come from the server's own origin; bodies are capped; paths are confined to the root;
// CPU jobs run in child processes under limits, at most two at a time. Errors are JSON
// {"error": "..."} with a 4xx status; no request can crash or hang the server.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

namespace proctex::cli::serve {

struct ServeOptions {
  std::string host = "127.0.0.1";
  int port = 8765;  // 0: any free port
  std::filesystem::path root = ".";
  std::filesystem::path web_dir;  // the built editor page
  bool allow_write = false;
  std::size_t max_body = 1 << 20;
  int threads = 16;  // connections served at once
};

// Serves until SIGINT or SIGTERM. `on_ready` receives the bound port once it listens.
void serve(const ServeOptions& options, const std::function<void(int port)>& on_ready);

}  // namespace proctex::cli::serve
