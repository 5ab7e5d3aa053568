#pragma once
// The editor's debugging requests (docs/glsl.md): a texture compiled for the preview with a
// variable shown in place of its colour (POST /api/compile with "show"), and the exact value of
// that variable at a pixel of the plane, computed on the CPU (POST /api/value).
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace proctex::cli::serve {

// compile_to_json of the texture rewritten to show `show` ("EXPR[@LINE]") as its colour: a
// scalar grey, a vector as RGB. The texture's own errors, if it has any, as compile_to_json
// gives them. std::invalid_argument for a malformed `show`.
nlohmann::json compile_shown(const std::string& source, const std::string& show);

// {"value": [components], "components": n} of `show` at pixel (x, y) of a width x height bake
// of the plane (y from the bottom, as gl_FragCoord), with the request's uniforms and images;
// {"components": 0} where execution does not reach it. With "point": {"P", "N", "uv"} (and
// "time"), at that point of the preview's sphere or torus instead (object space). std::invalid_argument for a bad request;
// proctex::UserError for a texture that fails.
nlohmann::json value_at(const nlohmann::json& request, const std::filesystem::path& root);

}  // namespace proctex::cli::serve
