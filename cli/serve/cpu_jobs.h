#pragma once
// The editor's CPU ground truth: `proctex render` and `proctex bake` of the texture being
// edited, each run as a child process of this executable under a CPU-time and memory limit, so
// that a hostile or runaway program costs one child, never the server.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace proctex::cli::serve {

struct JobLimits {
  int max_side = 2048;      // pixels per side
  int max_spp = 8;
  int cpu_seconds = 60;     // per job, all its threads together
  std::uint64_t address_space = 8ull << 30;
};

struct JobResult {
  bool ok = false;
  std::string png;    // the image, when ok
  int status = 200;   // an HTTP status: 400 a bad request, 422 the texture failed
  std::string error;  // why, when not ok
};

// `request`: {"source", "uniforms": {NAME: number | bool | [numbers]}, "width", "height",
// "spp", "time", "textures": {SAMPLER: {"path": image under `root`, "wrap": "repeat" | "clamp" |
// "mirror"}}, and for render "object": "sphere" | "plane" | "torus"}. `work_dir` holds the
// job's temporary files, removed when it ends. `root` is canonical.
// The request's "uniforms" as NAME=VALUES settings, and its "textures" as NAME=IMAGE:WRAP ones
// (each image confined to `root`). BadRequest-style errors are std::invalid_argument.
std::vector<std::string> uniform_settings(const nlohmann::json& request);
std::vector<std::string> texture_settings(const nlohmann::json& request, const std::filesystem::path& root);

JobResult run_cpu_job(const std::string& command, const nlohmann::json& request,
                      const std::filesystem::path& executable, const std::filesystem::path& work_dir,
                      const std::filesystem::path& root, const JobLimits& limits);

}  // namespace proctex::cli::serve
