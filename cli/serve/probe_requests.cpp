#include "cli/serve/probe_requests.h"

#include <array>
#include <cmath>
#include <stdexcept>

#include "cli/glsl_json.h"
#include "cli/serve/cpu_jobs.h"
#include "proctex/base/error.h"
#include "proctex/texture/bake.h"
#include "proctex/texture/conventions.h"
#include "proctex/texture/parameters.h"
#include "proctex/texture/points.h"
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

// A request's "point": {"P": [x, y, z], "N": [x, y, z], "uv": [u, v]}, the surface point under
// the cursor on the preview's sphere or torus (web/src/shapes.js), in object space.
struct SurfacePoint {
  std::array<float, 3> p{}, n{};
  std::array<float, 2> uv{};
};

template <std::size_t N>
std::array<float, N> numbers(const nlohmann::json& point, const char* key) {
  const std::string why = std::string("'point.") + key + "' must be " + std::to_string(N) + " finite numbers";
  if (!point.contains(key) || !point[key].is_array() || point[key].size() != N) throw std::invalid_argument(why);
  std::array<float, N> out{};
  for (std::size_t i = 0; i < N; ++i) {
    if (!point[key][i].is_number() || !std::isfinite(point[key][i].get<double>())) throw std::invalid_argument(why);
    out[i] = point[key][i].get<float>();
  }
  return out;
}

SurfacePoint surface_point(const nlohmann::json& request) {
  const nlohmann::json& point = request["point"];
  if (!point.is_object()) throw std::invalid_argument("'point' must be an object with P, N and uv");
  return {numbers<3>(point, "P"), numbers<3>(point, "N"), numbers<2>(point, "uv")};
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
  const bool on_solid = request.contains("point");
  const SurfacePoint point = on_solid ? surface_point(request) : SurfacePoint{};
  float time = 0.0f;
  if (request.contains("time")) {
    if (!request["time"].is_number() || !std::isfinite(request["time"].get<double>()))
      throw std::invalid_argument("'time' must be a finite number of seconds");
    time = request["time"].get<float>();
  }
  const texture::ProbeRequest probe = parse(request["show"].get<std::string>());
  const texture::CompileResult compiled =
      texture::Texture::compile(texture::probe_source(request["source"].get<std::string>(), probe), "texture.ptl");
  if (!compiled.texture) throw UserError(compiled.formatted());
  vm::ParameterValues parameters(compiled.texture->executable());
  texture::FrameInputs frame;
  frame.width = width;
  frame.height = height;
  frame.time = time;
  texture::bind_conventions(parameters, frame);
  texture::apply_settings(parameters, uniform_settings(request));
  texture::apply_settings(parameters, texture_settings(request, root));
  const std::vector<std::string> names(texture::kProbeOutputs.begin(), texture::kProbeOutputs.end());
  if (on_solid) {  // the point under the cursor, shaded as the preview's vertex shader gives it
    texture::PointOptions options;
    options.threads = 1;
    options.max_iterations = kPreviewIterations;
    options.time = time;
    options.normals = {point.n};
    options.uvs = {point.uv};
    const auto values = texture::evaluate_point_outputs(*compiled.texture, parameters, {point.p}, names, options);
    const int components = static_cast<int>(values[4][0] + 0.5f);
    nlohmann::json out = {{"components", components}, {"value", nlohmann::json::array()}};
    for (int c = 0; c < components; ++c) out["value"].push_back(values[static_cast<std::size_t>(c)][0]);
    return out;
  }
  // The one pixel of the plane, as the width x height bake has it (P = uv over the unit square).
  texture::BakeOptions options;
  options.width = options.height = 1;
  options.region = {static_cast<float>(x) / static_cast<float>(width), static_cast<float>(y) / static_cast<float>(height),
                    static_cast<float>(x + 1) / static_cast<float>(width), static_cast<float>(y + 1) / static_cast<float>(height)};
  options.threads = 1;
  options.max_iterations = kPreviewIterations;
  const image::Image pixel = texture::bake_outputs(*compiled.texture, parameters, options, names);
  const int components = static_cast<int>(pixel.pixels[4] + 0.5f);
  nlohmann::json out = {{"components", components}, {"value", nlohmann::json::array()}};
  for (int c = 0; c < components; ++c) out["value"].push_back(pixel.pixels[static_cast<std::size_t>(c)]);
  return out;
}

}  // namespace proctex::cli::serve
