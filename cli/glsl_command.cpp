// proctex glsl TEX.ptl [--target webgl2|glsl330|shadertoy] [-o tex.frag] [--set NAME=VALUE]...:
// the texture as a self-contained GLSL fragment shader (glsl/emitter.h). What cannot run on a
// GPU is reported as a compile error at its line and column, exit status 1.
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/glsl_json.h"
#include "cli/texture_loading.h"
#include "proctex/base/atomic_file.h"
#include "proctex/glsl/emitter.h"
#include "proctex/texture/parameters.h"

namespace proctex::cli {

namespace {

struct GlslArgs {
  std::string path;
  std::string target = "webgl2";
  std::string output;
  std::vector<std::string> settings;
  std::uint64_t max_iterations = 1'000'000;
  bool json = false;
};

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write_output(const GlslArgs& a, const std::string& text) {
  if (a.output.empty() || a.output == "-") {
    std::fputs(text.c_str(), stdout);
    return;
  }
  write_file_atomically(a.output, [&](const std::filesystem::path& temp) {
    std::ofstream out(temp, std::ios::binary);
    out << text;
    if (!out.flush()) throw UserError(a.output + ": cannot write the shader");
  });
}

// The JSON of the live editor's /api/compile; exit status 1 when there is no shader.
void run_json(const GlslArgs& a, glsl::Target target) {
  std::ifstream in(a.path, std::ios::binary);
  if (!in) throw UserError(a.path + ": cannot read the texture");
  glsl::EmitOptions options;
  options.target = target;
  options.max_iterations = a.max_iterations;
  const nlohmann::json out = compile_to_json(read_text(a.path), a.path, options);
  write_output(a, out.dump(1) + "\n");
  if (!out["glsl"].is_null()) return;
  std::string messages;
  for (const auto& d : out["diagnostics"])
    if (d["severity"] == "error")
      messages += a.path + ":" + std::to_string(d["line"].get<int>()) + ":" +
                  std::to_string(d["column"].get<int>()) + ": error: " + d["message"].get<std::string>() + "\n";
  throw DiagnosticsError(messages);
}

void run(const GlslArgs& a) {
  const std::optional<glsl::Target> target = glsl::parse_target(a.target);
  if (!target)
    throw SettingError("target", a.target, ": must be webgl2, glsl330 or shadertoy");
  if (a.json) return run_json(a, *target);
  const auto texture = load_texture(a.path);
  vm::ParameterValues parameters(texture->executable());
  texture::apply_settings(parameters, a.settings);
  glsl::EmitOptions options;
  options.target = *target;
  options.max_iterations = a.max_iterations;
  options.parameter_values = parameters.all_bits();
  glsl::Shader shader;
  try {
    shader = glsl::emit(texture->program(), options);
  } catch (const glsl::GlslError& e) {
    const Diagnostic d{Severity::Error, e.loc(), e.what()};
    throw DiagnosticsError(format_diagnostic(d, a.path, read_text(a.path)));
  }
  write_output(a, shader.source);
}

}  // namespace

void add_glsl_command(CLI::App& app) {
  auto a = std::make_shared<GlslArgs>();
  CLI::App* cmd = app.add_subcommand("glsl", "write a texture as a GLSL fragment shader");
  cmd->add_option("TEXTURE", a->path, "PTL program (.ptl) or IR (.ir)")->required();
  cmd->add_option("--target", a->target,
                  "webgl2 (GLSL ES 3.00, default), glsl330 (desktop GLSL 3.30) or shadertoy "
                  "(mainImage, uniforms as constants)");
  cmd->add_option("-o,--output", a->output, "the shader file (default: standard output)");
  cmd->add_option("--set", a->settings,
                  "NAME=VALUE: a uniform's value (the constant of shadertoy, the initialiser of glsl330)");
  cmd->add_option("--max-iterations", a->max_iterations,
                  "a loop's iteration budget; past it the pixel shows magenta");
  cmd->add_flag("--json", a->json,
                "write the live editor's JSON instead: the shader, diagnostics with positions, "
                "the uniforms with their defaults and slider ranges");
  cmd->callback([a] { run(*a); });
}

}  // namespace proctex::cli
