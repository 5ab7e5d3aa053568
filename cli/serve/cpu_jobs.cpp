#include "cli/serve/cpu_jobs.h"

#include <atomic>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/serve/confined_path.h"
#include "proctex/base/child_process.h"

namespace proctex::cli::serve {

namespace fs = std::filesystem;

namespace {

struct BadRequest : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

int integer_field(const nlohmann::json& request, const char* key, int fallback, int lo, int hi) {
  if (!request.contains(key)) return fallback;
  const nlohmann::json& v = request[key];
  if (!v.is_number_integer() || v.get<std::int64_t>() < lo || v.get<std::int64_t>() > hi)
    throw BadRequest(std::string("'") + key + "' must be an integer from " + std::to_string(lo) +
                     " to " + std::to_string(hi));
  return v.get<int>();
}

bool identifier(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    const bool letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    if (!letter && !(i > 0 && c >= '0' && c <= '9')) return false;
  }
  return true;
}

std::string number_text(const nlohmann::json& v) {
  if (v.is_boolean()) return v.get<bool>() ? "1" : "0";
  if (!v.is_number() || !std::isfinite(v.get<double>())) throw BadRequest("uniform values must be finite numbers");
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.9g", v.get<double>());
  return buffer;
}

// --set NAME=VALUES for each uniform the request gives.
std::vector<std::string> settings(const nlohmann::json& request) {
  std::vector<std::string> out;
  if (!request.contains("uniforms")) return out;
  const nlohmann::json& uniforms = request["uniforms"];
  if (!uniforms.is_object() || uniforms.size() > 256) throw BadRequest("'uniforms' must be an object of at most 256 values");
  for (const auto& [name, value] : uniforms.items()) {
    if (!identifier(name)) throw BadRequest("'" + name.substr(0, 64) + "' is not a uniform name");
    std::string text;
    if (value.is_array()) {
      if (value.empty() || value.size() > 16) throw BadRequest("uniform '" + name + "': 1 to 16 numbers");
      for (std::size_t i = 0; i < value.size(); ++i) text += (i ? "," : "") + number_text(value[i]);
    } else {
      text = number_text(value);
    }
    out.push_back("--set");
    out.push_back(name + "=" + text);
  }
  return out;
}

// --set SAMPLER=IMAGE:WRAP for each image the request binds, each confined to the root.
std::vector<std::string> image_settings(const nlohmann::json& request, const fs::path& root) {
  std::vector<std::string> out;
  if (!request.contains("textures")) return out;
  const nlohmann::json& textures = request["textures"];
  if (!textures.is_object() || textures.size() > 16) throw BadRequest("'textures' must be an object of at most 16 images");
  for (const auto& [name, binding] : textures.items()) {
    if (!identifier(name)) throw BadRequest("'" + name.substr(0, 64) + "' is not a sampler name");
    if (!binding.is_object() || !binding.contains("path") || !binding["path"].is_string())
      throw BadRequest("sampler '" + name + "': expected {\"path\": IMAGE, \"wrap\": ...}");
    const std::string wrap = binding.value("wrap", std::string("repeat"));
    if (wrap != "repeat" && wrap != "clamp" && wrap != "mirror")
      throw BadRequest("sampler '" + name + "': 'wrap' must be repeat, clamp or mirror");
    std::string why;
    const std::string relative = binding["path"];
    const auto path = confine(root, relative, why);
    if (!path) throw BadRequest("sampler '" + name + "': " + relative.substr(0, 200) + ": " + why);
    out.push_back("--set");
    out.push_back(name + "=" + path->string() + ":" + wrap);  // the wrap last: a path may hold ':'
  }
  return out;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

std::vector<std::string> uniform_settings(const nlohmann::json& request) {
  std::vector<std::string> out;
  const std::vector<std::string> pairs = settings(request);
  for (std::size_t i = 1; i < pairs.size(); i += 2) out.push_back(pairs[i]);
  return out;
}

std::vector<std::string> texture_settings(const nlohmann::json& request, const fs::path& root) {
  std::vector<std::string> out;
  const std::vector<std::string> pairs = image_settings(request, root);
  for (std::size_t i = 1; i < pairs.size(); i += 2) out.push_back(pairs[i]);
  return out;
}

JobResult run_cpu_job(const std::string& command, const nlohmann::json& request, const fs::path& executable,
                      const fs::path& work_dir, const fs::path& root, const JobLimits& limits) {
  JobResult result;
  static std::atomic<std::uint64_t> counter{0};
  const fs::path dir = work_dir / ("job" + std::to_string(counter++));
  try {
    if (!request.is_object() || !request.contains("source") || !request["source"].is_string())
      throw BadRequest("the request needs a JSON object with the texture's \"source\"");
    const int width = integer_field(request, "width", 256, 1, limits.max_side);
    const int height = integer_field(request, "height", 256, 1, limits.max_side);
    const int spp = integer_field(request, "spp", command == "render" ? 2 : 1, 1, limits.max_spp);
    std::string time = "0";
    if (request.contains("time")) time = number_text(request["time"]);
    std::vector<std::string> argv = {executable.string(), command};
    fs::create_directories(dir);
    const fs::path texture = dir / "texture.ptl", image = dir / "out.png";
    {
      std::ofstream out(texture, std::ios::binary);
      out << request["source"].get<std::string>();
    }
    argv.push_back(texture.string());
    if (command == "render") {
      const std::string object = request.value("object", std::string("sphere"));
      if (object != "sphere" && object != "plane" && object != "torus")
        throw BadRequest("'object' must be sphere, plane or torus");
      argv.insert(argv.end(), {"--object", object});
    }
    argv.insert(argv.end(), {"--size", std::to_string(width) + "x" + std::to_string(height), "--spp",
                             std::to_string(spp), "--time", time, "--threads", "2", "-o", image.string()});
    for (std::string& s : settings(request)) argv.push_back(std::move(s));
    for (std::string& s : image_settings(request, root)) argv.push_back(std::move(s));
    const ChildOutcome outcome = run_program(argv, {}, limits.cpu_seconds, limits.address_space);
    if (outcome.exited && outcome.exit_status == 0) {
      result.ok = true;
      result.png = read_file(image);
    } else {
      result.status = 422;
      result.error = outcome.exited ? outcome.error_tail : describe_failure(outcome);
      // The child names its temporary copy; the user knows it as the texture.
      for (std::size_t at; (at = result.error.find(texture.string())) != std::string::npos;)
        result.error.replace(at, texture.string().size(), "texture");
      // Images are known by their place under the root.
      const std::string prefix = root.string() + "/";
      for (std::size_t at; (at = result.error.find(prefix)) != std::string::npos;) result.error.erase(at, prefix.size());
      if (result.error.rfind("proctex: error: ", 0) == 0) result.error.erase(0, 16);
      while (!result.error.empty() && result.error.back() == '\n') result.error.pop_back();
    }
  } catch (const BadRequest& e) {
    result.status = 400;
    result.error = e.what();
  } catch (const nlohmann::json::exception& e) {
    result.status = 400;
    result.error = std::string("bad request: ") + e.what();
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  return result;
}

}  // namespace proctex::cli::serve
