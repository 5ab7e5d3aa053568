#include "cli/serve/probe_requests.h"

#include <stdexcept>

#include "cli/glsl_json.h"
#include "cli/serve/cpu_jobs.h"
#include "proctex/base/error.h"
#include "proctex/texture/bake.h"
#include "proctex/texture/conventions.h"
#include "proctex/texture/parameters.h"
#include "proctex/texture/probe.h"

namespace proctex::cli::serve {

namespace {

constexpr std::uint64_t kPreviewIterations = 100'000;  // as the preview's GPU budget

int integer(const nlohmann::json& request, const char* key, int lo, int hi) {
  if (!request.contains(key) || !request[key].is_number_integer() || request[key].get<std::int64_t>() < lo ||
      request[key].get<std::int64_t>() > hi)
    throw std::invalid_argument(std::string("'") + key + "' must be an integer from " + std::to_string(lo) + " to " +
                                std::to_string(hi));
  return request[key].get<int>();
}

texture::ProbeRequest parse(const std::string& show) {
  try {
    return texture::parse_probe(show);
  } catch (const UserError& e) {
    throw std::invalid_argument(e.what());
  }
}

}  // namespace

nlohmann::json compile_shown(const std::string& source, const std::string& show) {
  const texture::ProbeRequest request = parse(show);
  glsl::EmitOptions options;
  options.max_iterations = kPreviewIterations;
  const texture::CompileResult original = texture::Texture::compile(source, "texture.ptl");
  if (!original.texture) return compile_to_json(source, "texture.ptl", options);
  std::string colour = "gl_FragColor";
  int components = 4;
  for (const ir::Output& o : original.texture->program().outputs)
    if (o.role == ir::OutputRole::Color) {
      colour = o.name;
      components = static_cast<int>(o.regs.size());
    }
  std::string shown;
  try {
    shown = texture::probe_colour_source(source, request, colour, components);
  } catch (const UserError& e) {
    throw std::invalid_argument(e.what());
  }
  nlohmann::json out = compile_to_json(shown, "texture.ptl", options);
  out["show"] = show;
  return out;
}

nlohmann::json value_at(const nlohmann::json& request, const std::filesystem::path& root) {
  if (!request.is_object() || !request.contains("source") || !request["source"].is_string() || !request.contains("show") ||
      !request["show"].is_string())
    throw std::invalid_argument("the request needs the texture's \"source\" and the \"show\" expression");
  const int width = integer(request, "width", 1, 8192), height = integer(request, "height", 1, 8192);
  const int x = integer(request, "x", 0, width - 1), y = integer(request, "y", 0, height - 1);
  const texture::ProbeRequest probe = parse(request["show"].get<std::string>());
  const texture::CompileResult compiled =
      texture::Texture::compile(texture::probe_source(request["source"].get<std::string>(), probe), "texture.ptl");
  if (!compiled.texture) throw UserError(compiled.formatted());
  vm::ParameterValues parameters(compiled.texture->executable());
  texture::FrameInputs frame;
  frame.width = width;
  frame.height = height;
  texture::bind_conventions(parameters, frame);
  texture::apply_settings(parameters, uniform_settings(request));
  texture::apply_settings(parameters, texture_settings(request, root));
  // The one pixel of the plane, as the width x height bake has it (P = uv over the unit square).
  texture::BakeOptions options;
  options.width = options.height = 1;
  options.region = {static_cast<float>(x) / static_cast<float>(width), static_cast<float>(y) / static_cast<float>(height),
                    static_cast<float>(x + 1) / static_cast<float>(width), static_cast<float>(y + 1) / static_cast<float>(height)};
  options.threads = 1;
  options.max_iterations = kPreviewIterations;
  const std::vector<std::string> names(texture::kProbeOutputs.begin(), texture::kProbeOutputs.end());
  const image::Image pixel = texture::bake_outputs(*compiled.texture, parameters, options, names);
  const int components = static_cast<int>(pixel.pixels[4] + 0.5f);
  nlohmann::json out = {{"components", components}, {"value", nlohmann::json::array()}};
  for (int c = 0; c < components; ++c) out["value"].push_back(pixel.pixels[static_cast<std::size_t>(c)]);
  return out;
}

}  // namespace proctex::cli::serve
